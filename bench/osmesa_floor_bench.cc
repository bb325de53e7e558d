// The floor: what Mesa's software rasteriser can do at all on this machine. A bare OpenGL 4.5
// depth-only draw of every triangle of a benchmark scene (one buffer, one draw call, back faces
// culled as every scene mesh is closed, no frustum culling, no colour, no fragment work) and a
// glReadPixels of the depth buffer.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "bench/bench_scene.h"
#include "engine/render/gl_program.h"
#include "engine/render/mesh_closure.h"
#include "engine/render/osmesa_context.h"

namespace {

using vtr::bench::BenchScene;
using vtr::bench::BenchView;

const char* const kVertexShader = R"(#version 450 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_clip_from_world;
void main() { gl_Position = u_clip_from_world * vec4(a_position, 1.0); }
)";
const char* const kFragmentShader = R"(#version 450 core
void main() {}
)";

// Standard OpenGL perspective of the pinhole (near 0.05 m, far 200 m).
Eigen::Matrix4f clip_from_optical(const vtr::PinholeCamera& c) {
  Eigen::Matrix4f p = Eigen::Matrix4f::Zero();
  const double n = c.near_m, f = c.far_m;
  p(0, 0) = static_cast<float>(2 * c.fx / c.width);
  p(0, 2) = static_cast<float>(2 * c.cx / c.width - 1);
  p(1, 1) = static_cast<float>(2 * c.fy / c.height);
  p(1, 2) = static_cast<float>(2 * c.cy / c.height - 1);
  p(2, 2) = static_cast<float>((f + n) / (f - n));
  p(2, 3) = static_cast<float>(-2 * f * n / (f - n));
  p(3, 2) = 1;
  return p;
}

void BM_FloorDepth(benchmark::State& state, const BenchView* view_case,
                   const BenchScene* scene_case) {
  const BenchView& view = *view_case;
  const BenchScene& scene = *scene_case;
  vtr::make_osmesa_context_current();
  std::vector<float> vertices;
  std::vector<std::uint32_t> indices;
  for (const auto& object : scene.objects) {  // pre-transformed to the world: one draw call
    const auto base = static_cast<std::uint32_t>(vertices.size() / 3);
    for (const auto& p : object.mesh.positions_m) {
      const Eigen::Vector3f w = (object.X_WO * p.cast<double>()).cast<float>();
      vertices.insert(vertices.end(), {w.x(), w.y(), w.z()});
    }
    // Wound counter-clockwise seen from outside, so that one cull mode serves every mesh.
    const vtr::MeshClosure closure = vtr::mesh_closure(object.mesh);
    if (!closure.closed) {
      state.SkipWithError("floor scenes must be closed meshes");
      return;
    }
    const bool flip = closure.signed_volume_m3 < 0;
    for (auto t : object.mesh.triangles) {
      if (flip) std::swap(t[1], t[2]);
      indices.insert(indices.end(), {base + t[0], base + t[1], base + t[2]});
    }
  }
  GLuint vao = 0, vbo = 0, ibo = 0, fbo = 0, depth = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
               vertices.data(), GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(0);
  glGenBuffers(1, &ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
               GL_STATIC_DRAW);
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, view.width, view.height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    state.SkipWithError("floor framebuffer incomplete");
    return;
  }
  const GLuint program = vtr::link_gl_program(kVertexShader, kFragmentShader);
  glUseProgram(program);
  const vtr::PinholeCamera camera = vtr::bench::bench_pinhole(view);
  const Eigen::Matrix4f clip_from_world =
      clip_from_optical(camera) * vtr::bench::bench_camera_pose().inverse().matrix().cast<float>();
  glUniformMatrix4fv(glGetUniformLocation(program, "u_clip_from_world"), 1, GL_FALSE,
                     clip_from_world.data());
  glViewport(0, 0, view.width, view.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CW);  // optical y down is kept in window space: the image is mirrored
  std::vector<float> readback(static_cast<std::size_t>(view.width) * view.height);
  for (auto _ : state) {
    glClear(GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT, nullptr);
    glReadPixels(0, 0, view.width, view.height, GL_DEPTH_COMPONENT, GL_FLOAT, readback.data());
    benchmark::DoNotOptimize(readback.data());
  }
  std::size_t covered = 0;
  for (float d : readback) covered += d < 1.0f;
  state.counters["triangles"] = static_cast<double>(scene.triangles);
  state.counters["covered_px"] = static_cast<double>(covered);
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  glDeleteProgram(program);
  glDeleteFramebuffers(1, &fbo);
  glDeleteRenderbuffers(1, &depth);
  glDeleteBuffers(1, &vbo);
  glDeleteBuffers(1, &ibo);
  glDeleteVertexArrays(1, &vao);
}

}  // namespace

int main(int argc, char** argv) {
  vtr::bench::register_render_cases("floor_depth", BM_FloorDepth, "floor_depth", BM_FloorDepth);
  return vtr::bench::run_benchmarks(argc, argv);
}
