// Projecting a point of the optical frame to a flash-LiDAR pixel (seed 000 Eq. 1-2 with the
// frame's radial distortion): the forward model that the circle fits invert.
#pragma once

#include <Eigen/Core>

#include "interfaces/frames.h"

namespace vtr {

/// Pixel coordinates (u right, v down; pixel c spans [c, c+1)) of p_S (optical frame, metres):
/// u = fx x_d + cx, v = fy y_d + cy with (x_d, y_d) the distorted (x/z, y/z). NaN when z <= 0.
Eigen::Vector2d project_to_pixel(const FlashLidarFrame& frame, const Eigen::Vector3d& p_S_m);

}  // namespace vtr
