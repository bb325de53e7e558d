#include "perception/range_median_filter.h"

#include <opencv2/imgproc.hpp>

#include <cstdint>
#include <limits>
#include <stdexcept>

namespace vtr {

FlashLidarFrame median_blur_range(const FlashLidarFrame& frame, int kernel) {
  if (kernel != 3 && kernel != 5)
    throw std::invalid_argument(
        "median_blur_range: kernel must be 3 or 5 (OpenCV's medianBlur "
        "on float images)");
  if (frame.width <= 0 || frame.height <= 0 || frame.range_m.size() != frame.size() ||
      frame.flags.size() != frame.size())
    throw std::invalid_argument("median_blur_range: range and flags must hold width x height");
  cv::Mat range(frame.height, frame.width, CV_32F);  // continuous: one row after another
  float* in = range.ptr<float>(0);
  for (std::size_t i = 0; i < frame.size(); ++i)
    in[i] = frame.is_valid(i) ? frame.range_m[i] : 0.0f;
  cv::Mat blurred;
  cv::medianBlur(range, blurred, kernel);
  const float* median = blurred.ptr<float>(0);
  FlashLidarFrame out = frame;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (!frame.is_valid(i)) continue;
    const float r = median[i];
    if (r > 0.0f) {
      out.range_m[i] = r;
    } else {
      out.range_m[i] = std::numeric_limits<float>::quiet_NaN();
      out.flags[i] = static_cast<std::uint8_t>(out.flags[i] & ~kLidarValid);
    }
  }
  return out;
}

}  // namespace vtr
