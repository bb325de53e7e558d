// perception/adaptor_face_plane.h: on depth images ray-cast by hand from a tilted adaptor face
// (the face ring on its plane, the poppet 10 mm behind it, the panel further back), the fitted
// normal matches the true face normal to the depth quantisation's precision (noise-free) and
// within the stereo depth noise's expected spread (sigma_z = z^2 sigma_d / (f b)); the outlier
// rejection removes the poppet when the whole disc is read; the normal faces the camera; too
// few pixels give none; adaptor_orientation_with_normal against hand-built rotations.
#include "perception/adaptor_face_plane.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <random>
#include <stdexcept>
#include <vector>

#include "interfaces/refuelling_adaptor.h"

namespace vtr {
namespace adaptor_face_plane_test {

constexpr double kPi = 3.14159265358979323846;

Eigen::Matrix3d test_K() {
  Eigen::Matrix3d K;
  K << 600.0, 0.0, 320.0, 0.0, 600.0, 240.0, 0.0, 0.0, 1.0;
  return K;
}

// A face seen by the camera of test_K: R_CA, p_CA (frame A of interfaces/refuelling_adaptor.h).
struct Face {
  Eigen::Matrix3d R_CA;
  Eigen::Vector3d p_CA_m;
};

Face tilted_face(double tilt_deg, double distance_m) {
  // Facing the camera (+z_A towards -z_C), then tilted about C's vertical axis.
  const Eigen::Matrix3d facing =
      Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return {Eigen::AngleAxisd(tilt_deg * kPi / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix() *
              facing,
          Eigen::Vector3d(0.02, -0.01, distance_m)};
}

// Depth along the pixel's ray to the plane n . (X - q) = 0 (z component of the hit), metres.
double ray_plane_z(const Eigen::Vector3d& ray, const Eigen::Vector3d& n, const Eigen::Vector3d& q) {
  return n.dot(q) / n.dot(ray) * ray.z();
}

// Ray-cast depth (counts of 1 mm) of the face ring, the poppet and a panel 0.3 m behind, plus
// Gaussian depth noise of sigma_z = z^2 sigma_d / (f b) (0 for none).
// With wall_slope > 0, the ring beyond x_A = 0.025 m recedes by wall_slope (x_A - 0.025) in depth
// (a steep surface such as the body wall that a loose face ellipse takes in).
cv::Mat render_depth(const Face& face, double sigma_d_px, std::uint64_t seed,
                     double wall_slope = 0.0) {
  const Eigen::Matrix3d K_inv = test_K().inverse();
  const Eigen::Vector3d n = face.R_CA.col(2);
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  cv::Mat depth(480, 640, CV_16UC1, cv::Scalar(0));
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      const Eigen::Vector3d ray = K_inv * Eigen::Vector3d(u, v, 1.0);
      const double z_face = ray_plane_z(ray, n, face.p_CA_m);
      const Eigen::Vector3d X_A = face.R_CA.transpose() * (ray * (z_face / ray.z()) - face.p_CA_m);
      const double r = X_A.head<2>().norm();
      double z = 0.0;
      if (r <= refuelling_adaptor::kBoreRadius_m) {
        z = ray_plane_z(ray, n, face.p_CA_m + refuelling_adaptor::kPoppetZ_m * n);
      } else if (r <= refuelling_adaptor::kFaceOuterRadius_m) {
        z = z_face + wall_slope * std::max(X_A.x() - 0.025, 0.0);
      } else if (r <= 0.25) {
        z = ray_plane_z(ray, n, face.p_CA_m - 0.3 * n);
      }
      if (z <= 0.0) continue;
      z += unit(gen) * z * z * sigma_d_px / (600.0 * 0.05);
      depth.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(std::lround(z * 1000.0));
    }
  return depth;
}

// The face edge's image: the ellipse through the projections of 72 points of the outer circle.
cv::RotatedRect face_ellipse(const Face& face) {
  std::vector<cv::Point2f> points;
  const Eigen::Matrix3d K = test_K();
  for (int k = 0; k < 72; ++k) {
    const double a = k * 2.0 * kPi / 72.0;
    const Eigen::Vector3d X =
        face.R_CA * Eigen::Vector3d(refuelling_adaptor::kFaceOuterRadius_m * std::cos(a),
                                    refuelling_adaptor::kFaceOuterRadius_m * std::sin(a), 0.0) +
        face.p_CA_m;
    const Eigen::Vector3d x = K * X;
    points.emplace_back(static_cast<float>(x.x() / x.z()), static_cast<float>(x.y() / x.z()));
  }
  return cv::fitEllipse(points);
}

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / kPi;
}

TEST(AdaptorFacePlane, NoiseFreeTiltedFacesGiveTheirNormalToTheQuantisationsPrecision) {
  for (const double tilt_deg : {0.0, 20.0, 40.0}) {
    const Face face = tilted_face(tilt_deg, 1.0);
    const std::optional<AdaptorFacePlane> plane =
        fit_adaptor_face_plane(render_depth(face, 0.0, 1), test_K(), face_ellipse(face));
    ASSERT_TRUE(plane) << tilt_deg;
    // 1 mm counts: a uniform +-0.5 mm error (RMS 0.29 mm) over hundreds of points spread
    // +-40 mm tilts the normal by ~0.03 deg.
    EXPECT_LT(angle_deg(plane->normal_C, face.R_CA.col(2)), 0.1) << tilt_deg;
    EXPECT_LT(plane->normal_C.dot(plane->centroid_C_m), 0.0);  // towards the camera
    EXPECT_LT(plane->rms_residual_m, 0.0005) << tilt_deg;
    // The centroid lies on the true face plane.
    EXPECT_LT(std::abs((plane->centroid_C_m - face.p_CA_m).dot(face.R_CA.col(2))), 0.0005);
    EXPECT_GT(plane->inlier_pixels, 0.9 * plane->valid_pixels) << tilt_deg;
    // Every ring pixel has a depth: the annulus's area pi a b (0.95^2 - f_inner^2) in pixels.
    const cv::RotatedRect e = face_ellipse(face);
    const AdaptorFacePlaneParams p;
    const double area = kPi * 0.25 * e.size.width * e.size.height *
                        (p.outer_fraction * p.outer_fraction - p.inner_fraction * p.inner_fraction);
    EXPECT_NEAR(plane->valid_pixels, area, 0.03 * area) << tilt_deg;
    EXPECT_EQ(plane->valid_pixels, plane->ring_pixels) << tilt_deg;
  }
}

TEST(AdaptorFacePlane, StereoDepthNoiseTiltsTheNormalWithinItsExpectedSpread) {
  // At 1 m, sigma_d 0.08 px, f 600 px, b 0.05 m: sigma_z = 2.7 mm. Over N ~ 1300 ring points
  // with an in-plane RMS spread ~ 0.027 m the normal's error is ~ sigma_z / (sqrt(N) 0.027)
  // = 0.003 rad = 0.17 deg per axis; 1 deg is > 4 sigma.
  for (const double tilt_deg : {10.0, 30.0}) {
    const Face face = tilted_face(tilt_deg, 1.0);
    const auto plane =
        fit_adaptor_face_plane(render_depth(face, 0.08, 7), test_K(), face_ellipse(face));
    ASSERT_TRUE(plane);
    EXPECT_LT(angle_deg(plane->normal_C, face.R_CA.col(2)), 1.0) << tilt_deg;
    EXPECT_NEAR(plane->rms_residual_m, 0.0027, 0.0012) << tilt_deg;
    // The normal's standard error: the residual over sqrt(n) times the ring's in-plane spread
    // along one axis, sqrt((R_o^2 + R_i^2) / 4) for an annulus (R_o, R_i: 0.95 and 0.744 of the
    // face radius), within 30 %.
    const AdaptorFacePlaneParams p;
    const double r_o = p.outer_fraction * refuelling_adaptor::kFaceOuterRadius_m;
    const double r_i = p.inner_fraction * refuelling_adaptor::kFaceOuterRadius_m;
    const double expected = plane->rms_residual_m / std::sqrt(plane->inlier_pixels) /
                            std::sqrt(0.25 * (r_o * r_o + r_i * r_i));
    EXPECT_NEAR(plane->normal_sigma_rad, expected, 0.3 * expected) << tilt_deg;
  }
}

TEST(AdaptorFacePlane, SpikesAndHolesOnTheRingAreRejected) {
  // One ring pixel in ten replaced by a near (0.3 m) or far (3 m) spike, one in ten a hole: the
  // depth gate drops the spikes and the plane is recovered.
  const Face face = tilted_face(25.0, 0.8);
  cv::Mat depth = render_depth(face, 0.0, 1);
  const cv::RotatedRect e = face_ellipse(face);
  const auto clean = fit_adaptor_face_plane(depth, test_K(), e);
  ASSERT_TRUE(clean);
  int spikes = 0, holes = 0;
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      const int k = (u * 7 + v * 13) % 10;
      const double du = u - e.center.x, dv = v - e.center.y;
      if (du * du + dv * dv > 0.25 * e.size.width * e.size.width) continue;  // near the ring
      std::uint16_t& d = depth.at<std::uint16_t>(v, u);
      if (k == 0) d = (u % 2 == 0) ? 300 : 3000, ++spikes;
      if (k == 1) d = 0, ++holes;
    }
  ASSERT_GT(spikes, 100);
  const auto plane = fit_adaptor_face_plane(depth, test_K(), e);
  ASSERT_TRUE(plane);
  EXPECT_LT(angle_deg(plane->normal_C, face.R_CA.col(2)), 0.1);
  EXPECT_LT(plane->valid_pixels, clean->valid_pixels);  // the holes
  // About the spikes' share of the ring pixels is rejected (the pattern is uniform).
  EXPECT_NEAR(static_cast<double>(plane->valid_pixels - plane->inlier_pixels) / plane->ring_pixels,
              0.1, 0.03);
  // The spikes pull a plain least-squares fit far off: the gate is what recovers it.
  AdaptorFacePlaneParams no_reject;
  no_reject.gate_margin_m = 1e9;
  no_reject.inlier_threshold_m_at_1m = 1e9;
  const auto plain = fit_adaptor_face_plane(depth, test_K(), e, no_reject);
  ASSERT_TRUE(plain);
  EXPECT_GT(angle_deg(plain->normal_C, face.R_CA.col(2)), 5.0);
}

