#include "engine/spawn.h"

#include "engine/air_mass.h"
#include "engine/collision_shape.h"
#include "engine/mesh_primitives.h"
#include "engine/rotation.h"

namespace vtr {

double plane_render_half_size_m(const WorldSpec& world) {
  return (world.bounds_max_m - world.bounds_min_m).head<2>().maxCoeff();
}

void spawn_entities(const Scenario& scenario, const Extensions& extensions, World& world) {
  // The environment's air first: models find it as port "air" when they are built, and its
  // turbulence advances before any model's forces in every substep.
  auto air = std::make_shared<AirMass>(scenario.environment, scenario.seed,
                                       scenario.physics.dt_s / scenario.physics.substeps);
  world.set_port("air", air);
  world.add_substep_callback([air](World& w, double, double) { air->step(w.warnings()); });
  for (const EntitySpec& entity : scenario.entities) {
    if (!entity.shape) {
      extensions.models.find(entity.model)->build(entity, scenario, world);
      continue;
    }
    BodySpec body;
    body.name = entity.name;
    body.kind = entity.motion ? BodyKind::kKinematic
                              : (entity.mass_kg > 0.0 ? BodyKind::kDynamic : BodyKind::kStatic);
    const CollisionShape shape =
        make_collision_shape(*entity.shape, body.kind == BodyKind::kDynamic, world);
    body.shape = shape.shape;
    body.mass_kg = entity.mass_kg;
    if (shape.inertia_per_kg_m2) body.inertia_kgm2 = *shape.inertia_per_kg_m2 * entity.mass_kg;
    body.X_WB = pose_from_xyz_rpy_deg(entity.pose.xyz_m, entity.pose.rpy_deg);
    body.v_W_mps = entity.linear_velocity_mps;
    body.w_W_radps = entity.angular_velocity_radps;
    body.material = scenario.materials.at(entity.material);
    body.material_name = entity.material;
    if (entity.motion) body.trajectory.emplace(*entity.motion, entity.pose);
    body.visual_mesh = std::make_shared<const TriangleMesh>(
        shape_render_mesh(*entity.shape, plane_render_half_size_m(scenario.world)));
    world.add_body(std::move(body));
  }
}

}  // namespace vtr
