// Disparity map -> point cloud of the sensed object (seed 003 Sec. 2.6 and Sec. 3: "the
// calibration parameters and disparity map provide a means to map each disparity map pixel into
// a 3D point cloud"), and the crop box that keeps only the receiver (seed 003 Sec. 3, "a virtual
// box was constructed around the sensed receiver model ... all points outside of the box were
// removed").
#pragma once

#include <Eigen/Core>
#include <limits>
#include <opencv2/core.hpp>
#include <vector>

#include "perception/stereo_rectifier.h"

namespace vtr {

/// Points (metres) of every finite, positive disparity of `disparity` (CV_32FC1, pixels, NaN =
/// invalid), reprojected with cv::reprojectImageTo3D and Q (4x4) into the rectified left frame,
/// then rotated into the LEFT camera's unrectified optical frame C (x right, y down, z forward):
/// p_C = R1^T p_rect. Points whose rectified depth is not in (0, max_depth_m] are dropped.
/// Row-major pixel order. Throws std::invalid_argument on wrong types or sizes.
std::vector<Eigen::Vector3d> disparity_to_points(
    const cv::Mat& disparity, const cv::Mat& Q, const cv::Mat& R1,
    double max_depth_m = std::numeric_limits<double>::infinity());

/// Same, with Q and R1 of `rectifier`.
std::vector<Eigen::Vector3d> disparity_to_points(
    const cv::Mat& disparity, const StereoRectifier& rectifier,
    double max_depth_m = std::numeric_limits<double>::infinity());

/// An oriented box in the camera frame C: a point p_C is inside when every component of
/// R^T (p_C - centre_m) lies within +-half_extent_m (boundary included).
struct CropBox {
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();       ///< box centre in C, metres
  Eigen::Vector3d half_extent_m = Eigen::Vector3d::Zero();  ///< half sides along the box axes, m
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();          ///< R_CB: columns are the box axes in C

  /// Whether p_C (metres) lies inside the box.
  bool contains(const Eigen::Vector3d& p_C) const;
};

/// The points of `points_C` inside `box`, in their original order.
std::vector<Eigen::Vector3d> crop_points(const std::vector<Eigen::Vector3d>& points_C,
                                         const CropBox& box);

}  // namespace vtr
