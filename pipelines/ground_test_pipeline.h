// `type: drogue_ground_test` — the seed 000 ground test as a pipeline: each flash-LiDAR frame
// goes to the Sec. 3.4 drogue-centre estimator, the estimate to the Sec. 3.5 guidance, and the
// command to the ground robot's port; the AARD catch criteria (Sec. 3.6) judge the run.
// Writes estimates.csv (one row per LiDAR frame) and, with record.overlay, overlay PNGs. With
// flight_code.run onboard the estimator and guidance run in vtr-onboard (pipelines/onboard_link.h):
// the estimate columns are then empty and bridge.csv times every frame's answer.
#pragma once

#include "controllers/ground_test_guidance.h"
#include "engine/extensions.h"
#include "perception/drogue_centre.h"
#include "pipelines/catch_criteria.h"
#include "pipelines/onboard_link.h"

namespace vtr {

/// Resolved settings of one drogue_ground_test pipeline.
struct DrogueGroundTestParams {
  std::string sensor;  ///< flash_lidar sensor name
  std::string robot;   ///< ground_robot entity name
  std::string drogue;  ///< drogue entity name (mock_drogue or ma3_drogue)
  DrogueCentreParams perception;
  GroundTestGuidanceParams guidance;
  CatchCriteriaParams catch_criteria;
  double end_after_hold_s = 1.0;  ///< the run ends this long after the robot stops at Hold, s
  OnboardLinkParams flight_code;  ///< in process, or in vtr-onboard over the sensor's bridge
};

/// Every key of the pipeline item (besides name and type) with unit, default, bounds and doc.
void visit_params(ParamVisitor& v, DrogueGroundTestParams& p);

/// Registers `type: drogue_ground_test`.
void register_drogue_ground_test(Extensions& extensions);

}  // namespace vtr
