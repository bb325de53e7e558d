// The 737-class fuselage / wing / refuelling panel meshes and the adaptor seat of
// `model: b737_refuel_panel`, against the figures its header and script state.
#include "models/b737_refuel_panel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "engine/mesh.h"
#include "interfaces/refuelling_adaptor.h"
#include "tests/test_support.h"

namespace vtr {
namespace b737_refuel_panel_test {

namespace bp = b737_refuel_panel;

const double kD = 6.0 * M_PI / 180.0;

TriangleMesh asset(const char* name) {
  return load_mesh_file(std::string("shipped:models/assets/") + name, Eigen::Vector3d::Ones(),
                        "test");
}

// Distance along the ray o + t d (t > 0) to the nearest triangle of `mesh` placed at X_WM
// (Moller-Trumbore, brute force over every triangle); nullopt when it hits none.
std::optional<double> ray_hit(const TriangleMesh& mesh, const Eigen::Isometry3d& X_WM,
                              const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  std::optional<double> best;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = X_WM * mesh.positions_m[t[0]].cast<double>();
    const Eigen::Vector3d b = X_WM * mesh.positions_m[t[1]].cast<double>();
    const Eigen::Vector3d c = X_WM * mesh.positions_m[t[2]].cast<double>();
    const Eigen::Vector3d e1 = b - a, e2 = c - a, p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-14) continue;
    const Eigen::Vector3d s = o - a;
    const double u = s.dot(p) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (v < 0 || u + v > 1) continue;
    const double dist = e2.dot(q) / det;
    if (dist > 1e-9 && (!best || dist < *best)) best = dist;
  }
  return best;
}

TEST(B737RefuelPanel, SeatIsInTheRightWingsLowerSkinFacingDownAndOutboard) {
  const Eigen::Isometry3d X_FA = b737_adaptor_seat_in_panel("right");
  // Hand values: opening centre (0, -6.5, -1.35 + 5.5 tan 6 deg), face 0.014 m up the normal.
  EXPECT_NEAR(bp::kStationLowerZ_m, -1.35 + 5.5 * std::tan(kD), 1e-15);
  EXPECT_NEAR(X_FA.translation().x(), 0.0, 1e-15);
  EXPECT_NEAR(X_FA.translation().y(), -6.5 + 0.014 * std::sin(kD), 1e-15);
  EXPECT_NEAR(X_FA.translation().z(), bp::kStationLowerZ_m + 0.014 * std::cos(kD), 1e-15);
  EXPECT_LT((X_FA.linear().col(2) - Eigen::Vector3d(0, -std::sin(kD), -std::cos(kD))).norm(),
            1e-15);
  EXPECT_LT((X_FA.linear().col(0) - Eigen::Vector3d::UnitX()).norm(), 1e-15);
  EXPECT_NEAR(X_FA.linear().determinant(), 1.0, 1e-12);
  EXPECT_LT((X_FA.linear().transpose() * X_FA.linear() - Eigen::Matrix3d::Identity()).norm(),
            1e-12);
  const Eigen::Isometry3d X_FL = b737_adaptor_seat_in_panel("left");
  EXPECT_NEAR(X_FL.translation().y(), -X_FA.translation().y(), 1e-15);
  EXPECT_NEAR(X_FL.linear()(1, 2), std::sin(kD), 1e-15);  // outboard is +y on the left wing
  EXPECT_NEAR(X_FL.linear().determinant(), 1.0, 1e-12);
}

TEST(B737RefuelPanel, RecessIsTheOpeningDeepInTheSeatFrame) {
  const TriangleMesh recess = asset("b737_refuel_recess.gltf");
  const Eigen::Isometry3d X_AF = b737_adaptor_seat_in_panel("right").inverse();
  const double skin_z = bp::kRecessDepth_m - bp::kAdaptorFaceAboveCeiling_m;  // 0.014 m
  int rim = 0, ceiling = 0;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1), hi = Eigen::Vector3d::Constant(-1);
  for (const auto& p : recess.positions_m) {
    const Eigen::Vector3d a = X_AF * p.cast<double>();
    lo = lo.cwiseMin(a);
    hi = hi.cwiseMax(a);
    rim += std::abs(a.z() - skin_z) < 1e-6;
    ceiling += std::abs(a.z() - (skin_z - bp::kRecessDepth_m)) < 1e-6;
  }
  EXPECT_EQ(rim + ceiling, static_cast<int>(recess.positions_m.size()));
  EXPECT_GT(rim, 0);
  EXPECT_GT(ceiling, 0);
  EXPECT_NEAR(hi.x(), 0.5 * bp::kOpeningLength_m, 1e-6);
  EXPECT_NEAR(lo.x(), -0.5 * bp::kOpeningLength_m, 1e-6);
  EXPECT_NEAR(hi.y(), 0.5 * bp::kOpeningWidth_m, 1e-6);
  EXPECT_NEAR(lo.y(), -0.5 * bp::kOpeningWidth_m, 1e-6);
  // The ceiling is where the adaptor's flange bottom sits.
  EXPECT_NEAR(skin_z - bp::kRecessDepth_m, refuelling_adaptor::kFlangeBottomZ_m, 1e-15);
}

