// GLSL programs for the OSMesa context: compile, link, and say why not.
#pragma once

namespace vtr {

/// Compiles and links a vertex + fragment shader pair in the current GL context; returns the
/// program name (a GLuint). Throws std::runtime_error with the driver's log on failure.
unsigned link_gl_program(const char* vertex_source, const char* fragment_source);

}  // namespace vtr
