#include "perception/depth_decimation.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace vtr {

namespace {

int aligned_to_4(int n) {
  return (n + 3) / 4 * 4;
}

}  // namespace

cv::Size decimated_depth_size(cv::Size input, int magnitude) {
  if (magnitude < kDecimationMagnitudeMin || magnitude > kDecimationMagnitudeMax)
    throw std::invalid_argument("decimate_depth: magnitude must be in 2..8, got " +
                                std::to_string(magnitude));
  if (input.width < magnitude || input.height < magnitude)
    throw std::invalid_argument("decimate_depth: image " + std::to_string(input.width) + "x" +
                                std::to_string(input.height) + " is smaller than one " +
                                std::to_string(magnitude) + "x" + std::to_string(magnitude) +
                                " block");
  return {aligned_to_4(input.width / magnitude), aligned_to_4(input.height / magnitude)};
}

cv::Mat decimate_depth(const cv::Mat& depth, int magnitude) {
  if (depth.empty() || depth.type() != CV_16UC1)
    throw std::invalid_argument("decimate_depth: depth must be a non-empty CV_16UC1 image");
  const cv::Size padded = decimated_depth_size(depth.size(), magnitude);
  const int blocks_x = depth.cols / magnitude;
  const int blocks_y = depth.rows / magnitude;
  cv::Mat out = cv::Mat::zeros(padded, CV_16UC1);
  std::vector<std::uint16_t> valid;
  valid.reserve(static_cast<std::size_t>(magnitude * magnitude));
  const bool median = magnitude <= 3;
  for (int by = 0; by < blocks_y; ++by) {
    std::uint16_t* row_out = out.ptr<std::uint16_t>(by);
    for (int bx = 0; bx < blocks_x; ++bx) {
      valid.clear();
      for (int dy = 0; dy < magnitude; ++dy) {
        const std::uint16_t* row_in = depth.ptr<std::uint16_t>(by * magnitude + dy);
        for (int dx = 0; dx < magnitude; ++dx) {
          const std::uint16_t v = row_in[bx * magnitude + dx];
          if (v != 0) valid.push_back(v);
        }
      }
      if (valid.empty()) continue;
      if (median) {
        // Lower median: element (n - 1) / 2 of the sorted values.
        const auto mid = valid.begin() + static_cast<std::ptrdiff_t>((valid.size() - 1) / 2);
        std::nth_element(valid.begin(), mid, valid.end());
        row_out[bx] = *mid;
      } else {
        std::uint64_t sum = 0;
        for (const std::uint16_t v : valid) sum += v;
        const std::uint64_t n = valid.size();
        row_out[bx] = static_cast<std::uint16_t>((2 * sum + n) / (2 * n));  // round half up
      }
    }
  }
  return out;
}

DepthIntrinsics decimate_intrinsics(const DepthIntrinsics& intrinsics, int magnitude) {
  const cv::Size size = decimated_depth_size({intrinsics.width, intrinsics.height}, magnitude);
  DepthIntrinsics out;
  out.width = size.width;
  out.height = size.height;
  out.fx = intrinsics.fx / magnitude;
  out.fy = intrinsics.fy / magnitude;
  out.cx = intrinsics.cx / magnitude;
  out.cy = intrinsics.cy / magnitude;
  return out;
}

}  // namespace vtr
