// Intel's spatial edge-preserving filter (seed 001 Sec. IV-C; the recursive domain-transform
// filter of Gastal & Oliveira 2011): hand-worked recursions on 3-pixel lines, horizontal hole
// filling, no smearing across a step deeper than smooth_delta, and noise reduction on a plane.
#include "perception/depth_spatial_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

namespace vtr {
namespace depth_spatial_filter_test {

cv::Mat line(bool vertical, const std::vector<std::uint16_t>& v) {
  const int n = static_cast<int>(v.size());
  cv::Mat m = vertical ? cv::Mat(n, 1, CV_16UC1) : cv::Mat(1, n, CV_16UC1);
  for (int i = 0; i < n; ++i) m.at<std::uint16_t>(i) = v[static_cast<std::size_t>(i)];
  return m;
}

std::vector<int> values(const cv::Mat& m) {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(m.total()); ++i) out.push_back(m.at<std::uint16_t>(i));
  return out;
}

TEST(DepthSpatialFilter, OneIterationOnALineMatchesTheHandRecursion) {
  SpatialFilterParams p;
  p.magnitude = 1;  // alpha 0.5, delta 20
  for (const bool vertical : {false, true}) {
    SCOPED_TRACE(vertical ? "vertical" : "horizontal");
    // [100, 104, 108]: causal J = 100, 0.5*104 + 0.5*100 = 102, 0.5*108 + 0.5*102 = 105;
    // anti-causal K = 0.5*102 + 0.5*105 = 103.5 -> 104, 0.5*100 + 0.5*103.5 = 101.75 -> 102.
    EXPECT_EQ(values(spatial_filter_depth(line(vertical, {100, 104, 108}), p)),
              (std::vector<int>{102, 104, 105}));
    // [100, 104, 200]: the step 104 -> 200 (96 > 20) is an edge. J = 100, 102, 200;
    // K = 200, 102, 0.5*100 + 0.5*102 = 101.
    EXPECT_EQ(values(spatial_filter_depth(line(vertical, {100, 104, 200}), p)),
              (std::vector<int>{101, 102, 200}));
    // [100, 0, 104]: the missing pixel breaks the line and stays missing.
    EXPECT_EQ(values(spatial_filter_depth(line(vertical, {100, 0, 104}), p)),
              (std::vector<int>{100, 0, 104}));
  }
  // A step of exactly delta is still smoothed: [100, 120] -> J = 100, 110; K = 105, 110.
  EXPECT_EQ(values(spatial_filter_depth(line(false, {100, 120}), p)), (std::vector<int>{105, 110}));
}

TEST(DepthSpatialFilter, HolesFillRadiusFromLeftThenRight) {
  SpatialFilterParams p;
  p.smooth_alpha = 1.0f;  // no smoothing: the hole filling alone
  p.magnitude = 1;
  const cv::Mat row = line(false, {100, 0, 0, 0, 0, 0, 200});
  p.holes_fill = 0;
  EXPECT_EQ(values(spatial_filter_depth(row, p)), (std::vector<int>{100, 0, 0, 0, 0, 0, 200}));
  p.holes_fill = 1;  // 2 pixels from each side
  EXPECT_EQ(values(spatial_filter_depth(row, p)),
            (std::vector<int>{100, 100, 100, 0, 200, 200, 200}));
  p.holes_fill = 5;  // unlimited: the whole run from the left
  EXPECT_EQ(values(spatial_filter_depth(row, p)),
            (std::vector<int>{100, 100, 100, 100, 100, 100, 200}));
  // A run at the start of a row is filled from its right.
  p.holes_fill = 2;  // 4 pixels
  EXPECT_EQ(values(spatial_filter_depth(line(false, {0, 0, 300, 0}), p)),
            (std::vector<int>{300, 300, 300, 300}));
}

// A fronto-parallel plane at `depth` units with Gaussian noise of `sigma` units.
cv::Mat noisy(int rows, int cols, double depth, double sigma, std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  cv::Mat m(rows, cols, CV_16UC1);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      m.at<std::uint16_t>(r, c) = cv::saturate_cast<std::uint16_t>(depth + noise(gen));
  return m;
}

TEST(DepthSpatialFilter, DoesNotSmearAcrossAStepDeeperThanDelta) {
  // Left half 1000 units, right half 1100 (a 100-unit step, delta 20), noise sigma 3.
  cv::Mat in = noisy(40, 40, 1000.0, 3.0, 7);
  const cv::Mat right = noisy(40, 20, 1100.0, 3.0, 8);
  right.copyTo(in(cv::Rect(20, 0, 20, 40)));
  const cv::Mat out = spatial_filter_depth(in);
  for (const bool left_side : {true, false}) {
    const cv::Rect side = left_side ? cv::Rect(0, 0, 20, 40) : cv::Rect(20, 0, 20, 40);
    double lo = 0, hi = 0;
    cv::minMaxLoc(in(side), &lo, &hi);
    double out_lo = 0, out_hi = 0;
    cv::minMaxLoc(out(side), &out_lo, &out_hi);
    // Each output is a convex combination of its own side's inputs only.
    EXPECT_GE(out_lo, lo) << left_side;
    EXPECT_LE(out_hi, hi) << left_side;
    // The columns at the step keep their side's level (smearing would move them by ~50).
    const int col = left_side ? 19 : 20;
    EXPECT_NEAR(cv::mean(out.col(col))[0], left_side ? 1000.0 : 1100.0, 2.0);
  }
}

TEST(DepthSpatialFilter, SmoothsNoiseOnAPlane) {
  const cv::Mat in = noisy(60, 80, 2000.0, 4.0, 11);
  const cv::Mat out = spatial_filter_depth(in);
  cv::Scalar mean_in, std_in, mean_out, std_out;
  cv::meanStdDev(in, mean_in, std_in);
  cv::meanStdDev(out, mean_out, std_out);
  EXPECT_NEAR(std_in[0], 4.0, 0.3);
  EXPECT_LT(std_out[0], 0.5 * std_in[0]);
  EXPECT_NEAR(mean_out[0], mean_in[0], 0.5);
  // More iterations smooth more.
  SpatialFilterParams p;
  p.magnitude = 1;
  cv::Scalar m1, s1;
  cv::meanStdDev(spatial_filter_depth(in, p), m1, s1);
  EXPECT_GT(s1[0], std_out[0]);
}

TEST(DepthSpatialFilter, RejectsParametersOutsideIntelsRanges) {
  const cv::Mat ok(4, 4, CV_16UC1, cv::Scalar(1000));
  SpatialFilterParams p;
  p.smooth_alpha = 0.2f;
  EXPECT_THROW(spatial_filter_depth(ok, p), std::invalid_argument);
  p = {};
  p.smooth_delta = 51;
  EXPECT_THROW(spatial_filter_depth(ok, p), std::invalid_argument);
  p = {};
  p.magnitude = 6;
  EXPECT_THROW(spatial_filter_depth(ok, p), std::invalid_argument);
  p = {};
  p.holes_fill = 6;
  EXPECT_THROW(spatial_filter_depth(ok, p), std::invalid_argument);
  EXPECT_THROW(spatial_filter_depth(cv::Mat(4, 4, CV_8UC1, cv::Scalar(1))), std::invalid_argument);
}

}  // namespace depth_spatial_filter_test
}  // namespace vtr
