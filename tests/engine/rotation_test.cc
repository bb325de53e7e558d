// Roll-pitch-yaw conversions against rotation matrices written out by hand (REP-103:
// R = Rz(yaw) Ry(pitch) Rx(roll)).
#include "engine/rotation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vtr {
namespace rotation_test {

Eigen::Matrix3d rx(double a) {
  Eigen::Matrix3d m;
  m << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return m;
}
Eigen::Matrix3d ry(double a) {
  Eigen::Matrix3d m;
  m << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return m;
}
Eigen::Matrix3d rz(double a) {
  Eigen::Matrix3d m;
  m << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return m;
}

static_assert(deg_to_rad(180.0) > 3.14159265358979 && deg_to_rad(180.0) < 3.14159265358980);
static_assert(rad_to_deg(1.0) > 57.2957795130823 && rad_to_deg(1.0) < 57.2957795130824);

TEST(Rotation, DegreeRadianConversions) {
  EXPECT_DOUBLE_EQ(deg_to_rad(180.0), M_PI);
  EXPECT_DOUBLE_EQ(deg_to_rad(-90.0), -M_PI / 2);
  EXPECT_DOUBLE_EQ(rad_to_deg(M_PI), 180.0);
  EXPECT_EQ(deg_to_rad(0.0), 0.0);
  for (double deg = -720.0; deg <= 720.0; deg += 12.5) {
    EXPECT_NEAR(rad_to_deg(deg_to_rad(deg)), deg, 1e-12 * std::max(1.0, std::abs(deg)));
  }
}

TEST(Rotation, SingleAxisRotationsTurnTheRightWay) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
  // Yaw +90: x -> y. Pitch +90: x -> -z (nose down). Roll +90: y -> z.
  EXPECT_LT((quaternion_from_rpy_deg({0, 0, 90}) * x - Eigen::Vector3d(0, 1, 0)).norm(), 1e-15);
  EXPECT_LT((quaternion_from_rpy_deg({0, 90, 0}) * x - Eigen::Vector3d(0, 0, -1)).norm(), 1e-15);
  EXPECT_LT((quaternion_from_rpy_deg({90, 0, 0}) * y - Eigen::Vector3d(0, 0, 1)).norm(), 1e-15);
}

TEST(Rotation, ComposesZYXAsDocumented) {
  // A grid of angle triples, pitch kept off the +-90 deg singularity and on it.
  for (double roll = -170.0; roll <= 180.0; roll += 50.0) {
    for (double pitch = -90.0; pitch <= 90.0; pitch += 30.0) {
      for (double yaw = -175.0; yaw <= 180.0; yaw += 65.0) {
        const Eigen::Vector3d rpy_rad(roll * M_PI / 180, pitch * M_PI / 180, yaw * M_PI / 180);
        const Eigen::Matrix3d expected = rz(rpy_rad.z()) * ry(rpy_rad.y()) * rx(rpy_rad.x());
        const Eigen::Quaterniond q = quaternion_from_rpy(rpy_rad);
        EXPECT_NEAR(q.norm(), 1.0, 1e-14);
        EXPECT_LT((q.toRotationMatrix() - expected).norm(), 1e-14) << roll << " " << pitch;
        EXPECT_LT(
            (quaternion_from_rpy_deg({roll, pitch, yaw}).toRotationMatrix() - expected).norm(),
            1e-14);
      }
    }
  }
}

TEST(Rotation, ExtractedAnglesRecoverTheInput) {
  // Standard ZYX extraction from the matrix: yaw = atan2(R10, R00), pitch = -asin(R20),
  // roll = atan2(R21, R22).
  const Eigen::Vector3d rpy(0.3, -0.7, 2.4);
  const Eigen::Matrix3d r = quaternion_from_rpy(rpy).toRotationMatrix();
  EXPECT_NEAR(std::atan2(r(2, 1), r(2, 2)), rpy.x(), 1e-14);
  EXPECT_NEAR(-std::asin(r(2, 0)), rpy.y(), 1e-14);
  EXPECT_NEAR(std::atan2(r(1, 0), r(0, 0)), rpy.z(), 1e-14);
}

