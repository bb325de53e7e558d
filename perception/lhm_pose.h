// Marker pose from normalised image points: the orthogonal-iteration algorithm of Lu, Hager and
// Mjolsness ("Fast and globally convergent pose estimation from video images", IEEE TPAMI 22(6),
// 2000; "LHM", seed 004 ref. [18]) and its binocular extension, seed 004 Sec. 2.2 Eq. 2: minimise
// the object-space collinearity error summed over the cameras of a calibrated rig whose left
// camera is the reference frame. Also the pixel reprojection error that seed 004 gates at 20.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "interfaces/camera_frame.h"

namespace vtr {

/// Pose of the marker (model) frame M in the rig's reference (left camera optical) frame L:
/// p_L = R_LM p_M + p_LM. The [R t] that seed 004 Eq. 2 solves for.
struct MarkerPose {
  Eigen::Matrix3d R_LM = Eigen::Matrix3d::Identity();  ///< rotation M -> L
  Eigen::Vector3d p_LM_m = Eigen::Vector3d::Zero();    ///< origin of M in L, metres
};

/// One camera of a rig: intrinsics of its undistorted image and its optical frame C in the
/// reference frame L, p_L = R_LC p_C + p_LC: seed 004 Eq. 2's [R^c t^c] ([I 0] for the left
/// camera, [R^rl t^rl] from the stereo calibration for the right).
struct RigCamera {
  /// Pinhole intrinsics, pixels; OpenCV's convention (pixel centres at integer coordinates).
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d R_LC = Eigen::Matrix3d::Identity();  ///< rotation C -> L
  Eigen::Vector3d p_LC_m = Eigen::Vector3d::Zero();    ///< origin of C in L, metres
};

/// The reference (left) camera alone: K with [I 0].
RigCamera mono_rig(const Eigen::Matrix3d& K);

/// Left and right cameras of a stereo calibration (OpenCV's X_right = R X_left + T): the left
/// is [I 0] with K1, the right has K2 and R^rl = R^T, t^rl = -R^T T (metres).
std::array<RigCamera, 2> stereo_rig(const StereoCalibration& calibration);

/// One marker seen by one camera: the index of its model point and its undistorted normalised
/// image coordinates (x/z, y/z of the optical frame, e.g. from cv::undistortPoints).
struct MarkerObservation {
  int model_index = 0;                           ///< index into the model points
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();  ///< normalised coordinates (dimensionless)
};

/// What one camera of the rig saw.
struct CameraView {
  RigCamera camera;                        ///< the camera (its K is used for pixel errors only)
  std::vector<MarkerObservation> markers;  ///< its observations, any subset of the model
};

/// Stopping rule of the LHM iteration.
struct LhmOptions {
  int max_iterations = 1000;  ///< iterations of the (R, t) update, >= 1 (exact data: ~300)
  /// Stop when the object-space error decreases by less than this fraction of itself.
  double relative_tolerance = 1e-12;
  /// Stop when the object-space error falls below this, m^2 (exact data).
  double absolute_tolerance_m2 = 1e-20;
};

/// Outcome of an LHM solve.
struct LhmResult {
  MarkerPose pose;                     ///< the estimate
  int iterations = 0;                  ///< (R, t) updates done
  double object_space_error_m2 = 0.0;  ///< Eq. 2's sum of squared collinearity errors, m^2
  bool converged = false;              ///< a tolerance was met before max_iterations
};

/// Seed 004 Eq. 2 (binocular LHM; one view gives the original LHM): minimises
/// E(R, t) = sum_c sum_i |(I - V_i^c)(R P_i + t - t^c)|^2 with the line-of-sight projector
/// V_i^c = v v^T / v^T v, v = R^c [x_i^c y_i^c 1]^T. Each iteration projects the current points
/// on their lines of sight, solves the absolute orientation of the model to them by SVD and sets
/// t to its closed-form optimum t(R) (Lu et al. 2000, Sec. 3-4); E never increases. `initial`
/// empty: the weak-perspective start of Lu et al. (the image points put at the depth that
/// matches the model's spread). Throws std::invalid_argument for a model index out of range or
/// fewer than 3 observations of 3 distinct model points.
LhmResult lhm_pose(const std::vector<Eigen::Vector3d>& model_points_m,
                   const std::vector<CameraView>& views,
                   const std::optional<MarkerPose>& initial = std::nullopt,
                   const LhmOptions& options = LhmOptions{});

/// The original (mono) LHM in the camera's own frame: lhm_pose with one view [I 0].
LhmResult lhm_pose_mono(const std::vector<Eigen::Vector3d>& model_points_m,
                        const std::vector<MarkerObservation>& markers,
                        const std::optional<MarkerPose>& initial = std::nullopt,
                        const LhmOptions& options = LhmOptions{});

/// Binocular LHM (seed 004 Eq. 2) in the left frame; `right_camera` holds [R^rl t^rl] (see
/// stereo_rig).
LhmResult lhm_pose_binocular(const std::vector<Eigen::Vector3d>& model_points_m,
                             const std::vector<MarkerObservation>& left_markers,
                             const std::vector<MarkerObservation>& right_markers,
                             const RigCamera& right_camera,
                             const std::optional<MarkerPose>& initial = std::nullopt,
                             const LhmOptions& options = LhmOptions{});

/// Where model point p_M appears in `camera`'s undistorted image, pixels (u right, v down,
/// OpenCV pixel centres): K [x/z y/z 1]^T of p_C = R_LC^T (R_LM p_M + p_LM - p_LC). NaN when the
/// point is not in front of the camera (z <= 0).
Eigen::Vector2d project_marker(const Eigen::Vector3d& p_M_m, const MarkerPose& pose,
                               const RigCamera& camera);

/// Undistorted normalised coordinates -> undistorted pixels: K [x y 1]^T.
Eigen::Vector2d normalised_to_pixel(const Eigen::Vector2d& xy, const Eigen::Matrix3d& K);

/// Pixel reprojection error of a pose over all observations of all views, in the undistorted
/// image plane of each camera (|K-projected model point - K [x y 1]|).
struct ReprojectionError {
  double rms_px = 0.0;   ///< sqrt(mean squared distance), pixels: what the gate uses
  double mean_px = 0.0;  ///< mean distance, pixels
  double max_px = 0.0;   ///< largest distance, pixels
  int count = 0;         ///< observations summed over (markers x cameras)
};

/// Reprojection error of `pose` (see ReprojectionError); a point behind a camera counts as
/// +infinity. No observations: all zero. Throws std::invalid_argument for a bad model index.
ReprojectionError reprojection_error(const std::vector<Eigen::Vector3d>& model_points_m,
                                     const std::vector<CameraView>& views, const MarkerPose& pose);

}  // namespace vtr
