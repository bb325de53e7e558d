#include "perception/depth_hole_filling.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

namespace vtr {

cv::Mat fill_depth_holes(const cv::Mat& depth, DepthHoleFill mode) {
  if (depth.empty() || depth.type() != CV_16UC1)
    throw std::invalid_argument("fill_depth_holes: depth must be a non-empty CV_16UC1 image");
  if (mode != DepthHoleFill::kFillFromLeft && mode != DepthHoleFill::kFarestFromAround &&
      mode != DepthHoleFill::kNearestFromAround)
    throw std::invalid_argument("fill_depth_holes: mode must be 0, 1 or 2");
  cv::Mat out = depth.clone();
  const int rows = out.rows;
  const int cols = out.cols;
  for (int r = 0; r < rows; ++r) {
    std::uint16_t* row = out.ptr<std::uint16_t>(r);
    const std::uint16_t* up = r > 0 ? out.ptr<std::uint16_t>(r - 1) : nullptr;
    const std::uint16_t* down = r + 1 < rows ? out.ptr<std::uint16_t>(r + 1) : nullptr;
    for (int c = 0; c < cols; ++c) {
      if (row[c] != 0) continue;
      if (mode == DepthHoleFill::kFillFromLeft) {
        if (c > 0) row[c] = row[c - 1];
        continue;
      }
      const std::uint16_t neighbours[4] = {
          c > 0 ? row[c - 1] : std::uint16_t{0}, c + 1 < cols ? row[c + 1] : std::uint16_t{0},
          up ? up[c] : std::uint16_t{0}, down ? down[c] : std::uint16_t{0}};
      std::uint16_t best = 0;
      for (const std::uint16_t v : neighbours) {
        if (v == 0) continue;
        if (best == 0 || (mode == DepthHoleFill::kFarestFromAround ? v > best : v < best)) best = v;
      }
      row[c] = best;
    }
  }
  return out;
}

}  // namespace vtr
