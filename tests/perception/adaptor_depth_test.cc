// perception/adaptor_depth.h: on synthetic CV_16UC1 depth images the read-out takes exactly the
// pixels of the face annulus (brute-force count), returns their exact median (a plane at a
// known depth with holes, near and far outliers and a deeper poppet; a brute-force sorted median
// for an even count) and back-projects it through K^-1 at the disc centre (hand geometry); too
// few valid pixels give none; the occluder gate drops a nearer object over most of the ring
// (brute-force counts).
#include "perception/adaptor_depth.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "interfaces/refuelling_adaptor.h"

namespace vtr {
namespace adaptor_depth_test {

Eigen::Matrix3d test_K() {
  Eigen::Matrix3d K;
  K << 600.0, 0.0, 80.0, 0.0, 590.0, 60.0, 0.0, 0.0, 1.0;
  return K;
}

double rho2(int u, int v, const cv::Point2d& c, double r) {
  return ((u - c.x) * (u - c.x) + (v - c.y) * (v - c.y)) / (r * r);
}

TEST(AdaptorDepth, PlaneWithHolesOutliersAndPoppetGivesThePlaneDepthAndItsBackProjection) {
  const cv::Point2d c(70.3, 52.6);
  const double r = 20.0;
  const double inner = refuelling_adaptor::kBoreRadius_m / refuelling_adaptor::kFaceOuterRadius_m;
  cv::Mat depth(120, 160, CV_16UC1, cv::Scalar(3000));  // the panel behind, 3 m
  int annulus = 0, holes = 0, outliers = 0;
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      const double q = rho2(u, v, c, r);
      if (q > 1.0) continue;
      std::uint16_t& d = depth.at<std::uint16_t>(v, u);
      if (q < inner * inner) {
        d = 1244;  // the poppet, 10 mm deeper: outside the annulus, must not count
        continue;
      }
      ++annulus;
      const int k = u * 7 + v * 13;
      if (k % 9 == 0) {
        d = 0, ++holes;  // no data
      } else if (k % 9 == 1) {
        d = 200, ++outliers;  // near outlier
      } else if (k % 9 == 2) {
        d = 9000, ++outliers;  // far outlier
      } else {
        d = 1234;  // the face plane, 1.234 m
      }
    }
  ASSERT_GT(annulus, 400);
  const std::optional<AdaptorDepthPosition> pos = adaptor_position_in_circle(depth, test_K(), c, r);
  ASSERT_TRUE(pos);
  EXPECT_EQ(pos->disc_pixels, annulus);
  // The near (0.2 m) and far (9 m) outliers lie outside the occluder gate around the
  // size-distance depth 600 x 0.0445 / 20 = 1.335 m (+-35 %): left out of the median.
  EXPECT_NEAR(pos->expected_depth_m, 600.0 * 0.0445 / 20.0, 1e-12);
  EXPECT_EQ(pos->gated_pixels, outliers);
  EXPECT_EQ(pos->valid_pixels, annulus - holes - outliers);
  EXPECT_DOUBLE_EQ(pos->median_depth_m, 1.234);
  // K^-1 by hand: x = z (u - cx) / fx, y = z (v - cy) / fy.
  EXPECT_NEAR(pos->p_CA_m.x(), 1.234 * (70.3 - 80.0) / 600.0, 1e-15);
  EXPECT_NEAR(pos->p_CA_m.y(), 1.234 * (52.6 - 60.0) / 590.0, 1e-15);
  EXPECT_NEAR(pos->p_CA_m.z(), 1.234, 1e-15);
  EXPECT_GT(outliers, 50);

