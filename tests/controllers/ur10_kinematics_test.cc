// controllers/ur10_kinematics.h: forward kinematics at joint vectors whose flange pose follows by
// hand from the UR10 DH table, the DH step against Eigen's own Rz Tz Tx Rx product, and the
// geometric Jacobians against central differences of the forward kinematics.
#include "controllers/ur10_kinematics.h"

#include <gtest/gtest.h>

#include <random>

namespace vtr {
namespace ur10_kinematics_test {

constexpr double kDeg = kPi / 180.0;

Ur10Joints joints_deg(double a, double b, double c, double d, double e, double f) {
  Ur10Joints q;
  q << a, b, c, d, e, f;
  return q * kDeg;
}

void expect_pose(const Eigen::Isometry3d& X, const Eigen::Vector3d& p, const Eigen::Vector3d& x,
                 const Eigen::Vector3d& y, const Eigen::Vector3d& z) {
  EXPECT_LT((X.translation() - p).norm(), 1e-12) << X.translation().transpose();
  EXPECT_LT((X.linear().col(0) - x).norm(), 1e-12) << X.linear();
  EXPECT_LT((X.linear().col(1) - y).norm(), 1e-12) << X.linear();
  EXPECT_LT((X.linear().col(2) - z).norm(), 1e-12) << X.linear();
}

TEST(Ur10Kinematics, PublishedDhTableAndLimits) {
  EXPECT_DOUBLE_EQ(ur10::kD_m[0], 0.1273);
  EXPECT_DOUBLE_EQ(ur10::kA_m[1], -0.612);
  EXPECT_DOUBLE_EQ(ur10::kA_m[2], -0.5723);
  EXPECT_DOUBLE_EQ(ur10::kD_m[3], 0.163941);
  EXPECT_DOUBLE_EQ(ur10::kD_m[4], 0.1157);
  EXPECT_DOUBLE_EQ(ur10::kD_m[5], 0.0922);
  EXPECT_NEAR(ur10::kJointLimit_rad, 360.0 * kDeg, 1e-15);
  EXPECT_NEAR(ur10::kMaxJointSpeed_radps[1], 120.0 * kDeg, 1e-15);
  EXPECT_NEAR(ur10::kMaxJointSpeed_radps[2], 180.0 * kDeg, 1e-15);
}

TEST(Ur10Kinematics, AllZerosStretchesTheArmAlongMinusX) {
  // p = (a2 + a3, -(d4 + d6), d1 - d5); x_F = x_B, y_F = z_B, z_F = -y_B (worked by hand through
  // Rx(pi/2), two Tx, Tz(d4) Rx(pi/2), Tz(d5) Rx(-pi/2), Tz(d6)).
  expect_pose(ur10_forward_kinematics(Ur10Joints::Zero()), {-1.1843, -0.256141, 0.0116},
              Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY());
}

TEST(Ur10Kinematics, UprightPoseReachesTheFullHeight) {
  // q = (0, -90, 0, -90, 0, 0) deg: upper arm and forearm stand on z_B; the flange is at height
  // d1 - a2 - a3 + d5 = 1.4273 m, offset -(d4 + d6) in y; x_F = -x_B, y_F = -z_B, z_F = -y_B.
  expect_pose(ur10_forward_kinematics(joints_deg(0, -90, 0, -90, 0, 0)), {0.0, -0.256141, 1.4273},
              -Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY());
}

TEST(Ur10Kinematics, BaseJointTurnsTheWholeArmAboutZ) {
  // Joint 1 at +90 deg turns the all-zeros pose about z_B: (x, y) -> (-y, x).
  expect_pose(ur10_forward_kinematics(joints_deg(90, 0, 0, 0, 0, 0)), {0.256141, -1.1843, 0.0116},
              Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX());
  // Joint 6 turns the flange about its own z only.
  const Eigen::Isometry3d X = ur10_forward_kinematics(joints_deg(0, 0, 0, 0, 0, 90));
  expect_pose(X, {-1.1843, -0.256141, 0.0116}, Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitX(),
              -Eigen::Vector3d::UnitY());
}

TEST(Ur10Kinematics, DhStepIsRzTzTxRx) {
  for (int i = 1; i <= 6; ++i) {
    const auto k = static_cast<std::size_t>(i - 1);
    const double theta = 0.3 * i - 1.1;
    const Eigen::Isometry3d expected =
        Eigen::Isometry3d(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ())) *
        Eigen::Translation3d(0, 0, ur10::kD_m[k]) * Eigen::Translation3d(ur10::kA_m[k], 0, 0) *
        Eigen::AngleAxisd(ur10::kAlpha_rad[k], Eigen::Vector3d::UnitX());
    EXPECT_LT((ur10_dh_transform(i, theta).matrix() - expected.matrix()).norm(), 1e-15) << i;
  }
  const auto frames = ur10_link_frames(joints_deg(10, -20, 30, -40, 50, -60));
  EXPECT_EQ((frames[0].matrix() - Eigen::Matrix4d::Identity()).norm(), 0.0);
  EXPECT_LT(
      (frames[6].matrix() - ur10_forward_kinematics(joints_deg(10, -20, 30, -40, 50, -60)).matrix())
          .norm(),
      1e-15);
}

// Central-difference Jacobian of a point fixed in frame `link` (p_L in that frame): linear rows
// from the point's positions, angular rows from log(R(q + h e_j) R(q - h e_j)^T) / 2h.
Ur10Jacobian numeric_jacobian(const Ur10Joints& q, int link, const Eigen::Vector3d& p_L) {
  const double h = 1e-6;
  Ur10Jacobian J;
  for (int j = 0; j < 6; ++j) {
    Ur10Joints qp = q, qm = q;
    qp(j) += h;
    qm(j) -= h;
    const Eigen::Isometry3d Xp = ur10_link_frames(qp)[static_cast<std::size_t>(link)];
    const Eigen::Isometry3d Xm = ur10_link_frames(qm)[static_cast<std::size_t>(link)];
    J.block<3, 1>(0, j) = (Xp * p_L - Xm * p_L) / (2 * h);
    J.block<3, 1>(3, j) = rotation_vector_rad(Xp.linear() * Xm.linear().transpose()) / (2 * h);
  }
  return J;
}

TEST(Ur10Kinematics, JacobianMatchesFiniteDifferencesOfTheForwardKinematics) {
  std::mt19937_64 rng(10);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int n = 0; n < 50; ++n) {
    Ur10Joints q;
    for (int j = 0; j < 6; ++j) q(j) = angle(rng);
    EXPECT_LT(
        (ur10_jacobian(q) - numeric_jacobian(q, 6, Eigen::Vector3d::Zero())).cwiseAbs().maxCoeff(),
        1e-6);
    // A tool point (the nozzle tip 0.25 m out) and a point on the forearm (frame 3).
    const Eigen::Vector3d tip(0.01, -0.02, 0.25), forearm(0.2, 0.05, -0.03);
    EXPECT_LT((ur10_point_jacobian(q, 6, tip) - numeric_jacobian(q, 6, tip)).cwiseAbs().maxCoeff(),
              1e-6);
    const Ur10Jacobian J3 = ur10_point_jacobian(q, 3, forearm);
    EXPECT_LT((J3 - numeric_jacobian(q, 3, forearm)).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_EQ(J3.rightCols<3>().cwiseAbs().maxCoeff(), 0.0);  // wrists do not move the forearm
  }
}

TEST(Ur10Kinematics, JacobianAtZerosByHand) {
  // All zeros: joint 1 turns about z_B through the origin; the flange at p = (-1.1843, -0.256141,
  // 0.0116) moves with z x p = (0.256141, -1.1843, 0) per rad/s; w = z_B.
  const Ur10Jacobian J = ur10_jacobian(Ur10Joints::Zero());
  EXPECT_LT((J.col(0) - (Eigen::Matrix<double, 6, 1>() << 0.256141, -1.1843, 0, 0, 0, 1).finished())
                .norm(),
            1e-12);
  // Joint 6 turns about z_F = -y_B through the flange itself: no linear velocity.
  EXPECT_LT((J.col(5) - (Eigen::Matrix<double, 6, 1>() << 0, 0, 0, 0, -1, 0).finished()).norm(),
            1e-12);
}

TEST(Ur10Kinematics, RotationVectorOfKnownRotations) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
  EXPECT_LT(
      (rotation_vector_rad(Eigen::AngleAxisd(0.7, axis).toRotationMatrix()) - 0.7 * axis).norm(),
      1e-14);
  EXPECT_EQ(rotation_vector_rad(Eigen::Matrix3d::Identity()).norm(), 0.0);
  // A half turn about z: angle pi.
  EXPECT_NEAR(rotation_vector_rad(Eigen::Vector3d(-1, -1, 1).asDiagonal().toDenseMatrix()).norm(),
              kPi, 1e-12);
}

}  // namespace ur10_kinematics_test
}  // namespace vtr
