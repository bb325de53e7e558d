// Boom pointing for the multicopter tanker's 3-DOF boom (seed 004 Sec. 3.1; flight code: Eigen
// only): yaw, pitch and extension setpoints that put the boom tip on the estimated receptacle.
//
// Boom-base frame K (on the tanker): origin at the yaw/pitch pivot, +x the boom's neutral
// direction (yaw = pitch = 0), z up, y = z x x. The yaw servo turns about z_K (positive swings
// the tip towards +y_K); the pitch servo, carried by the yaw stage, turns about the yawed y axis
// (positive lowers the tip, towards -z_K); the extension servo sets the pivot-to-tip length.
//   p_K_tip = L (cos(pitch) cos(yaw), cos(pitch) sin(yaw), -sin(pitch)).
#pragma once

#include <Eigen/Core>

namespace vtr {

/// Boom travel. Defaults: seed 004's boom, 90 deg of yaw and pitch travel, 1 m retracted to
/// 2 m extended.
struct BoomPointingParams {
  double max_yaw_rad = 0.7853981633974483;    ///< yaw travel is [-max, +max], rad (45 deg)
  double max_pitch_rad = 0.7853981633974483;  ///< pitch travel is [-max, +max], rad (45 deg)
  double min_extension_m = 1.0;               ///< pivot-to-tip length fully retracted, m
  double max_extension_m = 2.0;               ///< pivot-to-tip length fully extended, m
};

/// Setpoints for the three servos.
struct BoomCommand {
  double yaw_rad = 0.0;      ///< yaw servo angle, rad
  double pitch_rad = 0.0;    ///< pitch servo angle, rad (positive: tip down)
  double extension_m = 1.0;  ///< pivot-to-tip length, m
};

/// Measured servo positions (same meaning and units as BoomCommand).
struct BoomFeedback {
  double yaw_rad = 0.0;      ///< yaw servo angle, rad
  double pitch_rad = 0.0;    ///< pitch servo angle, rad (positive: tip down)
  double extension_m = 1.0;  ///< pivot-to-tip length, m
};

/// A pointing solution and whether the target was reachable.
struct BoomPointingSolution {
  BoomCommand command;               ///< setpoints, inside the travel limits
  bool yaw_saturated = false;        ///< the target lies outside the yaw travel
  bool pitch_saturated = false;      ///< the target lies outside the pitch travel
  bool extension_saturated = false;  ///< the target is nearer or farther than the boom reaches
  /// True when the tip reaches the target exactly (no limit active).
  bool in_reach() const { return !yaw_saturated && !pitch_saturated && !extension_saturated; }
};

/// Unit boom direction in K for the given servo angles, rad.
Eigen::Vector3d boom_direction_K(double yaw_rad, double pitch_rad);

/// Tip position in K, m.
Eigen::Vector3d boom_tip_K_m(const BoomCommand& command);
/// Tip position in K from the servo feedback, m.
Eigen::Vector3d boom_tip_K_m(const BoomFeedback& feedback);

/// Setpoints that put the tip on p_K_target_m (receptacle in K, metres). Out of range: yaw is
/// clamped, then pitch is chosen in that yaw's vertical plane and clamped, then the extension is
/// the length along the resulting direction nearest the target, clamped to the travel.
BoomPointingSolution solve_boom_pointing(const Eigen::Vector3d& p_K_target_m,
                                         const BoomPointingParams& params);

/// Distance from the tip (per feedback) to the target, m: the boom pointing error.
double boom_pointing_error_m(const BoomFeedback& feedback, const Eigen::Vector3d& p_K_target_m);

/// Holds the last command while the receptacle estimate is missing (e.g. gated frames).
class BoomPointingController {
 public:
  /// The initial command is the stowed boom: yaw = pitch = 0, fully retracted.
  explicit BoomPointingController(const BoomPointingParams& params);

  /// One control step: valid = false keeps the previous command. p_K_target_m in metres.
  const BoomCommand& update(bool valid, const Eigen::Vector3d& p_K_target_m);

  /// The current command.
  const BoomCommand& command() const { return command_; }
  /// The last solution's limit flags (valid after the first valid update).
  const BoomPointingSolution& last_solution() const { return solution_; }

 private:
  BoomPointingParams p_;
  BoomCommand command_;
  BoomPointingSolution solution_;
};

}  // namespace vtr
