// A kinematic part of a scripted model (the drogues): it follows the model's trajectory, sensors
// see it, and other bodies pass through it (a scripted body cannot be pushed).
#pragma once

#include <memory>
#include <string>

#include "engine/scenario.h"
#include "engine/world.h"

namespace vtr {

/// Adds body `name` with the given collision shape (owned by the world), visual mesh (body frame)
/// and scenario material, moving along `motion` from the entity's pose. Returns its index.
std::size_t add_scripted_part(World& world, const std::string& name, btCollisionShape* shape,
                              std::shared_ptr<const TriangleMesh> visual,
                              const std::string& material, const EntitySpec& entity,
                              const MotionSpec& motion, const Scenario& scenario);

}  // namespace vtr
