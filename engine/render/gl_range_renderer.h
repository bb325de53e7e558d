// RangeRenderer on OpenGL 4.5 core through OSMesa (llvmpipe): one context per process, one
// framebuffer per camera, meshes uploaded once, a single pass writing range, incidence cosine,
// material and object id into one RGBA32F target.
#pragma once

#include <memory>

#include "engine/render/range_renderer.h"

namespace vtr {

/// Creates the GL renderer. Throws std::runtime_error when no OSMesa GL 4.5 context can be made.
std::unique_ptr<RangeRenderer> make_gl_range_renderer();

/// "GL_RENDERER | GL_VERSION" of the process-wide context (creates it if needed).
std::string gl_renderer_description();

}  // namespace vtr
