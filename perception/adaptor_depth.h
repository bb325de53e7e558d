// Seed 001 Sec. IV-C: the refuelling adaptor's 3-D position from the depth stream aligned to the
// colour image, inside the detected box. The seed reads the depth at the box and deprojects it
// with rs2_deproject_pixel_to_point; vtr makes the read robust: the median of the valid
// (non-zero) depth pixels on the adaptor's face (the ring annulus between the bore and the outer
// edge of the detected circle, or of the ellipse inscribed in the box scaled from the box to the
// face; the recessed poppet covers 45 % of the face disc 10 mm deeper and would pull a median of
// the whole disc towards it), back-projected through K at the disc centre (no distortion: the
// aligned stream of the seed is distortion-free, Brown-Conrady coefficients zero). The result is
// the position in the camera optical frame C (x right, y down, z forward) that the Kalman filter
// of Eq. 10-13 (perception/constant_acceleration_kalman.h) smooths.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>

#include "interfaces/refuelling_adaptor.h"

namespace vtr {

/// Parameters of the depth read-out.
struct AdaptorDepthParams {
  double depth_unit_m = 0.001;  ///< metres per depth count (RealSense default 1 mm; > 0)
  int min_valid_pixels = 20;    ///< fewest valid pixels in the annulus for a position (>= 1)
  /// Inner edge of the annulus read, as a fraction of the face's outer radius in [0, 1): default
  /// the bore (0.0318 / 0.0445, the ring only); 0 reads the whole disc.
  double inner_fraction =
      refuelling_adaptor::kBoreRadius_m / refuelling_adaptor::kFaceOuterRadius_m;
  /// The face's outer radius as a fraction of the box's half-size, (0, 1], for the *_in_box
  /// read: default 0.0445 / 0.075, a box around the whole adaptor outline (detect_adaptor's box
  /// and the truth box are bounded by the flange; the flange lying 0.063 m behind the face makes
  /// the face slightly larger than this fraction, by d / (d - 0.063) at face depth d); 1 for a
  /// box that is tight on the face ring.
  double box_face_fraction =
      refuelling_adaptor::kFaceOuterRadius_m / refuelling_adaptor::kFlangeRadius_m;
  /// Occluder gate, a fraction > 0: only depths within gate_fraction x z_expected of the
  /// expected face depth z_expected = fx kFaceOuterRadius_m / a (a: the larger semi-axis of the
  /// read ellipse, px; pinhole size-distance relation) enter the median, so that a nearer object
  /// over the ring (the nozzle) or the recess behind it does not move it. Default 0.35: wide
  /// enough for the radius error of a box read (the flange-to-face fraction is 26 % off at
  /// 0.2 m, 6 % at 1 m), narrow enough to drop a nozzle at less than 0.65 z_expected. Give a
  /// large value (e.g. 1e9) to turn the gate off.
  double gate_fraction = 0.35;
};

/// The face position read from the depth image.
struct AdaptorDepthPosition {
  Eigen::Vector3d p_CA_m = Eigen::Vector3d::Zero();  ///< face centre in the optical frame, m
  double median_depth_m = 0.0;    ///< median depth (z) of the valid disc pixels, m
  int valid_pixels = 0;           ///< valid (non-zero) depth pixels inside the annulus and the gate
  int gated_pixels = 0;           ///< valid pixels left out by the occluder gate
  double expected_depth_m = 0.0;  ///< the gate's centre, fx kFaceOuterRadius_m / a, m
  int disc_pixels = 0;            ///< all pixels inside the annulus (within the image)
};

/// Median of the valid pixels of `depth` (CV_16UC1, counts of depth_unit_m, 0 = no data) whose
/// centres (OpenCV convention: pixel (u, v) at integer coordinates) lie inside the ellipse with
/// centre centre_px, semi-axes semi_axes_px (u, v; pixels, > 0) aligned with the image axes, and
/// whose depth passes the occluder gate (AdaptorDepthParams::gate_fraction): the
/// middle value for an odd count, the mean of the two middle values for an even count, times
/// depth_unit_m. p_CA_m = median_depth_m K^-1 [u_c, v_c, 1]^T (K: pinhole, pixels). None when
/// fewer than min_valid_pixels are valid. Throws std::invalid_argument for a bad image, K,
/// ellipse or params.
std::optional<AdaptorDepthPosition> adaptor_position_in_ellipse(
    const cv::Mat& depth, const Eigen::Matrix3d& K, const cv::Point2d& centre_px,
    const cv::Point2d& semi_axes_px, const AdaptorDepthParams& params = {});

/// adaptor_position_in_ellipse on the detected face circle (centre, outer radius in pixels).
std::optional<AdaptorDepthPosition> adaptor_position_in_circle(
    const cv::Mat& depth, const Eigen::Matrix3d& K, const cv::Point2d& centre_px, double radius_px,
    const AdaptorDepthParams& params = {});

/// adaptor_position_in_ellipse on the ellipse inscribed in box_px (x, y, width, height in the
/// same pixel coordinates as K, e.g. detect_adaptor's box): centre (x + w / 2, y + h / 2),
/// semi-axes box_face_fraction (w / 2, h / 2).
std::optional<AdaptorDepthPosition> adaptor_position_in_box(const cv::Mat& depth,
                                                            const Eigen::Matrix3d& K,
                                                            const cv::Rect2d& box_px,
                                                            const AdaptorDepthParams& params = {});

}  // namespace vtr