  // Reading the whole disc instead lets the poppet pull the median off the face.
  AdaptorDepthParams whole;
  whole.inner_fraction = 0.0;
  const auto disc = adaptor_position_in_circle(depth, test_K(), c, r, whole);
  ASSERT_TRUE(disc);
  EXPECT_DOUBLE_EQ(disc->median_depth_m, 1.244);
}

TEST(AdaptorDepth, EvenCountMedianIsTheMeanOfTheTwoMiddleValuesByBruteForce) {
  const cv::Point2d c(40.0, 30.5);
  const cv::Point2d semi(12.5, 8.0);
  cv::Mat depth(64, 96, CV_16UC1, cv::Scalar(0));
  std::vector<double> expected;
  int count = 0;
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      const std::uint16_t value = static_cast<std::uint16_t>(500 + (u * 31 + v * 17) % 997);
      depth.at<std::uint16_t>(v, u) = value;
      const double du = (u - c.x) / semi.x, dv = (v - c.y) / semi.y;
      if (du * du + dv * dv <= 1.0) expected.push_back(value), ++count;
    }
  if (expected.size() % 2 == 1) {  // make the count even: drop one pixel inside
    depth.at<std::uint16_t>(30, 40) = 0;
    expected.erase(std::find(expected.begin(), expected.end(),
                             static_cast<double>(500 + (40 * 31 + 30 * 17) % 997)));
  }
  ASSERT_EQ(expected.size() % 2, 0u);
  std::sort(expected.begin(), expected.end());
  const double median =
      0.5 * (expected[expected.size() / 2 - 1] + expected[expected.size() / 2]) * 0.001;
  AdaptorDepthParams p;
  p.inner_fraction = 0.0;
  p.gate_fraction = 1e9;  // the median itself: no occluder gate
  const auto pos = adaptor_position_in_ellipse(depth, test_K(), c, semi, p);
  ASSERT_TRUE(pos);
  EXPECT_EQ(pos->disc_pixels, count);
  EXPECT_EQ(static_cast<std::size_t>(pos->valid_pixels), expected.size());
  EXPECT_DOUBLE_EQ(pos->median_depth_m, median);

  // The same ellipse as the box read: a 25 x 16 box centred on c, tight on the face.
  p.box_face_fraction = 1.0;
  const auto boxed = adaptor_position_in_box(
      depth, test_K(), cv::Rect2d(c.x - semi.x, c.y - semi.y, 2 * semi.x, 2 * semi.y), p);
  ASSERT_TRUE(boxed);
  EXPECT_EQ(boxed->valid_pixels, pos->valid_pixels);
  EXPECT_DOUBLE_EQ(boxed->median_depth_m, median);
  EXPECT_NEAR((boxed->p_CA_m - pos->p_CA_m).norm(), 0.0, 1e-15);
}

TEST(AdaptorDepth, DefaultBoxReadShrinksTheDetectorBoxToTheFace) {
  // A detector-style box around the whole outline: half-size 0.075 / 0.0445 of the face radius
  // (the flange; detect_adaptor's box and the truth box).
  const cv::Point2d c(80.0, 60.0);
  const double r = 16.0;
  const double half =
      r * refuelling_adaptor::kFlangeRadius_m / refuelling_adaptor::kFaceOuterRadius_m;
  // The face at the depth its radius gives, fx R / r = 600 x 0.0445 / 16 = 1.669 m (inside the
  // occluder gate); the flange / panel further back, outside the read ellipse.
  cv::Mat depth(120, 160, CV_16UC1, cv::Scalar(2500));
  cv::circle(depth, cv::Point(80, 60), 15, cv::Scalar(1669), cv::FILLED);  // the face, r ~ 16
  const auto pos = adaptor_position_in_box(depth, test_K(),
                                           cv::Rect2d(c.x - half, c.y - half, 2 * half, 2 * half));
  ASSERT_TRUE(pos);
  EXPECT_NEAR(pos->expected_depth_m, 600.0 * 0.0445 / 16.0, 1e-12);
  EXPECT_DOUBLE_EQ(pos->median_depth_m, 1.669);
  EXPECT_NEAR(pos->p_CA_m.x(), 0.0, 1e-15);  // the principal point: on the optical axis
  EXPECT_NEAR(pos->p_CA_m.y(), 0.0, 1e-15);
}

