#include "sensors/frame_rate.h"

#include <cmath>

namespace vtr {

bool divides_physics_rate(double rate_hz, double dt_s) {
  if (!(rate_hz > 0)) return false;
  const double steps = 1.0 / (rate_hz * dt_s);
  return steps >= 1.0 - 1e-9 && std::abs(steps - std::round(steps)) < 1e-6;
}

}  // namespace vtr
