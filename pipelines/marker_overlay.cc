#include "pipelines/marker_overlay.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sensors/png_encoder.h"

namespace vtr {
namespace {

constexpr int kGap = 8;

cv::Mat rgb_of(const CameraImage& image) {
  if (image.channels != 3 || image.bit_depth != 8 || image.pixels8.size() != image.sample_count())
    throw std::invalid_argument("marker overlay: needs 8-bit RGB images");
  return cv::Mat(image.height, image.width, CV_8UC3,
                 const_cast<std::uint8_t*>(image.pixels8.data()));
}

cv::Point pixel(const Eigen::Vector2d& p) {
  return cv::Point(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
}

}  // namespace

std::vector<Eigen::Vector2d> reproject_markers(const StereoCalibration& c, bool right,
                                               const MarkerPose& pose,
                                               const std::vector<Eigen::Vector3d>& model_points_m) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Eigen::Vector2d> out(model_points_m.size(), Eigen::Vector2d(nan, nan));
  const Eigen::Matrix3d& K = right ? c.K2 : c.K1;
  const Eigen::Matrix<double, 5, 1>& D = right ? c.D2 : c.D1;
  cv::Mat K_cv(3, 3, CV_64F), D_cv(1, 5, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) K_cv.at<double>(r, k) = K(r, k);
  for (int k = 0; k < 5; ++k) D_cv.at<double>(0, k) = D(k);
  std::vector<cv::Point3d> in_front;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < model_points_m.size(); ++i) {
    Eigen::Vector3d p = pose.R_LM * model_points_m[i] + pose.p_LM_m;
    if (right) p = c.R * p + c.T;  // OpenCV: X_right = R X_left + T
    if (!(p.z() > 0.0)) continue;
    in_front.emplace_back(p.x(), p.y(), p.z());
    index.push_back(i);
  }
  if (in_front.empty()) return out;
  std::vector<cv::Point2d> projected;
  cv::projectPoints(in_front, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K_cv, D_cv, projected);
  for (std::size_t k = 0; k < index.size(); ++k)
    out[index[k]] = Eigen::Vector2d(projected[k].x, projected[k].y);
  return out;
}

OverlayImage marker_overlay_image(const StereoCameraFrame& frame, const MarkerTrackerOutput& output,
                                  const std::vector<Eigen::Vector3d>& model_points_m) {
  const cv::Mat left = rgb_of(frame.left);
  const bool two = frame.stereo;
  const cv::Mat right = two ? rgb_of(frame.right) : cv::Mat();
  const int width = two ? left.cols + kGap + right.cols : left.cols;
  const int height = two ? std::max(left.rows, right.rows) : left.rows;
  cv::Mat canvas(height, width, CV_8UC3, cv::Scalar(40, 40, 40));
  left.copyTo(canvas(cv::Rect(0, 0, left.cols, left.rows)));
  const int right_x = left.cols + kGap;
  if (two) right.copyTo(canvas(cv::Rect(right_x, 0, right.cols, right.rows)));
  cv::Mat left_panel = canvas(cv::Rect(0, 0, left.cols, left.rows));
  cv::Mat reprojection_panel =
      two ? canvas(cv::Rect(right_x, 0, right.cols, right.rows)) : left_panel;
  // Colours in RGB order (the canvas is RGB).
  const cv::Scalar matched(40, 230, 60), unmatched(170, 170, 170), fresh(255, 230, 0),
      stale(255, 140, 0);
  std::vector<int> model_of(output.blobs[0].size(), -1);
  for (const MarkerMatch& m : output.matches[0])
    if (m.detection_index >= 0 && m.detection_index < static_cast<int>(model_of.size()))
      model_of[static_cast<std::size_t>(m.detection_index)] = m.model_index;
  for (std::size_t j = 0; j < output.blobs[0].size(); ++j) {
    const MarkerBlob& b = output.blobs[0][j];
    const cv::Point c = pixel(b.centre_px);
    const int radius = std::max(4, static_cast<int>(std::lround(0.5 * b.diameter_px)) + 3);
    cv::circle(left_panel, c, radius, model_of[j] >= 0 ? matched : unmatched, 1, cv::LINE_8);
    if (model_of[j] >= 0)
      cv::putText(left_panel, std::to_string(model_of[j]), c + cv::Point(radius + 2, -radius),
                  cv::FONT_HERSHEY_PLAIN, 1.0, matched, 1, cv::LINE_8);
  }
  if (output.valid) {
    const std::vector<Eigen::Vector2d> uv =
        reproject_markers(frame.calibration, two, output.pose, model_points_m);
    for (const Eigen::Vector2d& p : uv) {
      if (!p.allFinite()) continue;
      cv::drawMarker(reprojection_panel, pixel(p), output.gated ? stale : fresh, cv::MARKER_CROSS,
                     11, 1, cv::LINE_8);
    }
  }
  OverlayImage image;
  image.width = width;
  image.height = height;
  image.rgb.assign(canvas.datastart, canvas.dataend);
  return image;
}

std::string marker_overlay_png(const StereoCameraFrame& frame, const MarkerTrackerOutput& output,
                               const std::vector<Eigen::Vector3d>& model_points_m) {
  const OverlayImage image = marker_overlay_image(frame, output, model_points_m);
  return png_bytes(image.rgb, image.width, image.height);
}

}  // namespace vtr