TEST(B737RefuelPanel, LowerSkinIsOpenOverTheRecessAndClosedBesideIt) {
  const TriangleMesh airframe = asset("b737_lower_fuselage_wing_root.gltf");
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d X_FA = b737_adaptor_seat_in_panel("right");
  const Eigen::Vector3d z = X_FA.linear().col(2), x = X_FA.linear().col(0),
                        y = X_FA.linear().col(1);
  // Down the face normal from inside the recess: through the opening, nothing below.
  for (const Eigen::Vector3d& off : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.16, 0.13, 0),
                                     Eigen::Vector3d(-0.16, -0.13, 0)}) {
    const Eigen::Vector3d o = X_FA * Eigen::Vector3d(off.x(), off.y(), -0.05);
    EXPECT_FALSE(ray_hit(airframe, I, o, z).has_value()) << off.transpose();
  }
  // Just beside the opening (fore, aft, in- and outboard) the ray leaves through the skin,
  // 0.014 + 0.05 m below the start.
  const Eigen::Vector3d sides[] = {x * 0.19, -x * 0.19, y * 0.165, -y * 0.165};
  for (const Eigen::Vector3d& side : sides) {
    const Eigen::Vector3d o = X_FA * Eigen::Vector3d(0, 0, -0.05) + side;
    const auto hit = ray_hit(airframe, I, o, z);
    ASSERT_TRUE(hit.has_value()) << side.transpose();
    EXPECT_NEAR(*hit, 0.064, 1e-5);
  }
  // The wing's lower skin at the station (1 m aft of the opening), and the fuselage belly, straight
  // up from the floor.
  const auto skin = ray_hit(airframe, I, Eigen::Vector3d(-1.0, -6.5, -5), Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(skin.has_value());
  EXPECT_NEAR(*skin, 5 + bp::kStationLowerZ_m, 1e-5);
  const auto belly = ray_hit(airframe, I, Eigen::Vector3d(3, 0, -5), Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(belly.has_value());
  EXPECT_NEAR(*belly, 5 - bp::kFuselageRadius_m, 1e-5);
  // Local chord at the station: the lower skin ends at the trailing edge x = 0.6 - 4.1125 m.
  EXPECT_TRUE(ray_hit(airframe, I, Eigen::Vector3d(0.6 - bp::kStationChord_m + 0.01, -6.5, -5),
                      Eigen::Vector3d::UnitZ())
                  .has_value());
  EXPECT_FALSE(ray_hit(airframe, I, Eigen::Vector3d(0.6 - bp::kStationChord_m - 0.01, -6.5, -5),
                       Eigen::Vector3d::UnitZ())
                   .has_value());
  EXPECT_LT(airframe.triangles.size(), 20000u);
}

TEST(B737RefuelPanel, SpawnsThreeStaticPartsAndMirrorsForTheLeftSide) {
  const test::SpawnedScenario s = test::spawn_text(R"(
name: panel
materials:
  paint: {color_rgb: [0.85, 0.86, 0.88]}
entities:
  - name: aircraft
    model: b737_refuel_panel
    pose: {xyz_m: [0, 0, 2.85]}
    params: {side: left, airframe_material: paint}
)");
  ASSERT_EQ(s.world->body_count(), 3u);
  const auto airframe = s.world->find_body("aircraft/airframe");
  const auto recess = s.world->find_body("aircraft/recess");
  ASSERT_TRUE(airframe && recess && s.world->find_body("aircraft/door"));
  const TriangleMesh& r = *s.world->body_visual(*recess);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : r.positions_m) mean += p.cast<double>();
  mean /= static_cast<double>(r.positions_m.size());
  EXPECT_NEAR(mean.y(), 6.5, 0.05);  // the recess is on the left wing now (+y)
  // Mirrored faces keep their outward winding: the skin's lower face still looks down.
  const TriangleMesh& a = *s.world->body_visual(*airframe);
  const Eigen::Isometry3d X_WB = s.world->state(*airframe).pose();
  EXPECT_NEAR(X_WB.translation().z(), 2.85, 1e-12);
  const auto hit = ray_hit(a, X_WB, Eigen::Vector3d(-1.0, 6.5, 0.1), Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(*hit, 2.75 + bp::kStationLowerZ_m, 1e-5);
  int down = 0, up = 0;  // triangles under the probe point, by the direction they face
  for (const auto& t : a.triangles) {
    const Eigen::Vector3d p0 = a.positions_m[t[0]].cast<double>(),
                          p1 = a.positions_m[t[1]].cast<double>(),
                          p2 = a.positions_m[t[2]].cast<double>();
    const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0);
    const Eigen::Vector3d c = (p0 + p1 + p2) / 3;
    if (std::abs(c.y() - 6.0) < 1.0 && std::abs(c.z() - bp::kStationLowerZ_m) < 0.2 &&
        n.normalized().z() < -0.99)
      ++down;
    if (std::abs(c.y() - 6.0) < 1.0 && c.x() > -2.0 &&
        std::abs(c.z() - bp::kStationLowerZ_m) < 0.1 && n.normalized().z() > 0.99)
      ++up;
  }
  EXPECT_GT(down, 0);
  EXPECT_EQ(up, 0);
  EXPECT_NE(test::load_error(R"(
name: bad
entities:
  - name: aircraft
    model: b737_refuel_panel
    params: {side: starboard}
)")
                .find("side"),
            std::string::npos);
}

}  // namespace b737_refuel_panel_test
}  // namespace vtr
