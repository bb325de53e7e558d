// interfaces/refuelling_adaptor.h: the nominal adaptor geometry is self-consistent (lugs 120 deg
// apart, lug centres midway in the lug blocks, the parts nested as described) and the PnP object
// points are the lug centres then the face-edge points, checked against hand-computed values.
#include "interfaces/refuelling_adaptor.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace vtr {
namespace refuelling_adaptor_test {

namespace ra = refuelling_adaptor;

TEST(RefuellingAdaptorGeometry, LugsAre120DegreesApartWithLug0OnPlusX) {
  EXPECT_EQ(ra::kLugCount, 3);
  EXPECT_DOUBLE_EQ(ra::lug_angle_rad(0), 0.0);
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d a = ra::lug_centre_A_m(i);
    const Eigen::Vector3d b = ra::lug_centre_A_m((i + 1) % 3);
    const double angle = std::atan2(a.x() * b.y() - a.y() * b.x(), a.x() * b.x() + a.y() * b.y());
    EXPECT_NEAR(angle, 2.0 * M_PI / 3.0, 1e-12) << "lug " << i;
  }
  EXPECT_NEAR(ra::lug_centre_A_m(0).y(), 0.0, 1e-15);
  EXPECT_GT(ra::lug_centre_A_m(0).x(), 0.0);
  // Lug 1 at 120 deg: (-r/2, r sqrt(3)/2) by hand.
  EXPECT_NEAR(ra::lug_centre_A_m(1).x(), -0.0503 / 2.0, 1e-15);
  EXPECT_NEAR(ra::lug_centre_A_m(1).y(), 0.0503 * std::sqrt(3.0) / 2.0, 1e-15);
  EXPECT_NEAR(ra::kLugWidth_rad, M_PI / 6.0, 1e-15);
}

TEST(RefuellingAdaptorGeometry, LugCentreLiesBetweenTheRingAndTheLugOuterRadius) {
  EXPECT_GT(ra::kLugCentreRadius_m, ra::kFaceOuterRadius_m);
  EXPECT_LT(ra::kLugCentreRadius_m, ra::kLugOuterRadius_m);
  // Midway to the rounding of the 0.1 mm figure: (0.0445 + 0.0560) / 2 = 0.05025.
  EXPECT_NEAR(ra::kLugCentreRadius_m, 0.5 * (ra::kLugInnerRadius_m + ra::kLugOuterRadius_m),
              0.5e-4);
  EXPECT_DOUBLE_EQ(ra::kLugCentreZ_m, 0.5 * (ra::kLugTopZ_m + ra::kLugBottomZ_m));
  EXPECT_LT(ra::kLugTopZ_m, ra::kFaceZ_m);  // set back behind the face
  EXPECT_GT(ra::kLugBottomZ_m, ra::kBodyBottomZ_m);
  EXPECT_DOUBLE_EQ(ra::kLugInnerRadius_m, ra::kBodyRadius_m);  // lugs stand on the body
}

TEST(RefuellingAdaptorGeometry, PartsNestAsDescribed) {
  EXPECT_LT(ra::kPoppetRadius_m, ra::kBoreRadius_m);
  EXPECT_LT(ra::kBoreRadius_m, ra::kFaceOuterRadius_m);
  EXPECT_LT(ra::kPoppetZ_m, ra::kFaceZ_m);
  EXPECT_GT(ra::kPoppetZ_m, ra::kBodyBottomZ_m);
  EXPECT_GT(ra::kFlangeRadius_m, ra::kLugOuterRadius_m);
  EXPECT_DOUBLE_EQ(ra::kFlangeTopZ_m, ra::kBodyBottomZ_m);
  EXPECT_NEAR(ra::kFlangeTopZ_m - ra::kFlangeBottomZ_m, ra::kFlangeThickness_m, 1e-15);
}

TEST(RefuellingAdaptorGeometry, PnpObjectPointsAreLugCentresThenFaceEdgePoints) {
  const auto pts = ra::pnp_object_points_A_m();
  ASSERT_EQ(pts.size(), 6u);
  for (int i = 0; i < 3; ++i) {
    const double a = i * 2.0 * M_PI / 3.0;
    EXPECT_NEAR(
        (pts[i] - Eigen::Vector3d(0.0503 * std::cos(a), 0.0503 * std::sin(a), -0.016)).norm(), 0.0,
        1e-15);
    EXPECT_NEAR(
        (pts[3 + i] - Eigen::Vector3d(0.0445 * std::cos(a), 0.0445 * std::sin(a), 0.0)).norm(), 0.0,
        1e-15);
  }
  // Not coplanar: the smallest singular value of the centred points is well above zero.
  Eigen::Matrix<double, 3, 6> m;
  for (int i = 0; i < 6; ++i) m.col(i) = pts[i];
  const Eigen::Matrix<double, 3, 6> c = m.colwise() - m.rowwise().mean();
  const Eigen::JacobiSVD<Eigen::Matrix<double, 3, 6>> svd(c);
  EXPECT_GT(svd.singularValues()(2), 0.01);
}

}  // namespace refuelling_adaptor_test
}  // namespace vtr
