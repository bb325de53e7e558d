// Render views: what a sensor asks the renderer for (a camera, the image channels it needs) and
// one render job (a view at a pose, into an image). The runner turns each sensor's requests into
// views of the one renderer it owns; several jobs render in one call (a stereo pair). A new
// channel (colour, IR radiance, normals) is a new bit and a new image buffer: sensors that do not
// ask for it are unchanged.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/render/range_renderer.h"

namespace vtr {

/// Image channels a view can ask for (bit flags).
enum RenderChannel : std::uint32_t {
  kRenderRange = 1u << 0,         ///< radial range to the first surface, metres
  kRenderCosIncidence = 1u << 1,  ///< |cos| of the angle between ray and surface normal
  kRenderMaterial = 1u << 2,      ///< renderer material index of the surface
  kRenderObjectId = 1u << 3,      ///< object id of the surface (body index + 1)
};

/// Every channel of IdealRangeImage (what a range sensor uses).
inline constexpr std::uint32_t kRangeSensorChannels =
    kRenderRange | kRenderCosIncidence | kRenderMaterial | kRenderObjectId;

/// Names of the channels set in `channels` ("range, object_id").
std::string render_channel_names(std::uint32_t channels);

/// What a sensor asks for: a pinhole camera and the channels it needs.
struct RenderViewRequest {
  PinholeCamera camera;                           ///< size, intrinsics, near / far
  std::uint32_t channels = kRangeSensorChannels;  ///< RenderChannel bits
};

/// One render of a view: the view handle, its optical-frame pose now and where the image goes.
struct RenderViewJob {
  std::size_t view = 0;                                    ///< from SensorRuntime::add_render_view
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  ///< optical frame in the world, m
  IdealRangeImage* out = nullptr;                          ///< image buffers (sized by render)
};

}  // namespace vtr
