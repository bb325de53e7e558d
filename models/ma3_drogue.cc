#include "models/ma3_drogue.h"

#include <btBulletDynamicsCommon.h>

#include "engine/collision_shape.h"
#include "engine/entity_loader.h"
#include "engine/mesh.h"
#include "engine/scenario_writer.h"
#include "engine/world.h"
#include "models/drogue_target.h"
#include "models/plane_movement.h"
#include "models/scripted_part.h"

namespace vtr {
namespace {

constexpr double kAuthoredDiameterM = 0.6858;  // the size the assets are authored at
constexpr double kBandWidthM = 0.1016;         // the canopy ring's 4 in band, as authored

}  // namespace

void visit_params(ParamVisitor& v, Ma3DrogueParams& p) {
  v.number("outer_diameter_m", p.outer_diameter_m, "m", "canopy ring outer diameter (27 in)")
      .above(0);
  v.material("ring_material", p.ring_material, "the canopy ring band");
  v.material("canopy_material", p.canopy_material, "the canopy fabric");
  v.material("centre_body_material", p.centre_body_material, "the centre body (coupling)");
  visit_plane_movement_params(v, p.motion_amplitude_m, p.motion_rate_hz, p.motion_random_phase);
}

namespace {

std::size_t add_part(World& world, const EntitySpec& entity, const std::string& part,
                     const std::string& asset, double scale, const std::string& material,
                     const MotionSpec& motion, const Scenario& scenario) {
  const std::string path = "shipped:models/assets/" + asset;
  auto mesh = std::make_shared<TriangleMesh>(
      load_mesh_file(path, Eigen::Vector3d::Constant(scale), "entities." + entity.name));
  ShapeSpec shape;
  shape.kind = ShapeSpec::Kind::kMesh;
  shape.mesh = mesh;
  return add_scripted_part(world, entity.name + "/" + part,
                           make_collision_shape(shape, false, world).shape, std::move(mesh),
                           material, entity, motion, scenario);
}

constexpr const char* kCanopyRing = "canopy_ring";
constexpr const char* kCanopy = "canopy";
constexpr const char* kCentreBody = "centre_body";

// The PART names of the bodies build() adds, in build order (ModelType::parts).
std::vector<std::string> parts(const Ma3DrogueParams&) {
  return {kCanopyRing, kCanopy, kCentreBody};
}

void build(const EntitySpec& entity, const Scenario& scenario, World& world) {
  const Ma3DrogueParams& p = entity.params.get<Ma3DrogueParams>();
  const double scale = p.outer_diameter_m / kAuthoredDiameterM;
  const MotionSpec motion = plane_movement(p.motion_amplitude_m, p.motion_rate_hz,
                                           p.motion_random_phase, scenario.seed, entity.name);
  const std::size_t ring = add_part(world, entity, kCanopyRing, "ma3_canopy_ring.gltf", scale,
                                    p.ring_material, motion, scenario);
  add_part(world, entity, kCanopy, "ma3_canopy.gltf", scale, p.canopy_material, motion, scenario);
  add_part(world, entity, kCentreBody, "ma3_centre_body.gltf", scale, p.centre_body_material,
           motion, scenario);
  const double r_out = 0.5 * p.outer_diameter_m;
  world.set_port(entity.name, std::make_shared<DrogueTarget>(DrogueTarget{
                                  ring, r_out, {{r_out, r_out - kBandWidthM * scale, 0.0}}}));
}

}  // namespace

ModelType ma3_drogue_model_type() {
  ModelType type;
  type.name = "ma3_drogue";
  type.description = "MA-3 drogue meshes (glTF): retro canopy ring, canopy, centre body";
  declare_params<Ma3DrogueParams>(type);
  type.build = build;
  type.parts = [](const ParamSet& params) { return parts(params.get<Ma3DrogueParams>()); };
  return type;
}

}  // namespace vtr