TEST(AdaptorFacePlane, RansacKeepsTheDominantPlaneWhenASteepSurfaceJoinsTheRing) {
  // A quarter of the ring recedes steeply (1.5 m per m): least squares on every point tilts the
  // normal by degrees; the RANSAC band keeps the flat three quarters (and the steep surface's
  // first 2.4 mm, whose depths lie within the 3.6 mm band at 0.6 m: a bias of ~0.3 deg).
  const Face face = tilted_face(20.0, 0.6);
  const cv::Mat depth = render_depth(face, 0.0, 1, 1.5);
  const auto plane = fit_adaptor_face_plane(depth, test_K(), face_ellipse(face));
  ASSERT_TRUE(plane);
  EXPECT_LT(angle_deg(plane->normal_C, face.R_CA.col(2)), 0.5);
  AdaptorFacePlaneParams loose;
  loose.inlier_threshold_m_at_1m = 1e9;  // every point an inlier: plain least squares
  const auto plain = fit_adaptor_face_plane(depth, test_K(), face_ellipse(face), loose);
  ASSERT_TRUE(plain);
  EXPECT_GT(angle_deg(plain->normal_C, face.R_CA.col(2)), 2.0);
  // Same inputs, same seed: the same plane, bit for bit.
  const auto again = fit_adaptor_face_plane(depth, test_K(), face_ellipse(face));
  ASSERT_TRUE(again);
  EXPECT_EQ(again->normal_C, plane->normal_C);
  EXPECT_EQ(again->inlier_pixels, plane->inlier_pixels);
}

