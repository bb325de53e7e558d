// What a camera 1 m below the refuelling adaptor sees of it (label: render): the object-id disc
// of the flange's analytic silhouette (f r / z), the three lugs in the range image, and, with the
// adaptor seated in the b737_refuel_panel recess, the opening's edges where the model puts them.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/render/gl_range_renderer.h"
#include "engine/spawn.h"
#include "engine/world.h"
#include "engine/world_render_scene.h"
#include "interfaces/refuelling_adaptor.h"
#include "models/b737_refuel_panel.h"
#include "models/refuelling_adaptor.h"
#include "tests/test_support.h"

namespace vtr {
namespace refuelling_adaptor_render_test {

namespace ra = refuelling_adaptor;

constexpr int kSide = 480;                // square image, pixels
constexpr double kFov = 30 * M_PI / 180;  // horizontal field of view

struct View {
  PinholeCamera camera;
  IdealRangeImage image;
  std::uint32_t id(const std::string& body, const World& world) const {
    return WorldRenderScene::object_id_of_body(*world.find_body(body));
  }
  // Pixel whose centre is (du, dv) pixels from the principal point.
  std::size_t at(double du, double dv) const {
    const int c = static_cast<int>(std::floor(camera.cx + du));
    const int r = static_cast<int>(std::floor(camera.cy + dv));
    return static_cast<std::size_t>(r) * static_cast<std::size_t>(camera.width) +
           static_cast<std::size_t>(c);
  }
};

// Renders `world` from a camera 1 m out along frame A's +z, looking back at the face (optical
// x = A's x, optical z = -A's z).
View render_under(const World& world, const Scenario& s, const Eigen::Isometry3d& X_WA) {
  auto renderer = make_gl_range_renderer();
  std::vector<std::string> materials;
  for (const auto& [name, unused] : s.materials) materials.push_back(name);
  WorldRenderScene scene(world, materials, *renderer);
  View v;
  v.camera = pinhole_from_fov(kSide, kSide, kFov);
  const std::size_t cam = renderer->add_camera(v.camera);
  Eigen::Isometry3d X_WC = X_WA;
  X_WC.linear() = X_WA.linear() * Eigen::Vector3d(1, -1, -1).asDiagonal();
  X_WC.translation() = X_WA * Eigen::Vector3d(0, 0, 1.0);
  renderer->render(cam, X_WC, v.image);
  return v;
}

// Pixels (centres) of the image within r_in px of the centre that lack `id`, and beyond r_out px
// that show it.
void expect_disc(const View& v, std::uint32_t id, double r_px, double tol_px) {
  int missing = 0, extra = 0, count = 0;
  for (int r = 0; r < kSide; ++r) {
    for (int c = 0; c < kSide; ++c) {
      const double d = std::hypot(c + 0.5 - v.camera.cx, r + 0.5 - v.camera.cy);
      const bool is = v.image.object_id[static_cast<std::size_t>(r * kSide + c)] == id;
      count += is;
      missing += d < r_px - tol_px && !is;
      extra += d > r_px + tol_px && is;
    }
  }
  EXPECT_EQ(missing, 0);
  EXPECT_EQ(extra, 0);
  const double area = M_PI * r_px * r_px;
  EXPECT_NEAR(count, area, 2 * M_PI * r_px * 0.5);  // within half a pixel of the outline
}

TEST(RefuellingAdaptorRender, OneMetreBelowTheFaceTheIdDiscIsTheFlangeSilhouette) {
  const test::SpawnedScenario s = test::spawn_text(R"(
name: adaptor_alone
entities:
  - name: adaptor
    model: refuelling_adaptor
    pose: {xyz_m: [0, 0, 2], rpy_deg: [180, 0, 0]}   # face down
)");
  const Eigen::Isometry3d X_WA =
      refuelling_adaptor_X_WA(s.world->state(*s.world->find_body("adaptor/body")).pose());
  const View v = render_under(*s.world, s.scenario, X_WA);
  const double f = v.camera.fx;
  // The silhouette is the flange's near rim edge: radius 0.075 m at 1 + 0.060 m.
  const double r_px = f * ra::kFlangeRadius_m / (1.0 - ra::kFlangeTopZ_m);
  EXPECT_NEAR(r_px, 63.4, 0.1);
  expect_disc(v, v.id("adaptor/body", *s.world), r_px, 1.5);
  // Range: the poppet at the centre 1.010 m, the face ring 1.000 m.
  auto range_at = [&](double du, double dv) { return v.image.range_m[v.at(du, dv)]; };
  auto radial = [&](double du, double dv, double depth) {
    const double cu = std::floor(v.camera.cx + du) + 0.5 - v.camera.cx;
    const double cv = std::floor(v.camera.cy + dv) + 0.5 - v.camera.cy;
    return depth * std::sqrt(1 + (cu * cu + cv * cv) / (f * f));
  };
  EXPECT_NEAR(range_at(0, 0), radial(0, 0, 1 - ra::kPoppetZ_m), 1e-3);
  const double ring_px = f * 0.5 * (ra::kBoreRadius_m + ra::kFaceOuterRadius_m);
  EXPECT_NEAR(range_at(ring_px, 0), radial(ring_px, 0, 1.0), 1e-3);
  // At the lug centre radius: a lug (1.012 m) on 0, 120, 240 deg from A's +x, the flange
  // (1.060 m) half-way between. Optical x = A's x, optical y = -A's y.
  for (int k = 0; k < 6; ++k) {
    const double a = k * M_PI / 3;
    const double rho = f * ra::kLugCentreRadius_m / (1 - ra::kLugTopZ_m);
    const double du = rho * std::cos(a), dv = -rho * std::sin(a);
    const double depth = k % 2 == 0 ? 1 - ra::kLugTopZ_m : 1 - ra::kFlangeTopZ_m;
    EXPECT_NEAR(range_at(du, dv), radial(du, dv, depth), 1e-3) << "at " << k * 60 << " deg";
  }
}

TEST(RefuellingAdaptorRender, SeatedInThePanelTheOpeningFramesTheAdaptor) {
  const test::SpawnedScenario s = test::spawn_text(R"(
name: seated
materials:
  paint: {color_rgb: [0.85, 0.86, 0.88]}
  dark: {color_rgb: [0.05, 0.05, 0.05]}
entities:
  - name: aircraft
    model: b737_refuel_panel
    pose: {xyz_m: [0, 0, 2.85], rpy_deg: [0, 0, 90]}
    params: {airframe_material: paint, recess_material: dark, door_material: paint}
  - name: adaptor
    model: refuelling_adaptor
    params: {panel_entity: aircraft}
)");
  const World& w = *s.world;
  const Eigen::Isometry3d X_WA =
      refuelling_adaptor_X_WA(w.state(*w.find_body("adaptor/body")).pose());
  const View v = render_under(w, s.scenario, X_WA);
  const double f = v.camera.fx;
  expect_disc(v, v.id("adaptor/body", w), f * ra::kFlangeRadius_m / (1.0 - ra::kFlangeTopZ_m), 1.5);
  // The opening's edges lie on the skin, 0.014 m nearer than the face: the recess inside them,
  // the skin (aft, in- and outboard) or the open door (forward, hinged there) outside.
  const double skin_depth =
      1.0 - (b737_refuel_panel::kRecessDepth_m - b737_refuel_panel::kAdaptorFaceAboveCeiling_m);
  const double ex = f * 0.5 * b737_refuel_panel::kOpeningLength_m / skin_depth;
  const double ey = f * 0.5 * b737_refuel_panel::kOpeningWidth_m / skin_depth;
  // Forward, the open door's inner face starts kDoorThickness_m from the hinge line: aft of it
  // by t sin(110 deg), nearer the camera by t |cos(110 deg)|.
  const double door_angle = b737_refuel_panel::kDoorOpen_deg * M_PI / 180;
  const double t = b737_refuel_panel::kDoorThickness_m;
  const double ex_door = f *
                         (0.5 * b737_refuel_panel::kOpeningLength_m - t * std::sin(door_angle)) /
                         (skin_depth + t * std::cos(door_angle));
  const std::uint32_t recess = v.id("aircraft/recess", w), skin = v.id("aircraft/airframe", w),
                      door = v.id("aircraft/door", w);
  struct Edge {
    double du, dv;      // unit direction in the image
    double edge_px;     // expected distance of the edge
    std::uint32_t out;  // id beyond it
  };
  for (const Edge& e : {Edge{1, 0, ex_door, door}, Edge{-1, 0, ex, skin}, Edge{0, 1, ey, skin},
                        Edge{0, -1, ey, skin}}) {
    for (double off : {-20.0, 0.0, 20.0}) {  // three lines across each edge
      const double pu = e.dv != 0 ? off : 0, pv = e.du != 0 ? off : 0;
      EXPECT_EQ(
          v.image.object_id[v.at(pu + e.du * (e.edge_px - 1.5), pv + e.dv * (e.edge_px - 1.5))],
          recess)
          << e.du << "," << e.dv << " off " << off;
      EXPECT_EQ(
          v.image.object_id[v.at(pu + e.du * (e.edge_px + 1.5), pv + e.dv * (e.edge_px + 1.5))],
          e.out)
          << e.du << "," << e.dv << " off " << off;
    }
  }
  // Outside the opening and the door the lower skin is 0.986 m away.
  const double du = -(ex + 30);
  const double cu = std::floor(v.camera.cx + du) + 0.5 - v.camera.cx;
  const double cv = std::floor(v.camera.cy) + 0.5 - v.camera.cy;
  EXPECT_NEAR(v.image.range_m[v.at(du, 0)],
              skin_depth * std::sqrt(1 + (cu * cu + cv * cv) / (f * f)), 1e-3);
}

}  // namespace refuelling_adaptor_render_test
}  // namespace vtr
