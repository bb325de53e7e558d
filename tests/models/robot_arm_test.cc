// models/robot_arm.h: the simulated UR10-class arm in a world follows joint-rate commands, obeys
// its speed and joint limits, and places its links, camera and nozzle parts where the forward
// kinematics says (checked by hand at the stretched-out pose); scripted joint targets, bad input,
// determinism.
#include "models/robot_arm.h"

#include <gtest/gtest.h>

#include "controllers/visual_servo.h"
#include "engine/rotation.h"
#include "engine/spawn.h"
#include "engine/world.h"
#include "sensors/sensor_mount.h"
#include "tests/test_support.h"

namespace vtr {
namespace robot_arm_test {

constexpr double kDeg = kPi / 180.0;

std::string arm_yaml(const std::string& params,
                     const std::string& pose = "{xyz_m: [1, 2, 0.5], rpy_deg: [0, 0, 90]}") {
  return R"(
name: arm
physics: {dt_s: 0.01, substeps: 2}
entities:
  - name: arm
    model: robot_arm
    pose: )" +
         pose + R"(
    params: )" +
         params + "\n";
}

Eigen::Isometry3d pose_of(const World& world, const std::string& name) {
  return world.state(*world.find_body(name)).pose();
}

// Every moving part against X_WB * FK(q) * X_F_part, metres.
double max_part_error_m(const World& world, const RobotArmPort& port) {
  const auto X_BL = ur10_link_frames(port.q_rad);
  double worst = 0;
  for (std::size_t i = 0; i < 7; ++i) {
    const Eigen::Isometry3d X = pose_of(world, std::string("arm/") + kRobotArmLinkNames[i]);
    const Eigen::Isometry3d expected = port.X_WB * X_BL[i];
    worst = std::max(worst, (X.matrix() - expected.matrix()).cwiseAbs().maxCoeff());
  }
  for (const auto& [name, X_FP] :
       {std::pair{"arm/camera", port.X_FC}, std::pair{"arm/nozzle", port.X_FN}}) {
    const Eigen::Isometry3d expected = port.X_WB * X_BL[6] * X_FP;
    worst =
        std::max(worst, (pose_of(world, name).matrix() - expected.matrix()).cwiseAbs().maxCoeff());
  }
  return worst;
}