TEST(AdaptorFacePlane, TooFewPixelsOrAnEmptyRingGiveNone) {
  const Face face = tilted_face(0.0, 1.0);
  cv::Mat depth = render_depth(face, 0.0, 1);
  AdaptorFacePlaneParams many;
  many.min_valid_pixels = 100000;
  EXPECT_FALSE(fit_adaptor_face_plane(depth, test_K(), face_ellipse(face), many));
  // An ellipse off the image reads nothing.
  EXPECT_FALSE(fit_adaptor_face_plane(
      depth, test_K(), cv::RotatedRect(cv::Point2f(-500.f, -500.f), cv::Size2f(40.f, 40.f), 0.f)));
  // No depth at all.
  EXPECT_FALSE(fit_adaptor_face_plane(cv::Mat(480, 640, CV_16UC1, cv::Scalar(0)), test_K(),
                                      face_ellipse(face)));
}

TEST(AdaptorFacePlane, BadInputsThrow) {
  const cv::Mat depth(48, 64, CV_16UC1, cv::Scalar(1000));
  const cv::RotatedRect e(cv::Point2f(32.f, 24.f), cv::Size2f(20.f, 16.f), 10.f);
  EXPECT_THROW(fit_adaptor_face_plane(cv::Mat(48, 64, CV_32FC1), test_K(), e),
               std::invalid_argument);
  Eigen::Matrix3d bad_K = test_K();
  bad_K(0, 0) = 0.0;
  EXPECT_THROW(fit_adaptor_face_plane(depth, bad_K, e), std::invalid_argument);
  EXPECT_THROW(
      fit_adaptor_face_plane(depth, test_K(),
                             cv::RotatedRect(cv::Point2f(32.f, 24.f), cv::Size2f(0.f, 16.f), 0.f)),
      std::invalid_argument);
  AdaptorFacePlaneParams p;
  p.inner_fraction = 0.96;  // beyond outer_fraction 0.95
  EXPECT_THROW(fit_adaptor_face_plane(depth, test_K(), e, p), std::invalid_argument);
  p = {};
  p.ransac_iterations = 0;
  EXPECT_THROW(fit_adaptor_face_plane(depth, test_K(), e, p), std::invalid_argument);
  p = {};
  p.gate_margin_m = -0.01;
  EXPECT_THROW(fit_adaptor_face_plane(depth, test_K(), e, p), std::invalid_argument);
  p = {};
  p.min_valid_pixels = 2;
  EXPECT_THROW(fit_adaptor_face_plane(depth, test_K(), e, p), std::invalid_argument);
  EXPECT_THROW(
      adaptor_orientation_with_normal(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()),
      std::invalid_argument);
}

