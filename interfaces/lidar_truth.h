// Ground truth of a flash-LiDAR frame: what the simulator knows and a real camera does not. Kept
// apart from FlashLidarFrame (the flight-side frame) so that flight code cannot read it; the
// simulator publishes it beside the frame for datasets, labels and scoring.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace vtr {

/// Per-pixel truth of one frame, in the frame's pixel order (row-major, row 0 at the top).
struct FlashLidarTruth {
  std::uint64_t sequence = 0;            ///< the frame it belongs to (FlashLidarFrame::sequence)
  int width = 0;                         ///< columns, pixels
  int height = 0;                        ///< rows, pixels
  std::vector<float> ideal_range_m;      ///< noise-free radial range, metres; NaN = nothing
  std::vector<std::uint32_t> object_id;  ///< object seen (body index + 1); 0 = none

  /// Number of pixels.
  std::size_t size() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  }
};

}  // namespace vtr
