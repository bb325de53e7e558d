// Turning scenario entities into world bodies.
#pragma once

#include "engine/extensions.h"
#include "engine/scenario.h"
#include "engine/world.h"

namespace vtr {

/// Half edge of the square that stands in for an infinite plane in renderings: large enough to
/// reach past the world bounds from anywhere inside them, metres.
double plane_render_half_size_m(const WorldSpec& world);

/// Adds every entity of the scenario to the world: shape entities become one static, dynamic or
/// kinematic-scripted body named after the entity; model entities are built by their ModelType.
void spawn_entities(const Scenario& scenario, const Extensions& extensions, World& world);

}  // namespace vtr
