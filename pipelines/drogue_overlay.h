// Overlay picture of one drogue-centre estimate in the style of seed 000 Fig. 14 / 17: the
// intensity image with the fitted circle and its centre in red; beside it the pixels of the fit
// (colour = range, 0-100 ft palette of Fig. 14d), the pixels that passed the threshold but were
// left out of the fit (RANSAC outliers) in grey, and the circle in white.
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
/// each the frame scaled up `scale` times (values < 1 are taken as 1). Frame pixel (row, col)
/// covers image pixels [col * scale, (col + 1) * scale) of its panel; the circle is drawn
/// where an image pixel's centre lies within max(0.75, scale / 4) pixels of the fitted circle
/// (radius_px * scale about centre_px * scale), on a valid estimate only.
OverlayImage drogue_overlay_image(const FlashLidarFrame& frame,
                                  const DrogueCentreEstimate& estimate, int scale = 3);

/// PNG bytes of drogue_overlay_image.
std::string drogue_overlay_png(const FlashLidarFrame& frame, const DrogueCentreEstimate& estimate,
                               int scale = 3);

}  // namespace vtr
