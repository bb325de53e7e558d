#include "models/plane_movement.h"

#include "engine/random_stream.h"

namespace vtr {

MotionSpec plane_movement(double amplitude_m, double rate_hz, bool random_phase, std::uint64_t seed,
                          const std::string& entity) {
  MotionSpec motion;
  motion.sinusoids_in_body_frame = true;  // across the drogue's own axis
  if (amplitude_m > 0.0 && rate_hz > 0.0) {
    double phase_y = 0.0, phase_z = 90.0;
    if (random_phase) {
      RandomStream stream(seed, "motion/" + entity);
      phase_y = stream.uniform(0.0, 360.0);
      phase_z = stream.uniform(0.0, 360.0);
    }
    motion.sinusoids.push_back({SinusoidSpec::Axis::kY, amplitude_m, rate_hz, phase_y});
    motion.sinusoids.push_back({SinusoidSpec::Axis::kZ, amplitude_m, 0.7 * rate_hz, phase_z});
  }
  return motion;
}

}  // namespace vtr
