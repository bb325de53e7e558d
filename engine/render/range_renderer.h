// Rendering interface for range sensors: what a pinhole camera sees, per pixel, as radial range,
// incidence cosine, material and object. GL lives behind this interface (engine/render/ only).
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/mesh.h"

namespace vtr {

/// Pinhole camera in the optical frame (x right, y down, z forward). Pixel (row r, col c) covers
/// u in [c, c+1), v in [r, r+1); its centre ray is ((c + 0.5 - cx) / fx, (r + 0.5 - cy) / fy, 1).
struct PinholeCamera {
  int width = 0;         ///< pixels
  int height = 0;        ///< pixels
  double fx = 1.0;       ///< focal length, pixels
  double fy = 1.0;       ///< focal length, pixels
  double cx = 0.0;       ///< principal point, pixels from the left edge
  double cy = 0.0;       ///< principal point, pixels from the top edge
  double near_m = 0.01;  ///< nothing closer than this along z is drawn, metres
  double far_m = 1e4;    ///< objects wholly beyond this radial distance are culled, metres
};

/// Pinhole camera of a given size and horizontal field of view with square pixels, centred.
PinholeCamera pinhole_from_fov(int width, int height, double fov_horizontal_rad);

/// Image channels a view can ask for (bit flags).
enum RenderChannel : std::uint32_t {
  kRenderRange = 1u << 0,         ///< radial range to the first surface, metres
  kRenderCosIncidence = 1u << 1,  ///< |cos| of the angle between ray and surface normal
  kRenderMaterial = 1u << 2,      ///< renderer material index of the surface
  kRenderObjectId = 1u << 3,      ///< object id of the surface (body index + 1)
  kRenderColor = 1u << 4,         ///< linear RGB radiance of the shaded surface, W m^-2 sr^-1
  kRenderIrRadiance = 1u << 5,    ///< in-band thermal radiance leaving the surface, W m^-2 sr^-1
  kRenderNormal = 1u << 6,        ///< unit surface normal in the optical frame, facing the camera
  kRenderDepth = 1u << 7,         ///< z-depth along the optical axis, metres; 0 = no hit
};

/// Every channel of IdealRangeImage that a range sensor uses.
inline constexpr std::uint32_t kRangeSensorChannels =
    kRenderRange | kRenderCosIncidence | kRenderMaterial | kRenderObjectId;

/// The shading channels (a camera's): they need RenderViewRequest::materials and lighting.
inline constexpr std::uint32_t kShadingChannels =
    kRenderColor | kRenderIrRadiance | kRenderNormal | kRenderDepth;

/// The geometric (noise-free) image. Row-major, row 0 at the top. The range buffers are always
/// sized; the shading buffers only when their channel is asked for (else empty).
struct IdealRangeImage {
  int width = 0;
  int height = 0;
  std::vector<float> range_m;                 ///< radial range to the first surface, m; 0 = no hit
  std::vector<float> cos_incidence;           ///< |cos| of the angle between ray and surface normal
  std::vector<std::uint16_t> material_index;  ///< renderer material index of the surface hit
  std::vector<std::uint32_t> object_id;       ///< object id of the surface hit; 0 = no hit
  std::vector<float> color_rgb;    ///< kRenderColor: linear RGB radiance, 3 per pixel, W m^-2 sr^-1
  std::vector<float> ir_radiance;  ///< kRenderIrRadiance: in-band radiance, W m^-2 sr^-1
  std::vector<float> normal_optical;  ///< kRenderNormal: unit normal (x, y, z), 3 per pixel
  std::vector<float> depth_z_m;       ///< kRenderDepth: z along the optical axis, m; 0 = no hit

