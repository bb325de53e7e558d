#define GL_GLEXT_PROTOTYPES 1
#include "engine/render/gl_range_renderer.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <stdexcept>
#include <string>

#include "engine/render/gl_program.h"
#include "engine/render/mesh_closure.h"
#include "engine/render/osmesa_context.h"
#include "engine/render/srgb.h"

namespace vtr {
namespace {

// Object -> optical frame of the instance's layer (a stereo pair is one draw with two instances,
// one per layer), then a pinhole projection with reversed, infinite-far depth.
const char* const kVertexShader = R"(#version 450 core
#extension GL_ARB_shader_viewport_layer_array : require
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec2 a_uv;
uniform mat4 u_model_view[2];
uniform mat4 u_projection;
out vec3 v_position_optical;
out vec3 v_position_object;
out vec2 v_uv;
flat out int v_layer;
void main() {
  vec4 p = u_model_view[gl_InstanceID] * vec4(a_position, 1.0);
  v_position_optical = p.xyz;
  v_position_object = a_position;
  v_uv = a_uv;
  v_layer = gl_InstanceID;
  gl_Layer = gl_InstanceID;
  gl_Position = u_projection * p;
}
)";

// Output 0: radial range from the optical-frame position (never from the depth buffer) and the
// face normal from screen-space derivatives of that position; ids. Outputs 1 and 2 (the shading
// channels, only when the view asked for them): linear RGB radiance (Lambert + normalised
// Blinn-Phong under a sun and an ambient sky, RenderMaterial's pattern in the object frame, times
// a textured mesh part's base colour: factor * its texture, linearised before upload),
// in-band IR radiance (never textured), the camera-facing normal and the z-depth.
const char* const kFragmentShader = R"(#version 450 core
in vec3 v_position_optical;
in vec3 v_position_object;
in vec2 v_uv;
flat in int v_layer;
uniform vec2 u_ids;  // (object id, material index)
uniform bool u_shading;
uniform vec3 u_sun_optical[2];  // unit vector towards the sun, per layer
uniform float u_sun_irradiance;
uniform float u_ambient;
uniform vec3 u_albedo;
uniform float u_specular;
uniform float u_shininess;
uniform uint u_pattern;
uniform float u_pattern_size;
uniform uint u_pattern_seed;
uniform float u_ir;
uniform float u_ir_dark;
uniform bool u_has_base;  // a textured mesh's part: its base colour multiplies the albedo
uniform vec3 u_base_color;
uniform bool u_textured;
uniform sampler2D u_base_texture;  // linear RGB (GL_RGB16F)
layout(location = 0) out vec4 o_range;
layout(location = 1) out vec4 o_color;
layout(location = 2) out vec4 o_normal;

const float kPi = 3.14159265358979;

uint mix_hash(uint h) {
  h ^= h >> 16; h *= 0x7feb352du; h ^= h >> 15; h *= 0x846ca68bu; h ^= h >> 16;
  return h;
}
uint cell_hash(ivec3 c, uint seed) {
  uint h = mix_hash(seed * 0x9e3779b9u + 0x632be5abu);
  h = mix_hash(h ^ uint(c.x) * 0x8da6b343u);
  h = mix_hash(h ^ uint(c.y) * 0xd8163841u);
  return mix_hash(h ^ uint(c.z) * 0xcb1ab31fu);
}
float unit(uint h) { return float(h >> 8) * (1.0 / 16777216.0); }

// Seed 003's pseudo receiver texture: discs and squares of random grey levels on a grey ground,
// one candidate shape per cell of feature size, the highest-ranked covering shape wins.
float random_shapes(vec2 q, int axis, uint seed) {
  ivec2 cell = ivec2(floor(q));
  float level = 0.45;
  uint best = 0u;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      ivec2 c = cell + ivec2(dx, dy);
      uint h = cell_hash(ivec3(c, axis), seed);
      vec2 centre = vec2(c) + vec2(unit(h), unit(mix_hash(h + 1u)));
      float radius = 0.3 + 0.5 * unit(mix_hash(h + 2u));
      vec2 d = abs(q - centre);
      bool square = (mix_hash(h + 3u) & 1u) == 1u;
      bool inside = square ? max(d.x, d.y) < radius : dot(d, d) < radius * radius;
      uint rank = mix_hash(h + 4u) | 1u;
      if (inside && rank > best) {
        best = rank;
        level = 0.08 + 0.92 * unit(mix_hash(h + 5u));
      }
    }
  }
  return level;
}

