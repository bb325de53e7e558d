// perception/adaptor_pnp.h: SQPNP + LM recovers known adaptor poses (fronto-parallel to 45 deg
// oblique) from exact pinhole projections of the six model features to 1e-9 m / 1e-9 rad; with
// 0.5 px Gaussian pixel noise (Monte Carlo, fixed seed) the RMS errors match the first-order
// covariance sigma^2 (J^T J)^-1 within 15 % and stay under 5 % of the range / 6 deg;
// the 120 deg roll ambiguity gives three exact candidates and the prior picks the true one.
#include "perception/adaptor_pnp.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "interfaces/refuelling_adaptor.h"

namespace vtr {
namespace adaptor_pnp_test {

namespace ra = refuelling_adaptor;

Eigen::Matrix3d test_K() {
  Eigen::Matrix3d K;
  K << 615.0, 0.0, 321.5, 0.0, 612.0, 238.25, 0.0, 0.0, 1.0;
  return K;
}

// Face towards the camera (z_A = -z_C), then tilted by `tilt_deg` about the axis at `axis_deg` in
// the image plane, and rolled by `roll_deg` about z_A.
Eigen::Matrix3d facing_rotation(double tilt_deg, double axis_deg, double roll_deg) {
  const double d = M_PI / 180.0;
  const Eigen::Matrix3d facing = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  const Eigen::Vector3d axis(std::cos(axis_deg * d), std::sin(axis_deg * d), 0.0);
  return Eigen::AngleAxisd(tilt_deg * d, axis).toRotationMatrix() * facing *
         Eigen::AngleAxisd(roll_deg * d, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// Hand pinhole projection u = fx x / z + cx, v = fy y / z + cy (independent of OpenCV).
std::array<cv::Point2d, ra::kPnpPointCount> project_features(const Eigen::Matrix3d& K,
                                                             const Eigen::Matrix3d& R,
                                                             const Eigen::Vector3d& t) {
  std::array<cv::Point2d, ra::kPnpPointCount> out;
  const auto model = ra::pnp_object_points_A_m();
  for (int i = 0; i < ra::kPnpPointCount; ++i) {
    const Eigen::Vector3d X = R * model[i] + t;
    out[i] = {K(0, 0) * X.x() / X.z() + K(0, 2), K(1, 1) * X.y() / X.z() + K(1, 2)};
  }
  return out;
}

struct PoseCase {
  double tilt_deg, axis_deg, roll_deg;
  Eigen::Vector3d t;
};

std::vector<PoseCase> pose_cases() {
  return {{0.0, 0.0, 0.0, {0.0, 0.0, 0.8}},        {0.0, 0.0, 37.0, {0.05, -0.03, 0.6}},
          {10.0, 20.0, 95.0, {-0.1, 0.04, 1.2}},   {30.0, 0.0, -20.0, {0.02, 0.02, 0.5}},
          {30.0, 90.0, 200.0, {0.0, -0.08, 1.0}},  {38.0, 135.0, 10.0, {0.12, 0.05, 1.5}},
          {45.0, 60.0, 300.0, {-0.03, 0.06, 0.7}}, {45.0, 250.0, 77.0, {0.0, 0.0, 2.0}}};
}

TEST(AdaptorPnp, RecoversKnownPosesFromExactProjections) {
  const Eigen::Matrix3d K = test_K();
  for (const PoseCase& c : pose_cases()) {
    const Eigen::Matrix3d R = facing_rotation(c.tilt_deg, c.axis_deg, c.roll_deg);
    const std::optional<AdaptorPose> pose = solve_adaptor_pnp(project_features(K, R, c.t), K);
    ASSERT_TRUE(pose) << "tilt " << c.tilt_deg;
    EXPECT_LT((pose->p_CA_m - c.t).norm(), 1e-9) << "tilt " << c.tilt_deg << " roll " << c.roll_deg;
    EXPECT_LT(rotation_angle_between_rad(pose->R_CA, R), 1e-9)
        << "tilt " << c.tilt_deg << " roll " << c.roll_deg;
    EXPECT_LT(pose->rms_reprojection_px, 1e-7);
  }
}

// First-order (Gauss-Newton) covariance of the pose for isotropic pixel noise sigma_px:
// sigma^2 (J^T J)^-1 with J the 12 x 6 Jacobian of the six projections by central differences in
// (body-frame rotation increment dtheta, R exp([dtheta]x); translation dt). Returns the predicted
// RMS translation error (m) and RMS rotation angle (rad).
std::pair<double, double> first_order_rms(const Eigen::Matrix3d& K, const Eigen::Matrix3d& R,
                                          const Eigen::Vector3d& t, double sigma_px) {
  Eigen::Matrix<double, 12, 6> J;
  const double h = 1e-6;
  for (int k = 0; k < 6; ++k) {
    Eigen::Matrix<double, 6, 1> d = Eigen::Matrix<double, 6, 1>::Zero();
    d(k) = h;
    auto eval = [&](double sign) {
      const Eigen::Vector3d w = sign * d.head<3>();
      const Eigen::Matrix3d Rp = R * Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
      return project_features(K, Rp, t + sign * d.tail<3>());
    };
    const auto plus = eval(1.0), minus = eval(-1.0);
    for (int i = 0; i < ra::kPnpPointCount; ++i) {
      J(2 * i, k) = (plus[i].x - minus[i].x) / (2 * h);
      J(2 * i + 1, k) = (plus[i].y - minus[i].y) / (2 * h);
    }
  }
  const Eigen::Matrix<double, 6, 6> cov = sigma_px * sigma_px * (J.transpose() * J).inverse();
  return {std::sqrt(cov.bottomRightCorner<3, 3>().trace()),
          std::sqrt(cov.topLeftCorner<3, 3>().trace())};
}

TEST(AdaptorPnp, HalfPixelNoiseMonteCarloMatchesTheFirstOrderCovariance) {
  const Eigen::Matrix3d K = test_K();
  std::mt19937_64 gen(20);
  std::normal_distribution<double> noise(0.0, 0.5);
  // The bound: the Monte Carlo RMS errors (400 trials) within 15 % of sigma^2 (J^T J)^-1's (the
  // optimum's first-order spread: 4 % sampling error per RMS, 3 sigma ~ 12 %), i.e. SQPNP + LM
  // reach the least-squares optimum and no local minimum, plus an absolute worst case.
  const std::vector<PoseCase> cases = {{0.0, 0.0, 15.0, {0.02, -0.01, 0.6}},
                                       {20.0, 45.0, 80.0, {-0.05, 0.03, 0.8}},
                                       {40.0, 120.0, 200.0, {0.04, 0.05, 1.0}}};
  for (const PoseCase& c : cases) {
    const Eigen::Matrix3d R = facing_rotation(c.tilt_deg, c.axis_deg, c.roll_deg);
    const auto exact = project_features(K, R, c.t);
    const auto [pos_pred, rot_pred] = first_order_rms(K, R, c.t, 0.5);
    const int n = 400;
    double pos2 = 0.0, rot2 = 0.0, pos_max = 0.0, rot_max = 0.0;
    for (int trial = 0; trial < n; ++trial) {
      auto noisy = exact;
      for (cv::Point2d& q : noisy) q += cv::Point2d(noise(gen), noise(gen));
      const std::optional<AdaptorPose> pose = solve_adaptor_pnp(noisy, K);
      ASSERT_TRUE(pose) << "trial " << trial;
      const double pe = (pose->p_CA_m - c.t).norm();
      const double re = rotation_angle_between_rad(pose->R_CA, R);
      pos2 += pe * pe, rot2 += re * re;
      pos_max = std::max(pos_max, pe), rot_max = std::max(rot_max, re);
      EXPECT_LT(pose->rms_reprojection_px, 1.5);  // the optimum: about 0.5 px (12 residuals, 6 dof)
    }
    const double pos_rms = std::sqrt(pos2 / n), rot_rms = std::sqrt(rot2 / n);
    std::printf(
        "tilt %2.0f deg range %.2f m, 0.5 px noise: position RMS %.2f mm (first order "
        "%.2f) max %.2f mm; rotation RMS %.3f deg (first order %.3f) max %.3f deg\n",
        c.tilt_deg, c.t.norm(), 1e3 * pos_rms, 1e3 * pos_pred, 1e3 * pos_max, rot_rms * 180 / M_PI,
        rot_pred * 180 / M_PI, rot_max * 180 / M_PI);
    EXPECT_NEAR(pos_rms / pos_pred, 1.0, 0.15) << "tilt " << c.tilt_deg;
    EXPECT_NEAR(rot_rms / rot_pred, 1.0, 0.15) << "tilt " << c.tilt_deg;
    EXPECT_LT(pos_max, 0.05 * c.t.norm()) << "tilt " << c.tilt_deg;  // 5 % of the range
    EXPECT_LT(rot_max, 6.0 * M_PI / 180) << "tilt " << c.tilt_deg;   // 6 deg
  }
}

TEST(AdaptorPnp, RollIsAmbiguousModulo120DegreesAndThePriorPicksTheTruth) {
  const Eigen::Matrix3d K = test_K();
  const Eigen::Matrix3d R = facing_rotation(25.0, 30.0, 50.0);
  const Eigen::Vector3d t(0.03, -0.02, 0.9);
  const auto exact = project_features(K, R, t);
  // A detection whose lug k is model lug (2 - k) mod 3, as if the detector's lug 0 were model
  // lug 2: the true assignment is lug_shift 2.
  AdaptorDetection det;
  for (int k = 0; k < 3; ++k) {
    const int j = ((2 - k) % 3 + 3) % 3;
    det.lug_centres_px[k] = exact[j];
    det.face_edge_px[k] = exact[3 + j];
  }
  const std::vector<AdaptorPose> candidates = adaptor_pose_candidates(det, K);
  ASSERT_EQ(candidates.size(), 3u);
  for (const AdaptorPose& c : candidates) {
    EXPECT_LT(c.rms_reprojection_px, 1e-7);  // all three explain the image exactly
    EXPECT_LT((c.p_CA_m - t).norm(), 1e-9);  // same position
    // ... and differ from the truth by a roll of (shift - 2) * 120 deg about z_A.
    const Eigen::Matrix3d expected =
        R * Eigen::AngleAxisd((c.lug_shift - 2) * 2.0 * M_PI / 3.0, Eigen::Vector3d::UnitZ())
                .toRotationMatrix()
                .transpose();
    EXPECT_LT(rotation_angle_between_rad(c.R_CA, expected), 1e-9) << "shift " << c.lug_shift;
  }
  const Eigen::Matrix3d prior =
      R * Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, 0.3, 1.0).normalized())
              .toRotationMatrix();  // 17 deg off
  const std::optional<AdaptorPose> picked = adaptor_pose_from_detection(det, K, prior);
  ASSERT_TRUE(picked);
  EXPECT_EQ(picked->lug_shift, 2);
  EXPECT_LT(rotation_angle_between_rad(picked->R_CA, R), 1e-9);
  const std::optional<AdaptorPose> no_prior = adaptor_pose_from_detection(det, K);
  ASSERT_TRUE(no_prior);
  EXPECT_EQ(no_prior->lug_shift, 0);
}

TEST(AdaptorPnp, RejectsInconsistentPointsAndBadInput) {
  const Eigen::Matrix3d K = test_K();
  const Eigen::Matrix3d R = facing_rotation(0.0, 0.0, 0.0);
  auto pts = project_features(K, R, Eigen::Vector3d(0.0, 0.0, 0.8));
  std::swap(pts[0], pts[4]);  // a wrong correspondence: no pose reprojects within 3 px
  EXPECT_FALSE(solve_adaptor_pnp(pts, K));
  pts[1].x = std::nan("");
  EXPECT_THROW(solve_adaptor_pnp(pts, K), std::invalid_argument);
  Eigen::Matrix3d bad = K;
  bad(0, 0) = -1.0;
  EXPECT_THROW(solve_adaptor_pnp(project_features(K, R, Eigen::Vector3d(0, 0, 1)), bad),
               std::invalid_argument);
  AdaptorPnpParams p;
  p.max_rms_reprojection_px = 0.0;
  EXPECT_THROW(solve_adaptor_pnp(project_features(K, R, Eigen::Vector3d(0, 0, 1)), K,
                                 Eigen::Matrix<double, 5, 1>::Zero(), p),
               std::invalid_argument);
  EXPECT_THROW(adaptor_image_points(AdaptorDetection{}, 3), std::invalid_argument);
}

}  // namespace adaptor_pnp_test
}  // namespace vtr
