// Plain frame and command types shared by the simulator and the flight code.
// Header-only, no dependencies beyond the C++ standard library: perception/ and controllers/
// see sensors only through these structs, so a hardware driver that fills them gets the
// same behaviour as the simulator (DESIGN.md, "The one dependency rule").
#pragma once

#include <array>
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
/// looking along the optical axis (optical frame: x right, y down, z forward). The pixel model
/// is a pinhole (seed 000 Eq. 1-2) with optional radial distortion.
struct FlashLidarFrame {
  std::uint64_t sequence = 0;          ///< frame counter since sensor start
  double stamp_s = 0.0;                ///< simulation (or sensor) time of the exposure, seconds
  int width = 0;                       ///< columns, pixels
  int height = 0;                      ///< rows, pixels
  double fov_horizontal_rad = 0.0;     ///< full horizontal field of view, radians
  double fov_vertical_rad = 0.0;       ///< full vertical field of view, radians
  std::array<double, 9> K{};           ///< intrinsics, row-major 3x3, pixels (u right, v down)
  std::array<double, 2> distortion{};  ///< radial k1, k2: x_d = x_u (1 + k1 r^2 + k2 r^4)
  std::array<double, 3> p_WS_m{};      ///< optical-frame origin in the world, metres
  std::array<double, 4> q_WS_wxyz{1, 0, 0, 0};  ///< optical-frame orientation in the world
  std::vector<float> range_m;  ///< measured radial range, metres; NaN where no return
  std::vector<std::uint16_t> intensity_counts;  ///< received amplitude, 12-bit ADC counts
  std::vector<std::uint8_t> flags;  ///< LidarPixelFlag bits: the valid/saturated/dead masks

  /// Number of pixels.
  std::size_t size() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  }
  /// Row-major index of pixel (row, col); no bounds check.
  std::size_t index(int row, int col) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(col);
  }
  /// True when pixel i holds a return (valid and not dead).
  bool is_valid(std::size_t i) const {
    return (flags[i] & kLidarValid) != 0 && (flags[i] & kLidarDead) == 0;
  }
};

/// What the ground robot's motion controller (seed 000 Sec. 3.2, the Arduino) is asked to do.
/// Each axis runs its own velocity- and acceleration-limited triangular profile to the target.
struct GroundRobotCommand {
  double base_speed_mps = 0.0;       ///< forward speed of the base, m/s (+ forward)
  double base_yaw_rate_radps = 0.0;  ///< turn rate of the base, rad/s (+ counter-clockwise)
  double turret_angle_rad = 0.0;     ///< turret pan target relative to the base, rad (+ left)
  double lift_height_m = 0.0;        ///< scissor-lift extension target, metres (0 = lowest)
  /// Field-wise equality (doubles compare by value: NaN != NaN, -0.0 == 0.0).
  bool operator==(const GroundRobotCommand&) const = default;
};

/// The ground robot's encoders and limit switches (seed 000 Sec. 3.2), as the flight code sees
/// them.
struct GroundRobotFeedback {
  double stamp_s = 0.0;             ///< time of the reading, seconds
  double turret_angle_rad = 0.0;    ///< pan encoder, rad (+ left)
  double lift_height_m = 0.0;       ///< lift encoder, metres
  double odometry_x_m = 0.0;        ///< dead-reckoned base position in its start frame, metres
  double odometry_y_m = 0.0;        ///< (x forward at start, y left), metres
  double odometry_yaw_rad = 0.0;    ///< dead-reckoned heading, rad
  double base_speed_mps = 0.0;      ///< wheel-encoder forward speed, m/s
  bool turret_limit_left = false;   ///< pan limit switch at +limit is pressed
  bool turret_limit_right = false;  ///< pan limit switch at -limit is pressed
  bool lift_limit_low = false;      ///< lift limit switch at 0 is pressed
  bool lift_limit_high = false;     ///< lift limit switch at full travel is pressed
  /// Field-wise equality (doubles compare by value: NaN != NaN, -0.0 == 0.0).
  bool operator==(const GroundRobotFeedback&) const = default;
};

}  // namespace vtr
