#define GL_GLEXT_PROTOTYPES 1
#include "engine/render/gl_program.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <stdexcept>
#include <string>

namespace vtr {
namespace {

// Throws with the driver's log when `object` (a shader or a program) reports failure; the
// getters are glGetShaderiv/glGetShaderInfoLog or glGetProgramiv/glGetProgramInfoLog.
template <class GetStatus, class GetLog>
void require_ok(GLuint object, GLenum status, GetStatus get_status, GetLog get_log,
                const char* what) {
  GLint ok = 0;
  get_status(object, status, &ok);
  if (ok) return;
  char log[2048] = "";
  get_log(object, sizeof log, nullptr, log);
  throw std::runtime_error(std::string(what) + " failed: " + log);
}

GLuint compile(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  require_ok(shader, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog, "shader compile");
  return shader;
}

}  // namespace

unsigned link_gl_program(const char* vertex_source, const char* fragment_source) {
  const GLuint program = glCreateProgram();
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_source);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_source);
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  require_ok(program, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog, "shader link");
  return program;
}

}  // namespace vtr
