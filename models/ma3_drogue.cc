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

YAML::Node resolve(const ConfigNode& params, const Scenario& scenario) {
  Ma3DrogueParams p;
  p.outer_diameter_m = params.get<double>("outer_diameter_m", p.outer_diameter_m);
  params.check(p.outer_diameter_m > 0.0, "outer_diameter_m", "must be > 0 metres");
  YAML::Node out(YAML::NodeType::Map);
  out["outer_diameter_m"] = number_node(p.outer_diameter_m);
  for (auto [key, value] : {std::pair{"ring_material", &p.ring_material},
                            {"canopy_material", &p.canopy_material},
                            {"centre_body_material", &p.centre_body_material}}) {
    *value = params.get<std::string>(key, *value);
    require_material(params, key, *value, scenario);
    out[key] = *value;
  }
  p.motion_amplitude_m = params.get<double>("motion_amplitude_m", p.motion_amplitude_m);
  p.motion_rate_hz = params.get<double>("motion_rate_hz", p.motion_rate_hz);
  params.check(p.motion_amplitude_m >= 0.0, "motion_amplitude_m", "must be >= 0 metres");
  params.check(p.motion_rate_hz >= 0.0, "motion_rate_hz", "must be >= 0 Hz");
  p.motion_random_phase = params.get<bool>("motion_random_phase", p.motion_random_phase);
  out["motion_amplitude_m"] = number_node(p.motion_amplitude_m);
  out["motion_rate_hz"] = number_node(p.motion_rate_hz);
  out["motion_random_phase"] = p.motion_random_phase;
  params.reject_unknown_keys();
  return out;
}

std::size_t add_part(World& world, const EntitySpec& entity, const std::string& part,
                     const std::string& asset, double scale, const std::string& material,
                     const MotionSpec& motion, const Scenario& scenario) {
  const std::string path = std::string(VTR_MODEL_ASSET_DIR) + "/" + asset;
  auto mesh = std::make_shared<TriangleMesh>(
      load_mesh_file(path, Eigen::Vector3d::Constant(scale), "entities." + entity.name));
  ShapeSpec shape;
  shape.kind = ShapeSpec::Kind::kMesh;
  shape.mesh = mesh;
  return add_scripted_part(world, entity.name + "/" + part,
                           make_collision_shape(shape, false, world).shape, std::move(mesh),
                           material, entity, motion, scenario);
}

void build(const EntitySpec& entity, const Scenario& scenario, World& world) {
  const Ma3DrogueParams p = ma3_drogue_params(entity.params);
  const double scale = p.outer_diameter_m / kAuthoredDiameterM;
  const MotionSpec motion = plane_movement(p.motion_amplitude_m, p.motion_rate_hz,
                                           p.motion_random_phase, scenario.seed, entity.name);
  const std::size_t ring = add_part(world, entity, "canopy_ring", "ma3_canopy_ring.gltf", scale,
                                    p.ring_material, motion, scenario);
  add_part(world, entity, "canopy", "ma3_canopy.gltf", scale, p.canopy_material, motion, scenario);
  add_part(world, entity, "centre_body", "ma3_centre_body.gltf", scale, p.centre_body_material,
           motion, scenario);
  const double r_out = 0.5 * p.outer_diameter_m;
  world.set_port(entity.name, std::make_shared<DrogueTarget>(DrogueTarget{
                                  ring, r_out, {{r_out, r_out - kBandWidthM * scale, 0.0}}}));
}

}  // namespace

Ma3DrogueParams ma3_drogue_params(const YAML::Node& n) {
  Ma3DrogueParams p;
  p.outer_diameter_m = n["outer_diameter_m"].as<double>();
  p.ring_material = n["ring_material"].as<std::string>();
  p.canopy_material = n["canopy_material"].as<std::string>();
  p.centre_body_material = n["centre_body_material"].as<std::string>();
  p.motion_amplitude_m = n["motion_amplitude_m"].as<double>();
  p.motion_rate_hz = n["motion_rate_hz"].as<double>();
  p.motion_random_phase = n["motion_random_phase"].as<bool>();
  return p;
}

ModelType ma3_drogue_model_type() {
  ModelType type;
  type.name = "ma3_drogue";
  type.description = "MA-3 drogue meshes (glTF): retro canopy ring, canopy, centre body";
  type.resolve_params = resolve;
  type.build = build;
  return type;
}

}  // namespace vtr
