// Flash-LiDAR range image -> 3-D points in the sensor's optical frame (x right, y down, z forward).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "interfaces/frames.h"
#include "interfaces/pixel_ray.h"

namespace vtr {

/// How pixel indices map to viewing directions.
enum class LidarProjection {
  kPinhole,  ///< perspective camera: tan(angle) linear in pixel offset (what a GL renderer draws)
  kEquiangular  ///< seed 002 Eq. 4-5: angle linear in pixel offset (fov / width per pixel)
};

/// Unit viewing direction of the centre of pixel (row, col) in the optical frame.
/// fov_h_rad / fov_v_rad: full fields of view in radians; width/height in pixels.
Eigen::Vector3d lidar_pixel_direction(int row, int col, int width, int height, double fov_h_rad,
                                      double fov_v_rad, LidarProjection projection);

/// Points (metres, optical frame) of every pixel flagged kLidarValid and not kLidarDead.
/// Radial range r along the pixel direction d gives p = r * d. kPinhole uses lidar_pixel_ray
/// (the frame's K and distortion); kEquiangular uses seed 002 Eq. 4-7 written for radial range.
std::vector<Eigen::Vector3d> lidar_frame_to_points(const FlashLidarFrame& frame,
                                                   LidarProjection projection);

/// Seed 002 Eq. 6-7 exactly: from the forward distance x (the depth-buffer value, metres) and the
/// pixel's azimuth phi and elevation theta (radians, Eq. 4-5), y = x tan(phi),
/// z = sqrt(x^2 + y^2) tan(theta). Returned in the seed's sensor frame: x forward, y left, z up.
Eigen::Vector3d seed002_point_from_forward_depth(double x_forward_m, double phi_rad,
                                                 double theta_rad);

}  // namespace vtr
