// What a drogue model tells evaluators about itself: published as World port "ENTITY".
#pragma once

#include <cstddef>
#include <vector>

namespace vtr {

/// A visible (retro-reflective) ring of a drogue, coaxial with the drogue axis.
struct DrogueRing {
  double outer_radius_m = 0.0;  ///< outer edge of the band, metres
  double inner_radius_m = 0.0;  ///< inner edge of the band, metres
  double axial_offset_m = 0.0;  ///< centre of the ring along the drogue's +x from the canopy
                                ///< ring's centre, metres
};

/// Ground truth of a drogue for the catch criteria, error metrics and dataset labels.
struct DrogueTarget {
  std::size_t body = 0;           ///< world body whose origin is the canopy ring's centre and whose
                                  ///< +x is the drogue axis, pointing at the receiver
  double outer_radius_m = 0.0;    ///< canopy ring outer radius, metres
  std::vector<DrogueRing> rings;  ///< canopy ring first
};

}  // namespace vtr
