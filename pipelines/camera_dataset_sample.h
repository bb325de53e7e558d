// A labelled dataset sample from a camera frame: the left image, its noise-free z-depth and
// object ids, and for every labelled entity its pose in the optical frame, its model (visual
// mesh), visible pixels and box, and the silhouette of the model (BOP's mask and px_count_all).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/dataset/dataset_sample.h"
#include "engine/scenario.h"
#include "engine/world.h"
#include "interfaces/camera_frame.h"
#include "interfaces/camera_truth.h"

namespace vtr {

/// An entity that camera samples label, as one rigid object.
struct CameraLabelledEntity {
  std::string name;                             ///< entity name
  std::string category;                         ///< model type, or "shape"
  std::size_t body = 0;                         ///< body whose frame is the object frame O
  std::vector<std::uint32_t> ids;               ///< object ids of its bodies (body index + 1)
  std::shared_ptr<const TriangleMesh> model_O;  ///< its bodies' visual meshes in O, metres
};

/// The entities a camera labels: every entity of `scenario` with at least one body that has a
/// non-empty visual mesh, except the entity named `mount_entity` (the camera's carrier; an
/// "entity/part" name counts as its entity) and planes. The object frame O is the body named
/// like the entity, else its first part; the model joins the visual meshes of all the entity's
/// bodies as `world` places them now (the object is taken as rigid from then on).
std::vector<CameraLabelledEntity> camera_labelled_entities(const World& world,
                                                           const Scenario& scenario,
                                                           const std::string& mount_entity);

/// Where a mesh projects, whatever hides it.
struct MeshSilhouette {
  std::size_t pixel_count = 0;                  ///< covered pixels of the whole canvas, px
  std::optional<std::array<int, 4>> bbox_xywh;  ///< their tight box, image coordinates, px
  std::vector<std::uint8_t> mask;               ///< width * height, row-major: 1 = covered
};

/// The silhouette of `mesh_O` (metres) at pose X_SO in a pinhole camera K (row-major, OpenCV's
/// convention): pixel (row r, col c) is covered when its centre u = c, v = r lies in a
/// projected triangle (edges included). The triangles are clipped to near_m <= z <= far_m
/// first, as the renderer clips them. Counted over a canvas of 3 width x 3 height pixels with
/// the image in its middle (bop_toolkit's calc_gt_info: truncated parts count), so `bbox_xywh`
/// may reach outside the image; `mask` is the image part.
MeshSilhouette mesh_silhouette(const TriangleMesh& mesh_O, const Eigen::Isometry3d& X_SO,
                               const std::array<double, 9>& K, int width, int height, double near_m,
                               double far_m);

/// Builds the sample of `frame` (taken of `world` as it is now) from its ground truth `truth`:
/// image "left", channels "depth" (z-depth, m, NaN = nothing) and "object_id", and one label
/// per entity of `entities`. The silhouette labels (and visible_fraction, which is
/// pixel_count / silhouette_pixel_count as BOP's visib_fract) need an undistorted camera: with
/// lens distortion they are left unset and visible_fraction is NaN. `near_m` / `far_m` are the
/// camera's clip distances. Does not set index/episode/seed/randomised.
DatasetSample camera_dataset_sample(const StereoCameraFrame& frame, const CameraTruth& truth,
                                    const std::string& sensor,
                                    const std::vector<CameraLabelledEntity>& entities,
                                    const World& world, double near_m, double far_m);

}  // namespace vtr
