// Overlay picture of one drogue-centre estimate in the style of seed 000 Fig. 14 / 17: the
// intensity image, the pixels used (colour = range, 0-100 ft palette of Fig. 14d), and a red
// cross-hair at the estimated centre on both.
#pragma once

#include <string>

#include "interfaces/frames.h"
#include "perception/drogue_centre.h"

namespace vtr {

/// PNG bytes: two panels side by side, each the frame scaled up `scale` times (>= 1).
std::string drogue_overlay_png(const FlashLidarFrame& frame, const DrogueCentreEstimate& estimate,
                               int scale = 3);

}  // namespace vtr
