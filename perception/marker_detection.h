// Red-marker detection in an 8-bit RGB image, seed 004 Sec. 2.1: RGB -> HSV, hue / saturation /
// value bounds (red wraps around hue 0, so two hue ranges), morphological opening then closing,
// cv::SimpleBlobDetector with area and circularity bounds (C = 4 pi S / p^2), and
// cv::undistortPoints of the blob centroids to normalised image coordinates.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "interfaces/camera_frame.h"

namespace vtr {

/// Thresholds of the detector. Hue is OpenCV's 8-bit HSV hue, degrees / 2 in [0, 180);
/// saturation and value in [0, 255]. A pixel is a marker pixel when hue <= hue_max_low or
/// hue >= hue_min_high (red wraps around 0) and its saturation and value lie within bounds.
struct MarkerDetectorParams {
  int hue_max_low = 10;        ///< red range 1: hue in [0, hue_max_low] (OpenCV hue units)
  int hue_min_high = 170;      ///< red range 2: hue in [hue_min_high, 179] (OpenCV hue units)
  int saturation_min = 110;    ///< lower saturation bound, [0, 255]
  int saturation_max = 255;    ///< upper saturation bound, [0, 255]
  int value_min = 60;          ///< lower value (brightness) bound, [0, 255]; lower it in poor light
  int value_max = 255;         ///< upper value bound, [0, 255]
  int open_kernel_px = 3;      ///< elliptical opening kernel size, pixels (odd; <= 1: none)
  int close_kernel_px = 5;     ///< elliptical closing kernel size, pixels (odd; <= 1: none)
  double min_area_px2 = 12.0;  ///< smallest blob area S, pixels^2
  double max_area_px2 = 20000.0;  ///< largest blob area S, pixels^2
  double min_circularity = 0.75;  ///< smallest C = 4 pi S / p^2 (a disc: about 0.85-1)
  double max_circularity = 1.01;  ///< largest C (OpenCV's polygon contour can exceed 1 slightly)
  double min_distance_between_blobs_px = 4.0;  ///< SimpleBlobDetector's minDistBetweenBlobs
};

/// One detected marker blob.
struct MarkerBlob {
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();  ///< centroid (u right, v down), pixels,
                                                        ///< OpenCV pixel centres at integers
  double area_px2 = 0.0;     ///< pixel count S of its connected region in the mask, pixels^2
  double diameter_px = 0.0;  ///< SimpleBlobDetector's size, pixels
  Eigen::Vector2d normalised = Eigen::Vector2d::Zero();  ///< undistorted x/z, y/z (see below)
};

/// The 8-bit RGB image as a CV_8UC3 cv::Mat in RGB order (a copy). Throws std::invalid_argument
/// unless image is 8-bit, 3-channel and its buffer has width*height*3 samples.
cv::Mat camera_image_to_rgb8(const CameraImage& image);

/// Binary (0 / 255, CV_8UC1) marker mask of an RGB CV_8UC3 image: HSV bounds, then opening and
/// closing (seed 004 Sec. 2.1).
cv::Mat red_marker_mask(const cv::Mat& rgb, const MarkerDetectorParams& params);

/// Blobs of a binary mask with cv::SimpleBlobDetector (area and circularity filters only; the
/// centroid is the detector's contour-moment centre), sorted by (v, u) for determinism.
/// `normalised` is left zero.
std::vector<MarkerBlob> detect_blobs(const cv::Mat& mask, const MarkerDetectorParams& params);

/// Fills each blob's `normalised` with cv::undistortPoints(centre, K, D) (OpenCV's model,
/// D = k1, k2, p1, p2, k3; K with pixel centres at integers as interfaces/camera_frame.h).
void undistort_blobs(std::vector<MarkerBlob>& blobs, const Eigen::Matrix3d& K,
                     const Eigen::Matrix<double, 5, 1>& D);

/// The whole of seed 004 Sec. 2.1 on one image: mask, blobs, undistorted centroids.
std::vector<MarkerBlob> detect_markers(const CameraImage& image, const Eigen::Matrix3d& K,
                                       const Eigen::Matrix<double, 5, 1>& D,
                                       const MarkerDetectorParams& params = MarkerDetectorParams{});

}  // namespace vtr
