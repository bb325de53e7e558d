#include "interfaces/pixel_ray.h"

#include "interfaces/lens_distortion.h"

namespace vtr {

Eigen::Vector3d lidar_pixel_ray_at(double u, double v, const std::array<double, 9>& K,
                                   const std::array<double, 2>& distortion) {
  const Eigen::Vector2d distorted((u - K[2]) / K[0], (v - K[5]) / K[4]);
  const Eigen::Vector2d x = undistort(distorted, RadialDistortion{distortion[0], distortion[1]});
  return Eigen::Vector3d(x.x(), x.y(), 1.0).normalized();
}

Eigen::Vector3d lidar_pixel_ray(int row, int col, const FlashLidarFrame& f) {
  return lidar_pixel_ray_at(col + 0.5, row + 0.5, f.K, f.distortion);
}

}  // namespace vtr