  /// Sizes the range buffers for width x height, and the shading buffers that `channels` asks for
  /// (the others are emptied). No-op for a buffer already that size.
  void resize(int new_width, int new_height, std::uint32_t channels = kRangeSensorChannels);
};

/// How a surface looks to the shading channels; one per renderer material index.
struct RenderMaterial {
  Eigen::Vector3f albedo_rgb{0.7f, 0.7f, 0.7f};  ///< linear diffuse albedo, 0..1 each
  float specular = 0.0f;                         ///< Blinn-Phong specular reflectance k_s, 0..1
  float shininess = 32.0f;         ///< Blinn-Phong exponent m (normalised by (m + 8) / 8 pi)
  std::uint32_t pattern = 0;       ///< 0 none, 1 checker, 2 random shapes (RenderPattern)
  float pattern_size_m = 0.05f;    ///< checker square / random-shape feature size, metres
  std::uint32_t pattern_seed = 0;  ///< seed of the random shapes
  float ir_radiance = 0.0f;        ///< in-band radiance for kRenderIrRadiance, W m^-2 sr^-1
  float ir_radiance_dark = 0.0f;   ///< with a pattern: the radiance where the pattern is darkest
                                  ///< (paints of other emissivity): mix(dark, ir_radiance, pattern)
};

/// RenderMaterial::pattern values: textures computed in the body's own frame (triplanar), so any
/// shape gets them and they move with the body.
enum RenderPattern : std::uint32_t {
  kPatternNone = 0,  ///< the plain albedo
  kPatternChecker =
      1,  ///< checker of pattern_size_m squares across the face (triplanar): albedo or 0.15 albedo
  kPatternRandomShapes = 2,  ///< seeded discs and squares of random grey levels (seed 003)
};

/// The sun and the sky for the colour channel.
struct RenderLighting {
  Eigen::Vector3d sun_direction_W{0.0, 0.0, 1.0};  ///< unit vector towards the sun, world frame
  double sun_irradiance_wpm2 = 1000.0;  ///< sun irradiance on a surface facing it, W m^-2
  double ambient_fraction = 0.2;        ///< sky irradiance as a fraction of the sun's, >= 0
};

/// What a sensor asks for: a pinhole camera, the channels it needs and, for the shading
/// channels, the materials and the light. `layers` views of the same camera (a stereo pair)
/// render in one pass.
struct RenderViewRequest {
  PinholeCamera camera;                                      ///< size, intrinsics, near / far
  std::uint32_t channels = kRangeSensorChannels;             ///< RenderChannel bits
  int layers = 1;                                            ///< 1 (mono) or 2 (stereo pair)
  std::vector<RenderMaterial> materials;                     ///< by renderer material index
  RenderLighting lighting;                                   ///< sun and sky (kRenderColor)
  Eigen::Vector3d background_rgb = Eigen::Vector3d::Zero();  ///< kRenderColor where nothing is
                                                             ///< hit (the sky), W m^-2 sr^-1
  double background_ir = 0.0;  ///< kRenderIrRadiance where nothing is hit, W m^-2 sr^-1
  int antialias_samples = 1;   ///< > 1: the colour / IR channels are multisampled (MSAA, at most
                               ///< the renderer's limit); range, ids, normals and depth never are
};

/// Counters of the last render call.
struct RenderStats {
  std::size_t objects_drawn = 0;   ///< objects inside the frustum
  std::size_t objects_culled = 0;  ///< objects skipped by frustum culling
  double draw_s = 0;               ///< wall time to issue and finish the draws, seconds
  double readback_s = 0;           ///< wall time of the pixel readback, seconds
  double unpack_s = 0;             ///< wall time to unpack into the IdealRangeImage, seconds
  std::size_t layers = 0;          ///< views drawn in the pass (2 for a stereo pair)
};

/// A scene of meshes placed as objects, seen by any number of cameras.
class RangeRenderer {
 public:
  virtual ~RangeRenderer() = default;

  /// Uploads a mesh once; returns its handle.
  virtual std::size_t add_mesh(const TriangleMesh& mesh) = 0;
  /// Places an instance of a mesh. object_id > 0 is reported in IdealRangeImage::object_id.
  virtual std::size_t add_object(std::size_t mesh, std::uint32_t object_id,
                                 std::uint16_t material_index) = 0;
  /// Moves an object: X_WO is its pose in the world (metres).
  virtual void set_object_pose(std::size_t object, const Eigen::Isometry3d& X_WO) = 0;
  /// Registers a camera (allocates its buffers once); returns its handle.
  virtual std::size_t add_camera(const PinholeCamera& camera) = 0;
  /// Renders camera `camera` placed at X_WC (pose of its optical frame in the world) into `out`.
  virtual void render(std::size_t camera, const Eigen::Isometry3d& X_WC, IdealRangeImage& out) = 0;
  /// The RenderChannel bits this renderer can produce.
  virtual std::uint32_t supported_channels() const { return kRangeSensorChannels; }
  /// Registers a view; returns its handle (shared with add_camera's). The default serves
  /// one-layer views of the range channels through add_camera; throws std::invalid_argument for
  /// anything else.
  virtual std::size_t add_view(const RenderViewRequest& request);
  /// Renders the `layers` poses of view `view` (X_WC[i] into *out[i]) in one pass. The default
  /// renders them one by one.
  virtual void render_layers(std::size_t view, const Eigen::Isometry3d* X_WC,
                             IdealRangeImage* const* out, int layers);
  /// Counters of the last render() call.
  virtual RenderStats last_stats() const = 0;
};

/// Object bookkeeping shared by the implementations: placement, poses and render counters.
class PlacedObjectRenderer : public RangeRenderer {
 public:
  std::size_t add_object(std::size_t mesh, std::uint32_t object_id,
                         std::uint16_t material_index) final;
  void set_object_pose(std::size_t object, const Eigen::Isometry3d& X_WO) final;
  RenderStats last_stats() const final { return stats_; }

 protected:
  /// One placed instance of a mesh.
  struct PlacedObject {
    std::size_t mesh = 0;                                    ///< mesh handle
    std::uint32_t object_id = 0;                             ///< reported id (> 0)
    std::uint16_t material_index = 0;                        ///< reported material
    Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();  ///< pose in the world
  };
  std::vector<PlacedObject> objects_;  ///< in add_object() order
  RenderStats stats_;                  ///< filled by render()
};

/// Bounding sphere of a mesh in its own frame (centre of the bounding box, enclosing radius).
struct BoundingSphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< metres, mesh frame
  double radius_m = 0.0;                             ///< metres
};

/// Bounding sphere of `mesh`.
BoundingSphere bounding_sphere(const TriangleMesh& mesh);

/// True when a sphere (centre in the optical frame) may be visible to the camera: inside the four
/// side planes of the frustum, in front of near_m and not wholly beyond far_m.
bool sphere_in_frustum(const PinholeCamera& camera, const Eigen::Vector3d& centre_O,
                       double radius_m);

}  // namespace vtr
