#include "models/plane_movement.h"

namespace vtr {

MotionSpec plane_movement(double amplitude_m, double rate_hz) {
  MotionSpec motion;
  if (amplitude_m > 0.0 && rate_hz > 0.0) {
    motion.sinusoids.push_back({SinusoidSpec::Axis::kY, amplitude_m, rate_hz, 0.0});
    motion.sinusoids.push_back({SinusoidSpec::Axis::kZ, amplitude_m, 0.7 * rate_hz, 90.0});
  }
  return motion;
}

}  // namespace vtr
