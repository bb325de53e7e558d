// Intel's holes-filling filter (seed 001 Sec. IV-C): a single hole filled from the left, the
// farthest and the nearest of its four neighbours (the diagonals, set to extremes, must not be
// used), runs and borders, and isolated holes in a random image against a direct evaluation.
#include "perception/depth_hole_filling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <random>
#include <stdexcept>

namespace vtr {
namespace depth_hole_filling_test {

cv::Mat depth_image(int rows, int cols, std::initializer_list<std::uint16_t> values) {
  cv::Mat m(rows, cols, CV_16UC1);
  auto it = values.begin();
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) m.at<std::uint16_t>(r, c) = *it++;
  return m;
}

TEST(DepthHoleFilling, SingleHoleFromLeftFarthestNearest) {
  // Centre hole; left 250, right 300, up 150, down 400; diagonals 50 and 999.
  const cv::Mat in = depth_image(3, 3,
                                 {50, 150, 999,  //
                                  250, 0, 300,   //
                                  999, 400, 50});
  const auto centre = [&](DepthHoleFill mode) {
    const cv::Mat out = fill_depth_holes(in, mode);
    EXPECT_EQ(cv::countNonZero(out != in), 1);  // only the hole changes
    return out.at<std::uint16_t>(1, 1);
  };
  EXPECT_EQ(centre(DepthHoleFill::kFillFromLeft), 250);
  EXPECT_EQ(centre(DepthHoleFill::kFarestFromAround), 400);
  EXPECT_EQ(centre(DepthHoleFill::kNearestFromAround), 150);
  EXPECT_EQ(fill_depth_holes(in).at<std::uint16_t>(1, 1), 400);  // Intel's default: farest
}

TEST(DepthHoleFilling, MissingNeighboursAreIgnored) {
  // Three holes, filled in raster order: (0,1), then (1,0), then (1,1), which sees the first two
  // as filled.
  const cv::Mat in = depth_image(3, 3,
                                 {999, 0, 999,  //
                                  0, 0, 300,    //
                                  999, 400, 999});
  const cv::Mat nearest = fill_depth_holes(in, DepthHoleFill::kNearestFromAround);
  // (0,1): neighbours left 999, right 999, down 0 (missing) -> 999.
  EXPECT_EQ(nearest.at<std::uint16_t>(0, 1), 999);
  // (1,0): up 999, right 0 (missing), down 999 -> 999.
  EXPECT_EQ(nearest.at<std::uint16_t>(1, 0), 999);
  // (1,1): left 999 (filled), right 300, up 999 (filled), down 400 -> 300.
  EXPECT_EQ(nearest.at<std::uint16_t>(1, 1), 300);
  // With no valid neighbour a hole stays a hole.
  const cv::Mat empty = cv::Mat::zeros(2, 2, CV_16UC1);
  EXPECT_EQ(cv::countNonZero(fill_depth_holes(empty, DepthHoleFill::kFarestFromAround)), 0);
}

TEST(DepthHoleFilling, FillFromLeftCarriesTheValueAlongARun) {
  const cv::Mat in = depth_image(1, 6, {0, 100, 0, 0, 300, 0});
  const cv::Mat out = fill_depth_holes(in, DepthHoleFill::kFillFromLeft);
  const cv::Mat expected = depth_image(1, 6, {0, 100, 100, 100, 300, 300});
  EXPECT_EQ(cv::countNonZero(out != expected), 0) << out;
}

TEST(DepthHoleFilling, IsolatedHolesTakeTheExtremeOfTheirFourNeighbours) {
  std::mt19937_64 gen(3);
  std::uniform_int_distribution<int> depth(500, 5000);
  cv::Mat in(30, 40, CV_16UC1);
  for (int r = 0; r < in.rows; ++r)
    for (int c = 0; c < in.cols; ++c)
      in.at<std::uint16_t>(r, c) = static_cast<std::uint16_t>(depth(gen));
  // Holes on a lattice, none adjacent to another, inside the image.
  for (int r = 1; r < in.rows - 1; r += 3)
    for (int c = 1 + r % 2; c < in.cols - 1; c += 3) in.at<std::uint16_t>(r, c) = 0;
  const cv::Mat farthest = fill_depth_holes(in, DepthHoleFill::kFarestFromAround);
  const cv::Mat nearest_fill = fill_depth_holes(in, DepthHoleFill::kNearestFromAround);
  int holes = 0;
  for (int r = 0; r < in.rows; ++r)
    for (int c = 0; c < in.cols; ++c) {
      const std::uint16_t v = in.at<std::uint16_t>(r, c);
      if (v != 0) {
        ASSERT_EQ(farthest.at<std::uint16_t>(r, c), v);
        ASSERT_EQ(nearest_fill.at<std::uint16_t>(r, c), v);
        continue;
      }
      ++holes;
      const std::uint16_t n4[] = {in.at<std::uint16_t>(r, c - 1), in.at<std::uint16_t>(r, c + 1),
                                  in.at<std::uint16_t>(r - 1, c), in.at<std::uint16_t>(r + 1, c)};
      EXPECT_EQ(farthest.at<std::uint16_t>(r, c), *std::max_element(n4, n4 + 4)) << r << "," << c;
      EXPECT_EQ(nearest_fill.at<std::uint16_t>(r, c), *std::min_element(n4, n4 + 4))
          << r << "," << c;
    }
  EXPECT_GT(holes, 100);
}

TEST(DepthHoleFilling, RejectsBadInput) {
  EXPECT_THROW(fill_depth_holes(cv::Mat()), std::invalid_argument);
  EXPECT_THROW(fill_depth_holes(cv::Mat(2, 2, CV_32FC1, cv::Scalar(1))), std::invalid_argument);
  EXPECT_THROW(
      fill_depth_holes(cv::Mat(2, 2, CV_16UC1, cv::Scalar(1)), static_cast<DepthHoleFill>(3)),
      std::invalid_argument);
}

}  // namespace depth_hole_filling_test
}  // namespace vtr
