// Seed 001 Sec. IV-C: the refuelling adaptor's 6-D pose (the seed gives only the 3-D position
// from depth; vtr adds the orientation) with cv::solvePnP from the adaptor's known geometry
// (interfaces/refuelling_adaptor.h).
//
// Features (refuelling_adaptor::pnp_object_points_A_m, in this order): the centres of the three
// bayonet lugs (radius 0.0503 m, z = -0.016 m, at 0, 120, 240 deg about +z of frame A), then the
// three points of the face ring's outer edge (radius 0.0445 m, z = 0) on the same directions.
// The detector finds them around the detected ring (perception/adaptor_detector.h: the lug phase
// from the grey profile on the projected lug-centre circle, the points projected under its
// fronto-parallel face model).
//
// Solver: cv::solvePnP with SOLVEPNP_SQPNP and SOLVEPNP_EPNP for initial poses, then
// cv::solvePnPRefineLM (to a 1e-14 step) from each and from each one's "Necker" partner (the face
// normal mirrored about the line of sight: the second minimum of a nearly flat target seen
// tilted); the lowest reprojection error wins. IPPE needs coplanar points and the six features
// lie on two planes 16 mm apart; ITERATIVE without a guess starts from a 6-point DLT, ill-
// conditioned for a set only 16 mm deep across 112 mm (it ends in a local minimum on some noisy
// draws). SQPNP is globally optimal in its object-space error but not in the reprojection error:
// alone (with LM) left 70 of 2000 0.5 px noise draws at 40 deg tilt in the wrong basin. Internally
// the rotation is solved relative to the face-on orientation (see the .cc), away from the 180 deg
// rotation vector where cv::Rodrigues loses precision.
//
// Ambiguity: the three lugs look alike, so the pose is observable only modulo a 120 deg roll
// about the adaptor's +z: the three cyclic assignments of image lugs to model lugs give three
// poses with the same reprojection error (exactly, up to rounding). adaptor_pose_candidates
// returns all three; adaptor_pose_from_detection picks the one nearest a prior orientation when
// one is given, else the assignment whose image lug 0 is the detector's lug_angles_rad[0].
#pragma once

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "interfaces/refuelling_adaptor.h"
#include "perception/adaptor_detector.h"

namespace vtr {

/// Parameters of the adaptor PnP.
struct AdaptorPnpParams {
  bool refine_lm = true;                 ///< run cv::solvePnPRefineLM after SQPNP
  double max_rms_reprojection_px = 3.0;  ///< largest RMS reprojection error accepted, px (> 0)
};

/// An adaptor pose in the camera optical frame C (x right, y down, z forward):
/// X_C = R_CA X_A + p_CA_m for a point X_A of frame A.
struct AdaptorPose {
  Eigen::Matrix3d R_CA = Eigen::Matrix3d::Identity();  ///< rotation A -> C
  Eigen::Vector3d p_CA_m = Eigen::Vector3d::Zero();    ///< frame A's origin in C, m
  double rms_reprojection_px = 0.0;  ///< RMS reprojection error over the 6 features, px
  int lug_shift = 0;  ///< assignment used: model lug j <-> detector lug (lug_shift - j) mod 3
};

/// Pose from the six image points (px, OpenCV pixel convention), given in the order of
/// refuelling_adaptor::pnp_object_points_A_m (lug centres 0..2, then face-edge points 0..2), with
/// intrinsics K (pixels) and OpenCV distortion D (k1, k2, p1, p2, k3). None when the solver fails,
/// the adaptor would lie behind the camera, or the RMS reprojection error exceeds the bound.
/// Throws std::invalid_argument for non-finite points, a bad K or bad params.
std::optional<AdaptorPose> solve_adaptor_pnp(
    const std::array<cv::Point2d, refuelling_adaptor::kPnpPointCount>& image_points_px,
    const Eigen::Matrix3d& K,
    const Eigen::Matrix<double, 5, 1>& D = Eigen::Matrix<double, 5, 1>::Zero(),
    const AdaptorPnpParams& params = {});

/// The image points of a detection for assignment `lug_shift` (0..2): model lug j takes the
/// detector's lug (lug_shift - j) mod 3 (the face is seen from its front, so the model's
/// counter-clockwise lug order about +z runs with decreasing image angle).
std::array<cv::Point2d, refuelling_adaptor::kPnpPointCount> adaptor_image_points(
    const AdaptorDetection& detection, int lug_shift);

/// The three poses of the 120 deg roll ambiguity (lug_shift 0, 1, 2; failed ones left out), in
/// lug_shift order, from a detection with intrinsics K (no distortion: the detector assumes an
/// undistorted image).
std::vector<AdaptorPose> adaptor_pose_candidates(const AdaptorDetection& detection,
                                                 const Eigen::Matrix3d& K,
                                                 const AdaptorPnpParams& params = {});

/// One pose from the candidates: the one whose R_CA is nearest (geodesic angle) to R_CA_prior when
/// given, else the first (lug_shift 0 unless that one failed). None when every assignment fails.
std::optional<AdaptorPose> adaptor_pose_from_detection(
    const AdaptorDetection& detection, const Eigen::Matrix3d& K,
    const std::optional<Eigen::Matrix3d>& R_CA_prior = std::nullopt,
    const AdaptorPnpParams& params = {});

/// Geodesic angle between two rotations, radians in [0, pi].
double rotation_angle_between_rad(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b);

}  // namespace vtr
