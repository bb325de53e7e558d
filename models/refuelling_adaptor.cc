#include "models/refuelling_adaptor.h"

#include <stdexcept>
#include <utility>

#include "engine/collision_shape.h"
#include "engine/mesh.h"
#include "engine/rotation.h"
#include "engine/world.h"
#include "models/b737_refuel_panel.h"

namespace vtr {

void visit_params(ParamVisitor& v, RefuellingAdaptorParams& p) {
  v.material("material", p.material,
             "the adaptor's material (the glTF base colours multiply its albedo)");
  v.text("panel_entity", p.panel_entity,
         "a b737_refuel_panel entity above whose recess holds the adaptor (the pose is then "
         "relative to the seat); empty: the pose is frame A in the world");
  if (v.parsing() && v.scenario() != nullptr && !p.panel_entity.empty()) {
    const EntitySpec* panel = v.scenario()->find_entity(p.panel_entity);
    v.require(panel != nullptr, "panel_entity",
              "unknown entity '" + p.panel_entity + "' (define the panel above the adaptor)");
    v.require(panel == nullptr || panel->model == "b737_refuel_panel", "panel_entity",
              "entity '" + p.panel_entity + "' must be a model: b737_refuel_panel");
  }
}

Eigen::Isometry3d refuelling_adaptor_X_WA(const Eigen::Isometry3d& X_WB) {
  return X_WB;
}

Eigen::Isometry3d refuelling_adaptor_initial_X_WA(const EntitySpec& adaptor,
                                                  const Scenario& scenario) {
  const RefuellingAdaptorParams& p = adaptor.params.get<RefuellingAdaptorParams>();
  const Eigen::Isometry3d X_pose = pose_from_xyz_rpy_deg(adaptor.pose.xyz_m, adaptor.pose.rpy_deg);
  if (p.panel_entity.empty()) return X_pose;
  const EntitySpec* found = scenario.find_entity(p.panel_entity);
  if (found == nullptr || found->model != "b737_refuel_panel") {  // parsing checked this
    throw std::invalid_argument("refuelling_adaptor '" + adaptor.name + "': panel_entity '" +
                                p.panel_entity + "' is not a b737_refuel_panel entity");
  }
  const EntitySpec& panel = *found;
  const Eigen::Isometry3d X_WF = pose_from_xyz_rpy_deg(panel.pose.xyz_m, panel.pose.rpy_deg);
  return X_WF * b737_adaptor_seat_in_panel(panel.params.get<B737RefuelPanelParams>().side) * X_pose;
}

namespace {

constexpr const char* kBody = "body";

// The PART names of the bodies build() adds, in build order (ModelType::parts).
std::vector<std::string> parts(const RefuellingAdaptorParams&) {
  return {kBody};
}

void build(const EntitySpec& entity, const Scenario& scenario, World& world) {
  const RefuellingAdaptorParams& p = entity.params.get<RefuellingAdaptorParams>();
  auto mesh = std::make_shared<TriangleMesh>(
      load_mesh_file("shipped:models/assets/ms24484_adaptor.gltf", Eigen::Vector3d::Ones(),
                     "entities." + entity.name));
  ShapeSpec shape;
  shape.kind = ShapeSpec::Kind::kMesh;
  shape.mesh = mesh;
  BodySpec body;
  body.name =
      entity.name + "/" + kBody;  // ENTITY/PART, as every model's bodies (a sensor can ride on it)
  body.shape = make_collision_shape(shape, false, world).shape;
  body.kind = BodyKind::kStatic;
  body.X_WB = refuelling_adaptor_initial_X_WA(entity, scenario);  // frame A is the body frame
  body.material = scenario.materials.at(p.material);
  body.material_name = p.material;
  body.visual_mesh = std::move(mesh);
  world.add_body(std::move(body));
}

}  // namespace

ModelType refuelling_adaptor_model_type() {
  ModelType type;
  type.name = "refuelling_adaptor";
  type.description = "MS24484-5-class 2.5 in pressure refuelling adaptor (glTF), frame A";
  declare_params<RefuellingAdaptorParams>(type);
  type.build = build;
  type.parts = [](const ParamSet& params) { return parts(params.get<RefuellingAdaptorParams>()); };
  return type;
}

}  // namespace vtr