float pattern_factor(vec3 p, vec3 n) {
  if (u_pattern == 0u) return 1.0;
  vec3 a = abs(n);
  int axis = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
  vec3 q = p / u_pattern_size;
  // Both patterns in the plane of the face's dominant axis (triplanar): a face lying on a cell
  // boundary does not flicker between two cells.
  vec2 uv = axis == 0 ? q.yz : (axis == 1 ? q.xz : q.xy);
  if (u_pattern == 1u) {
    ivec2 c = ivec2(floor(uv));
    return ((c.x + c.y) & 1) == 0 ? 1.0 : 0.15;
  }
  return random_shapes(uv, axis, u_pattern_seed);
}

void main() {
  vec3 n = normalize(cross(dFdx(v_position_optical), dFdy(v_position_optical)));
  float r = length(v_position_optical);
  vec3 to_camera = -v_position_optical / r;
  o_range = vec4(r, abs(dot(n, to_camera)), u_ids.y, u_ids.x);
  if (!u_shading) return;
  if (dot(n, to_camera) < 0.0) n = -n;
  vec3 n_object = cross(dFdx(v_position_object), dFdy(v_position_object));
  float pattern = pattern_factor(v_position_object, n_object);
  vec3 albedo = u_albedo * pattern;
  if (u_has_base) {
    vec3 base = u_base_color;
    if (u_textured) base *= texture(u_base_texture, v_uv).rgb;
    albedo *= base;
  }
  vec3 s = u_sun_optical[v_layer];
  float cos_sun = max(dot(n, s), 0.0);
  vec3 radiance = albedo / kPi * u_sun_irradiance * (cos_sun + u_ambient);
  if (cos_sun > 0.0 && u_specular > 0.0) {
    vec3 h = normalize(s + to_camera);
    float lobe = (u_shininess + 8.0) / (8.0 * kPi) * pow(max(dot(n, h), 0.0), u_shininess);
    radiance += vec3(u_specular * lobe * u_sun_irradiance * cos_sun);
  }
  o_color = vec4(radiance, mix(u_ir_dark, u_ir, pattern));
  o_normal = vec4(n, v_position_optical.z);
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
    const auto at = [this](const char* name) { return glGetUniformLocation(program_, name); };
    u_model_view_ = at("u_model_view");
    u_projection_ = at("u_projection");
    u_ids_ = at("u_ids");
    u_shading_ = at("u_shading");
    u_sun_optical_ = at("u_sun_optical");
    u_sun_irradiance_ = at("u_sun_irradiance");
    u_ambient_ = at("u_ambient");
    u_albedo_ = at("u_albedo");
    u_specular_ = at("u_specular");
    u_shininess_ = at("u_shininess");
    u_pattern_ = at("u_pattern");
    u_pattern_size_ = at("u_pattern_size");
    u_pattern_seed_ = at("u_pattern_seed");
    u_ir_ = at("u_ir");
    u_ir_dark_ = at("u_ir_dark");
    u_has_base_ = at("u_has_base");
    u_base_color_ = at("u_base_color");
    u_textured_ = at("u_textured");
    glUseProgram(program_);
    glUniform1i(at("u_base_texture"), 0);  // texture unit 0
    glUseProgram(0);
  }

  ~GlRangeRenderer() override {
    make_osmesa_context_current();
    for (auto& m : meshes_) {
      glDeleteVertexArrays(1, &m.vao);
      glDeleteBuffers(1, &m.vertices);
      glDeleteBuffers(1, &m.indices);
      glDeleteBuffers(1, &m.uvs);
      glDeleteTextures(static_cast<GLsizei>(m.textures.size()), m.textures.data());
    }
    for (auto& c : cameras_) {
      glDeleteFramebuffers(1, &c.fbo);
      glDeleteTextures(static_cast<GLsizei>(c.color.size()), c.color.data());
      glDeleteTextures(1, &c.depth);
      glDeleteFramebuffers(1, &c.msaa_fbo);
      glDeleteFramebuffers(1, &c.resolve_fbo);
      glDeleteFramebuffers(1, &c.resolve_read_fbo);
      glDeleteTextures(1, &c.msaa_color);
      glDeleteTextures(1, &c.msaa_depth);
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
    if (!mesh.parts.empty()) upload_textured_parts(mesh, m);
    glBindVertexArray(0);
    meshes_.push_back(m);
    return meshes_.size() - 1;
  }

  std::size_t add_camera(const PinholeCamera& camera) override {
    RenderViewRequest request;
    request.camera = camera;
    return add_view(request);
  }

  std::uint32_t supported_channels() const override {
    return kRangeSensorChannels | kShadingChannels;
  }

  std::size_t add_view(const RenderViewRequest& request) override {
    if (request.layers < 1 || request.layers > kMaxLayers) {
      throw std::invalid_argument("a render view has 1 or 2 layers");
    }
    make_osmesa_context_current();
    const PinholeCamera& camera = request.camera;
    Camera c;
    c.model = camera;
    c.projection = projection(camera);
    c.layers = request.layers;
    c.shading = (request.channels & kShadingChannels) != 0;
    c.materials = request.materials;
    c.lighting = request.lighting;
    c.background = {static_cast<float>(request.background_rgb.x()),
                    static_cast<float>(request.background_rgb.y()),
                    static_cast<float>(request.background_rgb.z()),
                    static_cast<float>(request.background_ir)};
    glGenFramebuffers(1, &c.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, c.fbo);
    // Layered attachments: layer i is view i; the range image, then (shading) colour + IR and
    // normal + depth.
    c.color.resize(c.shading ? 3 : 1);
    glGenTextures(static_cast<GLsizei>(c.color.size()), c.color.data());
    std::vector<GLenum> draw_buffers;
    for (std::size_t i = 0; i < c.color.size(); ++i) {
      glBindTexture(GL_TEXTURE_2D_ARRAY, c.color[i]);
      glTexStorage3D(GL_TEXTURE_2D_ARRAY, 1, GL_RGBA32F, camera.width, camera.height, c.layers);
      const GLenum attachment = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i);
      glFramebufferTexture(GL_FRAMEBUFFER, attachment, c.color[i], 0);
      draw_buffers.push_back(attachment);
    }
    glDrawBuffers(static_cast<GLsizei>(draw_buffers.size()), draw_buffers.data());
    glGenTextures(1, &c.depth);
    glBindTexture(GL_TEXTURE_2D_ARRAY, c.depth);
    glTexStorage3D(GL_TEXTURE_2D_ARRAY, 1, GL_DEPTH_COMPONENT32F, camera.width, camera.height,
                   c.layers);
    glFramebufferTexture(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, c.depth, 0);
    glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("range framebuffer incomplete");
    }
    if (c.shading && request.antialias_samples > 1) {
      GLint max_samples = 1;
      glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
      const GLsizei samples = std::min<GLsizei>(request.antialias_samples, max_samples);
      glGenFramebuffers(1, &c.msaa_fbo);
      glBindFramebuffer(GL_FRAMEBUFFER, c.msaa_fbo);
      glGenTextures(1, &c.msaa_color);
      glBindTexture(GL_TEXTURE_2D_MULTISAMPLE_ARRAY, c.msaa_color);
      glTexStorage3DMultisample(GL_TEXTURE_2D_MULTISAMPLE_ARRAY, samples, GL_RGBA32F, camera.width,
                                camera.height, c.layers, GL_TRUE);
      glFramebufferTexture(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, c.msaa_color, 0);
      glGenTextures(1, &c.msaa_depth);
      glBindTexture(GL_TEXTURE_2D_MULTISAMPLE_ARRAY, c.msaa_depth);
      glTexStorage3DMultisample(GL_TEXTURE_2D_MULTISAMPLE_ARRAY, samples, GL_DEPTH_COMPONENT32F,
                                camera.width, camera.height, c.layers, GL_TRUE);
      glFramebufferTexture(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, c.msaa_depth, 0);
      glBindTexture(GL_TEXTURE_2D_MULTISAMPLE_ARRAY, 0);
      const GLenum msaa_buffers[3] = {GL_NONE, GL_COLOR_ATTACHMENT1, GL_NONE};
      glDrawBuffers(3, msaa_buffers);
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        throw std::runtime_error("multisampled colour framebuffer incomplete");
      }
      glGenFramebuffers(1, &c.resolve_fbo);
      glGenFramebuffers(1, &c.resolve_read_fbo);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    c.readback.resize(c.color.size());
    for (auto& buffer : c.readback) {
      buffer.resize(static_cast<std::size_t>(camera.width) * camera.height * 4 * c.layers);
    }
    c.channels = kRangeSensorChannels | (request.channels & kShadingChannels);
    cameras_.push_back(std::move(c));
    return cameras_.size() - 1;
  }

  void render(std::size_t camera_index, const Eigen::Isometry3d& X_WC,
              IdealRangeImage& out) override {
    IdealRangeImage* outs[1] = {&out};
    render_layers(camera_index, &X_WC, outs, 1);
  }

  void render_layers(std::size_t camera_index, const Eigen::Isometry3d* X_WC,
                     IdealRangeImage* const* out, int layers) override {
    using Clock = std::chrono::steady_clock;
    const Clock::time_point start = Clock::now();
    make_osmesa_context_current();
    Camera& camera = cameras_[camera_index];
    if (layers != camera.layers) throw std::invalid_argument("render: wrong number of layers");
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
    if (camera.shading) glClearBufferfv(GL_COLOR, 1, camera.background.data());
    glUseProgram(program_);
    glUniformMatrix4fv(u_projection_, 1, GL_FALSE, camera.projection.data());
    glUniform1i(u_shading_, camera.shading ? 1 : 0);
    std::array<Eigen::Isometry3d, kMaxLayers> X_CW;
    for (int i = 0; i < layers; ++i) X_CW[i] = X_WC[i].inverse();
    if (camera.shading) {
      std::array<float, 3 * kMaxLayers> sun{};
      for (int i = 0; i < layers; ++i) {
        const Eigen::Vector3f s =
            (X_CW[i].linear() * camera.lighting.sun_direction_W.normalized()).cast<float>();
        for (int k = 0; k < 3; ++k) sun[3 * i + k] = s[k];
      }
      glUniform3fv(u_sun_optical_, layers, sun.data());
      glUniform1f(u_sun_irradiance_, static_cast<float>(camera.lighting.sun_irradiance_wpm2));
      glUniform1f(u_ambient_, static_cast<float>(camera.lighting.ambient_fraction));
    }
    stats_ = {};
    stats_.layers = static_cast<std::size_t>(layers);
    draw_objects(camera, X_CW, layers, true);
    if (camera.msaa_fbo != 0) {
      // The colour again into the multisampled layers, resolved onto attachment 1; range, ids,
      // normals and depth keep their single-sample values.
      while (glGetError() != GL_NO_ERROR) {
      }
      glBindFramebuffer(GL_FRAMEBUFFER, camera.msaa_fbo);
      glClear(GL_DEPTH_BUFFER_BIT);
      glClearBufferfv(GL_COLOR, 1, camera.background.data());  // edges blend with the sky
      draw_objects(camera, X_CW, layers, false);
      // Resolve layer by layer through two single-layer framebuffers (a framebuffer cannot mix
      // layered and single-layer attachments).
      for (int layer = 0; layer < layers; ++layer) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, camera.resolve_read_fbo);
        glFramebufferTextureLayer(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, camera.msaa_color, 0,
                                  layer);
        glReadBuffer(GL_COLOR_ATTACHMENT0);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, camera.resolve_fbo);
        glFramebufferTextureLayer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, camera.color[1], 0,
                                  layer);
        glDrawBuffer(GL_COLOR_ATTACHMENT0);
        glBlitFramebuffer(0, 0, model.width, model.height, 0, 0, model.width, model.height,
                          GL_COLOR_BUFFER_BIT, GL_NEAREST);
      }
      if (glGetError() != GL_NO_ERROR) throw std::runtime_error("the MSAA resolve failed");
      glBindFramebuffer(GL_FRAMEBUFFER, camera.fbo);
    }
    glBindVertexArray(0);
    glFinish();  // the readback waits for the rasteriser anyway: this only splits the timing
    const Clock::time_point drawn = Clock::now();
    for (std::size_t i = 0; i < camera.color.size(); ++i) {
      glBindTexture(GL_TEXTURE_2D_ARRAY, camera.color[i]);
      glGetTexImage(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA, GL_FLOAT, camera.readback[i].data());
    }
    glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    const Clock::time_point read = Clock::now();
    const std::size_t n = static_cast<std::size_t>(model.width) * model.height;
    for (int layer = 0; layer < layers; ++layer) {
      IdealRangeImage& image = *out[layer];
      image.resize(model.width, model.height, camera.channels);
      const float* px = camera.readback[0].data() + n * 4 * static_cast<std::size_t>(layer);
      for (std::size_t i = 0; i < n; ++i, px += 4) {
        image.range_m[i] = px[0];
        image.cos_incidence[i] = px[1];
        image.material_index[i] = static_cast<std::uint16_t>(px[2]);
        image.object_id[i] = static_cast<std::uint32_t>(px[3]);
      }
      if (camera.shading) unpack_shading(camera, layer, n, image);
    }
    stats_.draw_s = std::chrono::duration<double>(drawn - start).count();
    stats_.readback_s = std::chrono::duration<double>(read - drawn).count();
    stats_.unpack_s = std::chrono::duration<double>(Clock::now() - read).count();
  }

 private:
  static constexpr int kMaxLayers = 2;
  /// A run of a textured mesh's triangles with one base colour.
  struct DrawPart {
    const void* first_index = nullptr;  ///< byte offset into the index buffer
    GLsizei index_count = 0;
    Eigen::Vector3f base_color{1.0f, 1.0f, 1.0f};  ///< linear factor
    GLuint texture = 0;                            ///< 0: the factor alone
  };
  struct Mesh {
    GLuint vao = 0, vertices = 0, indices = 0;
    GLsizei index_count = 0;
    GLuint uvs = 0;                ///< textured mesh: texture coordinates (attribute 1)
    std::vector<GLuint> textures;  ///< textured mesh: GL_SRGB8 textures, mipmapped
    std::vector<DrawPart> parts;   ///< textured mesh: one draw each when shading; else empty
    BoundingSphere bounds;
    GLenum cull_face = GL_NONE;  ///< GL_BACK or GL_FRONT for a closed mesh, else GL_NONE
  };
  struct Camera {
    PinholeCamera model;
    Matrix4f projection;
    int layers = 1;
    bool shading = false;
    std::uint32_t channels = kRangeSensorChannels;
    std::vector<RenderMaterial> materials;
    RenderLighting lighting;
    std::array<float, 4> background{};  ///< colour + IR where nothing is hit
    GLuint fbo = 0, depth = 0;
    std::vector<GLuint> color;                            ///< layered RGBA32F attachments
    GLuint msaa_fbo = 0, msaa_color = 0, msaa_depth = 0;  ///< antialiasing: the colour pass
    GLuint resolve_fbo = 0, resolve_read_fbo = 0;         ///< antialiasing: the resolve
    std::vector<std::vector<float>> readback;             ///< one per attachment, all layers
  };

  // One draw per visible object, both layers at once (instances); `count` updates the stats.
  void draw_objects(const Camera& camera, const std::array<Eigen::Isometry3d, kMaxLayers>& X_CW,
                    int layers, bool count) {
    const PinholeCamera& model = camera.model;
    for (const PlacedObject& object : objects_) {
      const Mesh& mesh = meshes_[object.mesh];
      // Compose in double so that large world coordinates keep their precision.
      std::array<Eigen::Isometry3d, kMaxLayers> X_CO;
      bool visible = false, outside = true;
      for (int i = 0; i < layers; ++i) {
        X_CO[i] = X_CW[i] * object.X_WO;
        const Eigen::Vector3d centre = X_CO[i] * mesh.bounds.centre;
        visible = visible || sphere_in_frustum(model, centre, mesh.bounds.radius_m);
        // Within near_m of its bounding sphere the camera may be inside the solid, or the near
        // plane may cut it open: draw both sides.
        outside = outside && centre.norm() > mesh.bounds.radius_m + model.near_m;
      }
      if (!visible) {
        if (count) ++stats_.objects_culled;
        continue;
      }
      if (count) ++stats_.objects_drawn;
      if (mesh.cull_face != GL_NONE && outside) {
        glEnable(GL_CULL_FACE);
        glCullFace(mesh.cull_face);
      } else {
        glDisable(GL_CULL_FACE);
      }
      std::array<float, 16 * kMaxLayers> model_view{};
      for (int i = 0; i < layers; ++i) {
        const Matrix4f m = X_CO[i].matrix().cast<float>();
        std::copy(m.data(), m.data() + 16, model_view.begin() + 16 * i);
      }
      glUniformMatrix4fv(u_model_view_, layers, GL_FALSE, model_view.data());
      glUniform2f(u_ids_, static_cast<float>(object.object_id),
                  static_cast<float>(object.material_index));
      if (camera.shading) set_material_uniforms(camera, object.material_index);
      glBindVertexArray(mesh.vao);
      if (!camera.shading || mesh.parts.empty()) {
        if (camera.shading) glUniform1i(u_has_base_, 0);
        glDrawElementsInstanced(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr, layers);
        continue;
      }
      glUniform1i(u_has_base_, 1);
      glActiveTexture(GL_TEXTURE0);
      for (const DrawPart& part : mesh.parts) {
        glUniform3f(u_base_color_, part.base_color.x(), part.base_color.y(), part.base_color.z());
        glUniform1i(u_textured_, part.texture != 0 ? 1 : 0);
        glBindTexture(GL_TEXTURE_2D, part.texture);
        glDrawElementsInstanced(GL_TRIANGLES, part.index_count, GL_UNSIGNED_INT, part.first_index,
                                layers);
      }
      glBindTexture(GL_TEXTURE_2D, 0);
    }
    glBindVertexArray(0);
  }

  // A textured mesh (its VAO bound): texture coordinates as attribute 1, each texture as a
  // mipmapped GL_RGB16F texture of linear values (srgb_to_linear on the CPU, exact to half-float
  // precision, where GL_SRGB8 decoding in llvmpipe is off by up to 2 % in dark texels), filtered
  // and mipmapped in linear space, with its sampler's wrap and filters; and the draw parts.
  static void upload_textured_parts(const TriangleMesh& mesh, Mesh& m) {
    glGenBuffers(1, &m.uvs);
    glBindBuffer(GL_ARRAY_BUFFER, m.uvs);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.uvs.size() * sizeof(float) * 2),
                 mesh.uvs.data(), GL_STATIC_DRAW);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector2f), nullptr);
    glEnableVertexAttribArray(1);
    m.textures.resize(mesh.textures.size());
    glGenTextures(static_cast<GLsizei>(m.textures.size()), m.textures.data());
    std::array<float, 256> linear{};
    for (int v = 0; v < 256; ++v) linear[v] = srgb_to_linear(static_cast<std::uint8_t>(v));
    std::vector<float> rows;  // at most about 1M texels converted at a time
    for (std::size_t i = 0; i < mesh.textures.size(); ++i) {
      const MeshTexture& t = mesh.textures[i];
      GLsizei levels = 1;
      while ((std::max(t.width, t.height) >> levels) > 0) ++levels;
      glBindTexture(GL_TEXTURE_2D, m.textures[i]);
      glTexStorage2D(GL_TEXTURE_2D, levels, GL_RGB16F, t.width, t.height);
      const int chunk = std::max(1, (1 << 20) / t.width);
      for (int row = 0; row < t.height; row += chunk) {
        const int count = std::min(chunk, t.height - row);
        const std::size_t begin = static_cast<std::size_t>(row) * t.width * 3;
        rows.resize(static_cast<std::size_t>(count) * t.width * 3);
        for (std::size_t k = 0; k < rows.size(); ++k) rows[k] = linear[t.srgb_rgb[begin + k]];
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, row, t.width, count, GL_RGB, GL_FLOAT, rows.data());
      }
      glGenerateMipmap(GL_TEXTURE_2D);
      // MeshTexture numbers wrap modes and filters as GL does.
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, t.wrap_s);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, t.wrap_t);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, t.mag_filter);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, t.min_filter);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    for (const MeshPart& part : mesh.parts) {
      const MeshMaterial& material = mesh.materials[part.material];
      DrawPart d;
      d.first_index =
          reinterpret_cast<const void*>(part.first_triangle * 3 * sizeof(std::uint32_t));
      d.index_count = static_cast<GLsizei>(part.triangle_count * 3);
      d.base_color = material.base_color_factor;
      if (material.base_color_texture >= 0)
        d.texture = m.textures[static_cast<std::size_t>(material.base_color_texture)];
      m.parts.push_back(d);
    }
  }

  void set_material_uniforms(const Camera& camera, std::uint16_t material_index) const {
    static const RenderMaterial kDefault{};
    const RenderMaterial& m =
        material_index < camera.materials.size() ? camera.materials[material_index] : kDefault;
    glUniform3f(u_albedo_, m.albedo_rgb.x(), m.albedo_rgb.y(), m.albedo_rgb.z());
    glUniform1f(u_specular_, m.specular);
    glUniform1f(u_shininess_, m.shininess);
    glUniform1ui(u_pattern_, m.pattern);
    glUniform1f(u_pattern_size_, m.pattern_size_m);
    glUniform1ui(u_pattern_seed_, m.pattern_seed);
    glUniform1f(u_ir_, m.ir_radiance);
    glUniform1f(u_ir_dark_, m.pattern == kPatternNone ? m.ir_radiance : m.ir_radiance_dark);
  }

  static void unpack_shading(const Camera& camera, int layer, std::size_t n,
                             IdealRangeImage& image) {
    const std::size_t offset = n * 4 * static_cast<std::size_t>(layer);
    const float* color = camera.readback[1].data() + offset;
    const float* normal = camera.readback[2].data() + offset;
    const bool want_color = !image.color_rgb.empty(), want_ir = !image.ir_radiance.empty();
    const bool want_normal = !image.normal_optical.empty(), want_depth = !image.depth_z_m.empty();
    for (std::size_t i = 0; i < n; ++i, color += 4, normal += 4) {
      if (want_color) std::copy(color, color + 3, image.color_rgb.begin() + 3 * i);
      if (want_ir) image.ir_radiance[i] = color[3];
      if (want_normal) std::copy(normal, normal + 3, image.normal_optical.begin() + 3 * i);
      if (want_depth) image.depth_z_m[i] = normal[3];
    }
  }

  PFNGLCLIPCONTROLPROC clip_control_ = nullptr;
  GLuint program_ = 0;
  GLint u_model_view_ = -1, u_projection_ = -1, u_ids_ = -1, u_shading_ = -1;
  GLint u_sun_optical_ = -1, u_sun_irradiance_ = -1, u_ambient_ = -1, u_albedo_ = -1;
  GLint u_specular_ = -1, u_shininess_ = -1, u_pattern_ = -1, u_pattern_size_ = -1;
  GLint u_pattern_seed_ = -1, u_ir_ = -1, u_ir_dark_ = -1;
  GLint u_has_base_ = -1, u_base_color_ = -1, u_textured_ = -1;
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
