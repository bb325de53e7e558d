// RangeRenderer by brute-force ray casting on the CPU: every pixel-centre ray against every
// triangle (Moller-Trumbore). Slow and exact; the test double for sensor logic and the
// independent reference for the GL renderer. Range channels only (kRangeSensorChannels): the
// shading channels, and so mesh textures (TriangleMesh::parts), are the GL renderer's alone.
#pragma once

#include <memory>

#include "engine/render/range_renderer.h"

namespace vtr {

/// Creates the ray-casting renderer.
std::unique_ptr<RangeRenderer> make_raycast_range_renderer();

}  // namespace vtr
