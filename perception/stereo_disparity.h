// Disparity from a rectified 8-bit pair (seed 003 Sec. 3: "the OpenCV stereo block matching
// function matches features along the epipolar lines and creates a disparity map"), with
// OpenCV's StereoBM (the seed's matcher) or StereoSGBM.
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace vtr {

/// Matcher settings (OpenCV's names; see cv::StereoBM and cv::StereoSGBM).
struct StereoMatchParams {
  std::string method = "bm";   ///< "bm" (cv::StereoBM) or "sgbm" (cv::StereoSGBM, MODE_SGBM)
  int num_disparities = 128;   ///< search range, pixels; a positive multiple of 16
  int block_size = 15;         ///< matched block side, pixels; odd (bm: 5..255)
  int min_disparity = 0;       ///< smallest disparity searched, pixels
  int uniqueness_ratio = 10;   ///< best cost must beat the second best by this many percent
  int speckle_window = 100;    ///< largest speckle region removed, pixels; 0 disables the filter
  int speckle_range = 2;       ///< disparity spread allowed inside a region, pixels
  int texture_threshold = 10;  ///< bm only: minimum block texture (sum |dI/dx|); below -> invalid
  int pre_filter_cap = 31;     ///< clip of the prefiltered image, 1..63
  int disp12_max_diff = -1;    ///< left-right consistency tolerance, pixels; < 0 disables it
  int sgbm_p1 = 0;             ///< sgbm smoothness penalty for +-1 px steps; 0: 8 block_size^2
  int sgbm_p2 = 0;             ///< sgbm penalty for larger steps; 0: 32 block_size^2
};

/// Disparity of every pixel of the rectified left image, in pixels (CV_32FC1, OpenCV's 16x
/// fixed-point values / 16); pixels the matcher rejects are NaN. Inputs: CV_8UC1, same size,
/// rectified (StereoRectifier). Deterministic: StereoBM's stripes depend on the image size only
/// and MODE_SGBM is single-threaded. Throws std::invalid_argument on bad images or parameters.
cv::Mat compute_disparity(const cv::Mat& left_rect, const cv::Mat& right_rect,
                          const StereoMatchParams& params);

/// Fraction (0..1) of finite pixels of a CV_32FC1 disparity map; 0 for an empty map.
double disparity_fill_rate(const cv::Mat& disparity);

}  // namespace vtr
