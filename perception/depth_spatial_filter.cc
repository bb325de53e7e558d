#include "perception/depth_spatial_filter.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace vtr {

namespace {

// The largest hole (pixels from each side) that holes_fill mode 1..5 fills.
int holes_fill_radius(int mode) {
  return mode >= 5 ? std::numeric_limits<int>::max() : 1 << mode;
}

// Fills each run of zeros in one row: up to `radius` pixels from the valid pixel on its left,
// then up to `radius` of the rest from the valid pixel on its right.
void fill_row_holes(float* row, int n, int radius) {
  int i = 0;
  while (i < n) {
    if (row[i] != 0.0f) {
      ++i;
      continue;
    }
    int end = i;  // one past the run of zeros [i, end)
    while (end < n && row[end] == 0.0f) ++end;
    int first = i;
    int last = end;  // pixels [first, last) still to fill
    if (i > 0)
      for (int k = 0; k < radius && first < last; ++k, ++first) row[first] = row[i - 1];
    if (end < n)
      for (int k = 0; k < radius && first < last; ++k) row[--last] = row[end];
    i = end;
  }
}

// One 1D pass (causal then anti-causal recursion) along n samples x[0], x[stride], ... . link[k]
// (k = 1..n-1) says whether samples k-1 and k are joined: both have data and the step between
// them, in the pass's input, is at most delta.
void recursive_pass(float* x, int n, std::ptrdiff_t stride, float alpha, float delta,
                    std::vector<std::uint8_t>& link) {
  link.assign(static_cast<std::size_t>(n), 0);
  for (int k = 1; k < n; ++k) {
    const float a = x[(k - 1) * stride];
    const float b = x[k * stride];
    link[static_cast<std::size_t>(k)] = a != 0.0f && b != 0.0f && std::fabs(b - a) <= delta;
  }
  const float feedback = 1.0f - alpha;
  for (int k = 1; k < n; ++k)
    if (link[static_cast<std::size_t>(k)])
      x[k * stride] = alpha * x[k * stride] + feedback * x[(k - 1) * stride];
  for (int k = n - 2; k >= 0; --k)
    if (link[static_cast<std::size_t>(k + 1)])
      x[k * stride] = alpha * x[k * stride] + feedback * x[(k + 1) * stride];
}

}  // namespace

cv::Mat spatial_filter_depth(const cv::Mat& depth, const SpatialFilterParams& params) {
  if (depth.empty() || depth.type() != CV_16UC1)
    throw std::invalid_argument("spatial_filter_depth: depth must be a non-empty CV_16UC1 image");
  if (!(params.smooth_alpha >= 0.25f && params.smooth_alpha <= 1.0f))
    throw std::invalid_argument("spatial_filter_depth: smooth_alpha must be in [0.25, 1]");
  if (params.smooth_delta < 1 || params.smooth_delta > 50)
    throw std::invalid_argument("spatial_filter_depth: smooth_delta must be in 1..50 depth units");
  if (params.magnitude < 1 || params.magnitude > 5)
    throw std::invalid_argument("spatial_filter_depth: magnitude (iterations) must be in 1..5");
  if (params.holes_fill < 0 || params.holes_fill > 5)
    throw std::invalid_argument("spatial_filter_depth: holes_fill must be in 0..5");

  cv::Mat work;  // freshly allocated, hence continuous
  depth.convertTo(work, CV_32F);
  const int rows = work.rows;
  const int cols = work.cols;
  float* data = work.ptr<float>(0);
  if (params.holes_fill > 0) {
    const int radius = holes_fill_radius(params.holes_fill);
    for (int r = 0; r < rows; ++r)
      fill_row_holes(data + static_cast<std::ptrdiff_t>(r) * cols, cols, radius);
  }
  const float alpha = params.smooth_alpha;
  const auto delta = static_cast<float>(params.smooth_delta);
  std::vector<std::uint8_t> link;
  for (int it = 0; it < params.magnitude; ++it) {
    for (int r = 0; r < rows; ++r)
      recursive_pass(data + static_cast<std::ptrdiff_t>(r) * cols, cols, 1, alpha, delta, link);
    for (int c = 0; c < cols; ++c) recursive_pass(data + c, rows, cols, alpha, delta, link);
  }
  cv::Mat out;
  work.convertTo(out, CV_16U);  // rounds to nearest, saturating
  return out;
}

}  // namespace vtr
