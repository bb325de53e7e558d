// The seed 000 ground test's flight code for one frame: the Sec. 3.4 drogue-centre estimator and
// the Sec. 3.5 guidance, as one step. The in-process pipeline (pipelines/ground_test_pipeline.h)
// and vtr-onboard both call it, so the code under test is the code that flies.
#pragma once

#include "controllers/ground_test_guidance.h"
#include "interfaces/frames.h"
#include "perception/drogue_centre.h"

namespace vtr {

/// What one frame did.
struct GroundTestFlightStep {
  bool perceiving = false;                      ///< the estimator ran (Sec. 3.4 line 1)
  ApproachPhase phase = ApproachPhase::kTrail;  ///< the phase before this frame's update
  DrogueCentreEstimate estimate;                ///< this frame's estimate (invalid if skipped)
  GroundRobotCommand command;                   ///< the command sent to the robot
};

/// The per-frame flight loop of the ground test.
class GroundTestFlight {
 public:
  /// frame_period_s: the LiDAR's frame period, seconds (the first frame's time step).
  GroundTestFlight(const DrogueCentreParams& perception, const GroundTestGuidanceParams& guidance,
                   double frame_period_s);

  /// One frame and the robot's latest feedback. The time step is the difference of the frames'
  /// stamp_s (the first frame uses the frame period), at least 1 us.
  GroundTestFlightStep on_frame(const FlashLidarFrame& frame, const GroundRobotFeedback& feedback);

  /// The guidance state machine (phase, perceiving).
  const GroundTestGuidance& guidance() const { return guidance_; }

 private:
  DrogueCentreParams perception_;
  GroundTestGuidance guidance_;
  double frame_period_s_;
  bool have_last_frame_ = false;
  double last_frame_s_ = 0.0;
};

}  // namespace vtr
