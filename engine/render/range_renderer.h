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

/// The geometric (noise-free) image. Row-major, row 0 at the top.
struct IdealRangeImage {
  int width = 0;
  int height = 0;
  std::vector<float> range_m;                 ///< radial range to the first surface, m; 0 = no hit
  std::vector<float> cos_incidence;           ///< |cos| of the angle between ray and surface normal
  std::vector<std::uint16_t> material_index;  ///< renderer material index of the surface hit
  std::vector<std::uint32_t> object_id;       ///< object id of the surface hit; 0 = no hit

  /// Sizes every buffer for width x height (no-op when already that size).
  void resize(int new_width, int new_height);
};

/// Counters of the last render call.
struct RenderStats {
  std::size_t objects_drawn = 0;   ///< objects inside the frustum
  std::size_t objects_culled = 0;  ///< objects skipped by frustum culling
  double draw_s = 0;               ///< wall time to issue and finish the draws, seconds
  double readback_s = 0;           ///< wall time of the pixel readback, seconds
  double unpack_s = 0;             ///< wall time to unpack into the IdealRangeImage, seconds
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
