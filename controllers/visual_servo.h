// Position-based visual servo (PBVS) that brings the refuelling nozzle on a UR10-class arm to the
// adaptor (flight code: Eigen only; issue 20 item 4, the manipulator of seed 001).
//
// Frames (all rigid transforms in metres): B the arm base (DH frame 0), F the tool flange (DH
// frame 6, controllers/ur10_kinematics.h), C the camera's optical frame (x right, y down, z along
// the view), N the nozzle tip frame (origin at the centre of the tip face, +z_N along the nozzle
// axis out of the tip, the insertion direction), A the adaptor frame (interfaces/
// refuelling_adaptor.h: origin at the centre of the mating face, +z_A out of the face towards the
// approaching nozzle, +x_A towards lug 0).
//
// Control law, each update with joint angles q and a fresh estimate X_CA:
//   X_BA = FK(q) X_FC X_CA                       adaptor in the base, through the camera
//   X_BN = FK(q) X_FN                            nozzle tip now
//   p* = p_BA + s z_BA,  R* = R_BA Rx(pi)        target: s = standoff_m while approaching, 0 at
//                                                the face; Rx(pi) turns z_N onto -z_A, x_N = x_A
//   e_p = p* - p_BN,  e_R = log(R* R_BN^T)       position error (m), rotation vector (rad)
//   v = sat(k_p e_p, v_max),  w = sat(k_R e_R, w_max)   tip twist xi = [v; w] in B, where
//                                                sat(x, c) = x min(1, c / |x|)
//   J_N = J_point(q, flange, p_FN)               geometric Jacobian of the tip (base frame)
//   q_dot = J_N^T (J_N J_N^T + lambda^2 I)^-1 xi   damped least squares
//   q_dot /= max(1, max_i |q_dot_i| / q_dot_max_i)  joint-speed caps, direction kept
//   q_dot /= max(1, |(J_N q_dot)_v| / v_max, |(J_N q_dot)_w| / w_max)   the realised tip twist
//                                                obeys the caps too (DLS can mix the rows)
// Phases: kApproach targets the stand-off point; once the tip is within align_tolerance_m and
// align_tolerance_rad of it, kInsert targets the face (s = 0) with the linear cap
// insert_max_linear_mps; within the same tolerances of the face, kMated (still servoing on the
// face). In kInsert or kMated, a tip more than 4 align_tolerance_m off the adaptor axis or
// 4 align_tolerance_rad off the target attitude falls back to kApproach.
// Hold: with no estimate, or one older than max_estimate_age_s (with blind_insert: in kApproach
// only, later phases use the pose latched at the switch), q_dot = 0 and the phase is kept. With
// align_roll false, e_R is the rotation vector of the smallest rotation from z_N onto z*_N = -z_A
// (the roll about the axis is free).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

#include "controllers/ur10_kinematics.h"

