#include "controllers/visual_servo.h"

#include <algorithm>
#include <cmath>

namespace vtr {

const char* visual_servo_phase_name(VisualServoPhase phase) {
  switch (phase) {
    case VisualServoPhase::kApproach:
      return "approach";
    case VisualServoPhase::kInsert:
      return "insert";
    case VisualServoPhase::kMated:
      return "mated";
  }
  return "approach";
}

Eigen::Isometry3d nozzle_target_pose(const Eigen::Isometry3d& X_BA, double offset_m) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  // Rx(pi) = diag(1, -1, -1): x stays, y and z flip.
  X.linear() = X_BA.linear() * Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  X.translation() = X_BA.translation() + offset_m * X_BA.linear().col(2);
  return X;
}

Eigen::Vector3d saturate_norm(const Eigen::Vector3d& x, double cap) {
  const double n = x.norm();
  return n > cap ? Eigen::Vector3d(x * (cap / n)) : x;
}

Ur10Joints damped_least_squares(const Ur10Jacobian& J, const Eigen::Matrix<double, 6, 1>& xi,
                                double lambda) {
  const Ur10Jacobian A = J * J.transpose() + lambda * lambda * Ur10Jacobian::Identity();
  return J.transpose() * A.ldlt().solve(xi);
}

VisualServo::VisualServo(const VisualServoParams& params, const Eigen::Isometry3d& X_FC,
                         const Eigen::Isometry3d& X_FN)
    : p_(params), X_FC_(X_FC), X_FN_(X_FN) {}

VisualServoOutput VisualServo::update(const VisualServoInput& in) {
  VisualServoOutput out;
  out.phase = phase_;
  out.position_error_m = last_position_error_m_;
  out.angle_error_rad = last_angle_error_rad_;
  // Blind: from the switch to kInsert on, the adaptor pose latched then (base frame).
  const bool blind =
      p_.blind_insert && phase_ != VisualServoPhase::kApproach && X_BA_latched_.has_value();
  const bool fresh =
      blind || (in.has_estimate && in.t_s - in.estimate_stamp_s <= p_.max_estimate_age_s);
  if (!fresh) return out;  // hold: zero rates, phase kept
  out.holding = false;

  const Eigen::Isometry3d X_BF = ur10_forward_kinematics(in.q_rad);
  const Eigen::Isometry3d X_BA = blind ? *X_BA_latched_ : X_BF * X_FC_ * in.X_CA;
  const Eigen::Isometry3d X_BN = X_BF * X_FN_;

  // Tip errors to a target at `offset` on the axis.
  auto errors = [&](double offset, Eigen::Isometry3d* target, Eigen::Vector3d* e_p,
                    Eigen::Vector3d* e_R) {
    *target = nozzle_target_pose(X_BA, offset);
    *e_p = target->translation() - X_BN.translation();
    if (p_.align_roll) {
      *e_R = rotation_vector_rad(target->linear() * X_BN.linear().transpose());
    } else {
      // The smallest rotation from the nozzle axis onto the target axis.
      const Eigen::Vector3d z_N = X_BN.linear().col(2), z_T = target->linear().col(2);
      const Eigen::Vector3d axis = z_N.cross(z_T);
      const double s = axis.norm();
      if (s > 0.0) {
        *e_R = axis * (std::atan2(s, z_N.dot(z_T)) / s);
      } else {  // parallel: none; opposite: a half turn about the nozzle's x axis
        *e_R = z_N.dot(z_T) > 0.0 ? Eigen::Vector3d::Zero()
                                  : Eigen::Vector3d(3.14159265358979323846 * X_BN.linear().col(0));
      }
    }
  };
  Eigen::Isometry3d target;
  Eigen::Vector3d e_p, e_R;

  // Phase logic (hysteresis: 4x the tolerances to fall back).
  if (phase_ != VisualServoPhase::kApproach) {
    errors(0.0, &target, &e_p, &e_R);
    const Eigen::Vector3d z_A = X_BA.linear().col(2);
    const Eigen::Vector3d r = X_BN.translation() - X_BA.translation();
    const double off_axis_m = (r - r.dot(z_A) * z_A).norm();
    if (off_axis_m > 4.0 * p_.align_tolerance_m || e_R.norm() > 4.0 * p_.align_tolerance_rad) {
      phase_ = VisualServoPhase::kApproach;
      X_BA_latched_.reset();
    }
  }
  if (phase_ == VisualServoPhase::kApproach) {
    errors(p_.standoff_m, &target, &e_p, &e_R);
    if (e_p.norm() <= p_.align_tolerance_m && e_R.norm() <= p_.align_tolerance_rad) {
      phase_ = VisualServoPhase::kInsert;
      if (p_.blind_insert) X_BA_latched_ = X_BA;
      errors(0.0, &target, &e_p, &e_R);
    }
  }
  if (phase_ == VisualServoPhase::kInsert && e_p.norm() <= p_.align_tolerance_m &&
      e_R.norm() <= p_.align_tolerance_rad)
    phase_ = VisualServoPhase::kMated;
  const double v_max =
      phase_ == VisualServoPhase::kApproach ? p_.max_linear_mps : p_.insert_max_linear_mps;

  // Capped proportional twist of the tip, then damped least squares.
  Eigen::Matrix<double, 6, 1> xi;
  xi.head<3>() = saturate_norm(p_.gain_linear_1ps * e_p, v_max);
  xi.tail<3>() = saturate_norm(p_.gain_angular_1ps * e_R, p_.max_angular_radps);
  const Ur10Jacobian J = ur10_point_jacobian(in.q_rad, 6, X_FN_.translation());
  Ur10Joints q_dot = damped_least_squares(J, xi, p_.damping_lambda);

  // Joint-speed caps, then the tip caps on the realised twist; both keep the direction.
  double joint_ratio = 1.0;
  for (int i = 0; i < ur10::kJointCount; ++i)
    joint_ratio = std::max(joint_ratio, std::abs(q_dot(i)) / p_.max_joint_speed_radps(i));
  q_dot /= joint_ratio;
  Eigen::Matrix<double, 6, 1> realised = J * q_dot;
  const double tip_ratio = std::max(
      {1.0, realised.head<3>().norm() / v_max, realised.tail<3>().norm() / p_.max_angular_radps});
  q_dot /= tip_ratio;
  realised /= tip_ratio;

  out.q_dot_radps = q_dot;
  out.tip_twist_B = realised;
  out.phase = phase_;
  out.position_error_m = last_position_error_m_ = e_p.norm();
  out.angle_error_rad = last_angle_error_rad_ = e_R.norm();
  out.X_BN_target = target;
  return out;
}

}  // namespace vtr
