// The MS24484-5-class adaptor mesh (models/assets/ms24484_adaptor.gltf) against the nominal
// geometry of interfaces/refuelling_adaptor.h, and the refuelling_adaptor model's placement.
#include "models/refuelling_adaptor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "engine/mesh.h"
#include "engine/rotation.h"
#include "engine/scenario_loader.h"
#include "engine/shipped_scenarios.h"
#include "engine/spawn.h"
#include "engine/world.h"
#include "interfaces/refuelling_adaptor.h"
#include "models/b737_refuel_panel.h"
#include "sensors/camera_params.h"
#include "sensors/sensor_mount.h"
#include "tests/test_support.h"

namespace vtr {
namespace models_refuelling_adaptor_test {

namespace ra = refuelling_adaptor;

constexpr double kTol = 1e-6;  // float32 positions of centimetre-sized figures

TriangleMesh adaptor_mesh() {
  return load_mesh_file("shipped:models/assets/ms24484_adaptor.gltf", Eigen::Vector3d::Ones(),
                        "test");
}

double radius(const Eigen::Vector3f& p) {
  return std::hypot(p.x(), p.y());
}

TEST(RefuellingAdaptorMesh, ExtentIsTheFlangeRadiusAndFaceToFlangeBottom) {
  const TriangleMesh m = adaptor_mesh();
  double r_max = 0;
  for (const auto& p : m.positions_m) r_max = std::max(r_max, radius(p));
  EXPECT_NEAR(r_max, ra::kFlangeRadius_m, kTol);
  EXPECT_NEAR(m.bounds_max().z(), ra::kFaceZ_m, kTol);
  EXPECT_NEAR(m.bounds_min().z(), ra::kFlangeBottomZ_m, kTol);
  // A flange vertex lies on +x (angle 0 is one of the 96 segment angles).
  EXPECT_NEAR(m.bounds_max().x(), ra::kFlangeRadius_m, kTol);
  EXPECT_LT(m.triangles.size(), 20000u);
}

TEST(RefuellingAdaptorMesh, LugsAreThreeThirtyDegreeBlocksAt120DegreeSteps) {
  const TriangleMesh m = adaptor_mesh();
  int in_sector[3] = {0, 0, 0};
  double r_max = 0, z_hi = -1, z_lo = 1;
  for (const auto& p : m.positions_m) {
    // Beyond the body radius and above the flange: only lug material.
    if (radius(p) <= ra::kFaceOuterRadius_m + kTol || p.z() < ra::kFlangeTopZ_m + kTol) continue;
    const double a = std::atan2(p.y(), p.x());
    int hit = -1;
    for (int i = 0; i < ra::kLugCount; ++i) {
      const double d = std::remainder(a - ra::lug_angle_rad(i), 2 * ra::kPi);
      if (std::abs(d) <= 0.5 * ra::kLugWidth_rad + 1e-6) hit = i;
    }
    ASSERT_GE(hit, 0) << "vertex at " << a * 180 / ra::kPi << " deg outside every lug sector";
    ++in_sector[hit];
    r_max = std::max(r_max, radius(p));
    z_hi = std::max(z_hi, double(p.z()));
    z_lo = std::min(z_lo, double(p.z()));
  }
  for (int n : in_sector) EXPECT_GT(n, 0);
  EXPECT_EQ(in_sector[0], in_sector[1]);
  EXPECT_EQ(in_sector[1], in_sector[2]);
  EXPECT_NEAR(r_max, ra::kLugOuterRadius_m, kTol);
  EXPECT_NEAR(z_hi, ra::kLugTopZ_m, kTol);
  EXPECT_NEAR(z_lo, ra::kLugBottomZ_m, kTol);
  // The lug edges: the extreme angles of the sector about lug 0 are +-15 deg.
  double a_max = 0;
  for (const auto& p : m.positions_m) {
    if (radius(p) > ra::kFaceOuterRadius_m + kTol && p.z() > ra::kFlangeTopZ_m + kTol && p.x() > 0)
      a_max = std::max(a_max, double(std::abs(std::atan2(p.y(), p.x()))));
  }
  EXPECT_NEAR(a_max, 0.5 * ra::kLugWidth_rad, 1e-6);
}

TEST(RefuellingAdaptorMesh, FaceRingLiesInZZeroBetweenBoreAndOuterRadius) {
  const TriangleMesh m = adaptor_mesh();
  double r_lo = 1, r_hi = 0;
  for (const auto& p : m.positions_m) {
    if (std::abs(p.z() - ra::kFaceZ_m) > kTol) continue;
    r_lo = std::min(r_lo, radius(p));
    r_hi = std::max(r_hi, radius(p));
  }
  EXPECT_NEAR(r_lo, ra::kBoreRadius_m, kTol);
  EXPECT_NEAR(r_hi, ra::kFaceOuterRadius_m, kTol);
}

TEST(RefuellingAdaptorMesh, ThreeColouredPartsWithThePoppetRecessed) {
  const TriangleMesh m = adaptor_mesh();
  ASSERT_EQ(m.parts.size(), 3u);  // aluminium, poppet, flange (kept by the 1x1 white texture)
  const MeshPart& poppet = m.parts[1];
  EXPECT_NEAR(m.materials[poppet.material].base_color_factor.x(), 0.22f, 1e-6);
  EXPECT_NEAR(m.materials[m.parts[0].material].base_color_factor.x(), 0.91f, 1e-6);
  EXPECT_NEAR(m.materials[m.parts[2].material].base_color_factor.x(), 0.45f, 1e-6);
  double r_hi = 0;
  for (std::size_t t = poppet.first_triangle; t < poppet.first_triangle + poppet.triangle_count;
       ++t) {
    for (auto i : m.triangles[t]) {
      EXPECT_NEAR(m.positions_m[i].z(), ra::kPoppetZ_m, kTol);
      r_hi = std::max(r_hi, radius(m.positions_m[i]));
    }
  }
  EXPECT_NEAR(r_hi, ra::kPoppetRadius_m, kTol);
  // The flange part spans the flange only: its top around the body, its rim and its bottom.
  const MeshPart& flange = m.parts[2];
  for (std::size_t t = flange.first_triangle; t < flange.first_triangle + flange.triangle_count;
       ++t) {
    for (auto i : m.triangles[t]) {
      const Eigen::Vector3f& p = m.positions_m[i];
      EXPECT_LE(p.z(), ra::kFlangeTopZ_m + kTol);
      EXPECT_GE(p.z(), ra::kFlangeBottomZ_m - kTol);
      if (p.z() > ra::kFlangeBottomZ_m + kTol) {
        EXPECT_GE(radius(p), ra::kBodyRadius_m - kTol);
      }
    }
  }
}

TEST(RefuellingAdaptorMesh, CommittedAssetsMatchTheirScript) {
  if (std::system("python3 --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no python3";
  std::string out;
  const int rc = test::run_shell(
      "cd '" VTR_SOURCE_DIR "' && python3 scripts/make_b737_refuel_scene_gltf.py --check", &out);
  EXPECT_EQ(rc, 0) << out;
}

const char* const kPanelAndAdaptor = R"(
name: seat
entities:
  - name: aircraft
    model: b737_refuel_panel
    pose: {xyz_m: [1, 2, 2.85], rpy_deg: [0, 0, 30]}
  - name: adaptor
    model: refuelling_adaptor
    pose: {rpy_deg: [0, 0, 20]}
    params: {panel_entity: aircraft}
)";

TEST(RefuellingAdaptor, PanelEntitySeatsFrameAInTheRecessAndPoseTurnsIt) {
  const test::SpawnedScenario s = test::spawn_text(kPanelAndAdaptor);
  const auto body = s.world->find_body("adaptor/body");
  ASSERT_TRUE(body.has_value());
  const Eigen::Isometry3d X_WA = refuelling_adaptor_X_WA(s.world->state(*body).pose());
  const Eigen::Isometry3d expected = pose_from_xyz_rpy_deg({1, 2, 2.85}, {0, 0, 30}) *
                                     b737_adaptor_seat_in_panel("right") *
                                     pose_from_xyz_rpy_deg({0, 0, 0}, {0, 0, 20});
  EXPECT_LT((X_WA.translation() - expected.translation()).norm(), 1e-9);
  EXPECT_LT((X_WA.linear() - expected.linear()).norm(), 1e-9);
  const EntitySpec& e = *s.scenario.find_entity("adaptor");
  EXPECT_LT((refuelling_adaptor_initial_X_WA(e, s.scenario).matrix() - expected.matrix()).norm(),
            1e-12);
  // Hand value: the face centre 0.014 m up the skin normal from the opening centre, rotated by
  // the aircraft's 30 deg yaw about its origin (1, 2, 2.85).
  const double d = 6 * M_PI / 180, c = std::cos(M_PI / 6), sn = std::sin(M_PI / 6);
  const double y_F = -6.5 + 0.014 * std::sin(d);
  EXPECT_NEAR(X_WA.translation().x(), 1 - sn * y_F, 1e-9);
  EXPECT_NEAR(X_WA.translation().y(), 2 + c * y_F, 1e-9);
  EXPECT_NEAR(X_WA.translation().z(), 2.85 - 0.7719267060387796 + 0.014 * std::cos(d), 1e-9);
  // The face looks down, tilted 6 deg outboard (the aircraft's -y, world (sin 30, -cos 30)).
  const Eigen::Vector3d z = X_WA.linear().col(2);
  EXPECT_NEAR(z.z(), -std::cos(d), 1e-12);
  EXPECT_NEAR(z.x(), std::sin(d) * sn, 1e-12);
  EXPECT_NEAR(z.y(), -std::sin(d) * c, 1e-12);
}

TEST(RefuellingAdaptor, WithoutAPanelThePoseIsFrameA) {
  const test::SpawnedScenario s = test::spawn_text(R"(
name: free
entities:
  - name: adaptor
    model: refuelling_adaptor
    pose: {xyz_m: [0.5, -0.25, 2], rpy_deg: [180, 0, 0]}
)");
  const Eigen::Isometry3d X_WA =
      refuelling_adaptor_X_WA(s.world->state(*s.world->find_body("adaptor/body")).pose());
  EXPECT_LT((X_WA.translation() - Eigen::Vector3d(0.5, -0.25, 2)).norm(), 1e-12);
  EXPECT_LT((X_WA.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  EXPECT_EQ(s.world->body_count(), 1u);
}

TEST(RefuellingAdaptor, BadPanelEntityNamesTheKey) {
  const std::string unknown = test::load_error(R"(
name: bad
entities:
  - name: adaptor
    model: refuelling_adaptor
    params: {panel_entity: wing}
)");
  EXPECT_NE(unknown.find("panel_entity"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("unknown entity 'wing'"), std::string::npos) << unknown;
  const std::string wrong_model = test::load_error(R"(
name: bad
entities:
  - name: box
    shape: {box: {size_m: [1, 1, 1]}}
  - name: adaptor
    model: refuelling_adaptor
    params: {panel_entity: box}
)");
  EXPECT_NE(wrong_model.find("panel_entity"), std::string::npos) << wrong_model;
  EXPECT_NE(wrong_model.find("b737_refuel_panel"), std::string::npos) << wrong_model;
  const std::string material = test::load_error(R"(
name: bad
entities:
  - name: adaptor
    model: refuelling_adaptor
    params: {material: chrome}
)");
  EXPECT_NE(material.find("material"), std::string::npos) << material;
}

TEST(RefuellingAdaptor, ShippedSceneHasTheCameraOneMetreBelowTheFaceLookingUpItsNormal) {
  const ShippedScenario* shipped = find_shipped_scenario("ground_refuel_scene");
  ASSERT_NE(shipped, nullptr);
  const Scenario s = load_shipped_scenario(*shipped, {}, test::extensions());
  World world(s.physics);
  spawn_entities(s, test::extensions(), world);
  const Eigen::Isometry3d X_WA =
      refuelling_adaptor_X_WA(world.state(*world.find_body("adaptor/body")).pose());
  ASSERT_EQ(s.sensors.size(), 1u);
  const CameraParams& cam = s.sensors[0].params.get<CameraParams>();
  SensorMount mount;
  mount.p_BM_m = cam.mount_xyz_m;
  mount.R_BM = Eigen::Quaterniond(
      pose_from_xyz_rpy_deg(Eigen::Vector3d::Zero(), cam.mount_rpy_deg).linear());
  const Eigen::Isometry3d X_WO =
      optical_pose_in_world(world.state(*world.find_body(cam.mount_entity)).pose(), mount);
  // The optical centre 1 m out along the face normal (the mast's figures have 4 decimals).
  EXPECT_LT((X_WO.translation() - X_WA * Eigen::Vector3d(0, 0, 1)).norm(), 1e-4);
  // The boresight is the face normal reversed, to 0.01 deg.
  EXPECT_GT(X_WO.linear().col(2).dot(-X_WA.linear().col(2)), std::cos(1e-2 * M_PI / 180));
  EXPECT_EQ(cam.width, 640);
  EXPECT_EQ(cam.height, 480);
}

}  // namespace models_refuelling_adaptor_test
}  // namespace vtr
