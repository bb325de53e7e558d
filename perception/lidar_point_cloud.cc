#include "perception/lidar_point_cloud.h"

#include <cmath>

#include "interfaces/lens_distortion.h"
#include "interfaces/pinhole.h"

namespace vtr {
namespace {

// Signed offset of a pixel centre from the image centre, in pixels (seed 002 Eq. 4-5:
// size/2 - index - 0.5, here with the sign of the optical axes: +x right, +y down).
double centre_offset_px(int index, int size) {
  return index + 0.5 - size / 2.0;
}

}  // namespace

Eigen::Vector3d lidar_pixel_direction(int row, int col, int width, int height, double fov_h_rad,
                                      double fov_v_rad, LidarProjection projection) {
  const double du = centre_offset_px(col, width);
  const double dv = centre_offset_px(row, height);
  if (projection == LidarProjection::kPinhole) {
    const double fx = focal_length_px(width, fov_h_rad);
    const double fy = focal_length_px(height, fov_v_rad);
    return Eigen::Vector3d(du / fx, dv / fy, 1.0).normalized();
  }
  // Equiangular: azimuth phi about the vertical axis, elevation theta above the horizontal plane.
  const double phi = du * fov_h_rad / width;
  const double theta = dv * fov_v_rad / height;
  return Eigen::Vector3d(std::cos(theta) * std::sin(phi), std::sin(theta),
                         std::cos(theta) * std::cos(phi));
}

std::vector<Eigen::Vector3d> lidar_frame_to_points(const FlashLidarFrame& frame,
                                                   LidarProjection projection) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(frame.range_m.size());
  for (int row = 0; row < frame.height; ++row) {
    for (int col = 0; col < frame.width; ++col) {
      const std::size_t i = frame.index(row, col);
      if (!frame.is_valid(i)) continue;
      const Eigen::Vector3d d =
          projection == LidarProjection::kPinhole
              ? lidar_pixel_ray(row, col, frame)
              : lidar_pixel_direction(row, col, frame.width, frame.height, frame.fov_horizontal_rad,
                                      frame.fov_vertical_rad, projection);
      points.push_back(static_cast<double>(frame.range_m[i]) * d);
    }
  }
  return points;
}

Eigen::Vector3d seed002_point_from_forward_depth(double x_forward_m, double phi_rad,
                                                 double theta_rad) {
  const double y = x_forward_m * std::tan(phi_rad);                                     // Eq. 6
  const double z = std::sqrt(x_forward_m * x_forward_m + y * y) * std::tan(theta_rad);  // Eq. 7
  return {x_forward_m, y, z};
}

}  // namespace vtr
