// Seed 000 Fig. 2: how many pixels of a 128 x 128 flash LiDAR fall on a 27 in (0.6858 m) target
// between 15 ft (4.57 m) and 50 ft (15.24 m), for the 30 and 45 deg lenses.
#pragma once

#include <string>
#include <vector>

namespace vtr {

/// One point of the curve.
struct PixelsOnTarget {
  double range_m = 0.0;        ///< sensor to target face, metres
  double fov_deg = 0.0;        ///< full field of view of the square image, degrees
  int rendered_pixels = 0;     ///< pixels whose centre ray hits the rendered disc
  double analytic_pixels = 0;  ///< disc area / pixel footprint: pi (D/2)^2 f^2 / r^2
};

/// Analytic count for a disc of diameter D (m) facing a `pixels`-wide square pinhole image at
/// range r (m): pi (D f / 2 r)^2 with f = (pixels / 2) / tan(fov / 2) (pixels).
double analytic_pixels_on_target(double diameter_m, double range_m, double fov_deg, int pixels);

/// Renders the disc (OSMesa, the flash LiDAR's pinhole) centred in view at each range and counts
/// the pixels on it.
std::vector<PixelsOnTarget> pixels_on_target(const std::vector<double>& fovs_deg,
                                             const std::vector<double>& ranges_m,
                                             double diameter_m = 0.6858, int pixels = 128);

/// Writes DIR/pixels_on_target.csv and DIR/pixels_on_target.png (and .svg).
void write_pixels_on_target_figure(const std::vector<PixelsOnTarget>& rows, const std::string& dir);

}  // namespace vtr
