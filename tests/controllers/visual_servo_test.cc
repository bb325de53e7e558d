// controllers/visual_servo.h: the target pose and damped least squares against hand-computed
// values, and the PBVS closed on the UR10 kinematics alone (no simulator): from several start
// poses the nozzle tip reaches the adaptor face within 1 mm and 0.5 deg through the stand-off,
// its speeds never above the caps; stale estimates hold the arm.
#include "controllers/visual_servo.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace vtr {
namespace visual_servo_test {

constexpr double kDeg = kPi / 180.0;

Ur10Joints joints_deg(double a, double b, double c, double d, double e, double f) {
  Ur10Joints q;
  q << a, b, c, d, e, f;
  return q * kDeg;
}

// The nozzle tip 0.25 m out along the flange z; the camera optical frame 0.09 m to the flange's
// +y and 0.05 m out, looking along z_F (x_C = -y_F, y_C = x_F).
Eigen::Isometry3d X_FN() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0, 0, 0.25);
  return X;
}
Eigen::Isometry3d X_FC() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  X.translation() = Eigen::Vector3d(0, 0.09, 0.05);
  return X;
}

// An adaptor facing up (tilted 10 deg about x, yawed 30 deg), below and beside where the nozzle
// of the arm in its ready pose (0, -90, 90, -90, -90, 0) deg points.
Eigen::Isometry3d adaptor_X_BA() {
  const Eigen::Isometry3d X_BN0 =
      ur10_forward_kinematics(joints_deg(0, -90, 90, -90, -90, 0)) * X_FN();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = X_BN0.translation() + Eigen::Vector3d(0.1, -0.15, -0.45);
  X.linear() = (Eigen::AngleAxisd(30 * kDeg, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(10 * kDeg, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return X;
}

// The perfect perception estimate: the adaptor seen from the camera at joint angles q.
Eigen::Isometry3d seen_X_CA(const Ur10Joints& q, const Eigen::Isometry3d& X_BA) {
  return (ur10_forward_kinematics(q) * X_FC()).inverse() * X_BA;
}

TEST(VisualServo, TargetPoseSitsOnTheAdaptorAxisFacingIt) {
  Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
  X_BA.translation() = Eigen::Vector3d(1, 2, 3);
  X_BA.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  // z_A = Rx(90) z = -y: the stand-off 0.2 m out is at (1, 1.8, 3); z_N = -z_A = +y, x_N = x.
  const Eigen::Isometry3d T = nozzle_target_pose(X_BA, 0.2);
  EXPECT_LT((T.translation() - Eigen::Vector3d(1, 1.8, 3)).norm(), 1e-15);
  EXPECT_LT((T.linear().col(2) - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LT((T.linear().col(0) - Eigen::Vector3d::UnitX()).norm(), 1e-15);
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-15);
}

TEST(VisualServo, SaturateKeepsTheDirection) {
  const Eigen::Vector3d s = saturate_norm(Eigen::Vector3d(3, 4, 0), 0.5);
  EXPECT_LT((s - Eigen::Vector3d(0.3, 0.4, 0)).norm(), 1e-15);
  EXPECT_EQ(saturate_norm(Eigen::Vector3d(0.1, 0, 0), 0.5), Eigen::Vector3d(0.1, 0, 0));
}

TEST(VisualServo, DampedLeastSquaresIsTheRegularisedInverse) {
  const Ur10Jacobian J =
      ur10_point_jacobian(joints_deg(10, -80, 70, -60, -90, 20), 6, Eigen::Vector3d(0, 0, 0.25));
  Eigen::Matrix<double, 6, 1> xi;
  xi << 0.1, -0.05, 0.02, 0.1, 0.2, -0.3;
  // lambda = 0: the exact inverse of a full-rank Jacobian.
  EXPECT_LT((damped_least_squares(J, xi, 0.0) - J.inverse() * xi).norm(), 1e-10);
  // lambda > 0: the same as (J^T J + lambda^2 I)^-1 J^T xi (push-through identity), and shorter.
  const double lambda = 0.3;
  const Ur10Joints expected =
      (J.transpose() * J + lambda * lambda * Ur10Jacobian::Identity()).inverse() * J.transpose() *
      xi;
  const Ur10Joints q_dot = damped_least_squares(J, xi, lambda);
  EXPECT_LT((q_dot - expected).norm(), 1e-12);
  EXPECT_LT(q_dot.norm(), (J.inverse() * xi).norm());
}

struct LoopResult {
  double position_error_m = 0, angle_error_rad = 0;   // tip to the face target at the end
  double max_v_mps = 0, max_w_radps = 0;              // from successive tip poses
  double max_insert_v_mps = 0;                        // the same, in kInsert and kMated
  double max_twist_v_mps = 0, max_twist_w_radps = 0;  // realised twists the servo reports
  double max_joint_ratio = 0;                         // max |q_dot_i| / cap_i
  double standoff_error_at_switch_m = -1;             // tip to the stand-off point on kInsert
  double max_off_axis_in_insert_m = 0;                // tip off the adaptor axis in kInsert
  std::vector<VisualServoPhase> phases;               // distinct phases in order
  bool held = false;                                  // some update held (no fresh estimate)
  double axis_angle_rad = 0;                          // z_N against -z_A at the end
};

// roll_jitter_rad: the estimate's roll about the adaptor axis is off by +-this, alternating each
// update (a noisy lug assignment); fresh_until_s: estimates stop coming after this time (the
// last one is then reused with its old stamp); jump_after_s: from this time on the estimate is
// 20 mm off along x_A (a bad late measurement).
LoopResult close_loop(const Ur10Joints& q0, const Eigen::Isometry3d& X_BA, double t_end_s,
                      const VisualServoParams& p = {}, double roll_jitter_rad = 0.0,
                      double fresh_until_s = 1e9, double jump_after_s = 1e9) {
  VisualServo servo(p, X_FC(), X_FN());
  Ur10Joints q = q0;
  const double dt = 0.01;
  LoopResult r;
  const Eigen::Vector3d z_A = X_BA.linear().col(2);
  for (int k = 0; k * dt < t_end_s; ++k) {
    VisualServoInput in;
    in.t_s = k * dt;
    in.has_estimate = true;
    in.estimate_stamp_s = std::min(in.t_s, fresh_until_s) - 0.05;  // 50 ms old, fresh
    Eigen::Isometry3d X_BA_seen = X_BA;
    X_BA_seen.linear() = X_BA.linear() * Eigen::AngleAxisd((k % 2 == 0 ? 1 : -1) * roll_jitter_rad,
                                                           Eigen::Vector3d::UnitZ())
                                             .toRotationMatrix();
    if (in.t_s > jump_after_s) X_BA_seen.translation() += 0.02 * X_BA.linear().col(0);
    in.X_CA = seen_X_CA(q, X_BA_seen);
    in.q_rad = q;
    const VisualServoOutput out = servo.update(in);
    r.held = r.held || out.holding;
    const Eigen::Isometry3d before = ur10_forward_kinematics(q) * X_FN();
    if (r.phases.empty() || r.phases.back() != out.phase) {
      if (out.phase == VisualServoPhase::kInsert)
        r.standoff_error_at_switch_m =
            (before.translation() - nozzle_target_pose(X_BA, p.standoff_m).translation()).norm();
      r.phases.push_back(out.phase);
    }
    q += out.q_dot_radps * dt;
    const Eigen::Isometry3d after = ur10_forward_kinematics(q) * X_FN();
    const double v = (after.translation() - before.translation()).norm() / dt;
    r.max_v_mps = std::max(r.max_v_mps, v);
    r.max_w_radps =
        std::max(r.max_w_radps,
                 rotation_vector_rad(after.linear() * before.linear().transpose()).norm() / dt);
    r.max_twist_v_mps = std::max(r.max_twist_v_mps, out.tip_twist_B.head<3>().norm());
    r.max_twist_w_radps = std::max(r.max_twist_w_radps, out.tip_twist_B.tail<3>().norm());
    for (int i = 0; i < 6; ++i)
      r.max_joint_ratio =
          std::max(r.max_joint_ratio, std::abs(out.q_dot_radps(i)) / p.max_joint_speed_radps(i));
    if (out.phase != VisualServoPhase::kApproach) {
      r.max_insert_v_mps = std::max(r.max_insert_v_mps, v);
      const Eigen::Vector3d d = after.translation() - X_BA.translation();
      r.max_off_axis_in_insert_m =
          std::max(r.max_off_axis_in_insert_m, (d - d.dot(z_A) * z_A).norm());
    }
  }
  const Eigen::Isometry3d face = nozzle_target_pose(X_BA, 0.0);
  const Eigen::Isometry3d tip = ur10_forward_kinematics(q) * X_FN();
  r.position_error_m = (face.translation() - tip.translation()).norm();
  r.angle_error_rad = rotation_vector_rad(face.linear() * tip.linear().transpose()).norm();
  r.axis_angle_rad =
      std::acos(std::clamp(-tip.linear().col(2).dot(X_BA.linear().col(2)), -1.0, 1.0));
  return r;
}

TEST(VisualServo, ClosedLoopBringsTheNozzleToTheFaceFromSeveralStarts) {
  const VisualServoParams p;
  const Eigen::Isometry3d X_BA = adaptor_X_BA();
  for (const Ur10Joints& q0 :
       {joints_deg(0, -90, 90, -90, -90, 0), joints_deg(20, -100, 100, -80, -90, 10),
        joints_deg(-15, -80, 70, -100, -80, -20), joints_deg(35, -70, 60, -110, -100, 40)}) {
    const LoopResult r = close_loop(q0, X_BA, 20.0);
    SCOPED_TRACE(testing::Message() << "start " << (q0 / kDeg).transpose());
    EXPECT_FALSE(r.held);
    // At the face: within 1 mm and 0.5 deg (the loop settles far below both).
    EXPECT_LT(r.position_error_m, 1e-3);
    EXPECT_LT(r.angle_error_rad, 0.5 * kDeg);
    // Approach, then insert from the stand-off (reached within the 2 mm tolerance), then mated.
    ASSERT_EQ(r.phases.size(), 3u);
    EXPECT_EQ(r.phases[0], VisualServoPhase::kApproach);
    EXPECT_EQ(r.phases[1], VisualServoPhase::kInsert);
    EXPECT_EQ(r.phases[2], VisualServoPhase::kMated);
    EXPECT_GE(r.standoff_error_at_switch_m, 0.0);
    EXPECT_LE(r.standoff_error_at_switch_m, p.align_tolerance_m);
    // The insertion runs along the axis: never more than the fall-back distance off it.
    EXPECT_LT(r.max_off_axis_in_insert_m, 4 * p.align_tolerance_m);
    // Speeds: the realised twists obey the caps exactly; the tip's motion over each 10 ms step
    // (the twist held for the step, plus the curvature of the joint motion) within 0.1 %.
    EXPECT_LE(r.max_twist_v_mps, p.max_linear_mps * (1 + 1e-12));
    EXPECT_LE(r.max_twist_w_radps, p.max_angular_radps * (1 + 1e-12));
    EXPECT_LE(r.max_v_mps, p.max_linear_mps * 1.001);
    EXPECT_LE(r.max_w_radps, p.max_angular_radps * 1.001);
    EXPECT_LE(r.max_insert_v_mps, p.insert_max_linear_mps * 1.001);
    EXPECT_LE(r.max_joint_ratio, 1.0 + 1e-12);
    // The caps were active (the start is far away): the loop ran at its speed limits.
    EXPECT_GT(r.max_v_mps, 0.5 * p.max_linear_mps);
  }
}

TEST(VisualServo, WithoutRollAlignmentAJitteryRollEstimateStillMates) {
  // The estimate's roll flips by +-3 deg every update: servoing the roll (the default) chases
  // it and never settles within the 0.23 deg attitude tolerance; with align_roll false the
  // axis and the position converge and the nozzle mates, its roll left where the start had it.
  const Eigen::Isometry3d X_BA = adaptor_X_BA();
  const Ur10Joints q0 = joints_deg(20, -100, 100, -80, -90, 10);
  const LoopResult chasing = close_loop(q0, X_BA, 20.0, {}, 3.0 * kDeg);
  EXPECT_EQ(chasing.phases.size(), 1u);  // approach only
  VisualServoParams free_roll;
  free_roll.align_roll = false;
  const LoopResult r = close_loop(q0, X_BA, 20.0, free_roll, 3.0 * kDeg);
  ASSERT_EQ(r.phases.size(), 3u);
  EXPECT_EQ(r.phases[2], VisualServoPhase::kMated);
  EXPECT_LT(r.position_error_m, 1e-3);
  EXPECT_LT(r.axis_angle_rad, 0.5 * kDeg);
}

TEST(VisualServo, BlindInsertFinishesOnTheLastEstimate) {
  // Estimates stop 0.3 s after the stand-off is reached (the nozzle hides the adaptor): the
  // default holds in kInsert; blind_insert goes on to the face with the pose of the switch.
  const Eigen::Isometry3d X_BA = adaptor_X_BA();
  const Ur10Joints q0 = joints_deg(0, -90, 90, -90, -90, 0);
  const LoopResult seeing = close_loop(q0, X_BA, 20.0);
  ASSERT_EQ(seeing.phases.size(), 3u);
  // When the stand-off was reached: rerun up to the switch to find it.
  double t_switch = -1.0;
  for (double t = 0.5; t < 20.0 && t_switch < 0; t += 0.5)
    if (close_loop(q0, X_BA, t).phases.size() >= 2) t_switch = t;
  ASSERT_GT(t_switch, 0.0);
  const LoopResult holding = close_loop(q0, X_BA, 20.0, {}, 0.0, t_switch + 0.3);
  EXPECT_TRUE(holding.held);
  ASSERT_EQ(holding.phases.size(), 2u);  // stuck in kInsert
  EXPECT_GT(holding.position_error_m, 0.01);
  VisualServoParams blind;
  blind.blind_insert = true;
  const LoopResult r = close_loop(q0, X_BA, 20.0, blind, 0.0, t_switch + 0.3);
  ASSERT_EQ(r.phases.size(), 3u);
  EXPECT_EQ(r.phases[2], VisualServoPhase::kMated);
  EXPECT_LT(r.position_error_m, 1e-3);
  // Blind means blind: an estimate 20 mm off from 0.3 s after the switch moves a seeing
  // insertion there, not a blind one.
  const LoopResult jumped_seeing = close_loop(q0, X_BA, 20.0, {}, 0.0, 1e9, t_switch + 0.3);
  EXPECT_NEAR(jumped_seeing.position_error_m, 0.02, 0.002);
  const LoopResult jumped_blind = close_loop(q0, X_BA, 20.0, blind, 0.0, 1e9, t_switch + 0.3);
  EXPECT_LT(jumped_blind.position_error_m, 1e-3);
}

TEST(VisualServo, JointSpeedCapsLimitEveryJoint) {
  VisualServoParams p;
  p.max_joint_speed_radps = Ur10Joints::Constant(0.05);  // 2.9 deg/s on every joint
  VisualServo servo(p, X_FC(), X_FN());
  const Ur10Joints q = joints_deg(0, -90, 90, -90, -90, 0);
  VisualServoInput in;
  in.has_estimate = true;
  in.X_CA = seen_X_CA(q, adaptor_X_BA());
  in.q_rad = q;
  const VisualServoOutput out = servo.update(in);
  // The far target asks for more: the largest joint runs exactly at its cap.
  EXPECT_NEAR(out.q_dot_radps.cwiseAbs().maxCoeff(), 0.05, 1e-12);
  // The direction is the uncapped one's: the same command as the default caps, scaled.
  VisualServo free_servo(VisualServoParams{}, X_FC(), X_FN());
  const Ur10Joints uncapped = free_servo.update(in).q_dot_radps;
  EXPECT_LT((out.q_dot_radps.normalized() - uncapped.normalized()).norm(), 1e-12);
}

TEST(VisualServo, HoldsWithoutAFreshEstimate) {
  VisualServo servo(VisualServoParams{}, X_FC(), X_FN());
  const Ur10Joints q = joints_deg(0, -90, 90, -90, -90, 0);
  VisualServoInput in;
  in.t_s = 5.0;
  in.q_rad = q;
  in.X_CA = seen_X_CA(q, adaptor_X_BA());
  in.has_estimate = false;
  VisualServoOutput out = servo.update(in);
  EXPECT_TRUE(out.holding);
  EXPECT_EQ(out.q_dot_radps, Ur10Joints::Zero());
  // 0.21 s old: stale (max_estimate_age_s = 0.2); 0.19 s old: fresh.
  in.has_estimate = true;
  in.estimate_stamp_s = 4.79;
  out = servo.update(in);
  EXPECT_TRUE(out.holding);
  EXPECT_EQ(out.q_dot_radps, Ur10Joints::Zero());
  in.estimate_stamp_s = 4.81;
  out = servo.update(in);
  EXPECT_FALSE(out.holding);
  EXPECT_GT(out.q_dot_radps.norm(), 0.0);
}

TEST(VisualServo, FallsBackToTheApproachWhenTheAdaptorMoves) {
  const Eigen::Isometry3d X_BA = adaptor_X_BA();
  VisualServo servo(VisualServoParams{}, X_FC(), X_FN());
  Ur10Joints q = joints_deg(0, -90, 90, -90, -90, 0);
  auto step = [&](const Eigen::Isometry3d& adaptor, double t) {
    VisualServoInput in;
    in.t_s = t;
    in.has_estimate = true;
    in.estimate_stamp_s = t;
    in.X_CA = seen_X_CA(q, adaptor);
    in.q_rad = q;
    const VisualServoOutput out = servo.update(in);
    q += out.q_dot_radps * 0.01;
    return out;
  };
  double t = 0;
  for (; t < 15.0; t += 0.01) step(X_BA, t);
  ASSERT_EQ(servo.phase(), VisualServoPhase::kMated);
  // The adaptor jumps 5 cm sideways: the nozzle backs off to the new stand-off first.
  Eigen::Isometry3d moved = X_BA;
  moved.translation() += 0.05 * X_BA.linear().col(0);
  const VisualServoOutput out = step(moved, t);
  EXPECT_EQ(out.phase, VisualServoPhase::kApproach);
  EXPECT_LT((out.X_BN_target.translation() - nozzle_target_pose(moved, 0.15).translation()).norm(),
            1e-9);
}

}  // namespace visual_servo_test
}  // namespace vtr
