// Seed 001 Sec. IV-C: the first block of the RealSense depth post-processing chain (Fig. 10),
// Intel's decimation filter (librealsense "Post-processing filters", Decimation filter): each
// magnitude x magnitude block of the depth image becomes one pixel, from its valid (non-zero)
// pixels only, so the filter also fills small holes. The output keeps Intel's 4-pixel
// alignment: 1280x720 at magnitude 3 -> [426.67, 240] -> 428x240 (the seed's example), the padded
// columns and rows zero (no data).
#pragma once

#include <opencv2/core.hpp>

namespace vtr {

/// Pinhole intrinsics of a depth image: pixel (row r, col c) covers u in [c, c+1), v in [r, r+1).
struct DepthIntrinsics {
  int width = 0;    ///< pixels
  int height = 0;   ///< pixels
  double fx = 1.0;  ///< focal length, pixels
  double fy = 1.0;  ///< focal length, pixels
  double cx = 0.0;  ///< principal point, pixels from the left edge
  double cy = 0.0;  ///< principal point, pixels from the top edge
};

/// Intel's decimation magnitude range and default ("Filter Magnitude": discrete 2-8, default 2).
constexpr int kDecimationMagnitudeMin = 2;
constexpr int kDecimationMagnitudeMax = 8;
constexpr int kDecimationMagnitudeDefault = 2;

/// Size of the decimated image, pixels: each side is floor(side / magnitude) whole blocks (a
/// partial block at the right or bottom edge is dropped), rounded up to a multiple of 4 (Intel's
/// 4-pixel block alignment): 1280x720 at 3 -> 428x240. Throws std::invalid_argument for a
/// magnitude outside 2..8 or a side shorter than magnitude.
cv::Size decimated_depth_size(cv::Size input, int magnitude);

/// Decimates a depth image (CV_16UC1 in depth units, 0 = no data; seed 001 Sec. IV-C). Each
/// output pixel is made of the non-zero pixels of its magnitude x magnitude input block: for
/// magnitude 2 and 3 their median (for an even count the lower of the two middle values, as
/// Intel picks "the member one below the middle"), for 4-8 their mean rounded to the nearest
/// depth unit (Intel: "median for small kernels, mean for larger" for performance); 0 when the
/// block has none. The padding of decimated_depth_size is 0. Runs in the depth domain (values are
/// taken as they come; the order statistics and means are the same whether the unit is mm or
/// any other). Throws std::invalid_argument for an empty or non-CV_16UC1 image or a magnitude
/// decimated_depth_size rejects.
cv::Mat decimate_depth(const cv::Mat& depth, int magnitude = kDecimationMagnitudeDefault);

/// The intrinsics of the decimated image ("the frame intrinsic parameters need to be
/// recalculated", seed 001 Sec. IV-C): fx, fy, cx and cy divided by magnitude (exact for the
/// pixel-area convention of DepthIntrinsics: block k covers input [k m, k m + m)), width and
/// height from decimated_depth_size (padding included, as Intel reports them). Throws as
/// decimated_depth_size does.
DepthIntrinsics decimate_intrinsics(const DepthIntrinsics& intrinsics, int magnitude);

}  // namespace vtr
