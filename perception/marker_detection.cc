#include "perception/marker_detection.h"

#include <algorithm>
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace vtr {
namespace {

cv::Mat structuring_element(int size_px) {
  const int k = std::max(1, size_px | 1);  // odd
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k));
}

}  // namespace

cv::Mat camera_image_to_rgb8(const CameraImage& image) {
  if (image.bit_depth != 8 || image.channels != 3 || image.width <= 0 || image.height <= 0 ||
      image.pixels8.size() != image.sample_count()) {
    throw std::invalid_argument("camera_image_to_rgb8: need an 8-bit RGB image of width*height*3");
  }
  cv::Mat rgb(image.height, image.width, CV_8UC3);
  std::copy(image.pixels8.begin(), image.pixels8.end(), rgb.data);
  return rgb;
}

cv::Mat red_marker_mask(const cv::Mat& rgb, const MarkerDetectorParams& params) {
  if (rgb.type() != CV_8UC3) throw std::invalid_argument("red_marker_mask: need CV_8UC3 RGB");
  // Sec. 2.1: RGB -> HSV, threshold segmentation on hue and saturation (and value).
  cv::Mat hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  cv::Mat low, high, mask;
  cv::inRange(hsv, cv::Scalar(0, params.saturation_min, params.value_min),
              cv::Scalar(params.hue_max_low, params.saturation_max, params.value_max), low);
  cv::inRange(hsv, cv::Scalar(params.hue_min_high, params.saturation_min, params.value_min),
              cv::Scalar(179, params.saturation_max, params.value_max), high);
  cv::bitwise_or(low, high, mask);
  // Sec. 2.1: opening (removes specks) then closing (fills small holes).
  if (params.open_kernel_px > 1) {
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN, structuring_element(params.open_kernel_px));
  }
  if (params.close_kernel_px > 1) {
    cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, structuring_element(params.close_kernel_px));
  }
  return mask;
}

std::vector<MarkerBlob> detect_blobs(const cv::Mat& mask, const MarkerDetectorParams& params) {
  if (mask.type() != CV_8UC1) throw std::invalid_argument("detect_blobs: need a CV_8UC1 mask");
  // Sec. 2.1: SimpleBlobDetector on the binary mask (one threshold), area and circularity bounds.
  cv::SimpleBlobDetector::Params p;
  p.minThreshold = 127;
  p.maxThreshold = 128;
  p.thresholdStep = 10;
  p.minRepeatability = 1;
  p.minDistBetweenBlobs = static_cast<float>(params.min_distance_between_blobs_px);
  p.filterByColor = true;
  p.blobColor = 255;
  p.filterByArea = true;
  p.minArea = static_cast<float>(params.min_area_px2);
  p.maxArea = static_cast<float>(params.max_area_px2);
  p.filterByCircularity = true;  // C = 4 pi S / p^2 of the contour
  p.minCircularity = static_cast<float>(params.min_circularity);
  p.maxCircularity = static_cast<float>(params.max_circularity);
  p.filterByInertia = false;
  p.filterByConvexity = false;
  const cv::Ptr<cv::SimpleBlobDetector> detector = cv::SimpleBlobDetector::create(p);
  std::vector<cv::KeyPoint> keypoints;
  detector->detect(mask, keypoints);

  cv::Mat labels, stats, centroids;
  cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<MarkerBlob> blobs;
  for (const cv::KeyPoint& k : keypoints) {
    MarkerBlob b;
    b.centre_px = Eigen::Vector2d(k.pt.x, k.pt.y);
    b.diameter_px = k.size;
    const int col = std::clamp(cvRound(k.pt.x), 0, mask.cols - 1);
    const int row = std::clamp(cvRound(k.pt.y), 0, mask.rows - 1);
    const int label = labels.at<int>(row, col);
    b.area_px2 = label > 0 ? stats.at<int>(label, cv::CC_STAT_AREA) : 0.0;
    blobs.push_back(b);
  }
  std::sort(blobs.begin(), blobs.end(), [](const MarkerBlob& a, const MarkerBlob& b) {
    return a.centre_px.y() != b.centre_px.y() ? a.centre_px.y() < b.centre_px.y()
                                              : a.centre_px.x() < b.centre_px.x();
  });
  return blobs;
}

void undistort_blobs(std::vector<MarkerBlob>& blobs, const Eigen::Matrix3d& K,
                     const Eigen::Matrix<double, 5, 1>& D) {
  if (blobs.empty()) return;
  cv::Mat k(3, 3, CV_64F), d(1, 5, CV_64F);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) k.at<double>(r, c) = K(r, c);
  }
  for (int i = 0; i < 5; ++i) d.at<double>(0, i) = D(i);
  std::vector<cv::Point2d> in, out;
  for (const MarkerBlob& b : blobs) in.emplace_back(b.centre_px.x(), b.centre_px.y());
  // Sec. 2.1: distortion correction of the blob centres (no R, no P: normalised coordinates);
  // iterated to convergence instead of OpenCV's default 5 fixed-point steps.
  cv::undistortPoints(
      in, out, k, d, cv::noArray(), cv::noArray(),
      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-10));
  for (std::size_t i = 0; i < blobs.size(); ++i) {
    blobs[i].normalised = Eigen::Vector2d(out[i].x, out[i].y);
  }
}

std::vector<MarkerBlob> detect_markers(const CameraImage& image, const Eigen::Matrix3d& K,
                                       const Eigen::Matrix<double, 5, 1>& D,
                                       const MarkerDetectorParams& params) {
  std::vector<MarkerBlob> blobs =
      detect_blobs(red_marker_mask(camera_image_to_rgb8(image), params), params);
  undistort_blobs(blobs, K, D);
  return blobs;
}

}  // namespace vtr
