// Seed 001 Sec. IV-C: the RealSense holes-filling filter, last block of the chain (Fig. 10),
// after Intel's librealsense "Post-processing filters" (Holes Filling filter): a pixel without
// data takes the value of one of its four immediate neighbours (left, right, up, down), chosen by
// a user-defined rule.
#pragma once

#include <opencv2/core.hpp>

namespace vtr {

/// Intel's hole-filling rules (their enumeration 0..2).
enum class DepthHoleFill {
  kFillFromLeft = 0,       ///< fill_from_left: the left neighbour's value
  kFarestFromAround = 1,   ///< farest_from_around: the neighbour furthest from the sensor
  kNearestFromAround = 2,  ///< nearest_from_around: the neighbour closest to the sensor
};

/// Intel's default rule: 1, farest_from_around.
constexpr DepthHoleFill kDepthHoleFillDefault = DepthHoleFill::kFarestFromAround;

/// Fills the pixels without data of a depth image (CV_16UC1 in depth units, 0 = no data; seed 001
/// Sec. IV-C) in raster order (rows top to bottom, each left to right), in place as librealsense
/// does, so that a pixel filled before serves as the left or upper neighbour of the next:
/// kFillFromLeft gives a run of missing pixels the value of the valid pixel left of it (a run at
/// the start of a row stays 0); kFarestFromAround / kNearestFromAround take the largest /
/// smallest depth among the valid pixels of left, right, up and down (neighbours outside the
/// image are ignored; with none valid the pixel stays 0). Runs in the depth domain: furthest =
/// largest depth. Pixels with data are never changed. Throws std::invalid_argument for an empty
/// or non-CV_16UC1 image or an unknown mode.
cv::Mat fill_depth_holes(const cv::Mat& depth, DepthHoleFill mode = kDepthHoleFillDefault);

}  // namespace vtr
