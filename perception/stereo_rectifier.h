// Stereo rectification of a calibrated camera pair (seed 003 Sec. 2.6 and Sec. 3, "the OpenCV
// rectify function rotates the image pairs to rectify the epipolar lines"): cv::stereoRectify
// with CALIB_ZERO_DISPARITY, then cv::initUndistortRectifyMap and cv::remap per image. Also the
// conversion of a CameraImage (8-bit RGB / gray EO or 16-bit IR) to the 8-bit gray image that
// block matching needs.
#pragma once

#include <opencv2/core.hpp>

#include "interfaces/camera_frame.h"

namespace vtr {

/// Linear map of 16-bit IR counts to 8 bits: out = clamp(255 (v - low) / (high - low), 0, 255).
struct IrScaling {
  double low_counts = 0.0;       ///< counts mapped to 0
  double high_counts = 65535.0;  ///< counts mapped to 255; must exceed low_counts
};

/// Robust IR contrast window of an image: the low_fraction and high_fraction quantiles of its
/// samples (defaults 1st and 99th percentile, so a few hot or dead pixels do not set the range),
/// from an exact 65536-bin histogram. When the quantiles coincide (a flat image) high is low + 1.
/// Precondition: image.bit_depth == 16 and 0 <= low_fraction < high_fraction <= 1.
IrScaling ir_scaling_from_percentiles(const CameraImage& image, double low_fraction = 0.01,
                                      double high_fraction = 0.99);

/// The image as one 8-bit gray cv::Mat (CV_8UC1, height x width, a copy). 8-bit RGB: cv::cvtColor
/// RGB2GRAY; 8-bit gray: copied; 16-bit (1 or 3 channels, RGB turned gray first): mapped with
/// `scaling`. Throws std::invalid_argument when the sizes, channels or bit depth are inconsistent.
cv::Mat camera_image_to_gray8(const CameraImage& image, const IrScaling& scaling = IrScaling{});

/// Rectification maps and projection matrices of one calibrated pair, computed once.
/// The rectified left frame is the left optical frame rotated by R1 (p_rect = R1 p_left); both
/// rectified cameras share the intrinsics of P1 and the epipolar lines are image rows.
class StereoRectifier {
 public:
  /// Builds the maps from `calibration` (OpenCV conventions, see StereoCalibration). alpha is
  /// cv::stereoRectify's free scaling: 0 keeps only valid pixels (default), 1 keeps all source
  /// pixels. Throws std::invalid_argument when width or height is not positive.
  explicit StereoRectifier(const StereoCalibration& calibration, double alpha = 0.0);

  /// Converts both images to 8-bit gray (camera_image_to_gray8; 16-bit IR uses the 1st/99th
  /// percentile window of the LEFT image for both, so that both images get the same mapping),
  /// then remaps them (bilinear, black outside). Throws std::invalid_argument when an image's
  /// size differs from the calibration's or the two bit depths differ.
  void rectify(const CameraImage& left, const CameraImage& right, cv::Mat& left_rect,
               cv::Mat& right_rect) const;

  /// Remaps 8-bit gray images that are already at the calibration's size.
  void rectify_gray(const cv::Mat& left_gray, const cv::Mat& right_gray, cv::Mat& left_rect,
                    cv::Mat& right_rect) const;

  const cv::Mat& R1() const { return R1_; }      ///< 3x3 CV_64F, left optical -> rectified left
  const cv::Mat& R2() const { return R2_; }      ///< 3x3 CV_64F, right optical -> rectified right
  const cv::Mat& P1() const { return P1_; }      ///< 3x4 CV_64F, rectified left projection, pixels
  const cv::Mat& P2() const { return P2_; }      ///< 3x4 CV_64F, rectified right projection, pixels
  const cv::Mat& Q() const { return Q_; }        ///< 4x4 CV_64F disparity-to-depth map (metres)
  cv::Size image_size() const { return size_; }  ///< rectified image size, pixels
  double focal_px() const;                       ///< rectified focal length f = P1(0,0), pixels
  double baseline_m() const;                     ///< rectified baseline b = -P2(0,3) / f, metres

 private:
  cv::Size size_;
  cv::Mat R1_, R2_, P1_, P2_, Q_;
  cv::Mat map1x_, map1y_, map2x_, map2y_;
};

}  // namespace vtr
