#include "models/scripted_part.h"

namespace vtr {

std::size_t add_scripted_part(World& world, const std::string& name, btCollisionShape* shape,
                              std::shared_ptr<const TriangleMesh> visual,
                              const std::string& material, const EntitySpec& entity,
                              const MotionSpec& motion, const Scenario& scenario) {
  BodySpec body;
  body.name = name;
  body.shape = shape;
  body.kind = BodyKind::kKinematic;
  body.material = scenario.materials.at(material);
  body.material_name = material;
  body.trajectory.emplace(motion, entity.pose);
  body.visual_mesh = std::move(visual);
  body.contact_response = false;
  return world.add_body(std::move(body));
}

}  // namespace vtr
