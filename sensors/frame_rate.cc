#include "sensors/frame_rate.h"

#include <cmath>

namespace vtr {

bool divides_physics_rate(double rate_hz, double dt_s) {
  if (!(rate_hz > 0)) return false;
  const double steps = 1.0 / (rate_hz * dt_s);
  // One tolerance for both: a rate that is one step to 1e-6 (60 Hz at dt_s 0.0166666667) counts.
  return steps >= 1.0 - 1e-6 && std::abs(steps - std::round(steps)) < 1e-6;
}

}  // namespace vtr
