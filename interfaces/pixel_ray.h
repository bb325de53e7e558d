// The inverse pinhole camera of a flash-LiDAR frame (seed 000 Eq. 1-2 with radial distortion):
// the viewing ray of a pixel. Shared by the simulator (recorded point clouds) and flight code.
#pragma once

#include <Eigen/Core>
#include <array>

#include "interfaces/frames.h"

namespace vtr {

/// Unit ray of the centre of pixel (row, col) from the frame's own intrinsics K and radial
/// distortion: the inverse of the pinhole model x = K [R | -R C] X (seed 000 Eq. 1-2), with the
/// distorted normalised coordinates undistorted first.
Eigen::Vector3d lidar_pixel_ray(int row, int col, const FlashLidarFrame& frame);

/// Unit ray through the image point (u, v) in pixels (u = column + 0.5 at a pixel centre), for
/// intrinsics K (row-major) and radial distortion {k1, k2}.
Eigen::Vector3d lidar_pixel_ray_at(double u, double v, const std::array<double, 9>& K,
                                   const std::array<double, 2>& distortion);

}  // namespace vtr
