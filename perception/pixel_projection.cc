#include "perception/pixel_projection.h"

#include <cmath>

#include "interfaces/lens_distortion.h"

namespace vtr {

Eigen::Vector2d project_to_pixel(const FlashLidarFrame& frame, const Eigen::Vector3d& p_S_m) {
  if (!(p_S_m.z() > 0.0)) return {NAN, NAN};
  const Eigen::Vector2d xd =
      distort(p_S_m.head<2>() / p_S_m.z(), {frame.distortion[0], frame.distortion[1]});
  return {frame.K[0] * xd.x() + frame.K[2], frame.K[4] * xd.y() + frame.K[5]};
}

}  // namespace vtr
