// The airborne probe-and-drogue flight code for one frame: the seed 000 Sec. 3.4 drogue-centre
// estimator on the nose LiDAR's frame, the fix carried into the navigation frame N with the
// LiDAR's pose from the receiver's navigation, and the probe-and-drogue guidance. The in-process
// pipeline (pipelines/probe_drogue_approach.h) and vtr-onboard both call it.
#pragma once

#include <Eigen/Geometry>

#include "controllers/probe_drogue_guidance.h"
#include "interfaces/frames.h"
#include "perception/drogue_centre.h"

namespace vtr {

/// What one frame did.
struct ProbeDrogueFlightStep {
  RefuellingPhase phase = RefuellingPhase::kAstern;  ///< the phase before this frame's update
  DrogueCentreEstimate estimate;                     ///< this frame's estimate
  Eigen::Vector3d p_N_m = Eigen::Vector3d::Zero();   ///< the fix: estimate in N, metres
  Eigen::Vector3d velocity_command_N_mps = Eigen::Vector3d::Zero();  ///< command, m/s
};

/// The per-frame flight loop of the probe-and-drogue approach.
class ProbeDrogueFlight {
 public:
  ProbeDrogueFlight(const DrogueCentreParams& perception,
                    const ProbeDrogueGuidanceParams& guidance);

  /// One frame, the LiDAR optical frame's pose in N (X_NS) and the receiver's navigation.
  ProbeDrogueFlightStep on_frame(const FlashLidarFrame& frame, const Eigen::Isometry3d& X_NS,
                                 const ReceiverNavigation& nav);

  /// The guidance state machine.
  const ProbeDrogueGuidance& guidance() const { return guidance_; }

 private:
  DrogueCentreParams perception_;
  ProbeDrogueGuidance guidance_;
};

}  // namespace vtr
