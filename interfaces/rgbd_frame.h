// Plain RGB-D types shared by the simulator and the flight code (DESIGN.md, "The one dependency
// rule"): one frame of an active-stereo RGB-D camera (Intel RealSense D435-like, seed 001) as a
// driver built on librealsense would fill it: the colour image, the 16-bit depth image in depth
// units (rs2 "depth_scale"), both intrinsics, the depth -> colour extrinsics and, optionally, the
// depth reprojected into the colour image (rs2::align). Header-only, Eigen and std only.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "interfaces/camera_frame.h"

namespace vtr {

/// Pinhole intrinsics of one stream in OpenCV's convention (pixel centres at integer
/// coordinates; rs2_intrinsics ppx/ppy are the same numbers), no distortion.
struct RgbdIntrinsics {
  int width = 0;                                    ///< columns, pixels
  int height = 0;                                   ///< rows, pixels
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();  ///< [fx 0 cx; 0 fy cy; 0 0 1], pixels
};

/// One RGB-D frame. The streams run at their own rates: a frame carries the latest colour image
/// and the latest depth image, each with its own sequence and stamp. The depth image's origin is
/// the left IR imager (as on the D435); poses are optical frames (x right, y down, z forward).
struct RgbdFrame {
  std::uint64_t sequence = 0;        ///< publication index from 0 (a new colour or depth image)
  std::uint64_t color_sequence = 0;  ///< index of the colour image from 0 (its file number)
  std::uint64_t depth_sequence = 0;  ///< index of the depth image from 0 (its file number)
  double color_stamp_s = 0.0;        ///< exposure time of the colour image, seconds
  double depth_stamp_s = 0.0;        ///< exposure time of the depth image, seconds
  bool has_color = false;            ///< a colour image has been taken
  bool has_depth = false;            ///< a depth image has been taken
  CameraImage color;                 ///< 8-bit sRGB, 3 channels
  CameraImage depth;  ///< 16-bit, 1 channel, z along the optical axis in depth units; 0 = invalid
  double depth_unit_m = 0.001;      ///< metres per depth count (librealsense depth_scale)
  RgbdIntrinsics color_intrinsics;  ///< colour stream
  RgbdIntrinsics depth_intrinsics;  ///< depth stream (the left IR imager)
  Eigen::Matrix3d R_color_depth = Eigen::Matrix3d::Identity();  ///< X_color = R X_depth + T
  Eigen::Vector3d T_color_depth = Eigen::Vector3d::Zero();      ///< metres (rs2_extrinsics)
  double baseline_m = 0.05;        ///< distance between the IR imagers, metres
  bool has_aligned = false;        ///< aligned_depth is filled (align_depth_to_color)
  CameraImage aligned_depth;       ///< the depth in the colour image's pixels (rs2::align), 16-bit
                                   ///< depth units, colour size; 0 where no depth pixel lands
  std::array<double, 3> p_WC_m{};  ///< colour optical-frame origin in the world, m
  std::array<double, 4> q_WC_wxyz{1, 0, 0, 0};  ///< colour optical-frame orientation in the world
  std::array<double, 3> p_WD_m{};               ///< depth optical-frame origin in the world, m
  std::array<double, 4> q_WD_wxyz{1, 0, 0, 0};  ///< depth optical-frame orientation in the world
};

/// Depth of depth pixel (row, col) in metres; 0 where the pixel is invalid. Precondition: the
/// pixel is inside frame.depth.
inline double depth_m_at(const RgbdFrame& frame, int row, int col) {
  const std::size_t i =
      static_cast<std::size_t>(row) * static_cast<std::size_t>(frame.depth.width) +
      static_cast<std::size_t>(col);
  return frame.depth.pixels16[i] * frame.depth_unit_m;
}

/// The point of the depth optical frame seen at pixel (u, v) (OpenCV pixel coordinates) at
/// z-depth z_m metres: rs2_deproject_pixel_to_point without distortion,
/// ((u - cx) / fx z, (v - cy) / fy z, z).
inline Eigen::Vector3d deproject_pixel(const RgbdIntrinsics& intrinsics, double u, double v,
                                       double z_m) {
  const Eigen::Matrix3d& K = intrinsics.K;
  return {(u - K(0, 2)) / K(0, 0) * z_m, (v - K(1, 2)) / K(1, 1) * z_m, z_m};
}

}  // namespace vtr