TEST(AdaptorFacePlane, OrientationWithNormalKeepsTheRollAndTakesTheNormal) {
  // R_CA = Rz(50 deg): face-on normal +z_C. A normal tilted by 20 deg about x: the result is
  // Rx(20 deg) Rz(50 deg), the smallest turn from z onto n applied before.
  const Eigen::Matrix3d Rz =
      Eigen::AngleAxisd(50.0 * kPi / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d Rx =
      Eigen::AngleAxisd(20.0 * kPi / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d n = Rx.col(2) * 3.0;  // any length
  const Eigen::Matrix3d R = adaptor_orientation_with_normal(Rz, n);
  EXPECT_LT((R - Rx * Rz).norm(), 1e-14);
  EXPECT_LT((R.col(2) - n.normalized()).norm(), 1e-15);
  // Parallel: unchanged; opposite: a half turn about R_CA's x axis (z flipped, x kept).
  EXPECT_LT((adaptor_orientation_with_normal(Rz, Rz.col(2)) - Rz).norm(), 1e-15);
  const Eigen::Matrix3d flipped = adaptor_orientation_with_normal(Rz, -Rz.col(2));
  EXPECT_LT((flipped.col(0) - Rz.col(0)).norm(), 1e-14);
  EXPECT_LT((flipped.col(2) + Rz.col(2)).norm(), 1e-14);
  EXPECT_NEAR(flipped.determinant(), 1.0, 1e-14);
}

TEST(AdaptorNormalFilter, GatedMeanByHandOutliersLeftOutThenAReset) {
  AdaptorNormalFilterParams p;
  p.gate_rad = 5.0 * kPi / 180.0;
  p.gain = 0.5;
  p.reset_after = 2;
  AdaptorNormalFilter f(p);
  EXPECT_FALSE(f.has_estimate());
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  EXPECT_EQ(f.update(2.0 * z), z);  // the first, normalised
  // 4 deg off about x: accepted; the estimate is the normalised half-way vector, 2 deg off.
  const Eigen::Vector3d n4 = Eigen::AngleAxisd(4.0 * kPi / 180.0, Eigen::Vector3d::UnitX()) * z;
  const Eigen::Vector3d e = f.update(n4);
  EXPECT_LT((e - (0.5 * z + 0.5 * n4).normalized()).norm(), 1e-15);
  EXPECT_NEAR(angle_deg(e, z), 2.0, 1e-12);
  // 30 deg off: an outlier, left out; the estimate stays.
  const Eigen::Vector3d n30 = Eigen::AngleAxisd(30.0 * kPi / 180.0, Eigen::Vector3d::UnitY()) * z;
  EXPECT_EQ(f.update(n30), e);
  EXPECT_EQ(f.outliers(), 1);
  // An inlier in between ends the run of outliers: the next outlier is again left out.
  f.update(e);
  EXPECT_LT((f.update(n30) - e).norm(), 1e-15);
  // The second outlier in a row replaces the estimate.
  EXPECT_LT((f.update(n30) - n30).norm(), 1e-15);
  EXPECT_EQ(f.outliers(), 3);
  AdaptorNormalFilterParams bad;
  bad.gain = 0.0;
  EXPECT_THROW(AdaptorNormalFilter{bad}, std::invalid_argument);
  bad = {};
  bad.reset_after = 0;
  EXPECT_THROW(AdaptorNormalFilter{bad}, std::invalid_argument);
  EXPECT_THROW(f.update(Eigen::Vector3d::Zero()), std::invalid_argument);
}

}  // namespace adaptor_face_plane_test
}  // namespace vtr
