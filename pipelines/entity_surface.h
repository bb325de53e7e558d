// An entity's bodies and surface as a pose pipeline needs them: its root body, and points sampled
// from its visual meshes to serve as a registration reference (seed 002 Sec. 3.6, seed 003
// Sec. 2.7: the reference point cloud of the receiver's model).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/world.h"

namespace vtr {

/// The root body of an entity: the body named ENTITY, else its first part ENTITY/... Throws
/// RunFailure naming `who` (the pipeline) when it has none.
std::size_t entity_root_body(const World& world, const std::string& entity, const std::string& who);

/// `count` points drawn uniformly (by area) over the visual meshes of the entity's bodies, in the
/// frame of body `root` at the world's current state, metres; deterministic for `seed`. Throws
/// RunFailure naming `who` when the entity has no visual mesh.
std::vector<Eigen::Vector3d> entity_surface_points(const World& world, const std::string& entity,
                                                   std::size_t root, std::size_t count,
                                                   std::uint64_t seed, const std::string& who);

}  // namespace vtr
