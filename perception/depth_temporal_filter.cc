#include "perception/depth_temporal_filter.h"

#include <bitset>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace vtr {

namespace {

// Frames with data among the last `frames` ones of the history.
int valid_in_last(unsigned history, int frames) {
  return static_cast<int>(std::bitset<8>(history & ((1u << frames) - 1u)).count());
}

}  // namespace

bool temporal_persistence_allows(int mode, unsigned history) {
  switch (mode) {
    case 0:  // disabled
      return false;
    case 1:  // valid in 8/8
      return valid_in_last(history, 8) == 8;
    case 2:  // valid in 2/last 3
      return valid_in_last(history, 3) >= 2;
    case 3:  // valid in 2/last 4
      return valid_in_last(history, 4) >= 2;
    case 4:  // valid in 2/8
      return valid_in_last(history, 8) >= 2;
    case 5:  // valid in 1/last 2
      return valid_in_last(history, 2) >= 1;
    case 6:  // valid in 1/last 5
      return valid_in_last(history, 5) >= 1;
    case 7:  // valid in 1/8
      return valid_in_last(history, 8) >= 1;
    case 8:  // always on
      return true;
    default:
      throw std::invalid_argument("temporal filter: persistence_control must be in 0..8, got " +
                                  std::to_string(mode));
  }
}

TemporalDepthFilter::TemporalDepthFilter(const TemporalFilterParams& params) : params_(params) {
  if (!(params.smooth_alpha >= 0.0f && params.smooth_alpha <= 1.0f))
    throw std::invalid_argument("temporal filter: smooth_alpha must be in [0, 1]");
  if (params.smooth_delta < 1 || params.smooth_delta > 100)
    throw std::invalid_argument("temporal filter: smooth_delta must be in 1..100 depth units");
  temporal_persistence_allows(params.persistence_control, 0);  // throws for a bad mode
}

void TemporalDepthFilter::reset() {
  stored_.release();
  history_.release();
}

cv::Mat TemporalDepthFilter::filter(const cv::Mat& depth) {
  if (depth.empty() || depth.type() != CV_16UC1)
    throw std::invalid_argument("temporal filter: depth must be a non-empty CV_16UC1 image");
  if (stored_.size() != depth.size()) {
    stored_ = cv::Mat::zeros(depth.size(), CV_32FC1);
    history_ = cv::Mat::zeros(depth.size(), CV_8UC1);
  }
  const float alpha = params_.smooth_alpha;
  const auto delta = static_cast<float>(params_.smooth_delta);
  cv::Mat out(depth.size(), CV_16UC1);
  for (int r = 0; r < depth.rows; ++r) {
    const std::uint16_t* in = depth.ptr<std::uint16_t>(r);
    float* stored = stored_.ptr<float>(r);
    std::uint8_t* history = history_.ptr<std::uint8_t>(r);
    std::uint16_t* o = out.ptr<std::uint16_t>(r);
    for (int c = 0; c < depth.cols; ++c) {
      const auto cur = static_cast<float>(in[c]);
      unsigned h = history[c];
      if (in[c] != 0) {
        if (stored[c] != 0.0f && std::fabs(cur - stored[c]) < delta) {
          stored[c] = alpha * cur + (1.0f - alpha) * stored[c];
        } else {  // first data or a new surface: start a new track
          stored[c] = cur;
          h = 0;
        }
        o[c] = cv::saturate_cast<std::uint16_t>(stored[c]);
        h = (h << 1) | 1u;
      } else {
        const bool fill =
            stored[c] != 0.0f && temporal_persistence_allows(params_.persistence_control, h);
        o[c] = fill ? cv::saturate_cast<std::uint16_t>(stored[c]) : std::uint16_t{0};
        h <<= 1;
      }
      history[c] = static_cast<std::uint8_t>(h & 0xFFu);
    }
  }
  return out;
}

}  // namespace vtr
