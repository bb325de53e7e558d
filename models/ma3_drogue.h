// `model: ma3_drogue` — an MA-3 refuelling drogue (seed 000 Sec. 2.2, Fig. 5 and 12b) as meshes
// authored in models/assets/ (scripts/make_ma3_drogue_gltf.py): the retro-reflective canopy ring,
// the canopy fabric and the centre body (coupling), on the same plane movement as the mock-up.
#pragma once

#include <string>

#include "engine/extensions.h"

namespace vtr {

/// Resolved parameters. The drogue axis is the entity's +x (pointing at the receiver); the
/// canopy ring lies in the entity's y-z plane through its origin, the centre body 0.30-0.60 m
/// ahead (at the 27 in size; everything scales with outer_diameter_m).
struct Ma3DrogueParams {
  double outer_diameter_m = 0.6858;              ///< canopy ring diameter, metres (27 in)
  std::string ring_material = "default";         ///< canopy ring band (make it retroreflective)
  std::string canopy_material = "default";       ///< canopy fabric
  std::string centre_body_material = "default";  ///< coupling (retroreflective in Fig. 5c)
  double motion_amplitude_m = 0.3;               ///< plane-movement amplitude, metres (0 = still)
  double motion_rate_hz = 0.1;                   ///< plane-movement rate, Hz
  bool motion_random_phase = false;              ///< start phases drawn from the run's seed
};

/// Every key of the model's `params:` with unit, default, bounds and doc (engine/params.h).
void visit_params(ParamVisitor& v, Ma3DrogueParams& p);

/// The registry entry. Parts: ENTITY/canopy_ring (truth.csv origin = ring centre),
/// ENTITY/canopy and ENTITY/centre_body, all kinematic on one trajectory; other bodies pass
/// through them (the drogue is scripted, so it cannot be pushed).
ModelType ma3_drogue_model_type();

}  // namespace vtr
