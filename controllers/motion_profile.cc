#include "controllers/motion_profile.h"

#include <algorithm>
#include <cmath>

namespace vtr {

double slew_toward(double current, double target, double max_rate, double dt_s) {
  const double step = max_rate * dt_s;
  return current + std::clamp(target - current, -step, step);
}

double triangular_profile_velocity(double position, double velocity, double target,
                                   const AxisLimits& limits, double dt_s) {
  const double error = target - position;
  // The fastest speed from which the axis can still stop on target, then the cap. Allow the
  // distance covered during this period so the axis does not overshoot by a step.
  const double stopping = std::sqrt(2.0 * limits.max_accel * std::abs(error));
  double wanted = std::copysign(std::min(limits.max_speed, stopping), error);
  if (std::abs(error) < limits.max_accel * dt_s * dt_s) wanted = error / dt_s;
  return slew_toward(velocity, wanted, limits.max_accel, dt_s);
}

}  // namespace vtr
