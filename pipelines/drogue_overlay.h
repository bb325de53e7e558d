// Overlay picture of one drogue-centre estimate in the style of seed 000 Fig. 14 / 17: the
// intensity image, the pixels used (colour = range, 0-100 ft palette of Fig. 14d), and a red
// cross-hair at the estimated centre on both.
#pragma once

#include <string>
#include <vector>

#include "interfaces/frames.h"
#include "perception/drogue_centre.h"

namespace vtr {

/// An 8-bit RGB picture, row-major.
struct OverlayImage {
  std::vector<unsigned char> rgb;  ///< width * height * 3 bytes
  int width = 0;                   ///< pixels
  int height = 0;                  ///< pixels
};

/// The overlay's pixels: two panels side by side (4 * scale pixels apart, grey 40 between them),
/// each the frame scaled up `scale` times (values < 1 are taken as 1).
OverlayImage drogue_overlay_image(const FlashLidarFrame& frame,
                                  const DrogueCentreEstimate& estimate, int scale = 3);

/// PNG bytes of drogue_overlay_image.
std::string drogue_overlay_png(const FlashLidarFrame& frame, const DrogueCentreEstimate& estimate,
                               int scale = 3);

}  // namespace vtr
