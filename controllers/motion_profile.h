// Velocity- and acceleration-limited motion profiles: the triangular speed pattern of seed 000
// Sec. 3.2 (the Arduino accelerates at a fixed rate, and decelerates so it stops on target; with
// a speed cap this becomes a trapezoid).
#pragma once

namespace vtr {

/// Limits of one axis (units of the axis: metres or radians).
struct AxisLimits {
  double max_speed = 1.0;  ///< per second; > 0
  double max_accel = 1.0;  ///< per second^2; > 0
};

/// Next velocity command for moving to `target` from `position` at `velocity` over one period
/// dt_s (> 0): accelerate at max_accel, cap at max_speed, and brake at max_accel so the axis
/// stops at the target (v = sqrt(2 a |error|)). Units per second.
double triangular_profile_velocity(double position, double velocity, double target,
                                   const AxisLimits& limits, double dt_s);

/// Moves `current` toward `target` by at most max_rate * dt_s (a slew-rate limit).
double slew_toward(double current, double target, double max_rate, double dt_s);

}  // namespace vtr
