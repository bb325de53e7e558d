#include "models/b737_refuel_panel.h"

#include <cmath>
#include <utility>

#include "engine/collision_shape.h"
#include "engine/mesh.h"
#include "engine/rotation.h"
#include "engine/world.h"

namespace vtr {

void visit_params(ParamVisitor& v, B737RefuelPanelParams& p) {
  v.choice("side", p.side, {"right", "left"},
           "wing modelled (a 737's single-point refuelling station is in the right wing)");
  v.material("airframe_material", p.airframe_material, "fuselage and wing paint (white / grey)");
  v.material("recess_material", p.recess_material, "the refuelling recess interior (dark)");
  v.material("door_material", p.door_material, "the open access door");
}

Eigen::Isometry3d b737_adaptor_seat_in_panel(const std::string& side) {
  using namespace b737_refuel_panel;
  const double d = kDihedral_deg * M_PI / 180.0;
  const double mirror = side == "left" ? -1.0 : 1.0;  // y of the modelled wing's station is -+
  const Eigen::Vector3d n_up(0.0, mirror * std::sin(d), std::cos(d));  // into the wing
  const Eigen::Vector3d centre(0.0, -mirror * kStationSpan_m, kStationLowerZ_m);
  const Eigen::Vector3d z = -n_up;
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  Eigen::Isometry3d X_FA = Eigen::Isometry3d::Identity();
  X_FA.linear().col(0) = x;
  X_FA.linear().col(1) = z.cross(x);
  X_FA.linear().col(2) = z;
  X_FA.translation() = centre + (kRecessDepth_m - kAdaptorFaceAboveCeiling_m) * n_up;
  return X_FA;
}

namespace {

void add_part(World& world, const EntitySpec& entity, const std::string& part,
              const std::string& asset, bool mirror, const std::string& material,
              const Scenario& scenario) {
  auto mesh = std::make_shared<TriangleMesh>(
      load_mesh_file("shipped:models/assets/" + asset,
                     Eigen::Vector3d(1.0, mirror ? -1.0 : 1.0, 1.0), "entities." + entity.name));
  if (mirror) {  // a reflection turns the winding: keep the faces counter-clockwise outside
    for (auto& t : mesh->triangles) std::swap(t[1], t[2]);
  }
  ShapeSpec shape;
  shape.kind = ShapeSpec::Kind::kMesh;
  shape.mesh = mesh;
  BodySpec body;
  body.name = entity.name + "/" + part;
  body.shape = make_collision_shape(shape, false, world).shape;
  body.kind = BodyKind::kStatic;
  body.X_WB = pose_from_xyz_rpy_deg(entity.pose.xyz_m, entity.pose.rpy_deg);
  body.material = scenario.materials.at(material);
  body.material_name = material;
  body.visual_mesh = std::move(mesh);
  world.add_body(std::move(body));
}

constexpr const char* kAirframe = "airframe";
constexpr const char* kRecess = "recess";
constexpr const char* kDoor = "door";

// The PART names of the bodies build() adds, in build order (ModelType::parts).
std::vector<std::string> parts(const B737RefuelPanelParams&) {
  return {kAirframe, kRecess, kDoor};
}

void build(const EntitySpec& entity, const Scenario& scenario, World& world) {
  const B737RefuelPanelParams& p = entity.params.get<B737RefuelPanelParams>();
  const bool mirror = p.side == "left";
  add_part(world, entity, kAirframe, "b737_lower_fuselage_wing_root.gltf", mirror,
           p.airframe_material, scenario);
  add_part(world, entity, kRecess, "b737_refuel_recess.gltf", mirror, p.recess_material, scenario);
  add_part(world, entity, kDoor, "b737_refuel_door.gltf", mirror, p.door_material, scenario);
}

}  // namespace

ModelType b737_refuel_panel_model_type() {
  ModelType type;
  type.name = "b737_refuel_panel";
  type.description =
      "737-class lower fuselage, wing root and wing with the open refuelling panel (glTF)";
  declare_params<B737RefuelPanelParams>(type);
  type.build = build;
  type.parts = [](const ParamSet& params) { return parts(params.get<B737RefuelPanelParams>()); };
  return type;
}

}  // namespace vtr
