// Sensor mounting: optical frame conventions (REP-103) and pose composition.
#include <gtest/gtest.h>

#include <cmath>

#include "sensors/sensor_mount.h"

namespace vtr {
namespace sensor_mount_test {

TEST(SensorMount, OpticalAxesInTheMountFrame) {
  const Eigen::Matrix3d R = optical_to_mount_rotation();
  EXPECT_TRUE((R * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX()));   // looks forward
  EXPECT_TRUE((R * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitY()));  // right
  EXPECT_TRUE((R * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitZ()));  // down
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
}

TEST(SensorMount, ComposedPoseMatchesHandComputedGeometry) {
  // Body at (10, 0, 1) yawed +90 deg (facing world +y); sensor 0.5 m ahead, pitched 30 deg down.
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(10, 0, 1);
  X_WB.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  SensorMount mount;
  mount.p_BM_m = Eigen::Vector3d(0.5, 0, 0);
  mount.R_BM = Eigen::Quaterniond(
      Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitY()));  // +pitch = nose down
  const Eigen::Isometry3d X_WO = optical_pose_in_world(X_WB, mount);
  EXPECT_TRUE(X_WO.translation().isApprox(Eigen::Vector3d(10, 0.5, 1)));
  const Eigen::Vector3d boresight = X_WO.linear() * Eigen::Vector3d::UnitZ();
  EXPECT_TRUE(boresight.isApprox(Eigen::Vector3d(0, std::cos(M_PI / 6), -std::sin(M_PI / 6))));
  // Image "right" stays horizontal: world +x for a sensor facing +y (its left is world -x).
  EXPECT_TRUE((X_WO.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d(1, 0, 0)));
}

}  // namespace sensor_mount_test
}  // namespace vtr

namespace vtr {
namespace sensor_mount_test {

TEST(SensorMount, WPositiveKeepsTheRotationWithANonNegativeW) {
  const Eigen::Quaterniond q(-0.5, 0.5, -0.5, 0.5);
  const Eigen::Quaterniond p = w_positive(q);
  EXPECT_DOUBLE_EQ(p.w(), 0.5);
  EXPECT_DOUBLE_EQ(p.x(), -0.5);
  EXPECT_TRUE(p.toRotationMatrix().isApprox(q.toRotationMatrix(), 1e-15));
  EXPECT_DOUBLE_EQ(w_positive(Eigen::Quaterniond(2, 0, 0, 0)).w(), 1.0);  // normalised
}

// The orbit mount by hand: at polar 90, azimuth 0, distance 2 the mount sits at (2, 0, 0) of the
// body, looks back along -x with its up on +z; polar 0 puts it on +z looking down, its up along
// -x (towards the pole side of the azimuth); every orbit looks at the origin from distance_m.
TEST(SensorMount, OrbitLooksAtTheBodyOriginFromItsDistance) {
  MountOrbit o;
  o.distance_m = 2.0;
  o.polar_deg = 90.0;
  SensorMount m = orbit_mount(o);
  EXPECT_TRUE(m.p_BM_m.isApprox(Eigen::Vector3d(2, 0, 0), 1e-15));
  Eigen::Matrix3d R = m.R_BM.toRotationMatrix();
  EXPECT_TRUE(R.col(0).isApprox(Eigen::Vector3d(-1, 0, 0), 1e-15));
  EXPECT_TRUE(R.col(2).isApprox(Eigen::Vector3d(0, 0, 1), 1e-15));
  o.polar_deg = 0.0;
  m = orbit_mount(o);
  R = m.R_BM.toRotationMatrix();
  EXPECT_TRUE(m.p_BM_m.isApprox(Eigen::Vector3d(0, 0, 2), 1e-15));
  EXPECT_TRUE(R.col(0).isApprox(Eigen::Vector3d(0, 0, -1), 1e-15));
  EXPECT_TRUE(R.col(2).isApprox(Eigen::Vector3d(-1, 0, 0), 1e-15));
  for (const double polar : {15.0, 30.0, 45.0, 120.0}) {
    for (const double azimuth : {-60.0, 0.0, 100.0}) {
      o.distance_m = 0.7, o.polar_deg = polar, o.azimuth_deg = azimuth, o.roll_deg = 25.0;
      m = orbit_mount(o);
      R = m.R_BM.toRotationMatrix();
      EXPECT_NEAR(m.p_BM_m.norm(), 0.7, 1e-12);
      EXPECT_NEAR(std::acos(m.p_BM_m.z() / 0.7) * 180.0 / 3.14159265358979323846, polar, 1e-9);
      EXPECT_TRUE((-R.col(0) * 0.7).isApprox(m.p_BM_m, 1e-12));  // the boresight hits the origin
      EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    }
  }
}

}  // namespace sensor_mount_test
}  // namespace vtr
