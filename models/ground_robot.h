// `model: ground_robot` — the ground navigation robot of seed 000 Sec. 3.1-3.2 / Fig. 9-11: a
// differential-drive base, a turret that pans +-90 deg between limit switches, a scissor lift with
// 20 in of travel, and the flash LiDAR on top. Every axis is a Bullet motor driven by the
// motion controller's triangular speed profile (Sec. 3.2); nothing is teleported.
#pragma once

#include <Eigen/Core>
#include <string>

#include "engine/extensions.h"
#include "interfaces/frames.h"

namespace vtr {

/// Resolved parameters. The base's +x is forward; the entity pose puts the base's footprint
/// centre on the floor (z = floor height) and sets the heading (yaw).
struct GroundRobotParams {
  Eigen::Vector3d base_size_m{0.6, 0.45, 0.25};  ///< length, width, height of the base, metres
  double base_mass_kg = 35.0;                    ///< metres, kg
  double wheel_track_m = 0.45;                   ///< distance between the two drive wheels, m
  double wheel_friction = 0.8;                   ///< tyre-floor friction coefficient
  double max_speed_mps = 1.0;                    ///< base speed limit, m/s
  double max_accel_mps2 = 0.5;                   ///< base acceleration limit, m/s^2
  double max_yaw_rate_degps = 45.0;              ///< base turn-rate limit, deg/s
  double max_yaw_accel_degps2 = 90.0;            ///< base turn acceleration limit, deg/s^2
  double turret_limit_deg = 90.0;                ///< pan limit switches at +-this, degrees
  double turret_max_rate_degps = 60.0;           ///< pan speed limit, deg/s
  double turret_max_accel_degps2 = 120.0;        ///< pan acceleration limit, deg/s^2
  double lift_travel_m = 0.508;                  ///< scissor-lift stroke (20 in), metres
  double lift_min_height_m = 0.35;        ///< turret top to head bottom with the lift collapsed, m
  double lift_max_speed_mps = 0.15;       ///< lift speed limit (full stroke in ~3.4 s), m/s
  double lift_max_accel_mps2 = 0.3;       ///< lift acceleration limit, m/s^2
  double lift_initial_m = 0.254;          ///< lift extension at t = 0, metres
  std::string body_material = "default";  ///< material of every part
};

/// Every key of the model's `params:` with unit, default, bounds and doc (engine/params.h).
void visit_params(ParamVisitor& v, GroundRobotParams& p);

/// The robot's command and feedback, published as World port "ENTITY" (see World::port).
/// A pipeline writes `command`; the robot's motion controller fills `feedback` every substep.
struct GroundRobotPort {
  GroundRobotCommand command;    ///< written by the flight code
  GroundRobotFeedback feedback;  ///< encoders and limit switches
};

/// The registry entry. Parts: ENTITY/base (dynamic box), ENTITY/turret (hinged to the base),
/// ENTITY/head (on a slider above the turret; mount sensors here, its origin is its centre,
/// its top is head_size/2 = 0.05 m above).
ModelType ground_robot_model_type();

}  // namespace vtr
