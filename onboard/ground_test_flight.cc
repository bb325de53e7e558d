#include "onboard/ground_test_flight.h"

#include <algorithm>

namespace vtr {

GroundTestFlight::GroundTestFlight(const DrogueCentreParams& perception,
                                   const GroundTestGuidanceParams& guidance, double frame_period_s)
    : perception_(perception), guidance_(guidance), frame_period_s_(frame_period_s) {}

GroundTestFlightStep GroundTestFlight::on_frame(const FlashLidarFrame& frame,
                                                const GroundRobotFeedback& feedback) {
  GroundTestFlightStep step;
  step.perceiving = guidance_.perceiving();
  if (step.perceiving) step.estimate = estimate_drogue_centre(frame, perception_);
  DrogueObservation obs;
  obs.stamp_s = frame.stamp_s;
  obs.valid = step.estimate.valid;
  obs.p_S_m = step.estimate.centre_S_m;
  obs.range_m = step.estimate.mean_range_m;
  const double dt = have_last_frame_ ? frame.stamp_s - last_frame_s_ : frame_period_s_;
  have_last_frame_ = true;
  last_frame_s_ = frame.stamp_s;
  step.phase = guidance_.phase();
  step.command = guidance_.update(obs, feedback, std::max(dt, 1e-6));
  return step;
}

}  // namespace vtr