TEST(AdaptorDepth, NearOccluderOverMostOfTheRingIsGatedOut) {
  // The face ring at 0.73 m with the radius that depth gives (600 x 0.0445 / 0.73 px); a nearer
  // occluder (the nozzle, 0.285 m) over every ring pixel left of u = c.x + 8: more than half of
  // the ring. Counted by brute force.
  const double z = 0.73, r = 600.0 * 0.0445 / z;
  const cv::Point2d c(80.2, 60.4);
  const double inner = refuelling_adaptor::kBoreRadius_m / refuelling_adaptor::kFaceOuterRadius_m;
  cv::Mat depth(120, 160, CV_16UC1, cv::Scalar(730));
  int ring = 0, occluded = 0;
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      if (u >= c.x + 8) continue;
      depth.at<std::uint16_t>(v, u) = 285;
      const double q = rho2(u, v, c, r);
      if (q <= 1.0 && q >= inner * inner) ++occluded;
    }
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      const double q = rho2(u, v, c, r);
      ring += q <= 1.0 && q >= inner * inner;
    }
  ASSERT_GT(occluded, ring / 2);
  const auto pos = adaptor_position_in_circle(depth, test_K(), c, r);
  ASSERT_TRUE(pos);
  EXPECT_EQ(pos->disc_pixels, ring);
  EXPECT_EQ(pos->gated_pixels, occluded);
  EXPECT_EQ(pos->valid_pixels, ring - occluded);
  EXPECT_NEAR(pos->expected_depth_m, z, 1e-12);
  EXPECT_DOUBLE_EQ(pos->median_depth_m, 0.73);
  // Without the gate the occluder is the majority and takes the median.
  AdaptorDepthParams open;
  open.gate_fraction = 1e9;
  const auto ungated = adaptor_position_in_circle(depth, test_K(), c, r, open);
  ASSERT_TRUE(ungated);
  EXPECT_DOUBLE_EQ(ungated->median_depth_m, 0.285);
  // A gate too narrow for the face itself (the radius says 0.73 m, the ring reads 1.0 m) gives
  // no pixels: none.
  cv::Mat far(120, 160, CV_16UC1, cv::Scalar(1000));
  EXPECT_FALSE(adaptor_position_in_circle(far, test_K(), c, r));
}

TEST(AdaptorDepth, TooFewValidPixelsGiveNone) {
  cv::Mat depth(40, 40, CV_16UC1, cv::Scalar(0));
  for (int i = 0; i < 9; ++i) depth.at<std::uint16_t>(20, 15 + i) = 1000;  // 9 valid on the row
  AdaptorDepthParams p;
  p.inner_fraction = 0.0;
  p.gate_fraction = 1e9;  // 1 m read with a 6 px radius: no occluder gate here
  p.min_valid_pixels = 10;
  EXPECT_FALSE(adaptor_position_in_circle(depth, test_K(), cv::Point2d(20, 20), 6.0, p));
  p.min_valid_pixels = 9;
  const auto pos = adaptor_position_in_circle(depth, test_K(), cv::Point2d(20, 20), 6.0, p);
  ASSERT_TRUE(pos);
  EXPECT_EQ(pos->valid_pixels, 9);
  EXPECT_DOUBLE_EQ(pos->median_depth_m, 1.0);
  // A disc wholly outside the image: no pixels at all.
  EXPECT_FALSE(adaptor_position_in_circle(depth, test_K(), cv::Point2d(-50, -50), 6.0, p));
}

TEST(AdaptorDepth, BadInputThrows) {
  const cv::Mat depth(10, 10, CV_16UC1, cv::Scalar(100));
  const cv::Mat wrong(10, 10, CV_32FC1, cv::Scalar(1));
  EXPECT_THROW(adaptor_position_in_circle(wrong, test_K(), {5, 5}, 3), std::invalid_argument);
  EXPECT_THROW(adaptor_position_in_circle(depth, test_K(), {5, 5}, 0.0), std::invalid_argument);
  AdaptorDepthParams p;
  p.depth_unit_m = 0.0;
  EXPECT_THROW(adaptor_position_in_circle(depth, test_K(), {5, 5}, 3, p), std::invalid_argument);
  p = {};
  p.inner_fraction = 1.0;
  EXPECT_THROW(adaptor_position_in_circle(depth, test_K(), {5, 5}, 3, p), std::invalid_argument);
  p = {};
  p.min_valid_pixels = 0;
  EXPECT_THROW(adaptor_position_in_circle(depth, test_K(), {5, 5}, 3, p), std::invalid_argument);
  p = {};
  p.gate_fraction = 0.0;
  EXPECT_THROW(adaptor_position_in_circle(depth, test_K(), {5, 5}, 3, p), std::invalid_argument);
}

}  // namespace adaptor_depth_test
}  // namespace vtr