TEST(RobotArm, PartsSitWhereTheKinematicsSaysAtTheStretchedPose) {
  auto spawned = test::spawn_text(arm_yaml("{}"));
  World& world = *spawned.world;
  const auto port = world.port<RobotArmPort>("arm");
  ASSERT_NE(port, nullptr);
  EXPECT_EQ(world.body_kind(*world.find_body("arm/base")), BodyKind::kStatic);
  for (const char* part : {"arm/shoulder", "arm/upper_arm", "arm/forearm", "arm/wrist_1",
                           "arm/wrist_2", "arm/wrist_3", "arm/camera", "arm/nozzle"})
    EXPECT_EQ(world.body_kind(*world.find_body(part)), BodyKind::kKinematic) << part;
  // All joints at zero, base at (1, 2, 0.5) turned 90 deg about z: (x, y, z)_B -> (1 - y, 2 + x,
  // 0.5 + z). Flange at (-1.1843, -0.256141, 0.0116)_B with z_F = -y_B; the nozzle tip 0.25 m
  // along z_F; the camera 0.18 m along y_F = z_B.
  const Eigen::Isometry3d X_flange = pose_of(world, "arm/wrist_3");
  EXPECT_LT((X_flange.translation() - Eigen::Vector3d(1.256141, 0.8157, 0.5116)).norm(), 1e-9);
  EXPECT_LT((X_flange.linear().col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-9);
  const Eigen::Isometry3d X_nozzle = pose_of(world, "arm/nozzle");
  EXPECT_LT((X_nozzle.translation() - Eigen::Vector3d(1.506141, 0.8157, 0.5116)).norm(), 1e-9);
  EXPECT_LT((X_nozzle.linear().col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-9);
  const Eigen::Isometry3d X_camera = pose_of(world, "arm/camera");
  EXPECT_LT((X_camera.translation() - Eigen::Vector3d(1.256141, 0.8157, 0.6916)).norm(), 1e-9);
  // rpy (0, -66, -90) in F: x = (0, -sin 24, cos 24)_F = (0, -cos 24, -sin 24)_B, which the base's
  // yaw turns onto (cos 24, 0, -sin 24): along the world x, 24 deg down onto the nozzle axis;
  // y = x_F = x_B -> +y of the world; z = (0, cos 24, sin 24)_F -> (sin 24, 0, cos 24).
  const double c = std::cos(24 * kDeg), s = std::sin(24 * kDeg);
  EXPECT_LT((X_camera.linear().col(0) - Eigen::Vector3d(c, 0, -s)).norm(), 1e-9);
  EXPECT_LT((X_camera.linear().col(1) - Eigen::Vector3d::UnitY()).norm(), 1e-9);
  EXPECT_LT((X_camera.linear().col(2) - Eigen::Vector3d(s, 0, c)).norm(), 1e-9);
  // The view axis meets the nozzle axis 0.40 m out of the flange (0.15 m beyond the tip).
  const Eigen::Vector3d meet = X_flange * Eigen::Vector3d(0, 0, 0.18 / std::tan(24 * kDeg));
  const Eigen::Vector3d to_meet = meet - X_camera.translation();
  EXPECT_LT((to_meet.normalized() - X_camera.linear().col(0)).norm(), 1e-9);
  EXPECT_NEAR(0.18 / std::tan(24 * kDeg), 0.4043, 1e-4);
  EXPECT_LT(max_part_error_m(world, *port), 1e-9);
  // The nozzle mesh: a 0.07 m cylinder from z_N = -0.25 to 0; the camera housing behind x = 0.
  const TriangleMesh& nozzle = *world.body_visual(*world.find_body("arm/nozzle"));
  EXPECT_NEAR(nozzle.bounds_min().z(), -0.25, 1e-6);
  EXPECT_NEAR(nozzle.bounds_max().z(), 0.0, 1e-6);
  EXPECT_NEAR(nozzle.bounds_max().x(), 0.035, 1e-6);
  const TriangleMesh& camera = *world.body_visual(*world.find_body("arm/camera"));
  EXPECT_NEAR(camera.bounds_min().x(), -0.025, 1e-6);
  EXPECT_NEAR(camera.bounds_max().x(), 0.0, 1e-6);
  EXPECT_NEAR(camera.bounds_max().y(), 0.045, 1e-6);
}

TEST(RobotArm, FollowsJointRateCommands) {
  auto spawned = test::spawn_text(arm_yaml("{initial_joints_deg: [0, -90, 90, -90, -90, 0]}"));
  World& world = *spawned.world;
  const auto port = world.port<RobotArmPort>("arm");
  Ur10Joints q0;
  q0 << 0, -90, 90, -90, -90, 0;
  q0 *= kDeg;
  EXPECT_LT((port->q_rad - q0).norm(), 1e-15);
  Ur10Joints rate;
  rate << 0.5, -0.3, 0.8, 1.0, -1.2, 2.0;  // rad/s, all inside the UR10 speed limits
  port->command_radps = rate;
  Eigen::Vector3d p_prev = pose_of(world, "arm/nozzle").translation();
  for (int k = 1; k <= 50; ++k) {
    world.step();
    const double t = 0.01 * k;
    ASSERT_LT((port->q_rad - (q0 + rate * t)).cwiseAbs().maxCoeff(), 1e-12) << k;
    EXPECT_LT((port->q_dot_radps - rate).norm(), 1e-12);
    EXPECT_NEAR(port->stamp_s, t, 1e-12);
    ASSERT_LT(max_part_error_m(world, *port), 1e-9) << k;
    // The reported nozzle velocity is the kinematic twist: it matches the motion over the step
    // to first order (the step is 10 ms, the path curves).
    const BodyState s = world.state(*world.find_body("arm/nozzle"));
    EXPECT_LT((s.v_WB_mps - (s.p_WB_m - p_prev) / 0.01).norm(), 0.05 * s.v_WB_mps.norm()) << k;
    p_prev = s.p_WB_m;
  }
  // Stop: the arm holds.
  port->command_radps.setZero();
  const Ur10Joints held = port->q_rad;
  for (int k = 0; k < 10; ++k) world.step();
  EXPECT_EQ(port->q_rad, held);
  EXPECT_EQ(world.warnings().count(warning_kind::kValueClamped), 0);
}

TEST(RobotArm, ClampsRatesToTheSpeedLimitsAndStopsAtTheJointLimits) {
  auto spawned = test::spawn_text(arm_yaml("{initial_joints_deg: [0, 0, 0, 0, 0, 350]}"));
  World& world = *spawned.world;
  const auto port = world.port<RobotArmPort>("arm");
  port->command_radps = Ur10Joints::Constant(10.0);  // beyond every limit
  world.step();
  // 120 deg/s on the base and shoulder, 180 deg/s on the others.
  Ur10Joints limit;
  limit << 120, 120, 180, 180, 180, 180;
  limit *= kDeg;
  EXPECT_LT((port->q_dot_radps - limit).norm(), 1e-12);
  EXPECT_GT(world.warnings().count(warning_kind::kValueClamped), 0);
  // Joint 6 starts 10 deg short of +360: it reaches the limit after 10/180 s and stays there.
  for (int k = 0; k < 20; ++k) world.step();
  EXPECT_EQ(port->q_rad(5), 2 * kPi);
  EXPECT_TRUE(port->at_limit[5]);
  EXPECT_FALSE(port->at_limit[0]);
  EXPECT_EQ(port->q_dot_radps(5), 0.0);
  EXPECT_NEAR(port->q_rad(0), 120 * kDeg * 0.21, 1e-12);
  EXPECT_LT(max_part_error_m(world, *port), 1e-9);
  // Commanding back leaves the limit.
  port->command_radps.setZero();
  port->command_radps(5) = -1.0;
  world.step();
  EXPECT_NEAR(port->q_rad(5), 2 * kPi - 0.01, 1e-12);
  EXPECT_FALSE(port->at_limit[5]);
}

TEST(RobotArm, IntegrateClampsRateThenTravel) {
  Ur10Joints q = Ur10Joints::Zero();
  q(2) = 2 * kPi - 0.001;
  Ur10Joints cmd = Ur10Joints::Zero();
  cmd(0) = -5.0;
  cmd(2) = 1.0;
  std::array<bool, 6> at{};
  const Ur10Joints applied =
      robot_arm_integrate(q, cmd, Ur10Joints(ur10::kMaxJointSpeed_radps.data()), 0.01, &at);
  EXPECT_NEAR(applied(0), -120 * kDeg, 1e-15);
  EXPECT_NEAR(q(0), -120 * kDeg * 0.01, 1e-15);
  EXPECT_NEAR(applied(2), 0.1, 1e-9);  // 1 mrad left of travel in 10 ms
  EXPECT_EQ(q(2), 2 * kPi);
  EXPECT_TRUE(at[2]);
}

TEST(RobotArm, FollowsAScriptedJointMotion) {
  auto spawned =
      test::spawn_text(arm_yaml("{joint_script: [{t_s: 0, joints_deg: [0, -90, 90, -90, -90, 0]}, "
                                "{t_s: 1, joints_deg: [30, -90, 90, -90, -90, 0]}, "
                                "{t_s: 1.5, joints_deg: [30, -90, 90, -90, -90, 180]}]}"));
  World& world = *spawned.world;
  const auto port = world.port<RobotArmPort>("arm");
  EXPECT_NEAR(port->q_rad(3), -90 * kDeg, 1e-15);
  for (int k = 0; k < 50; ++k) world.step();  // 30 deg/s on the base: within its limit
  EXPECT_NEAR(port->q_rad(0), 15 * kDeg, 1e-12);
  for (int k = 0; k < 60; ++k) world.step();
  // t = 1.1 s: the wrist is asked for 360 deg/s, twice its limit: it runs at 180 deg/s.
  EXPECT_NEAR(port->q_rad(0), 30 * kDeg, 1e-12);
  EXPECT_NEAR(port->q_rad(5), 18 * kDeg, 1e-9);
  for (int k = 0; k < 100; ++k) world.step();
  EXPECT_NEAR(port->q_rad(5), 180 * kDeg, 1e-9);  // t = 2.1 s: caught up and holding
  EXPECT_LT(max_part_error_m(world, *port), 1e-9);
  EXPECT_EQ(world.warnings().count(warning_kind::kValueClamped), 0);
  // The script resolves back to degrees.
  const YAML::Node yaml = spawned.scenario.entities[0].params.yaml();
  EXPECT_DOUBLE_EQ(yaml["joint_script"][1]["joints_deg"][0].as<double>(), 30.0);
  EXPECT_DOUBLE_EQ(yaml["max_joint_speed_degps"][2].as<double>(), 180.0);
}

TEST(RobotArm, ScriptTargetInterpolatesLinearly) {
  std::vector<RobotArmWaypoint> script(2);
  script[0].t_s = 1.0;
  script[1].t_s = 3.0;
  script[1].joints_deg = Ur10Joints::Constant(20.0);
  EXPECT_EQ(robot_arm_script_target(script, 0.0), Ur10Joints::Zero());
  // A quarter of the way at 1.5 s: 5 deg; the end target after the script.
  EXPECT_LT((robot_arm_script_target(script, 1.5) - Ur10Joints::Constant(5 * kDeg)).norm(), 1e-15);
  EXPECT_LT((robot_arm_script_target(script, 9.0) - Ur10Joints::Constant(20 * kDeg)).norm(), 1e-15);
}

TEST(RobotArm, LongScriptFindsTheSegmentOfAnyTime) {
  // 100k waypoints q1 = i deg at t = i ms: the target at any time is on its own segment (the
  // lookup is a binary search, so a long script does not cost n per substep).
  std::vector<RobotArmWaypoint> script(100000);
  for (std::size_t i = 0; i < script.size(); ++i) {
    script[i].t_s = 0.001 * static_cast<double>(i);
    script[i].joints_deg(0) = std::fmod(static_cast<double>(i), 360.0);
  }
  for (const double t : {0.0005, 0.0015, 12.3455, 99.9985}) {
    const double i = std::floor(t / 0.001);
    const double expected = std::fmod(i, 360.0) + (t / 0.001 - i);
    EXPECT_NEAR(robot_arm_script_target(script, t)(0), expected * kDeg, 1e-9) << t;
  }
  EXPECT_EQ(robot_arm_script_target(script, 1e9)(0), script.back().joints_deg(0) * kDeg);
}

TEST(RobotArm, SameCommandsSamePoses) {
  auto a = test::spawn_text(arm_yaml("{initial_joints_deg: [10, -80, 70, -100, -80, -20]}"));
  auto b = test::spawn_text(arm_yaml("{initial_joints_deg: [10, -80, 70, -100, -80, -20]}"));
  for (int k = 0; k < 100; ++k) {
    Ur10Joints cmd;
    for (int i = 0; i < 6; ++i) cmd(i) = std::sin(0.05 * k + i);
    a.world->port<RobotArmPort>("arm")->command_radps = cmd;
    b.world->port<RobotArmPort>("arm")->command_radps = cmd;
    a.world->step();
    b.world->step();
  }
  for (std::size_t i = 0; i < a.world->body_count(); ++i) {
    const BodyState sa = a.world->state(i), sb = b.world->state(i);
    EXPECT_EQ(sa.p_WB_m, sb.p_WB_m) << i;
    EXPECT_EQ(sa.q_WB.coeffs(), sb.q_WB.coeffs()) << i;
  }
}

TEST(RobotArm, VisualServoBringsTheSimulatedNozzleToATrueAdaptor) {
  // The flight code's servo closed through the arm's port, with the adaptor pose taken from the
  // truth in the camera's optical frame (a camera mounted on arm/camera with no offset): the
  // model integrates the commands the servo caps, so the nozzle ends on the face.
  auto spawned = test::spawn_text(
      arm_yaml("{initial_joints_deg: [0, -90, 90, -90, -90, 0]}", "{xyz_m: [0, 0, 0]}"));
  World& world = *spawned.world;
  const auto port = world.port<RobotArmPort>("arm");
  Eigen::Isometry3d X_MO = Eigen::Isometry3d::Identity();
  X_MO.linear() = optical_to_mount_rotation();
  const Eigen::Isometry3d X_FC = port->X_FC * X_MO;  // optical frame in the flange
  // An adaptor face up, 0.45 m below and beside the nozzle tip's start, tilted 8 deg.
  const Eigen::Isometry3d tip0 = pose_of(world, "arm/nozzle");
  Eigen::Isometry3d X_WA = Eigen::Isometry3d::Identity();
  X_WA.translation() = tip0.translation() + Eigen::Vector3d(0.08, 0.1, -0.45);
  X_WA.linear() = Eigen::AngleAxisd(8 * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix();
  VisualServo servo(VisualServoParams{}, X_FC, port->X_FN);
  for (int k = 0; k < 1500; ++k) {
    VisualServoInput in;
    in.t_s = world.time_s();
    in.has_estimate = true;
    in.estimate_stamp_s = in.t_s;
    in.q_rad = port->q_rad;
    const Eigen::Isometry3d X_WC = pose_of(world, "arm/camera") * X_MO;
    in.X_CA = X_WC.inverse() * X_WA;
    port->command_radps = servo.update(in).q_dot_radps;
    world.step();
  }
  EXPECT_EQ(servo.phase(), VisualServoPhase::kMated);
  const Eigen::Isometry3d face = nozzle_target_pose(X_WA, 0.0);
  const Eigen::Isometry3d tip = pose_of(world, "arm/nozzle");
  EXPECT_LT((tip.translation() - face.translation()).norm(), 1e-3);
  EXPECT_LT(rotation_vector_rad(face.linear() * tip.linear().transpose()).norm(), 0.5 * kDeg);
  // z_N against -z_A: the nozzle points into the adaptor.
  EXPECT_GT(tip.linear().col(2).dot(-X_WA.linear().col(2)), std::cos(0.5 * kDeg));
  EXPECT_EQ(world.warnings().count(warning_kind::kValueClamped), 0);
}

TEST(RobotArm, RejectsBadParams) {
  struct Case {
    const char* params;
    const char* key;
    const char* says;
  };
  for (const Case& c : {
           Case{"{initial_joints_deg: [0, 0, 0, 0, 0]}", "initial_joints_deg", "six joint angles"},
           Case{"{initial_joints_deg: [0, 0, 400, 0, 0, 0]}", "initial_joints_deg", "[-360, 360]"},
           Case{"{max_joint_speed_degps: [1, 1, 1, 1, 1, 0]}", "max_joint_speed_degps", "> 0"},
           Case{"{nozzle_diameter_m: 0}", "nozzle_diameter_m", ""},
           Case{"{joint_script: [{t_s: 1, joints_deg: [0, 0, 0, 0, 0, 0]}, "
                "{t_s: 1, joints_deg: [0, 0, 0, 0, 0, 0]}]}",
                "joint_script", "increase"},
           Case{"{joint_script: [{t_s: 0, joints_deg: [0, 0, 0, 0, 0, 0], speed: 1}]}",
                "joint_script", "speed"},
           Case{"{body_material: nope}", "body_material", ""},
       }) {
    const std::string m = test::load_error(arm_yaml(c.params));
    EXPECT_NE(m.find(std::string("entities.arm.params.") + c.key), std::string::npos)
        << c.params << ": " << m;
    EXPECT_NE(m.find(c.says), std::string::npos) << c.params << ": " << m;
  }
}

}  // namespace robot_arm_test
}  // namespace vtr
