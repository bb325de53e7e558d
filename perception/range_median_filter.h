// Seed 002 Sec. 3.4: OpenCV's medianBlur on the flash LiDAR's range image before it becomes a
// point cloud, "which replaces each pixel with the median of its neighboring pixels" and
// flattens the noisy returns of a surface.
#pragma once

#include "interfaces/frames.h"

namespace vtr {

/// The frame with its range image median-filtered over kernel x kernel pixels (cv::medianBlur on
/// 32-bit floats, which OpenCV supports for kernel 3 or 5 only). Pixels without a return (not
/// valid, or dead) enter the median as 0 m and stay without a return; a pixel with a return
/// whose median is 0 (most of its window empty: the edge of the target) loses it. Intensities
/// are kept. Throws std::invalid_argument for a kernel other than 3 or 5 or a frame whose
/// arrays do not match width x height.
FlashLidarFrame median_blur_range(const FlashLidarFrame& frame, int kernel);

}  // namespace vtr
