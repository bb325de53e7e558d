// What a drogue model tells evaluators about itself: published as World port "ENTITY".
#pragma once

#include <cstddef>

namespace vtr {

/// Ground truth of a drogue for the catch criteria and error metrics.
struct DrogueTarget {
  std::size_t body = 0;         ///< world body whose origin is the canopy ring's centre and whose
                                ///< +x is the drogue axis, pointing at the receiver
  double outer_radius_m = 0.0;  ///< canopy ring outer radius, metres
};

}  // namespace vtr
