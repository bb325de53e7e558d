#include "models/mock_drogue.h"

#include <btBulletDynamicsCommon.h>

#include <cmath>

#include "engine/bullet_convert.h"
#include "engine/collision_shape.h"
#include "engine/entity_loader.h"
#include "engine/mesh_primitives.h"
#include "engine/scenario_writer.h"
#include "engine/world.h"
#include "models/drogue_target.h"
#include "models/plane_movement.h"
#include "models/scripted_part.h"

namespace vtr {
namespace {

constexpr double kPi = 3.141592653589793;

YAML::Node resolve(const ConfigNode& params, const Scenario& scenario) {
  MockDrogueParams p;
  p.outer_diameter_m = params.get<double>("outer_diameter_m", p.outer_diameter_m);
  p.inner_ring_diameter_m = params.get<double>("inner_ring_diameter_m", p.inner_ring_diameter_m);
  p.tape_width_m = params.get<double>("tape_width_m", p.tape_width_m);
  p.ring_thickness_m = params.get<double>("ring_thickness_m", p.ring_thickness_m);
  p.centre_body_offset_m = params.get<double>("centre_body_offset_m", p.centre_body_offset_m);
  p.rod_radius_m = params.get<double>("rod_radius_m", p.rod_radius_m);
  for (const auto& [key, value] : {std::pair{"outer_diameter_m", p.outer_diameter_m},
                                   {"inner_ring_diameter_m", p.inner_ring_diameter_m},
                                   {"tape_width_m", p.tape_width_m},
                                   {"ring_thickness_m", p.ring_thickness_m},
                                   {"rod_radius_m", p.rod_radius_m}}) {
    params.check(value > 0.0, key, "must be > 0 metres");
  }
  params.check(p.centre_body_offset_m >= 0.0, "centre_body_offset_m", "must be >= 0 metres");
  params.check(p.inner_ring_diameter_m < p.outer_diameter_m - 2 * p.tape_width_m,
               "inner_ring_diameter_m",
               "the centre-body ring must fit inside the canopy ring's tape");
  params.check(2 * p.tape_width_m < p.inner_ring_diameter_m, "tape_width_m",
               "each tape ring needs a hole: 2 * tape_width_m < inner_ring_diameter_m");
  p.tape_material = params.get<std::string>("tape_material", p.tape_material);
  p.rod_material = params.get<std::string>("rod_material", p.rod_material);
  require_material(params, "tape_material", p.tape_material, scenario);
  require_material(params, "rod_material", p.rod_material, scenario);
  p.motion_amplitude_m = params.get<double>("motion_amplitude_m", p.motion_amplitude_m);
  p.motion_rate_hz = params.get<double>("motion_rate_hz", p.motion_rate_hz);
  params.check(p.motion_amplitude_m >= 0.0, "motion_amplitude_m", "must be >= 0 metres");
  params.check(p.motion_rate_hz >= 0.0, "motion_rate_hz", "must be >= 0 Hz");
  p.motion_random_phase = params.get<bool>("motion_random_phase", p.motion_random_phase);
  params.reject_unknown_keys();

  YAML::Node out(YAML::NodeType::Map);
  out["outer_diameter_m"] = number_node(p.outer_diameter_m);
  out["inner_ring_diameter_m"] = number_node(p.inner_ring_diameter_m);
  out["tape_width_m"] = number_node(p.tape_width_m);
  out["ring_thickness_m"] = number_node(p.ring_thickness_m);
  out["centre_body_offset_m"] = number_node(p.centre_body_offset_m);
  out["rod_radius_m"] = number_node(p.rod_radius_m);
  out["tape_material"] = p.tape_material;
  out["rod_material"] = p.rod_material;
  out["motion_amplitude_m"] = number_node(p.motion_amplitude_m);
  out["motion_rate_hz"] = number_node(p.motion_rate_hz);
  out["motion_random_phase"] = p.motion_random_phase;
  return out;
}

// A ring or rod placed in the drogue frame: ring axes (body z of the primitive) along drogue +x.
Eigen::Isometry3d along_x(double x) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, 0, 0);
  return X;
}

void build(const EntitySpec& entity, const Scenario& scenario, World& world) {
  const MockDrogueParams p = mock_drogue_params(entity.params);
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
      add_scripted_part(world, entity.name + "/rings", world.own_shape(std::move(rings)),
                        rings_mesh, p.tape_material, entity, motion, scenario);
  const double r_centre_body = 0.5 * p.inner_ring_diameter_m;
  world.set_port(entity.name,
                 std::make_shared<DrogueTarget>(DrogueTarget{
                     rings_body,
                     r_out,
                     {{r_out, r_out - p.tape_width_m, 0.0},
                      {r_centre_body, r_centre_body - p.tape_width_m, p.centre_body_offset_m}}}));
  add_scripted_part(world, entity.name + "/rods", world.own_shape(std::move(rods)), rods_mesh,
                    p.rod_material, entity, motion, scenario);
}

}  // namespace

MockDrogueParams mock_drogue_params(const YAML::Node& n) {
  MockDrogueParams p;
  p.outer_diameter_m = n["outer_diameter_m"].as<double>();
  p.inner_ring_diameter_m = n["inner_ring_diameter_m"].as<double>();
  p.tape_width_m = n["tape_width_m"].as<double>();
  p.ring_thickness_m = n["ring_thickness_m"].as<double>();
  p.centre_body_offset_m = n["centre_body_offset_m"].as<double>();
  p.rod_radius_m = n["rod_radius_m"].as<double>();
  p.tape_material = n["tape_material"].as<std::string>();
  p.rod_material = n["rod_material"].as<std::string>();
  p.motion_amplitude_m = n["motion_amplitude_m"].as<double>();
  p.motion_rate_hz = n["motion_rate_hz"].as<double>();
  p.motion_random_phase = n["motion_random_phase"].as<bool>();
  return p;
}

ModelType mock_drogue_model_type() {
  ModelType type;
  type.name = "mock_drogue";
  type.description =
      "seed 000 Fig. 12 drogue mock-up: two retro-reflective rings and three rods, plane movement";
  type.resolve_params = resolve;
  type.build = build;
  return type;
}

}  // namespace vtr
