// Seed 001 Sec. IV-C: the RealSense temporal filter (Fig. 10), after Intel's librealsense
// "Post-processing filters" (Temporal filter): one pass per frame that smooths each pixel over
// time with an exponential moving average while it stays on one surface, keeps a per-pixel
// validity history of the last 8 frames, and fills a pixel that has no data with its stored
// value when that history matches the chosen persistence rule.
#pragma once

#include <opencv2/core.hpp>

namespace vtr {

/// Intel's temporal-filter controls, with Intel's ranges and defaults.
struct TemporalFilterParams {
  /// Weight of the current frame in the moving average: 1 = no filter, 0 = infinite filter;
  /// Intel's range [0, 1], default 0.4.
  float smooth_alpha = 0.4f;
  /// Step-size boundary that preserves surfaces (edges), in depth units (vtr runs the filter on
  /// depth, not on disparity as Intel's D400 chain does; at 0.001 m per unit 20 = 20 mm);
  /// Intel's range 1..100, default 20.
  int smooth_delta = 20;
  /// Intel's persistency index 0..8: 0 disabled, 1 valid in 8/8, 2 valid in 2/last 3, 3 valid in
  /// 2/last 4, 4 valid in 2/8, 5 valid in 1/last 2, 6 valid in 1/last 5, 7 valid in 1/8, 8 always
  /// on (persist indefinitely); default 3.
  int persistence_control = 3;
};

/// Whether a pixel without data in the current frame is filled under persistence mode `mode`
/// (TemporalFilterParams::persistence_control), given its validity in the 8 frames before:
/// bit k of `history` set = the pixel had data k + 1 frames ago (bit 0 the previous frame).
/// Throws std::invalid_argument for a mode outside 0..8.
bool temporal_persistence_allows(int mode, unsigned history);

/// The temporal filter of seed 001 Sec. IV-C on a stream of depth images (CV_16UC1 in depth
/// units, 0 = no data). Per pixel it stores a value (floating point) and its validity history.
/// A pixel with data that differs from the stored value by less than smooth_delta is smoothed,
/// out = alpha cur + (1 - alpha) stored, and out is stored; otherwise (first data, or a step of
/// smooth_delta or more: a new surface) out = cur, cur is stored and the history of the earlier
/// frames is cleared. A pixel without data gets the stored value if it has one and
/// temporal_persistence_allows(persistence_control, history), else stays 0; it counts as
/// invalid in the history either way. Outputs are rounded to the nearest depth unit.
/// Deterministic; not thread-safe.
class TemporalDepthFilter {
 public:
  /// Throws std::invalid_argument for a parameter outside Intel's range.
  explicit TemporalDepthFilter(const TemporalFilterParams& params = TemporalFilterParams{});

  /// Filters the next frame and updates the history. A frame of another size than the previous
  /// one restarts the filter (as librealsense does on a new stream profile). Throws
  /// std::invalid_argument for an empty or non-CV_16UC1 image.
  cv::Mat filter(const cv::Mat& depth);

  /// Forgets the stored values and histories.
  void reset();

  /// The parameters in use.
  const TemporalFilterParams& params() const { return params_; }

 private:
  TemporalFilterParams params_;
  cv::Mat stored_;   // CV_32FC1, depth units; 0 = nothing stored
  cv::Mat history_;  // CV_8UC1, bit k = had data k + 1 frames ago
};

}  // namespace vtr
