// `model: mock_drogue` — the full-size drogue mock-up of seed 000 Sec. 3.3 / Fig. 12: two
// concentric rings of retro-reflective tape (the canopy ring, 27 in across, and the smaller
// centre-body ring) joined by three light rods, carried by a scripted "plane movement" (Table 1):
// a wander in the vertical plane across the line of sight.
#pragma once

#include <string>

#include "engine/extensions.h"

namespace vtr {

/// Resolved parameters. The drogue axis is the entity's +x (the ring faces look along -x/+x);
/// the canopy ring lies in the entity's y-z plane through its origin, the centre-body ring
/// `centre_body_offset_m` further along +x.
struct MockDrogueParams {
  double outer_diameter_m = 0.6858;       ///< canopy ring outer diameter (27 in)
  double inner_ring_diameter_m = 0.3;     ///< centre-body ring outer diameter, metres
  double tape_width_m = 0.0254;           ///< radial width of each tape ring (1 in)
  double ring_thickness_m = 0.01;         ///< axial thickness of each ring, metres
  double centre_body_offset_m = 0.3;      ///< axial distance canopy ring -> centre-body ring, m
  double rod_radius_m = 0.005;            ///< radius of the three joining rods, metres
  std::string tape_material = "default";  ///< material of both rings (make it retroreflective)
  std::string rod_material = "default";   ///< material of the rods
  double motion_amplitude_m = 0.3;        ///< wander amplitude in y and z, metres (0 = still)
  double motion_rate_hz = 0.1;            ///< wander frequency along y, Hz (z runs at 0.7 of it)
  bool motion_random_phase = false;       ///< start phases drawn from the run's seed
};

/// Every key of the model's `params:` with unit, default, bounds and doc (engine/params.h).
void visit_params(ParamVisitor& v, MockDrogueParams& p);

/// The registry entry. Parts: ENTITY/rings (both tape rings) and ENTITY/rods, both kinematic on the
/// same trajectory; truth.csv records ENTITY/rings, whose origin is the canopy ring's centre.
ModelType mock_drogue_model_type();

}  // namespace vtr
