#include "onboard/probe_drogue_flight.h"

namespace vtr {

ProbeDrogueFlight::ProbeDrogueFlight(const DrogueCentreParams& perception,
                                     const ProbeDrogueGuidanceParams& guidance)
    : perception_(perception), guidance_(guidance) {}

ProbeDrogueFlightStep ProbeDrogueFlight::on_frame(const FlashLidarFrame& frame,
                                                  const Eigen::Isometry3d& X_NS,
                                                  const ReceiverNavigation& nav) {
  ProbeDrogueFlightStep step;
  step.estimate = estimate_drogue_centre(frame, perception_);
  DrogueFix fix;
  fix.stamp_s = frame.stamp_s;
  fix.valid = step.estimate.valid;
  step.p_N_m = X_NS * step.estimate.centre_S_m;
  fix.p_N_m = step.p_N_m;
  step.phase = guidance_.phase();
  step.velocity_command_N_mps = guidance_.update(fix, nav);
  return step;
}

}  // namespace vtr