namespace vtr {

/// Tuning of the visual servo.
struct VisualServoParams {
  double standoff_m = 0.15;             ///< stand-off distance on the adaptor axis, m (>= 0)
  double gain_linear_1ps = 1.5;         ///< proportional gain k_p on the position error, 1/s
  double gain_angular_1ps = 1.5;        ///< proportional gain k_R on the rotation error, 1/s
  double max_linear_mps = 0.25;         ///< cap v_max on the tip's linear speed, m/s
  double max_angular_radps = 0.5;       ///< cap w_max on the tip's angular speed, rad/s
  double insert_max_linear_mps = 0.05;  ///< linear cap from the stand-off to the face, m/s
  double damping_lambda = 0.05;         ///< DLS damping lambda (units of J: m or 1), >= 0
  double align_tolerance_m = 0.002;     ///< phase switch: tip within this of its target, m
  double align_tolerance_rad = 0.004;   ///< phase switch: attitude within this, rad
  double max_estimate_age_s = 0.2;      ///< estimates older than this are not fresh, s
  /// true: the nozzle's roll about its axis is servoed too (x_N onto x_A); false: the axis only,
  /// e_R the smallest rotation taking z_N onto -z_A (a nozzle whose coupling collar turns to
  /// engage the lugs; the roll estimate, resting on the lugs, is the noisiest part of the pose).
  bool align_roll = true;
  /// true: from the switch to kInsert on, the servo ignores new estimates and goes on with the
  /// adaptor pose (base frame) of the switch (a parked adaptor, whose pose in the base frame does
  /// not change, while the nozzle hides it and the view grows too oblique to trust).
  bool blind_insert = false;
  Ur10Joints max_joint_speed_radps =  ///< joint-speed caps q_dot_max, rad/s (> 0)
      Ur10Joints(ur10::kMaxJointSpeed_radps.data());
};

/// Where the servo is in the approach.
enum class VisualServoPhase {
  kApproach,  ///< to the stand-off point on the adaptor axis
  kInsert,    ///< from the stand-off along the axis to the face
  kMated,     ///< at the face (within the tolerances), holding it
};

/// Name of a phase ("approach", "insert", "mated").
const char* visual_servo_phase_name(VisualServoPhase phase);

/// One control input.
struct VisualServoInput {
  double t_s = 0.0;               ///< time now, s
  bool has_estimate = false;      ///< an adaptor estimate exists
  double estimate_stamp_s = 0.0;  ///< time of the image the estimate came from, s
  Eigen::Isometry3d X_CA = Eigen::Isometry3d::Identity();  ///< adaptor in the camera, m
  Ur10Joints q_rad = Ur10Joints::Zero();                   ///< joint angles now, rad
};

/// One control output.
struct VisualServoOutput {
  Ur10Joints q_dot_radps = Ur10Joints::Zero();  ///< joint-rate command, rad/s (0 when holding)
  bool holding = true;                          ///< no fresh estimate: zero command
  VisualServoPhase phase = VisualServoPhase::kApproach;  ///< phase after this update
  /// The realised tip twist [v; w] = J_N q_dot, base frame, m/s and rad/s.
  Eigen::Matrix<double, 6, 1> tip_twist_B = Eigen::Matrix<double, 6, 1>::Zero();
  double position_error_m = 0.0;  ///< |e_p| to the phase's target, m (last fresh update)
  double angle_error_rad = 0.0;   ///< |e_R| to the target attitude, rad (last fresh update)
  Eigen::Isometry3d X_BN_target = Eigen::Isometry3d::Identity();  ///< target tip pose in B, m
};

/// Target pose of the nozzle tip for an adaptor at X_BA: on the adaptor axis at offset_m in front
/// of the face, R* = R_BA Rx(pi) (z_N = -z_A, x_N = x_A). Metres.
Eigen::Isometry3d nozzle_target_pose(const Eigen::Isometry3d& X_BA, double offset_m);

/// x scaled to norm at most cap (sat(x, cap) above); cap >= 0.
Eigen::Vector3d saturate_norm(const Eigen::Vector3d& x, double cap);

/// Damped least squares q_dot = J^T (J J^T + lambda^2 I)^-1 xi (rad/s for xi in m/s, rad/s).
Ur10Joints damped_least_squares(const Ur10Jacobian& J, const Eigen::Matrix<double, 6, 1>& xi,
                                double lambda);

/// The PBVS controller above. Holds its phase between updates.
class VisualServo {
 public:
  /// X_FC: camera optical frame in the flange; X_FN: nozzle tip frame in the flange (metres,
  /// both fixed). Preconditions: params within their documented ranges (caps > 0).
  VisualServo(const VisualServoParams& params, const Eigen::Isometry3d& X_FC,
              const Eigen::Isometry3d& X_FN);

  /// One update: joint-rate command for the input (see the control law above).
  VisualServoOutput update(const VisualServoInput& input);

  /// Phase now.
  VisualServoPhase phase() const { return phase_; }
  /// The tuning.
  const VisualServoParams& params() const { return p_; }

 private:
  VisualServoParams p_;
  Eigen::Isometry3d X_FC_;
  Eigen::Isometry3d X_FN_;
  VisualServoPhase phase_ = VisualServoPhase::kApproach;
  std::optional<Eigen::Isometry3d> X_BA_latched_;  ///< blind_insert: adaptor at the switch, m
  double last_position_error_m_ = 0.0;
  double last_angle_error_rad_ = 0.0;
};

}  // namespace vtr
