#include "models/conference_room.h"

#include <algorithm>

#include "engine/collision_shape.h"
#include "engine/entity_loader.h"
#include "engine/mesh_primitives.h"
#include "engine/rotation.h"
#include "engine/scenario_writer.h"
#include "engine/world.h"

namespace vtr {
namespace {}  // namespace

void visit_params(ParamVisitor& v, ConferenceRoomParams& p) {
  v.number("length_m", p.length_m, "m", "inside length along the body x (90 ft, seed 000 Sec. 3)")
      .above(0);
  v.number("width_m", p.width_m, "m", "inside width along the body y (44 ft)").above(0);
  v.number("height_m", p.height_m, "m", "floor to ceiling").above(0);
  v.number("wall_thickness_m", p.wall_thickness_m, "m", "thickness of walls and ceiling").above(0);
  v.flag("ceiling", p.ceiling, "add a ceiling slab");
  v.material("floor_material", p.floor_material, "material of the floor (e.g. carpet)");
  v.material("wall_material", p.wall_material, "material of walls and ceiling");
}

namespace {

void add_static_box(World& world, const std::string& name, const Eigen::Isometry3d& X_WR,
                    const Eigen::Vector3d& centre_R, const Eigen::Vector3d& size_m,
                    const std::string& material, const Scenario& scenario) {
  ShapeSpec shape;
  shape.kind = ShapeSpec::Kind::kBox;
  shape.size_m = size_m;
  BodySpec body;
  body.name = name;
  body.shape = make_collision_shape(shape, false, world).shape;
  body.kind = BodyKind::kStatic;
  body.X_WB = X_WR * Eigen::Translation3d(centre_R);
  body.material = scenario.materials.at(material);
  body.material_name = material;
  body.visual_mesh = std::make_shared<const TriangleMesh>(make_box_mesh(size_m));
  world.add_body(std::move(body));
}

constexpr const char* kFloor = "floor";
constexpr const char* kWallFront = "wall_front";
constexpr const char* kWallBack = "wall_back";
constexpr const char* kWallLeft = "wall_left";
constexpr const char* kWallRight = "wall_right";
constexpr const char* kCeiling = "ceiling";

// The PART names of the bodies build() adds, in build order (ModelType::parts).
std::vector<std::string> parts(const ConferenceRoomParams& p) {
  std::vector<std::string> out = {kFloor, kWallFront, kWallBack, kWallLeft, kWallRight};
  if (p.ceiling) out.push_back(kCeiling);
  return out;
}

void build(const EntitySpec& entity, const Scenario& scenario, World& world) {
  const ConferenceRoomParams& p = entity.params.get<ConferenceRoomParams>();
  const Eigen::Isometry3d X_WR = pose_from_xyz_rpy_deg(entity.pose.xyz_m, entity.pose.rpy_deg);
  ShapeSpec plane;
  plane.kind = ShapeSpec::Kind::kPlane;
  BodySpec floor;
  floor.name = entity.name + "/" + kFloor;
  floor.shape = make_collision_shape(plane, false, world).shape;
  floor.X_WB = X_WR;
  floor.material = scenario.materials.at(p.floor_material);
  floor.material_name = p.floor_material;
  // The floor collides as an infinite plane; sensors see a square as large as the room's walls.
  floor.visual_mesh = std::make_shared<const TriangleMesh>(
      make_plane_mesh(0.5 * std::max(p.length_m, p.width_m) + p.wall_thickness_m));
  world.add_body(std::move(floor));

  const double t = p.wall_thickness_m;
  const double hx = 0.5 * p.length_m, hy = 0.5 * p.width_m, hz = 0.5 * p.height_m;
  const std::string& wall = p.wall_material;
  add_static_box(world, entity.name + "/" + kWallFront, X_WR, {hx + 0.5 * t, 0, hz},
                 {t, p.width_m + 2 * t, p.height_m}, wall, scenario);
  add_static_box(world, entity.name + "/" + kWallBack, X_WR, {-hx - 0.5 * t, 0, hz},
                 {t, p.width_m + 2 * t, p.height_m}, wall, scenario);
  add_static_box(world, entity.name + "/" + kWallLeft, X_WR, {0, hy + 0.5 * t, hz},
                 {p.length_m, t, p.height_m}, wall, scenario);
  add_static_box(world, entity.name + "/" + kWallRight, X_WR, {0, -hy - 0.5 * t, hz},
                 {p.length_m, t, p.height_m}, wall, scenario);
  if (p.ceiling) {
    add_static_box(world, entity.name + "/" + kCeiling, X_WR, {0, 0, p.height_m + 0.5 * t},
                   {p.length_m + 2 * t, p.width_m + 2 * t, t}, wall, scenario);
  }
}

}  // namespace

ModelType conference_room_model_type() {
  ModelType type;
  type.name = "conference_room";
  type.description = "90 x 44 ft indoor range of seed 000: floor plane and four walls";
  declare_params<ConferenceRoomParams>(type);
  type.build = build;
  type.parts = [](const ParamSet& params) { return parts(params.get<ConferenceRoomParams>()); };
  return type;
}

}  // namespace vtr
