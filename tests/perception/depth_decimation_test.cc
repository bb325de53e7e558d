// Intel's decimation filter (seed 001 Sec. IV-C): hand-worked blocks for the median (magnitude
// 2, 3) and mean (4-8) rules, the output sizes against the seed's 1280x720 / 3 -> 428x240 example
// and a hand-made table, and the recalculated intrinsics.
#include "perception/depth_decimation.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <initializer_list>
#include <stdexcept>

namespace vtr {
namespace depth_decimation_test {

cv::Mat depth_image(int rows, int cols, std::initializer_list<std::uint16_t> values) {
  cv::Mat m(rows, cols, CV_16UC1);
  auto it = values.begin();
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) m.at<std::uint16_t>(r, c) = *it++;
  return m;
}

TEST(DepthDecimation, MagnitudeTwoIsTheLowerMedianOfTheValidPixels) {
  // Blocks (2x2): top-left {10, 20, 30, 0} -> valid {10, 20, 30}, median 20; top-right
  // {5, 7, 9, 11} -> lower of the middle pair 7; bottom-left all 0 -> 0; bottom-right
  // {0, 40, 50, 0} -> lower of {40, 50} = 40. Output 2x2 blocks padded to 4x4 with zeros.
  const cv::Mat in = depth_image(4, 4,
                                 {10, 20, 5, 7,  //
                                  30, 0, 9, 11,  //
                                  0, 0, 0, 40,   //
                                  0, 0, 50, 0});
  const cv::Mat out = decimate_depth(in, 2);
  ASSERT_EQ(out.size(), cv::Size(4, 4));
  ASSERT_EQ(out.type(), CV_16UC1);
  const cv::Mat expected = depth_image(4, 4,
                                       {20, 7, 0, 0,  //
                                        0, 40, 0, 0,  //
                                        0, 0, 0, 0,   //
                                        0, 0, 0, 0});
  EXPECT_EQ(cv::countNonZero(out != expected), 0) << out;
}

TEST(DepthDecimation, MagnitudeThreeMedianAndMagnitudeFourMean) {
  // 3x3 block with valid {100, 300, 200, 500, 400, 600}: sorted 100..600, lower median 300.
  const cv::Mat in3 = depth_image(3, 3,
                                  {100, 0, 300,  //
                                   200, 500, 0,  //
                                   400, 0, 600});
  const cv::Mat out3 = decimate_depth(in3, 3);
  ASSERT_EQ(out3.size(), cv::Size(4, 4));
  EXPECT_EQ(out3.at<std::uint16_t>(0, 0), 300);
  EXPECT_EQ(cv::countNonZero(out3), 1);
  // 4x4 block with valid {1000, 1001, 1003, 1004, 1003}: mean 5011 / 5 = 1002.2 -> 1002; a second
  // block {1000, 1001}: 1000.5 -> rounded half up to 1001.
  cv::Mat in4 = cv::Mat::zeros(4, 8, CV_16UC1);
  in4.at<std::uint16_t>(0, 0) = 1000;
  in4.at<std::uint16_t>(1, 2) = 1001;
  in4.at<std::uint16_t>(2, 1) = 1003;
  in4.at<std::uint16_t>(3, 3) = 1004;
  in4.at<std::uint16_t>(3, 0) = 1003;
  in4.at<std::uint16_t>(0, 7) = 1000;
  in4.at<std::uint16_t>(3, 4) = 1001;
  const cv::Mat out4 = decimate_depth(in4, 4);
  ASSERT_EQ(out4.size(), cv::Size(4, 4));  // 2x1 blocks, padded to 4x4
  EXPECT_EQ(out4.at<std::uint16_t>(0, 0), 1002);
  EXPECT_EQ(out4.at<std::uint16_t>(0, 1), 1001);
  EXPECT_EQ(cv::countNonZero(out4), 2);
}

TEST(DepthDecimation, SeedExampleSizeAndConstantImageForEveryMagnitude) {
  // Intel's 4-pixel alignment, worked by hand: 1280x720 / m -> floor -> next multiple of 4.
  const int expected_size[9][2] = {{0, 0},     {0, 0},     {640, 360}, {428, 240}, {320, 180},
                                   {256, 144}, {216, 120}, {184, 104}, {160, 92}};
  const cv::Mat constant(720, 1280, CV_16UC1, cv::Scalar(2345));
  for (int m = 2; m <= 8; ++m) {
    SCOPED_TRACE(m);
    const cv::Mat out = decimate_depth(constant, m);
    ASSERT_EQ(out.cols, expected_size[m][0]);
    ASSERT_EQ(out.rows, expected_size[m][1]);
    const int real_w = 1280 / m;
    const int real_h = 720 / m;
    for (int r = 0; r < out.rows; ++r)
      for (int c = 0; c < out.cols; ++c) {
        const bool inside = r < real_h && c < real_w;
        ASSERT_EQ(out.at<std::uint16_t>(r, c), inside ? 2345 : 0) << r << "," << c;
      }
  }
  EXPECT_EQ(decimated_depth_size({1280, 720}, 3), cv::Size(428, 240));  // seed 001's example
}

TEST(DepthDecimation, HolesInsideABlockAreFilledByItsValidPixels) {
  cv::Mat in(8, 8, CV_16UC1, cv::Scalar(1500));
  in.at<std::uint16_t>(0, 0) = 0;
  in.at<std::uint16_t>(0, 1) = 0;
  in.at<std::uint16_t>(1, 0) = 0;
  for (const int m : {2, 4}) {
    const cv::Mat out = decimate_depth(in, m);
    EXPECT_EQ(out.at<std::uint16_t>(0, 0), 1500) << m;
  }
}

TEST(DepthDecimation, IntrinsicsScaleWithTheMagnitude) {
  const DepthIntrinsics d435{1280, 720, 640.0, 641.0, 639.5, 359.5};
  const DepthIntrinsics k = decimate_intrinsics(d435, 3);
  EXPECT_EQ(k.width, 428);
  EXPECT_EQ(k.height, 240);
  EXPECT_DOUBLE_EQ(k.fx, 640.0 / 3);
  EXPECT_DOUBLE_EQ(k.fy, 641.0 / 3);
  EXPECT_DOUBLE_EQ(k.cx, 639.5 / 3);
  EXPECT_DOUBLE_EQ(k.cy, 359.5 / 3);
  // A point 2 m ahead lands in input column u = cx + fx x / z and in the decimated image at u / 3,
  // the same place on the sensor (block k covers input columns [3k, 3k + 3)).
  const double x = 0.37, y = -0.21, z = 2.0;
  EXPECT_NEAR(k.cx + k.fx * x / z, (d435.cx + d435.fx * x / z) / 3, 1e-12);
  EXPECT_NEAR(k.cy + k.fy * y / z, (d435.cy + d435.fy * y / z) / 3, 1e-12);
}

TEST(DepthDecimation, RejectsBadInput) {
  const cv::Mat ok(8, 8, CV_16UC1, cv::Scalar(1));
  EXPECT_THROW(decimate_depth(ok, 1), std::invalid_argument);
  EXPECT_THROW(decimate_depth(ok, 9), std::invalid_argument);
  EXPECT_THROW(decimate_depth(cv::Mat(8, 8, CV_32FC1, cv::Scalar(1)), 2), std::invalid_argument);
  EXPECT_THROW(decimate_depth(cv::Mat(), 2), std::invalid_argument);
  EXPECT_THROW(decimate_depth(cv::Mat(2, 8, CV_16UC1, cv::Scalar(1)), 3), std::invalid_argument);
}

}  // namespace depth_decimation_test
}  // namespace vtr
