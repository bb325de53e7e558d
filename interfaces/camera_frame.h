// Plain camera types shared by the simulator and the flight code (DESIGN.md, "The one dependency
// rule"): an image, a stereo calibration in OpenCV's conventions and one mono or stereo frame.
// Header-only, Eigen and the standard library only; perception/ converts to cv::Mat itself.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace vtr {

/// One image, row-major, row 0 at the top, channels interleaved (RGB order for 3 channels).
/// Exactly one of pixels8 / pixels16 holds the data, as bit_depth says.
struct CameraImage {
  int width = 0;                        ///< columns, pixels
  int height = 0;                       ///< rows, pixels
  int channels = 1;                     ///< 1 (gray / IR) or 3 (RGB)
  int bit_depth = 8;                    ///< 8 (pixels8) or 16 (pixels16)
  std::vector<std::uint8_t> pixels8;    ///< 8-bit samples (sRGB-encoded EO)
  std::vector<std::uint16_t> pixels16;  ///< 16-bit samples (IR counts)

  /// Number of samples (width * height * channels).
  std::size_t sample_count() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
           static_cast<std::size_t>(channels);
  }
};

/// Intrinsics and extrinsics of a camera pair in OpenCV's conventions (cv::stereoCalibrate):
/// K and D per camera (D = k1, k2, p1, p2, k3), and R, T taking a point from the left camera's
/// optical frame to the right's: X_right = R X_left + T (metres). A mono camera has only K1, D1.
struct StereoCalibration {
  int width = 0;                                     ///< image columns, pixels
  int height = 0;                                    ///< image rows, pixels
  Eigen::Matrix3d K1 = Eigen::Matrix3d::Identity();  ///< left intrinsics, pixels
  Eigen::Matrix<double, 5, 1> D1 = Eigen::Matrix<double, 5, 1>::Zero();  ///< left distortion
  Eigen::Matrix3d K2 = Eigen::Matrix3d::Identity();  ///< right intrinsics, pixels
  Eigen::Matrix<double, 5, 1> D2 = Eigen::Matrix<double, 5, 1>::Zero();  ///< right distortion
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();                       ///< left -> right rotation
  Eigen::Vector3d T = Eigen::Vector3d::Zero();  ///< left -> right translation, metres
};

/// One frame of a mono or stereo camera as the flight code gets it. The left camera is the
/// mount's; p_WS / q_WS are its optical frame (x right, y down, z forward) in the world.
struct StereoCameraFrame {
  std::uint64_t sequence = 0;                   ///< frame counter since sensor start
  double stamp_s = 0.0;                         ///< exposure time of the left image, seconds
  double stamp_right_s = 0.0;                   ///< exposure time of the right image, seconds
  std::string band;                             ///< "visible" or "lwir"
  bool stereo = false;                          ///< right and calibration.K2.. are meaningful
  CameraImage left;                             ///< left (or only) image
  CameraImage right;                            ///< right image (stereo only)
  StereoCalibration calibration;                ///< the true calibration of the pair
  std::array<double, 3> p_WS_m{};               ///< left optical-frame origin in the world, m
  std::array<double, 4> q_WS_wxyz{1, 0, 0, 0};  ///< left optical-frame orientation in the world
};

}  // namespace vtr
