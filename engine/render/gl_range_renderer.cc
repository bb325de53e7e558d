#define GL_GLEXT_PROTOTYPES 1
#include "engine/render/gl_range_renderer.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <array>
#include <chrono>
#include <stdexcept>
#include <string>

#include "engine/render/gl_program.h"
#include "engine/render/mesh_closure.h"
#include "engine/render/osmesa_context.h"

namespace vtr {
namespace {

// Object -> optical frame, then a pinhole projection with reversed, infinite-far depth.
const char* const kVertexShader = R"(#version 450 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_model_view;
uniform mat4 u_projection;
out vec3 v_position_optical;
void main() {
  vec4 p = u_model_view * vec4(a_position, 1.0);
  v_position_optical = p.xyz;
  gl_Position = u_projection * p;
}
)";

// Radial range from the optical-frame position (never from the depth buffer); the face normal
// from screen-space derivatives of that position.
const char* const kFragmentShader = R"(#version 450 core
in vec3 v_position_optical;
uniform vec2 u_ids;  // (object id, material index)
layout(location = 0) out vec4 o_range;
void main() {
  vec3 n = normalize(cross(dFdx(v_position_optical), dFdy(v_position_optical)));
  float r = length(v_position_optical);
  o_range = vec4(r, abs(dot(n, v_position_optical / r)), u_ids.y, u_ids.x);
}
)";

using Matrix4f = Eigen::Matrix<float, 4, 4, Eigen::ColMajor>;

// Optical frame -> clip space: x_ndc = 2u/W - 1, y_ndc = 2v/H - 1 (so GL row 0 is image row 0),
// depth = near / z in (0, 1] with glClipControl(ZERO_TO_ONE) and GL_GREATER.
Matrix4f projection(const PinholeCamera& c) {
  Matrix4f p = Matrix4f::Zero();
  p(0, 0) = static_cast<float>(2.0 * c.fx / c.width);
  p(0, 2) = static_cast<float>(2.0 * c.cx / c.width - 1.0);
  p(1, 1) = static_cast<float>(2.0 * c.fy / c.height);
  p(1, 2) = static_cast<float>(2.0 * c.cy / c.height - 1.0);
  p(2, 3) = static_cast<float>(c.near_m);
  p(3, 2) = 1.0f;
  return p;
}

class GlRangeRenderer final : public PlacedObjectRenderer {
 public:
  GlRangeRenderer() {
    make_osmesa_context_current();
    // Not exported by libOSMesa under its name: fetch the GL 4.5 entry point.
    clip_control_ = reinterpret_cast<PFNGLCLIPCONTROLPROC>(OSMesaGetProcAddress("glClipControl"));
    if (clip_control_ == nullptr) throw std::runtime_error("OSMesa lacks glClipControl (GL 4.5)");
    program_ = link_gl_program(kVertexShader, kFragmentShader);
    u_model_view_ = glGetUniformLocation(program_, "u_model_view");
    u_projection_ = glGetUniformLocation(program_, "u_projection");
    u_ids_ = glGetUniformLocation(program_, "u_ids");
  }

  ~GlRangeRenderer() override {
    make_osmesa_context_current();
    for (auto& m : meshes_) {
      glDeleteVertexArrays(1, &m.vao);
      glDeleteBuffers(1, &m.vertices);
      glDeleteBuffers(1, &m.indices);
    }
    for (auto& c : cameras_) {
      glDeleteFramebuffers(1, &c.fbo);
      glDeleteTextures(1, &c.color);
      glDeleteRenderbuffers(1, &c.depth);
    }
    glDeleteProgram(program_);
  }

