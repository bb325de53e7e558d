#include "pipelines/drogue_overlay.h"

#include <algorithm>
#include <cmath>

#include "sensors/lidar_frame_io.h"

namespace vtr {
namespace {

constexpr double kPaletteMaxRangeM = 30.48;  // Fig. 14d: 0 to 100 ft

}  // namespace

OverlayImage drogue_overlay_image(const FlashLidarFrame& f, const DrogueCentreEstimate& estimate,
                                  int scale) {
  scale = std::max(scale, 1);
  const int panel_w = f.width * scale, gap = 4 * scale, width = 2 * panel_w + gap;
  const int height = f.height * scale;
  OverlayImage image{std::vector<unsigned char>(static_cast<std::size_t>(width) * height * 3, 40),
                     width, height};
  std::vector<unsigned char>& rgb = image.rgb;
  auto put = [&](int x, int y, const unsigned char* c) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    unsigned char* p = &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
    p[0] = c[0], p[1] = c[1], p[2] = c[2];
  };
  // One frame pixel becomes a scale x scale block: its first image row is written pixel by
  // pixel, the other scale - 1 rows of the frame row are copies of it (see below).
  auto fill_pixel = [&](int panel, int row, int col, const unsigned char* c) {
    unsigned char* p = &rgb[(static_cast<std::size_t>(row) * scale * width +
                             static_cast<std::size_t>(panel * (panel_w + gap) + col * scale)) *
                            3];
    for (int dx = 0; dx < scale; ++dx, p += 3) p[0] = c[0], p[1] = c[1], p[2] = c[2];
  };
  std::vector<bool> used(f.size(), false);
  for (int i : estimate.passed_pixels) used[static_cast<std::size_t>(i)] = true;
  for (int row = 0; row < f.height; ++row) {
    for (int col = 0; col < f.width; ++col) {
      const std::size_t i = f.index(row, col);
      unsigned char grey[3] = {0, 0, 0}, colour[3] = {0, 0, 0};
      if (f.is_valid(i)) {
        // Square-root scale, so weak returns (walls, floor) stay visible next to the tape.
        const auto g = static_cast<unsigned char>(
            std::lround(255.0 * std::sqrt(std::min(1.0, f.intensity_counts[i] / 4095.0))));
        grey[0] = grey[1] = grey[2] = g;
        if (used[i]) range_colour(f.range_m[i] / kPaletteMaxRangeM, colour);
      }
      fill_pixel(0, row, col, grey);
      fill_pixel(1, row, col, colour);
    }
    const std::size_t row_bytes = static_cast<std::size_t>(width) * 3;
    const unsigned char* first = &rgb[static_cast<std::size_t>(row) * scale * row_bytes];
    for (int dy = 1; dy < scale; ++dy)
      std::copy(first, first + row_bytes,
                &rgb[(static_cast<std::size_t>(row) * scale + dy) * row_bytes]);
  }
  if (estimate.valid) {
    // Red on the intensity panel (as in the paper); white on the range-coloured one, where
    // near returns are red themselves.
    const unsigned char red[3] = {255, 0, 0}, white[3] = {255, 255, 255};
    const int arm = 6 * scale;
    for (int panel = 0; panel < 2; ++panel) {
      const int x0 = panel * (panel_w + gap);
      const int cx = x0 + static_cast<int>(std::lround(estimate.centre_px.x() * scale));
      const int cy = static_cast<int>(std::lround(estimate.centre_px.y() * scale));
      auto put_in_panel = [&](int x, int y) {
        if (x >= x0 && x < x0 + panel_w) put(x, y, panel == 0 ? red : white);
      };
      for (int k = -arm; k <= arm; ++k) {
        for (int t = -1; t <= 1; ++t) {
          put_in_panel(cx + k, cy + t);
          put_in_panel(cx + t, cy + k);
        }
      }
    }
  }
  return image;
}

std::string drogue_overlay_png(const FlashLidarFrame& frame, const DrogueCentreEstimate& estimate,
                               int scale) {
  const OverlayImage image = drogue_overlay_image(frame, estimate, scale);
  return png_bytes(image.rgb, image.width, image.height);
}

}  // namespace vtr
