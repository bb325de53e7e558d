#include "perception/stereo_cloud.h"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <stdexcept>

namespace vtr {

std::vector<Eigen::Vector3d> disparity_to_points(const cv::Mat& disparity, const cv::Mat& Q,
                                                 const cv::Mat& R1, double max_depth_m) {
  if (disparity.type() != CV_32FC1) {
    throw std::invalid_argument("disparity_to_points: disparity must be CV_32FC1");
  }
  if (Q.rows != 4 || Q.cols != 4 || R1.rows != 3 || R1.cols != 3) {
    throw std::invalid_argument("disparity_to_points: Q must be 4x4 and R1 3x3");
  }
  std::vector<Eigen::Vector3d> points;
  if (disparity.empty()) return points;
  cv::Mat R1d;
  R1.convertTo(R1d, CV_64F);
  Eigen::Matrix3d R_rect_C;  // R1: left optical frame C -> rectified left frame
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R_rect_C(r, c) = R1d.at<double>(r, c);
  }
  const Eigen::Matrix3d R_C_rect = R_rect_C.transpose();
  cv::Mat xyz;  // CV_32FC3, rectified left frame, metres
  cv::reprojectImageTo3D(disparity, xyz, Q, false, CV_32F);
  points.reserve(disparity.total());
  for (int r = 0; r < disparity.rows; ++r) {
    const auto* d = disparity.ptr<float>(r);
    const auto* p = xyz.ptr<cv::Vec3f>(r);
    for (int c = 0; c < disparity.cols; ++c) {
      if (!std::isfinite(d[c]) || !(d[c] > 0.0f)) continue;
      const Eigen::Vector3d p_rect(p[c][0], p[c][1], p[c][2]);
      if (!p_rect.allFinite() || !(p_rect.z() > 0.0) || p_rect.z() > max_depth_m) continue;
      points.push_back(R_C_rect * p_rect);
    }
  }
  return points;
}

std::vector<Eigen::Vector3d> disparity_to_points(const cv::Mat& disparity,
                                                 const StereoRectifier& rectifier,
                                                 double max_depth_m) {
  return disparity_to_points(disparity, rectifier.Q(), rectifier.R1(), max_depth_m);
}

bool CropBox::contains(const Eigen::Vector3d& p_C) const {
  const Eigen::Vector3d q = R.transpose() * (p_C - centre_m);
  return (q.array().abs() <= half_extent_m.array()).all();
}

std::vector<Eigen::Vector3d> crop_points(const std::vector<Eigen::Vector3d>& points_C,
                                         const CropBox& box) {
  std::vector<Eigen::Vector3d> kept;
  for (const Eigen::Vector3d& p : points_C) {
    if (box.contains(p)) kept.push_back(p);
  }
  return kept;
}

}  // namespace vtr
