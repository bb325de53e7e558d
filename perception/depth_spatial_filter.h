// Seed 001 Sec. IV-C: the RealSense spatial edge-preserving filter (Fig. 10), after Intel's
// librealsense "Post-processing filters" (Spatial Edge-Preserving filter), which is the
// recursive-filter (RF) variant of the domain transform of Gastal & Oliveira, "Domain Transform
// for Edge-Aware Image and Video Processing" (SIGGRAPH 2011). Each iteration runs a horizontal
// then a vertical 1D pass; each 1D pass is a causal then an anti-causal first-order recursive
// filter J[n] = alpha I[n] + (1 - alpha) J[n-1]. Intel's form of the paper's edge stop: the
// feedback (1 - alpha) is kept where the step |I[n] - I[n-1]| of the pass's input is at most
// smooth_delta and dropped (an edge: J[n] = I[n]) where it is larger or either pixel has no data.
#pragma once

#include <opencv2/core.hpp>

namespace vtr {

/// Intel's spatial-filter controls, with Intel's ranges and defaults.
struct SpatialFilterParams {
  /// Weight of the current pixel in the moving average: 1 = no filter, towards 0 = stronger
  /// smoothing; Intel's range [0.25, 1], default 0.5.
  float smooth_alpha = 0.5f;
  /// Step-size boundary that preserves edges, in depth units (vtr runs the filter on depth, not
  /// on disparity as Intel's D400 chain does; at 0.001 m per unit 20 = 20 mm); Intel's range
  /// 1..50, default 20.
  int smooth_delta = 20;
  /// Filter magnitude: the number of horizontal + vertical iterations; Intel's range 1..5,
  /// default 2.
  int magnitude = 2;
  /// Intel's in-place horizontal hole filling, 0..5 = none, 2, 4, 8, 16, unlimited pixels;
  /// default 0 (none). See spatial_filter_depth.
  int holes_fill = 0;
};

/// The spatial edge-preserving filter of seed 001 Sec. IV-C on a depth image (CV_16UC1 in depth
/// units, 0 = no data), computed in floating point and rounded to the nearest depth unit at the
/// end. Pixels without data stay without data and break the recursion. With holes_fill > 0, before
/// the iterations each row's runs of missing pixels are filled horizontally: up to r pixels of a
/// run (r = 2, 4, 8, 16 or the whole run) take the value of the valid pixel on their left, then up
/// to r of the remaining ones the value of the valid pixel on their right; the filled pixels are
/// then smoothed like valid ones. Deterministic. Throws std::invalid_argument for an empty or
/// non-CV_16UC1 image or a parameter outside Intel's range.
cv::Mat spatial_filter_depth(const cv::Mat& depth,
                             const SpatialFilterParams& params = SpatialFilterParams{});

}  // namespace vtr
