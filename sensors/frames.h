// Plain frame and command types shared by the simulator and the flight code.
// Header-only, no dependencies beyond the C++ standard library: perception/ and controllers/
// see sensors only through these structs, so a hardware driver that fills them gets the
// same behaviour as the simulator (DESIGN.md, "The one dependency rule").
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace vtr {

/// Per-pixel state bits of a flash-LiDAR frame.
enum LidarPixelFlag : std::uint8_t {
  kLidarNoReturn = 0,         ///< nothing above the detection threshold
  kLidarValid = 1u << 0,      ///< range and intensity hold a return
  kLidarSaturated = 1u << 1,  ///< intensity clipped at full scale
  kLidarDead = 1u << 2,       ///< pixel is known dead; its values carry no information
};

/// One flash-LiDAR frame: row-major images, row 0 at the top, column 0 at the left as seen
/// looking along the optical axis (optical frame: x right, y down, z forward).
struct FlashLidarFrame {
  std::uint64_t sequence = 0;       ///< frame counter since sensor start
  double stamp_s = 0.0;             ///< simulation (or sensor) time of the exposure, seconds
  int width = 0;                    ///< columns, pixels
  int height = 0;                   ///< rows, pixels
  double fov_horizontal_rad = 0.0;  ///< full horizontal field of view, radians
  double fov_vertical_rad = 0.0;    ///< full vertical field of view, radians
  std::vector<float> range_m;       ///< radial range per pixel, metres; 0 where no return
  std::vector<std::uint16_t> intensity_counts;  ///< received amplitude, ADC counts
  std::vector<std::uint8_t> flags;              ///< LidarPixelFlag bits per pixel

  /// Row-major index of pixel (row, col); no bounds check.
  std::size_t index(int row, int col) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(col);
  }
};

}  // namespace vtr
