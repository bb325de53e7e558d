// The one place that turns a field of view and a resolution into a pinhole focal length (the
// K matrix's fx, fy), shared by the renderer, the sensors and the perception code.
#pragma once

#include <cmath>

namespace vtr {

/// Focal length in pixels of a pinhole camera whose `pixels` pixels span the full field of view
/// `fov_rad` (radians, in (0, pi)) along one axis: f = (pixels / 2) / tan(fov / 2) (seed 000
/// Eq. 1-2 with the principal point at the image centre).
inline double focal_length_px(double pixels, double fov_rad) {
  return (pixels / 2.0) / std::tan(fov_rad / 2.0);
}

}  // namespace vtr
