// The process-wide OSMesa OpenGL 4.5 core context (off-screen, CPU rasteriser).
#pragma once

#include <string>

namespace vtr {

/// Makes the process-wide context current on this thread, creating it on first use.
/// Throws std::runtime_error when OSMesa cannot provide an OpenGL 4.5 core context.
/// Rendering is single-threaded: call all GL from one thread.
void make_osmesa_context_current();

}  // namespace vtr
