#include "models/mock_drogue.h"

#include <btBulletDynamicsCommon.h>

#include <cmath>

#include "engine/bullet_convert.h"
#include "engine/collision_shape.h"
#include "engine/entity_loader.h"
#include "engine/mesh_primitives.h"
#include "engine/scenario_writer.h"
#include "engine/world.h"
#include "interfaces/units.h"
#include "models/drogue_target.h"
#include "models/plane_movement.h"
#include "models/scripted_part.h"

namespace vtr {
namespace {}  // namespace

void visit_params(ParamVisitor& v, MockDrogueParams& p) {
  v.number("outer_diameter_m", p.outer_diameter_m, "m", "canopy ring outer diameter (27 in)")
      .above(0);
  v.number("inner_ring_diameter_m", p.inner_ring_diameter_m, "m", "centre-body ring outer diameter")
      .above(0);
  v.number("tape_width_m", p.tape_width_m, "m", "width of the retro-reflective tape rings")
      .above(0);
  v.number("ring_thickness_m", p.ring_thickness_m, "m", "ring thickness along the drogue axis")
      .above(0);
  v.number("centre_body_offset_m", p.centre_body_offset_m, "m",
           "centre-body ring behind the canopy ring, along the axis")
      .at_least(0);
  v.number("rod_radius_m", p.rod_radius_m, "m", "radius of the rods that hold the rings").above(0);
  v.require(p.inner_ring_diameter_m < p.outer_diameter_m - 2 * p.tape_width_m,
            "inner_ring_diameter_m", "the centre-body ring must fit inside the canopy ring's tape");
  v.require(2 * p.tape_width_m < p.inner_ring_diameter_m, "tape_width_m",
            "each tape ring needs a hole: 2 * tape_width_m < inner_ring_diameter_m");
  v.material("tape_material", p.tape_material, "material of the tape rings");
  v.material("rod_material", p.rod_material, "material of the rods");
  visit_plane_movement_params(v, p.motion_amplitude_m, p.motion_rate_hz, p.motion_random_phase);
}

namespace {

// A ring or rod placed in the drogue frame: ring axes (body z of the primitive) along drogue +x.
Eigen::Isometry3d along_x(double x) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, 0, 0);
  return X;
}

constexpr const char* kRings = "rings";
constexpr const char* kRods = "rods";

// The PART names of the bodies build() adds, in build order (ModelType::parts).
std::vector<std::string> parts(const MockDrogueParams&) {
  return {kRings, kRods};
}

void build(const EntitySpec& entity, const Scenario& scenario, World& world) {
  const MockDrogueParams& p = entity.params.get<MockDrogueParams>();
  const double r_out = 0.5 * p.outer_diameter_m, r_in_ring = 0.5 * p.inner_ring_diameter_m;
  ShapeSpec canopy_ring;
  canopy_ring.kind = ShapeSpec::Kind::kAnnulus;
  canopy_ring.outer_radius_m = r_out;
  canopy_ring.inner_radius_m = r_out - p.tape_width_m;
  canopy_ring.thickness_m = p.ring_thickness_m;
  ShapeSpec centre_ring = canopy_ring;
  centre_ring.outer_radius_m = r_in_ring;
  centre_ring.inner_radius_m = r_in_ring - p.tape_width_m;

  auto rings_mesh = std::make_shared<TriangleMesh>();
  append_mesh(*rings_mesh, shape_render_mesh(canopy_ring, 0), along_x(0));
  append_mesh(*rings_mesh, shape_render_mesh(centre_ring, 0), along_x(p.centre_body_offset_m));
  auto rings = std::make_unique<btCompoundShape>();
  rings->addChildShape(to_bt(along_x(0)), make_collision_shape(canopy_ring, false, world).shape);
  rings->addChildShape(to_bt(along_x(p.centre_body_offset_m)),
                       make_collision_shape(centre_ring, false, world).shape);

  // Three rods from the canopy ring's inner edge to the centre-body ring, 120 degrees apart.
  auto rods_mesh = std::make_shared<TriangleMesh>();
  auto rods = std::make_unique<btCompoundShape>();
  const double r_canopy = r_out - 0.5 * p.tape_width_m, r_centre = r_in_ring - 0.5 * p.tape_width_m;
  for (int k = 0; k < 3; ++k) {
    const double a = 2 * kPi * k / 3 + kPi / 2;
    const Eigen::Vector3d from(0, r_canopy * std::cos(a), r_canopy * std::sin(a));
    const Eigen::Vector3d to(p.centre_body_offset_m, r_centre * std::cos(a),
                             r_centre * std::sin(a));
    const double length = (to - from).norm();
    if (length <= 0.0) continue;
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), (to - from) / length)
                     .toRotationMatrix();
    X.translation() = 0.5 * (from + to);
    ShapeSpec rod;
    rod.kind = ShapeSpec::Kind::kCylinder;
    rod.radius_m = p.rod_radius_m;
    rod.length_m = length;
    append_mesh(*rods_mesh, make_cylinder_mesh(p.rod_radius_m, length, 12), X);
    rods->addChildShape(to_bt(X), make_collision_shape(rod, false, world).shape);
  }
  const MotionSpec motion = plane_movement(p.motion_amplitude_m, p.motion_rate_hz,
                                           p.motion_random_phase, scenario.seed, entity.name);
  const std::size_t rings_body =
      add_scripted_part(world, entity.name + "/" + kRings, world.own_shape(std::move(rings)),
                        rings_mesh, p.tape_material, entity, motion, scenario);
  const double r_centre_body = 0.5 * p.inner_ring_diameter_m;
  world.set_port(entity.name,
                 std::make_shared<DrogueTarget>(DrogueTarget{
                     rings_body,
                     r_out,
                     {{r_out, r_out - p.tape_width_m, 0.0},
                      {r_centre_body, r_centre_body - p.tape_width_m, p.centre_body_offset_m}}}));
  add_scripted_part(world, entity.name + "/" + kRods, world.own_shape(std::move(rods)), rods_mesh,
                    p.rod_material, entity, motion, scenario);
}

}  // namespace

ModelType mock_drogue_model_type() {
  ModelType type;
  type.name = "mock_drogue";
  type.description =
      "seed 000 Fig. 12 drogue mock-up: two retro-reflective rings and three rods, plane movement";
  declare_params<MockDrogueParams>(type);
  type.build = build;
  type.parts = [](const ParamSet& params) { return parts(params.get<MockDrogueParams>()); };
  return type;
}

}  // namespace vtr