  std::size_t add_mesh(const TriangleMesh& mesh) override {
    make_osmesa_context_current();
    Mesh m;
    m.bounds = bounding_sphere(mesh);
    // A closed mesh never shows its back faces from outside: skip them (half the triangles).
    const MeshClosure closure = mesh_closure(mesh);
    if (closure.closed) m.cull_face = closure.signed_volume_m3 > 0 ? GL_BACK : GL_FRONT;
    m.index_count = static_cast<GLsizei>(mesh.triangles.size() * 3);
    glGenVertexArrays(1, &m.vao);
    glBindVertexArray(m.vao);
    glGenBuffers(1, &m.vertices);
    glBindBuffer(GL_ARRAY_BUFFER, m.vertices);
    glBufferData(GL_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(mesh.positions_m.size() * sizeof(float) * 3),
                 mesh.positions_m.data(), GL_STATIC_DRAW);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector3f), nullptr);
    glEnableVertexAttribArray(0);
    glGenBuffers(1, &m.indices);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.indices);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(mesh.triangles.size() * sizeof(std::uint32_t) * 3),
                 mesh.triangles.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    meshes_.push_back(m);
    return meshes_.size() - 1;
  }

  std::size_t add_camera(const PinholeCamera& camera) override {
    make_osmesa_context_current();
    Camera c;
    c.model = camera;
    c.projection = projection(camera);
    glGenFramebuffers(1, &c.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, c.fbo);
    glGenTextures(1, &c.color);
    glBindTexture(GL_TEXTURE_2D, c.color);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA32F, camera.width, camera.height);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, c.color, 0);
    glGenRenderbuffers(1, &c.depth);
    glBindRenderbuffer(GL_RENDERBUFFER, c.depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, camera.width, camera.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, c.depth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("range framebuffer incomplete");
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    c.readback.resize(static_cast<std::size_t>(camera.width) * camera.height * 4);
    cameras_.push_back(std::move(c));
    return cameras_.size() - 1;
  }

  void render(std::size_t camera_index, const Eigen::Isometry3d& X_WC,
              IdealRangeImage& out) override {
    using Clock = std::chrono::steady_clock;
    const Clock::time_point start = Clock::now();
    make_osmesa_context_current();
    Camera& camera = cameras_[camera_index];
    const PinholeCamera& model = camera.model;
    glBindFramebuffer(GL_FRAMEBUFFER, camera.fbo);
    glViewport(0, 0, model.width, model.height);
    clip_control_(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    // The projection keeps the optical frame's y-down rows, which mirrors window space: a face
    // wound counter-clockwise seen from the camera is clockwise on screen.
    glFrontFace(GL_CW);
    glClearColor(0.f, 0.f, 0.f, 0.f);
    glClearDepth(0.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glUseProgram(program_);
    glUniformMatrix4fv(u_projection_, 1, GL_FALSE, camera.projection.data());
    const Eigen::Isometry3d X_CW = X_WC.inverse();
    stats_ = {};
    for (const PlacedObject& object : objects_) {
      const Mesh& mesh = meshes_[object.mesh];
      // Compose in double so that large world coordinates keep their precision.
      const Eigen::Isometry3d X_CO = X_CW * object.X_WO;
      if (!sphere_in_frustum(model, X_CO * mesh.bounds.centre, mesh.bounds.radius_m)) {
        ++stats_.objects_culled;
        continue;
      }
      ++stats_.objects_drawn;
      // Within near_m of its bounding sphere the camera may be inside the solid, or the near
      // plane may cut it open: draw both sides.
      const bool outside = (X_CO * mesh.bounds.centre).norm() > mesh.bounds.radius_m + model.near_m;
      if (mesh.cull_face != GL_NONE && outside) {
        glEnable(GL_CULL_FACE);
        glCullFace(mesh.cull_face);
      } else {
        glDisable(GL_CULL_FACE);
      }
      const Matrix4f model_view = X_CO.matrix().cast<float>();
      glUniformMatrix4fv(u_model_view_, 1, GL_FALSE, model_view.data());
      glUniform2f(u_ids_, static_cast<float>(object.object_id),
                  static_cast<float>(object.material_index));
      glBindVertexArray(mesh.vao);
      glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
    }
    glBindVertexArray(0);
    glFinish();  // the readback waits for the rasteriser anyway: this only splits the timing
    const Clock::time_point drawn = Clock::now();
    glReadPixels(0, 0, model.width, model.height, GL_RGBA, GL_FLOAT, camera.readback.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    const Clock::time_point read = Clock::now();
    out.resize(model.width, model.height);
    const std::size_t n = out.range_m.size();
    const float* px = camera.readback.data();
    for (std::size_t i = 0; i < n; ++i, px += 4) {
      out.range_m[i] = px[0];
      out.cos_incidence[i] = px[1];
      out.material_index[i] = static_cast<std::uint16_t>(px[2]);
      out.object_id[i] = static_cast<std::uint32_t>(px[3]);
    }
    stats_.draw_s = std::chrono::duration<double>(drawn - start).count();
    stats_.readback_s = std::chrono::duration<double>(read - drawn).count();
    stats_.unpack_s = std::chrono::duration<double>(Clock::now() - read).count();
  }

 private:
  struct Mesh {
    GLuint vao = 0, vertices = 0, indices = 0;
    GLsizei index_count = 0;
    BoundingSphere bounds;
    GLenum cull_face = GL_NONE;  ///< GL_BACK or GL_FRONT for a closed mesh, else GL_NONE
  };
  struct Camera {
    PinholeCamera model;
    Matrix4f projection;
    GLuint fbo = 0, color = 0, depth = 0;
    std::vector<float> readback;
  };

  PFNGLCLIPCONTROLPROC clip_control_ = nullptr;
  GLuint program_ = 0;
  GLint u_model_view_ = -1, u_projection_ = -1, u_ids_ = -1;
  std::vector<Mesh> meshes_;
  std::vector<Camera> cameras_;
};

}  // namespace

std::unique_ptr<RangeRenderer> make_gl_range_renderer() {
  return std::make_unique<GlRangeRenderer>();
}

std::string gl_renderer_description() {
  make_osmesa_context_current();
  return std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + " | " +
         reinterpret_cast<const char*>(glGetString(GL_VERSION));
}

}  // namespace vtr
