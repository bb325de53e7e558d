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

void visit_plane_movement_params(ParamVisitor& v, double& amplitude_m, double& rate_hz,
                                 bool& random_phase) {
  v.number("motion_amplitude_m", amplitude_m, "m",
           "plane movement amplitude A (seed 000 Table 1); 0 = still")
      .at_least(0);
  v.number("motion_rate_hz", rate_hz, "Hz", "plane movement rate f").at_least(0);
  v.flag("motion_random_phase", random_phase,
         "start the movement at phases drawn from the run seed");
}

}  // namespace vtr
