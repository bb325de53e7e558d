// An entity's root body and its surface points against the analytic faces of a box.
#include "pipelines/entity_surface.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/input_error.h"
#include "tests/test_support.h"

namespace vtr {
namespace entity_surface_test {

const char* const kScene = R"(
name: surface
entities:
  - name: crate
    shape: {box: {size_m: [2, 1, 0.5]}}
    pose: {xyz_m: [10, -3, 2], rpy_deg: [0, 0, 90]}
  - name: drogue
    model: mock_drogue
    pose: {xyz_m: [0, 0, 1]}
)";

TEST(EntitySurface, RootBodiesOfShapesAndModels) {
  const test::SpawnedScenario s = test::spawn_text(kScene);
  const std::size_t crate = entity_root_body(*s.world, "crate", "test");
  EXPECT_EQ(s.world->body_name(crate), "crate");
  // A model entity without a body of its own name: its first part.
  const std::size_t drogue = entity_root_body(*s.world, "drogue", "test");
  EXPECT_EQ(s.world->body_name(drogue).rfind("drogue/", 0), 0u);
  try {
    entity_root_body(*s.world, "tanker", "my_pipeline");
    ADD_FAILURE() << "no error for a missing entity";
  } catch (const RunFailure& e) {
    EXPECT_STREQ(e.what(), "my_pipeline: entity 'tanker' has no body in the world");
  }
}

// Points on a 2 x 1 x 0.5 m box, in its own body frame: every point on a face, the faces hit
// in proportion to their areas (2 of 7 m^2 on the two 2 x 1 faces), deterministic for a seed.
TEST(EntitySurface, PointsLieOnTheBoxFacesInProportionToTheirArea) {
  const test::SpawnedScenario s = test::spawn_text(kScene);
  const std::size_t crate = entity_root_body(*s.world, "crate", "test");
  const std::vector<Eigen::Vector3d> points =
      entity_surface_points(*s.world, "crate", crate, 20000, 5, "test");
  ASSERT_EQ(points.size(), 20000u);
  const Eigen::Vector3d half(1.0, 0.5, 0.25);
  int on_top_or_bottom = 0;
  for (const Eigen::Vector3d& p : points) {
    ASSERT_LE((p.cwiseAbs() - half).maxCoeff(), 1e-9) << p.transpose();
    const double distance_to_face = (half - p.cwiseAbs()).minCoeff();
    ASSERT_LT(distance_to_face, 1e-9) << p.transpose();
    on_top_or_bottom += std::abs(std::abs(p.z()) - 0.25) < 1e-9;
  }
  // Faces 2 x 1 (two), 2 x 0.5 (two), 1 x 0.5 (two): 4 + 2 + 1 = 7 m^2, z faces 4/7.
  const double share = on_top_or_bottom / 20000.0;
  EXPECT_NEAR(share, 4.0 / 7.0, 4.0 * std::sqrt(4.0 / 7.0 * 3.0 / 7.0 / 20000.0));
  EXPECT_EQ(entity_surface_points(*s.world, "crate", crate, 20000, 5, "test"), points);
  EXPECT_NE(entity_surface_points(*s.world, "crate", crate, 20000, 6, "test"), points);
}

}  // namespace entity_surface_test
}  // namespace vtr
