// Bullet collision shapes for the YAML shape primitives and meshes.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "engine/scenario.h"
#include "engine/world.h"

namespace vtr {

/// A collision shape owned by a World, with its principal inertia per kilogram when the shape's
/// own estimate is not good enough (annulus).
struct CollisionShape {
  btCollisionShape* shape = nullptr;                 ///< owned by the world
  std::optional<Eigen::Vector3d> inertia_per_kg_m2;  ///< principal inertia / mass, m^2
};

/// Builds the collision shape of `spec` inside `world`. Conventions: cylinder and annulus axes
/// are the body z axis; a plane is z = 0 of the body frame; a static mesh collides as its
/// triangles, a dynamic mesh as their convex hull.
CollisionShape make_collision_shape(const ShapeSpec& spec, bool dynamic, World& world);

}  // namespace vtr
