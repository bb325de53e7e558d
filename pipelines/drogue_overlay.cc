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
  // 1: passed the threshold but left out of the fit (a RANSAC outlier); 2: used by the fit.
  std::vector<unsigned char> use(f.size(), 0);
  for (int i : estimate.passed_pixels) use[static_cast<std::size_t>(i)] = 1;
  for (int i : estimate.inlier_pixels) use[static_cast<std::size_t>(i)] = 2;
  const unsigned char outlier_grey[3] = {128, 128, 128};
  for (int row = 0; row < f.height; ++row) {
    for (int col = 0; col < f.width; ++col) {
      const std::size_t i = f.index(row, col);
      unsigned char grey[3] = {0, 0, 0}, colour[3] = {0, 0, 0};
      if (f.is_valid(i)) {
        // Square-root scale, so weak returns (walls, floor) stay visible next to the tape.
        const auto g = static_cast<unsigned char>(
            std::lround(255.0 * std::sqrt(std::min(1.0, f.intensity_counts[i] / 4095.0))));
        grey[0] = grey[1] = grey[2] = g;
        if (use[i] == 2) range_colour(f.range_m[i] / kPaletteMaxRangeM, colour);
        if (use[i] == 1) std::copy(outlier_grey, outlier_grey + 3, colour);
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
  // A fit on nearly collinear pixels may give a huge or non-finite circle: nothing to draw then
  // (and no float-to-int conversion out of range).
  const double reach = 4.0 * (f.width + f.height);
  const bool drawable = estimate.valid && std::isfinite(estimate.radius_px) &&
                        std::isfinite(estimate.centre_px.x()) &&
                        std::isfinite(estimate.centre_px.y()) && estimate.radius_px < reach &&
                        std::abs(estimate.centre_px.x()) < reach &&
                        std::abs(estimate.centre_px.y()) < reach;
  if (drawable) {
    // The fitted circle (Sec. 3.4 line 15) and a short cross at its centre: red on the
    // intensity panel (as in the paper), white on the range-coloured one, where near returns
    // are red themselves.
    const unsigned char red[3] = {255, 0, 0}, white[3] = {255, 255, 255};
    const double cu = estimate.centre_px.x() * scale, cv = estimate.centre_px.y() * scale;
    const double radius = estimate.radius_px * scale;
    const double half_width = 0.5 * std::max(1.5, 0.5 * scale);  // line width, image pixels
    const int arm = 2 * scale;
    for (int panel = 0; panel < 2; ++panel) {
      const int x0 = panel * (panel_w + gap);
      const unsigned char* colour = panel == 0 ? red : white;
      const int y_lo = std::max(0, static_cast<int>(std::floor(cv - radius - 2)));
      const int y_hi = std::min(height - 1, static_cast<int>(std::ceil(cv + radius + 2)));
      const int x_lo = std::max(0, static_cast<int>(std::floor(cu - radius - 2)));
      const int x_hi = std::min(panel_w - 1, static_cast<int>(std::ceil(cu + radius + 2)));
      for (int y = y_lo; y <= y_hi; ++y) {
        for (int x = x_lo; x <= x_hi; ++x) {
          const double d = std::hypot(x + 0.5 - cu, y + 0.5 - cv);
          if (std::abs(d - radius) <= half_width) put(x0 + x, y, colour);
        }
      }
      const int cx = static_cast<int>(std::floor(cu)), cy = static_cast<int>(std::floor(cv));
      for (int k = -arm; k <= arm; ++k) {
        if (cx + k >= 0 && cx + k < panel_w) put(x0 + cx + k, cy, colour);
        if (cx >= 0 && cx < panel_w) put(x0 + cx, cy + k, colour);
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
