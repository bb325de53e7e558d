#include "perception/stereo_rectifier.h"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace vtr {
namespace {

cv::Mat to_mat(const Eigen::Matrix3d& m) {
  cv::Mat out(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.at<double>(r, c) = m(r, c);
  }
  return out;
}

cv::Mat to_mat(const Eigen::Matrix<double, 5, 1>& d) {
  cv::Mat out(1, 5, CV_64F);
  for (int i = 0; i < 5; ++i) out.at<double>(0, i) = d(i);
  return out;
}

cv::Mat to_mat(const Eigen::Vector3d& v) {
  cv::Mat out(3, 1, CV_64F);
  for (int i = 0; i < 3; ++i) out.at<double>(i, 0) = v(i);
  return out;
}

void check_image(const CameraImage& image, const char* what) {
  const auto fail = [&](const std::string& why) {
    throw std::invalid_argument(std::string(what) + ": " + why);
  };
  if (image.width <= 0 || image.height <= 0) fail("width and height must be positive");
  if (image.channels != 1 && image.channels != 3) fail("channels must be 1 or 3");
  if (image.bit_depth == 8) {
    if (image.pixels8.size() != image.sample_count()) fail("pixels8 size != width*height*channels");
  } else if (image.bit_depth == 16) {
    if (image.pixels16.size() != image.sample_count()) {
      fail("pixels16 size != width*height*channels");
    }
  } else {
    fail("bit_depth must be 8 or 16");
  }
}

}  // namespace

IrScaling ir_scaling_from_percentiles(const CameraImage& image, double low_fraction,
                                      double high_fraction) {
  check_image(image, "ir_scaling_from_percentiles");
  if (image.bit_depth != 16) {
    throw std::invalid_argument("ir_scaling_from_percentiles: image is not 16-bit");
  }
  if (!(low_fraction >= 0.0 && low_fraction < high_fraction && high_fraction <= 1.0)) {
    throw std::invalid_argument("ir_scaling_from_percentiles: need 0 <= low < high <= 1");
  }
  std::vector<std::size_t> histogram(65536, 0);
  for (const std::uint16_t v : image.pixels16) ++histogram[v];
  const std::size_t n = image.pixels16.size();
  // Nearest rank on the sorted samples: the value at index floor(fraction * (n - 1)).
  const auto quantile = [&](double fraction) {
    const auto rank = static_cast<std::size_t>(std::floor(fraction * static_cast<double>(n - 1)));
    std::size_t cumulative = 0;
    for (std::size_t v = 0; v < histogram.size(); ++v) {
      cumulative += histogram[v];
      if (cumulative > rank) return static_cast<double>(v);
    }
    return 65535.0;
  };
  IrScaling s;
  s.low_counts = quantile(low_fraction);
  s.high_counts = std::max(quantile(high_fraction), s.low_counts + 1.0);
  return s;
}

cv::Mat camera_image_to_gray8(const CameraImage& image, const IrScaling& scaling) {
  check_image(image, "camera_image_to_gray8");
  const int type = (image.bit_depth == 8 ? CV_8UC(image.channels) : CV_16UC(image.channels));
  // A header over the caller's samples (no copy); every branch below writes a new matrix.
  void* data = image.bit_depth == 8
                   ? static_cast<void*>(const_cast<std::uint8_t*>(image.pixels8.data()))
                   : static_cast<void*>(const_cast<std::uint16_t*>(image.pixels16.data()));
  const cv::Mat view(image.height, image.width, type, data);
  cv::Mat gray;
  if (image.channels == 3) {
    cv::cvtColor(view, gray, cv::COLOR_RGB2GRAY);
  } else {
    gray = view.clone();
  }
  if (image.bit_depth == 8) return gray;
  if (!(scaling.high_counts > scaling.low_counts)) {
    throw std::invalid_argument("camera_image_to_gray8: IrScaling needs high_counts > low_counts");
  }
  const double gain = 255.0 / (scaling.high_counts - scaling.low_counts);
  cv::Mat out;
  gray.convertTo(out, CV_8U, gain, -scaling.low_counts * gain);  // saturates to [0, 255]
  return out;
}

StereoRectifier::StereoRectifier(const StereoCalibration& calibration, double alpha)
    : size_(calibration.width, calibration.height) {
  if (calibration.width <= 0 || calibration.height <= 0) {
    throw std::invalid_argument("StereoRectifier: calibration width and height must be positive");
  }
  const cv::Mat K1 = to_mat(calibration.K1), D1 = to_mat(calibration.D1);
  const cv::Mat K2 = to_mat(calibration.K2), D2 = to_mat(calibration.D2);
  cv::stereoRectify(K1, D1, K2, D2, size_, to_mat(calibration.R), to_mat(calibration.T), R1_, R2_,
                    P1_, P2_, Q_, cv::CALIB_ZERO_DISPARITY, alpha, size_);
  cv::initUndistortRectifyMap(K1, D1, R1_, P1_, size_, CV_32FC1, map1x_, map1y_);
  cv::initUndistortRectifyMap(K2, D2, R2_, P2_, size_, CV_32FC1, map2x_, map2y_);
}

void StereoRectifier::rectify(const CameraImage& left, const CameraImage& right, cv::Mat& left_rect,
                              cv::Mat& right_rect) const {
  check_image(left, "StereoRectifier::rectify (left)");
  check_image(right, "StereoRectifier::rectify (right)");
  if (left.bit_depth != right.bit_depth) {
    throw std::invalid_argument("StereoRectifier::rectify: left and right bit depths differ");
  }
  IrScaling scaling;
  if (left.bit_depth == 16) scaling = ir_scaling_from_percentiles(left);
  rectify_gray(camera_image_to_gray8(left, scaling), camera_image_to_gray8(right, scaling),
               left_rect, right_rect);
}

void StereoRectifier::rectify_gray(const cv::Mat& left_gray, const cv::Mat& right_gray,
                                   cv::Mat& left_rect, cv::Mat& right_rect) const {
  if (left_gray.size() != size_ || right_gray.size() != size_) {
    throw std::invalid_argument("StereoRectifier: image size differs from the calibration's (" +
                                std::to_string(size_.width) + "x" + std::to_string(size_.height) +
                                ")");
  }
  if (left_gray.type() != CV_8UC1 || right_gray.type() != CV_8UC1) {
    throw std::invalid_argument("StereoRectifier::rectify_gray: images must be CV_8UC1");
  }
  cv::remap(left_gray, left_rect, map1x_, map1y_, cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
  cv::remap(right_gray, right_rect, map2x_, map2y_, cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
}

double StereoRectifier::focal_px() const {
  return P1_.at<double>(0, 0);
}

double StereoRectifier::baseline_m() const {
  return -P2_.at<double>(0, 3) / P2_.at<double>(0, 0);
}

}  // namespace vtr
