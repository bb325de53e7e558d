// Seed 001 Eq. 28-29 (ADE, LE) and the IoU of Sec. V-B against hand-computed values.
#include "pipelines/adaptor_pose_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace vtr {
namespace adaptor_pose_metrics_test {

TEST(AdaptorPoseMetrics, AbsoluteDistanceErrorIsTheDifferenceOfTheRanges) {
  // |(3, 4, 12)| = 13 (5-12-13 on top of 3-4-5) against a truth 12.5 m straight ahead.
  EXPECT_NEAR(absolute_distance_error_m({3.0, 4.0, 12.0}, {0.0, 0.0, 12.5}), 0.5, 1e-15);
  EXPECT_NEAR(absolute_distance_error_m({0.0, 0.0, 12.5}, {3.0, 4.0, 12.0}), 0.5, 1e-15);
  // |(0.3, 0.4, 1.2)| = 1.3 against |(0, 1.2, 0)| = 1.2.
  EXPECT_NEAR(absolute_distance_error_m({0.3, 0.4, 1.2}, {0.0, 1.2, 0.0}), 0.1, 1e-15);
  // Same range, different direction: Eq. 28 does not see it.
  EXPECT_EQ(absolute_distance_error_m({3.0, 4.0, 0.0}, {0.0, 0.0, 5.0}), 0.0);
  EXPECT_EQ(absolute_distance_error_m({1.0, -2.0, 2.0}, {1.0, -2.0, 2.0}), 0.0);
}

TEST(AdaptorPoseMetrics, LateralErrorUsesTheImagePlaneAxesOnly) {
  // sqrt(3^2 + 4^2) = 5 against sqrt(6^2 + 8^2) = 10; z (the depth) does not enter.
  EXPECT_NEAR(lateral_error_m({3.0, 4.0, 10.0}, {6.0, 8.0, -2.0}), 5.0, 1e-15);
  EXPECT_NEAR(lateral_error_m({0.6, -0.8, 2.0}, {0.0, 0.5, 2.1}), 0.5, 1e-15);
  EXPECT_EQ(lateral_error_m({3.0, 4.0, 100.0}, {3.0, 4.0, 1.0}), 0.0);
  // Only the lateral distance from the optical axis counts, not its direction.
  EXPECT_EQ(lateral_error_m({-3.0, -4.0, 2.0}, {4.0, 3.0, 2.0}), 0.0);
  // A pure depth error: ADE sees it, LE does not.
  EXPECT_NEAR(absolute_distance_error_m({0.0, 0.0, 2.2}, {0.0, 0.0, 2.0}), 0.2, 1e-15);
  EXPECT_EQ(lateral_error_m({0.0, 0.0, 2.2}, {0.0, 0.0, 2.0}), 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(lateral_error_m({nan, 0.0, 1.0}, {0.0, 0.0, 1.0})));
  EXPECT_TRUE(std::isnan(absolute_distance_error_m({0.0, 0.0, 1.0}, {0.0, 0.0, nan})));
}

TEST(AdaptorPoseMetrics, IntersectionOverUnionHandValues) {
  const PixelBox a{0.0, 0.0, 2.0, 2.0};
  EXPECT_EQ(intersection_over_union(a, a), 1.0);
  // Unit overlap of two 2x2 boxes: 1 / (4 + 4 - 1).
  EXPECT_NEAR(intersection_over_union(a, {1.0, 1.0, 3.0, 3.0}), 1.0 / 7.0, 1e-15);
  // Half-width shift of a 4x2 box: 4 / (8 + 8 - 4).
  EXPECT_NEAR(intersection_over_union({0.0, 0.0, 4.0, 2.0}, {2.0, 0.0, 6.0, 2.0}), 1.0 / 3.0,
              1e-15);
  // A 5x5 box inside a 10x10 one: 25 / 100.
  EXPECT_NEAR(intersection_over_union({0.0, 0.0, 10.0, 10.0}, {2.0, 3.0, 7.0, 8.0}), 0.25, 1e-15);
  // Disjoint, touching along an edge, touching at a corner.
  EXPECT_EQ(intersection_over_union({0.0, 0.0, 1.0, 1.0}, {5.0, 5.0, 6.0, 6.0}), 0.0);
  EXPECT_EQ(intersection_over_union({0.0, 0.0, 1.0, 1.0}, {1.0, 0.0, 2.0, 1.0}), 0.0);
  EXPECT_EQ(intersection_over_union({0.0, 0.0, 1.0, 1.0}, {1.0, 1.0, 2.0, 2.0}), 0.0);
  // Empty (zero-area) boxes, even identical ones.
  EXPECT_EQ(intersection_over_union({1.0, 1.0, 1.0, 5.0}, {0.0, 0.0, 2.0, 6.0}), 0.0);
  EXPECT_EQ(intersection_over_union({1.0, 1.0, 1.0, 1.0}, {1.0, 1.0, 1.0, 1.0}), 0.0);
}

TEST(AdaptorPoseMetrics, IntersectionOverUnionProperties) {
  std::mt19937_64 gen(29);
  std::uniform_real_distribution<double> corner(0.0, 640.0), size(1.0, 200.0), frac(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const double x = corner(gen), y = corner(gen), w = size(gen), h = size(gen);
    const PixelBox a{x, y, x + w, y + h};
    const double bx = corner(gen), by = corner(gen);
    const PixelBox b{bx, by, bx + size(gen), by + size(gen)};
    const double iou = intersection_over_union(a, b);
    EXPECT_EQ(iou, intersection_over_union(b, a));
    EXPECT_GE(iou, 0.0);
    EXPECT_LE(iou, 1.0);
    EXPECT_NEAR(intersection_over_union(a, a), 1.0, 1e-15);
    // The same box moved by a fraction f of its width: overlap (1 - f) of each box, so
    // IoU = (1 - f) / (1 + f).
    const double f = frac(gen);
    const PixelBox shifted{x + f * w, y, x + w + f * w, y + h};
    EXPECT_NEAR(intersection_over_union(a, shifted), (1.0 - f) / (1.0 + f), 1e-9);
    // Moved diagonally by (f w, f h): (1 - f)^2 / (2 - (1 - f)^2).
    const PixelBox diagonal{x + f * w, y + f * h, x + w + f * w, y + h + f * h};
    const double o = (1.0 - f) * (1.0 - f);
    EXPECT_NEAR(intersection_over_union(a, diagonal), o / (2.0 - o), 1e-9);
  }
}

TEST(AdaptorPoseMetrics, IntersectionOverUnionRejectsInvertedBoxes) {
  const PixelBox good{0.0, 0.0, 2.0, 2.0};
  EXPECT_THROW(intersection_over_union({2.0, 0.0, 1.0, 2.0}, good), std::invalid_argument);
  EXPECT_THROW(intersection_over_union(good, {0.0, 2.0, 2.0, 1.0}), std::invalid_argument);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(intersection_over_union(good, {0.0, 0.0, nan, 1.0}), std::invalid_argument);
  EXPECT_THROW(
      intersection_over_union(good, {0.0, 0.0, std::numeric_limits<double>::infinity(), 1.0}),
      std::invalid_argument);
}

}  // namespace adaptor_pose_metrics_test
}  // namespace vtr
