// The range-image median blur (seed 002 Sec. 3.4) against a brute-force median, its effect on a
// noisy plane's flatness against the median's known spread, and its handling of pixels without
// a return.
#include "perception/range_median_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "perception/lidar_point_cloud.h"

namespace vtr {
namespace range_median_filter_test {

constexpr int kSize = 64;
constexpr double kFov = 0.5;  // rad, both axes

// A fronto-parallel wall 20 m ahead seen by a kSize x kSize equiangular LiDAR, every range with
// Gaussian noise of sigma_m.
FlashLidarFrame noisy_wall(double sigma_m, std::uint64_t seed) {
  FlashLidarFrame f;
  f.width = f.height = kSize;
  f.fov_horizontal_rad = f.fov_vertical_rad = kFov;
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> noise(0.0, sigma_m);
  for (int row = 0; row < kSize; ++row)
    for (int col = 0; col < kSize; ++col) {
      const Eigen::Vector3d d =
          lidar_pixel_direction(row, col, kSize, kSize, kFov, kFov, LidarProjection::kEquiangular);
      f.range_m.push_back(static_cast<float>(20.0 / d.z() + noise(gen)));
      f.flags.push_back(kLidarValid);
    }
  f.intensity_counts.assign(f.size(), 100);
  return f;
}

// RMS distance from the wall plane z = 20 m of the points of the interior pixels.
double wall_rms_m(const FlashLidarFrame& f) {
  double sum = 0.0;
  int n = 0;
  for (int row = 4; row < kSize - 4; ++row)
    for (int col = 4; col < kSize - 4; ++col) {
      const std::size_t i = f.index(row, col);
      const Eigen::Vector3d d =
          lidar_pixel_direction(row, col, kSize, kSize, kFov, kFov, LidarProjection::kEquiangular);
      const double z = f.range_m[i] * d.z();
      sum += (z - 20.0) * (z - 20.0);
      ++n;
    }
  return std::sqrt(sum / n);
}

TEST(RangeMedianFilter, InteriorPixelsAreTheMedianOfTheirWindow) {
  const FlashLidarFrame f = noisy_wall(0.2, 1);
  for (const int k : {3, 5}) {
    const FlashLidarFrame out = median_blur_range(f, k);
    const int h = k / 2;
    for (int row = h; row < kSize - h; ++row)
      for (int col = h; col < kSize - h; ++col) {
        std::vector<float> window;
        for (int dr = -h; dr <= h; ++dr)
          for (int dc = -h; dc <= h; ++dc) window.push_back(f.range_m[f.index(row + dr, col + dc)]);
        std::nth_element(window.begin(), window.begin() + window.size() / 2, window.end());
        ASSERT_EQ(out.range_m[out.index(row, col)], window[window.size() / 2])
            << "kernel " << k << " at " << row << ", " << col;
      }
    EXPECT_EQ(out.intensity_counts, f.intensity_counts);
  }
}

TEST(RangeMedianFilter, FlattensANoisyWallByTheMediansSpread) {
  // The median of n Gaussian samples spreads 0.407 sigma for n = 9 and 0.249 sigma for n = 25
  // (200,000 medians drawn by Monte Carlo; sqrt(pi / 2n) sigma for large n): the wall's 0.2 m
  // noise drops to ~0.05 m. Bands of +-5 %; a mean filter would give 0.333 and 0.2, outside both.
  const FlashLidarFrame f = noisy_wall(0.2, 2);
  const double before = wall_rms_m(f);
  const double after5 = wall_rms_m(median_blur_range(f, 5));
  const double after3 = wall_rms_m(median_blur_range(f, 3));
  std::printf("wall RMS %.4f m -> %.4f m (3x3), %.4f m (5x5)\n", before, after3, after5);
  EXPECT_NEAR(before, 0.2, 0.01);
  EXPECT_NEAR(after5 / before, 0.249, 0.05 * 0.249);
  EXPECT_NEAR(after3 / before, 0.407, 0.05 * 0.407);
}

TEST(RangeMedianFilter, PixelsWithoutAReturnStayEmptyAndAnIsolatedReturnIsDropped) {
  FlashLidarFrame f = noisy_wall(0.0, 3);
  // A hole of 1 pixel in the wall, and a wall that ends: columns >= 40 have no return except one
  // stray return at (10, 50).
  const std::size_t hole = f.index(20, 20);
  f.flags[hole] = kLidarNoReturn;
  f.range_m[hole] = NAN;
  for (int row = 0; row < kSize; ++row)
    for (int col = 40; col < kSize; ++col) {
      f.flags[f.index(row, col)] = kLidarNoReturn;
      f.range_m[f.index(row, col)] = NAN;
    }
  f.flags[f.index(10, 50)] = kLidarValid;
  f.range_m[f.index(10, 50)] = 15.0f;
  const FlashLidarFrame out = median_blur_range(f, 3);
  EXPECT_FALSE(out.is_valid(hole));             // no return in, none out
  EXPECT_FALSE(out.is_valid(f.index(10, 50)));  // the stray return's window is empty
  EXPECT_TRUE(std::isnan(out.range_m[f.index(10, 50)]));
  EXPECT_TRUE(out.is_valid(f.index(21, 21)));  // beside the hole: a median of 8 returns and 0
  EXPECT_NEAR(out.range_m[f.index(21, 21)], f.range_m[f.index(21, 21)], 0.01);
  EXPECT_THROW(median_blur_range(f, 7), std::invalid_argument);
  FlashLidarFrame short_frame = f;
  short_frame.range_m.pop_back();
  EXPECT_THROW(median_blur_range(short_frame, 3), std::invalid_argument);
}

}  // namespace range_median_filter_test
}  // namespace vtr
