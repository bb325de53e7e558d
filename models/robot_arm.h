// `model: robot_arm` — a kinematic (not dynamic) UR10-class 6-DOF serial arm carrying a camera
// and a refuelling nozzle on its tool flange (issue 20 item 4; seed 001 refuels a parked aircraft
// with such a manipulator). The joints integrate joint-rate commands (rad/s) written into the
// arm's port, clamped to the speed limits, every physics substep, and stop at the joint limits
// (+-360 deg, UR10). Every link is a kinematic Bullet body placed by the flight code's forward
// kinematics (controllers/ur10_kinematics.h); nothing collides with it (contact is judged from
// the part poses), sensors see its meshes.
//
// Frames: the entity pose is the base frame B (DH frame 0: the mounting plate, z up along joint
// 1); the flange F is DH frame 6 (z_F out of the flange face). Parts, each body frame = the
// named frame:
//   ENTITY/base       static, frame B (pedestal up to the shoulder, height d1)
//   ENTITY/shoulder, ENTITY/upper_arm, ENTITY/forearm, ENTITY/wrist_1, ENTITY/wrist_2,
//   ENTITY/wrist_3    kinematic, DH frames 1..6 (wrist_3 carries the flange disc)
//   ENTITY/camera     kinematic, frame X_FC = camera_xyz_m / camera_rpy_deg in F; its axes follow
//                     the body convention of sensor mounts (x forward along the view, y left, z
//                     up): mount a sensor here ("ENTITY/camera"). The origin is the centre of the
//                     D435-sized housing's front face; the housing (25 x 90 x 25 mm) lies behind
//                     it (x from -0.025 to 0), on a bracket from the flange. The default sits
//                     0.18 m to the flange's +y and looks at the nozzle axis 0.40 m out, the
//                     stand-off point of a 0.25 m nozzle and a 0.15 m stand-off: rpy (0, -66, -90)
//                     gives x = (0, -sin 24, cos 24), y = x_F, z = (0, cos 24, sin 24) in F, so the
//                     nozzle shows at the bottom of the image. At 0.18 m off the axis the nozzle
//                     does not hide an adaptor (radius 0.0445 m) at the stand-off.
//   ENTITY/nozzle     kinematic, the nozzle tip frame N = nozzle_xyz_m / nozzle_rpy_deg in F:
//                     origin at the centre of the tip face, +z_N along the nozzle axis out of
//                     the tip (the insertion direction, controllers/visual_servo.h). The nozzle
//                     is a cylinder of nozzle_diameter_m from z_N = -nozzle_length_m to 0.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "controllers/ur10_kinematics.h"
#include "engine/extensions.h"

namespace vtr {

/// One waypoint of a scripted joint motion.
struct RobotArmWaypoint {
  double t_s = 0.0;                            ///< time, s (strictly increasing along the script)
  Ur10Joints joints_deg = Ur10Joints::Zero();  ///< joint targets, degrees (within +-360)
};

/// Resolved parameters.
struct RobotArmParams {
  /// Joint angles at t = 0, degrees (within +-360).
  Ur10Joints initial_joints_deg = Ur10Joints::Zero();
  /// Joint-speed limits, deg/s (UR10: 120, 120, 180, 180, 180, 180).
  Ur10Joints max_joint_speed_degps = (Ur10Joints() << 120, 120, 180, 180, 180, 180).finished();
  Eigen::Vector3d camera_xyz_m{0.0, 0.18, 0.0};       ///< camera part origin in the flange F, m
  Eigen::Vector3d camera_rpy_deg{0.0, -66.0, -90.0};  ///< camera part roll, pitch, yaw in F, deg
  Eigen::Vector3d nozzle_xyz_m{0.0, 0.0, 0.25};       ///< nozzle tip in F, m
  Eigen::Vector3d nozzle_rpy_deg{0.0, 0.0, 0.0};  ///< nozzle tip frame roll, pitch, yaw in F, deg
  double nozzle_diameter_m = 0.07;                ///< nozzle outer diameter (2.5 in class), m
  double nozzle_length_m = 0.25;                  ///< nozzle length behind its tip, m
  /// Scripted joint motion: with waypoints, the arm follows the piecewise-linear joint targets
  /// (held before the first and after the last) instead of the port's command, at its speed
  /// limits at most.
  std::vector<RobotArmWaypoint> joint_script;
  std::string body_material = "default";    ///< material of the links and the camera housing
  std::string nozzle_material = "default";  ///< material of the nozzle
};

/// Every key of the model's `params:` with unit, default, bounds and doc (engine/params.h).
void visit_params(ParamVisitor& v, RobotArmParams& p);

/// Pose of the camera part in the flange, X_FC (metres), from the params.
Eigen::Isometry3d robot_arm_X_F_camera(const RobotArmParams& p);
/// Pose of the nozzle tip frame in the flange, X_FN (metres), from the params.
Eigen::Isometry3d robot_arm_X_F_nozzle(const RobotArmParams& p);

/// Joint targets of a script at time t_s, rad: linear in joint space between waypoints, the end
/// targets outside.
/// Precondition: the script is not empty and its times increase.
Ur10Joints robot_arm_script_target(const std::vector<RobotArmWaypoint>& script, double t_s);

/// Body names of the links, DH frames 0..6: base, shoulder, upper_arm, forearm, wrist_1, wrist_2,
/// wrist_3 (each prefixed "ENTITY/").
extern const std::array<const char*, 7> kRobotArmLinkNames;

/// The arm's command and feedback, published as World port "ENTITY" (World::port<RobotArmPort>).
/// A pipeline writes `command_radps`; the arm fills the rest every substep.
struct RobotArmPort {
  Ur10Joints command_radps = Ur10Joints::Zero();  ///< joint-rate command, rad/s (flight code)
  Ur10Joints q_rad = Ur10Joints::Zero();          ///< joint angles after the last substep, rad
  Ur10Joints q_dot_radps = Ur10Joints::Zero();    ///< joint rates applied in it, rad/s
  double stamp_s = 0.0;                           ///< time of q_rad, s
  std::array<bool, 6> at_limit{};                 ///< joint i stopped at +-360 deg
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  ///< base frame in the world, m
  Eigen::Isometry3d X_FC = Eigen::Isometry3d::Identity();  ///< camera part in the flange, m
  Eigen::Isometry3d X_FN = Eigen::Isometry3d::Identity();  ///< nozzle tip in the flange, m
};

/// One substep of the joints (what the model does before each Bullet substep of length h_s):
/// rates = command clamped to +-max_joint_speed, q += rates h_s, q clamped to +-360 deg (the
/// applied rate is then what reached the limit). Returns the applied rates, rad/s; *at_limit
/// (optional) tells which joints stopped at a limit.
Ur10Joints robot_arm_integrate(Ur10Joints& q_rad, const Ur10Joints& command_radps,
                               const Ur10Joints& max_speed_radps, double h_s,
                               std::array<bool, 6>* at_limit = nullptr);

/// The registry entry. Parts: see the header comment.
ModelType robot_arm_model_type();

}  // namespace vtr