TEST(Rotation, PoseFromXyzRpyDegMapsBodyPointsToTheWorld) {
  const Eigen::Isometry3d X = pose_from_xyz_rpy_deg({1.0, -2.0, 3.5}, {0.0, 0.0, 90.0});
  EXPECT_LT((X.translation() - Eigen::Vector3d(1.0, -2.0, 3.5)).norm(), 1e-15);
  // Body point one metre ahead lies one metre along world +y from the origin of the pose.
  EXPECT_LT((X * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(1.0, -1.0, 3.5)).norm(), 1e-15);
  const Eigen::Vector3d rpy_deg(10.0, 20.0, -30.0);
  const Eigen::Isometry3d Y = pose_from_xyz_rpy_deg(Eigen::Vector3d::Zero(), rpy_deg);
  const Eigen::Matrix3d expected =
      rz(-30.0 * M_PI / 180) * ry(20.0 * M_PI / 180) * rx(10.0 * M_PI / 180);
  EXPECT_LT((Y.linear() - expected).norm(), 1e-14);
  EXPECT_EQ(Y.matrix().row(3), Eigen::RowVector4d(0, 0, 0, 1));
}

// A frame's (p, q_wxyz): a quarter turn about z, written out by hand, and the position.
TEST(Rotation, PoseFromPositionAndQuaternion) {
  const double h = std::sqrt(0.5);
  const Eigen::Isometry3d X = pose_from_p_q_wxyz({1.0, -2.0, 3.5}, {h, 0.0, 0.0, h});
  EXPECT_TRUE(X.translation().isApprox(Eigen::Vector3d(1.0, -2.0, 3.5), 0.0));
  EXPECT_TRUE((X * Eigen::Vector3d(1, 0, 0)).isApprox(Eigen::Vector3d(1.0, -1.0, 3.5), 1e-15));
  EXPECT_TRUE((X.linear() * Eigen::Vector3d(0, 1, 0)).isApprox(Eigen::Vector3d(-1, 0, 0), 1e-15));
  EXPECT_EQ(X.matrix().row(3), Eigen::RowVector4d(0, 0, 0, 1));
}

// rpy_deg_from_rotation inverts quaternion_from_rpy_deg inside the principal ranges, and at the
// gimbal lock (pitch +-90) gives roll 0 and the yaw that rebuilds the same rotation.
TEST(Rotation, RpyFromRotationInvertsRpyToRotation) {
  for (const Eigen::Vector3d& rpy : {Eigen::Vector3d(10, -20, 30), Eigen::Vector3d(-170, 80, -95),
                                     Eigen::Vector3d(0, 0, 180), Eigen::Vector3d(45, -89, 0)}) {
    const Eigen::Matrix3d R = quaternion_from_rpy_deg(rpy).toRotationMatrix();
    const Eigen::Vector3d back = rpy_deg_from_rotation(R);
    EXPECT_TRUE(quaternion_from_rpy_deg(back).toRotationMatrix().isApprox(R, 1e-12)) << rpy;
    if (std::abs(rpy.z()) < 180) {
      EXPECT_NEAR((back - rpy).norm(), 0.0, 1e-9) << rpy;
    }
  }
  // Pitch -90, yaw -90 with roll 90: the same rotation as roll 0, yaw -180 (x along +z).
  const Eigen::Matrix3d L =
      quaternion_from_rpy_deg(Eigen::Vector3d(90, -90, -90)).toRotationMatrix();
  const Eigen::Vector3d lock = rpy_deg_from_rotation(L);
  EXPECT_EQ(lock.x(), 0.0);
  EXPECT_EQ(lock.y(), -90.0);
  EXPECT_TRUE(quaternion_from_rpy_deg(lock).toRotationMatrix().isApprox(L, 1e-7));
}

}  // namespace rotation_test
}  // namespace vtr
