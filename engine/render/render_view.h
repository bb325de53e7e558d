// Render views: what a sensor asks the renderer for (a camera, the image channels it needs) and
// one render job (a view at a pose, into an image). The runner turns each sensor's requests into
// views of the one renderer it owns; the layers of a view render in one pass (a stereo pair).
// Channels (range_renderer.h) are bits with their own image buffers: sensors that do not ask for
// a channel do not pay for it.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/render/range_renderer.h"

namespace vtr {

/// Names of the channels set in `channels` ("range, object_id").
std::string render_channel_names(std::uint32_t channels);

/// One render of a view: the view handle, its optical-frame pose now and where the image goes.
/// Jobs of one view with layers 0 and 1 (a stereo pair) in one call render in one pass.
struct RenderViewJob {
  std::size_t view = 0;                                    ///< from SensorRuntime::add_render_view
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  ///< optical frame in the world, m
  IdealRangeImage* out = nullptr;                          ///< image buffers (sized by render)
  int layer = 0;                                           ///< layer of a multi-layer view
};

}  // namespace vtr
