// Range image -> points (seed 002 Eq. 4-7), against analytic geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "perception/lidar_point_cloud.h"

namespace vtr {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A pinhole frame of a wall perpendicular to the boresight at distance d: radial range per
// pixel is d / cos(angle off axis).
FlashLidarFrame wall_frame(int width, int height, double fov_h, double fov_v, double d) {
  FlashLidarFrame f;
  f.width = width;
  f.height = height;
  f.fov_horizontal_rad = fov_h;
  f.fov_vertical_rad = fov_v;
  f.range_m.resize(static_cast<std::size_t>(width * height));
  f.flags.assign(f.range_m.size(), kLidarValid);
  f.intensity_counts.assign(f.range_m.size(), 100);
  const double fx = (width / 2.0) / std::tan(fov_h / 2), fy = (height / 2.0) / std::tan(fov_v / 2);
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) {
      const double x = (c + 0.5 - width / 2.0) / fx, y = (r + 0.5 - height / 2.0) / fy;
      f.range_m[f.index(r, c)] = static_cast<float>(d * std::sqrt(1 + x * x + y * y));
    }
  }
  return f;
}

TEST(LidarPointCloud, PinholeWallReprojectsToAPlane) {
  FlashLidarFrame f = wall_frame(128, 32, 15 * kDeg, 15 * kDeg * 32 / 128, 30.0);
  f.flags[5] = kLidarValid | kLidarDead;
  f.flags[6] = kLidarNoReturn;
  const auto points = lidar_frame_to_points(f, LidarProjection::kPinhole);
  EXPECT_EQ(points.size(), 128u * 32u - 2u);  // dead and empty pixels are skipped
  for (const auto& p : points) ASSERT_NEAR(p.z(), 30.0, 1e-4);
  // Corner pixel centre: x = z * tan(half fov) * (1 - 1/width) at the right edge.
  const Eigen::Vector3d d =
      lidar_pixel_direction(0, 127, 128, 32, 15 * kDeg, 15 * kDeg / 4, LidarProjection::kPinhole);
  EXPECT_NEAR(d.x() / d.z(), std::tan(7.5 * kDeg) * (127.5 - 64) / 64, 1e-12);
  EXPECT_LT(d.y(), 0.0);  // row 0 is the top of the image: optical y (down) negative
}

TEST(LidarPointCloud, EquiangularMatchesSeed002Equations) {
  // Seed 002: 15 deg across 128 columns -> 15/128 deg per pixel; phi = (64 - col - 0.5) pixels.
  const int col = 10, row = 3;
  const double phi = (128 / 2.0 - col - 0.5) * 15.0 / 128 * kDeg;   // Eq. 4, positive to the left
  const double theta = (32 / 2.0 - row - 0.5) * 15.0 / 128 * kDeg;  // Eq. 5, positive up
  const double x_forward = 25.0;
  const Eigen::Vector3d seed =
      seed002_point_from_forward_depth(x_forward, phi, theta);  // x fwd, y left, z up
  EXPECT_NEAR(seed.y(), x_forward * std::tan(phi), 1e-12);      // Eq. 6
  EXPECT_NEAR(seed.z(), std::hypot(x_forward, seed.y()) * std::tan(theta), 1e-12);  // Eq. 7
  // The same ray in the optical frame from lidar_pixel_direction (x right = -y_left, y down =
  // -z_up).
  const Eigen::Vector3d d = lidar_pixel_direction(row, col, 128, 32, 15 * kDeg, 3.75 * kDeg,
                                                  LidarProjection::kEquiangular);
  const Eigen::Vector3d seed_optical(-seed.y(), -seed.z(), seed.x());
  EXPECT_LT((d - seed_optical.normalized()).norm(), 1e-12);
}

}  // namespace
}  // namespace vtr
