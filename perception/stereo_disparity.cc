#include "perception/stereo_disparity.h"

#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <stdexcept>

namespace vtr {

cv::Mat compute_disparity(const cv::Mat& left_rect, const cv::Mat& right_rect,
                          const StereoMatchParams& params) {
  if (left_rect.type() != CV_8UC1 || right_rect.type() != CV_8UC1) {
    throw std::invalid_argument("compute_disparity: images must be CV_8UC1");
  }
  if (left_rect.empty() || left_rect.size() != right_rect.size()) {
    throw std::invalid_argument("compute_disparity: images must be non-empty and equally sized");
  }
  if (params.num_disparities <= 0 || params.num_disparities % 16 != 0) {
    throw std::invalid_argument(
        "compute_disparity: num_disparities must be a positive multiple "
        "of 16");
  }
  if (params.block_size < 1 || params.block_size % 2 == 0) {
    throw std::invalid_argument("compute_disparity: block_size must be odd and positive");
  }
  cv::Mat raw;  // CV_16S, disparity * 16
  if (params.method == "bm") {
    if (params.block_size < 5 || params.block_size > 255) {
      throw std::invalid_argument("compute_disparity: bm needs block_size in 5..255");
    }
    if (params.block_size > left_rect.rows || params.block_size > left_rect.cols) {
      throw std::invalid_argument("compute_disparity: block_size exceeds the image");
    }
    const cv::Ptr<cv::StereoBM> bm =
        cv::StereoBM::create(params.num_disparities, params.block_size);
    bm->setMinDisparity(params.min_disparity);
    bm->setUniquenessRatio(params.uniqueness_ratio);
    bm->setSpeckleWindowSize(params.speckle_window);
    bm->setSpeckleRange(params.speckle_range);
    bm->setTextureThreshold(params.texture_threshold);
    bm->setPreFilterCap(params.pre_filter_cap);
    bm->setDisp12MaxDiff(params.disp12_max_diff);
    bm->compute(left_rect, right_rect, raw);
  } else if (params.method == "sgbm") {
    const int area = params.block_size * params.block_size;
    const cv::Ptr<cv::StereoSGBM> sgbm = cv::StereoSGBM::create(
        params.min_disparity, params.num_disparities, params.block_size,
        params.sgbm_p1 > 0 ? params.sgbm_p1 : 8 * area,
        params.sgbm_p2 > 0 ? params.sgbm_p2 : 32 * area, params.disp12_max_diff,
        params.pre_filter_cap, params.uniqueness_ratio, params.speckle_window, params.speckle_range,
        cv::StereoSGBM::MODE_SGBM);
    sgbm->compute(left_rect, right_rect, raw);
  } else {
    throw std::invalid_argument("compute_disparity: method must be \"bm\" or \"sgbm\", got \"" +
                                params.method + "\"");
  }
  // Both matchers mark rejected pixels with (min_disparity - 1) * 16.
  const int invalid_below = params.min_disparity * 16;
  cv::Mat disparity(raw.size(), CV_32FC1);
  for (int r = 0; r < raw.rows; ++r) {
    const auto* in = raw.ptr<std::int16_t>(r);
    auto* out = disparity.ptr<float>(r);
    for (int c = 0; c < raw.cols; ++c) {
      out[c] = in[c] < invalid_below ? std::numeric_limits<float>::quiet_NaN()
                                     : static_cast<float>(in[c]) / 16.0f;
    }
  }
  return disparity;
}

double disparity_fill_rate(const cv::Mat& disparity) {
  if (disparity.empty()) return 0.0;
  if (disparity.type() != CV_32FC1) {
    throw std::invalid_argument("disparity_fill_rate: disparity must be CV_32FC1");
  }
  std::size_t finite = 0;
  for (int r = 0; r < disparity.rows; ++r) {
    const auto* row = disparity.ptr<float>(r);
    for (int c = 0; c < disparity.cols; ++c) finite += std::isfinite(row[c]) ? 1 : 0;
  }
  return static_cast<double>(finite) / static_cast<double>(disparity.total());
}

}  // namespace vtr
