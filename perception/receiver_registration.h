// Seed 002's receiver pose from one flash-LiDAR frame (Sec. 3.4-3.7): the range image is
// median-blurred (Sec. 3.4), turned into a cloud (Eq. 4-7), cut to a box around the expected
// receiver (a static box, or the seed's "dynamic filter" that follows the last estimate), thinned
// to voxels (Sec. 3.6, 0.2 m), and a reference model of the receiver is registered onto it with
// point-to-point ICP (Besl-McKay), point-to-plane ICP or FGR on FPFH features (Sec. 2.3.4.3,
// 3.6); Algorithm 1 (Sec. 3.7) scores the result. One ReceiverRegistration per method keeps that
// method's own track (its box and its ICP seed), as if each ran on its own computer.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "interfaces/frames.h"
#include "perception/cloud_registration.h"
#include "perception/lidar_point_cloud.h"

namespace vtr {

/// The registration methods compared by seed 002.
enum class RegistrationMethod {
  kIcpPointToPoint,  ///< Besl-McKay ICP: point-to-point error (the seed's "original ICP")
  kIcpPointToPlane,  ///< ICP minimising the distance to the reference's tangent planes
  kFgr               ///< Fast Global Registration on FPFH features (no initial pose)
};

/// "icp_point_to_point", "icp_point_to_plane" or "fgr".
const char* registration_method_name(RegistrationMethod method);
/// The method of a name above; nullopt for any other text.
std::optional<RegistrationMethod> registration_method_from_name(const std::string& name);
/// The three names, in the order above.
std::vector<std::string> registration_method_names();

/// Settings of the chain (every length in metres).
struct ReceiverRegistrationParams {
  int median_kernel = 3;  ///< cv::medianBlur kernel on the range image: 0 = off, 3 or 5
  LidarProjection projection = LidarProjection::kPinhole;  ///< pixel -> direction (Eq. 4-7)
  /// Box half sides along the receiver's expected axes, metres (around its body origin).
  Eigen::Vector3d box_half_extent_m{9.0, 9.0, 3.0};
  bool follow_estimate = true;        ///< the box (and ICP's seed) follow the last registration
  double voxel_m = 0.2;               ///< voxel edge of the thinned sensed and FGR reference clouds
  std::size_t min_cloud_points = 10;  ///< fewer voxel points in the box: no registration
  IcpParams icp;                      ///< the first (wide-gate) ICP pass
  double fine_correspondence_m = 0.0;  ///< a second ICP pass with this gate, metres; 0 = none
  /// ICP with fewer sensed points paired than this (final pass) is "no registration".
  std::size_t min_icp_correspondences = 10;
  /// FGR settings; its normal and feature radii are set from voxel_m by the 1 : 2 : 5 rule when
  /// `fgr_radii_from_voxel` is true (seed 002 Sec. 3.6).
  FgrParams fgr;
  bool fgr_radii_from_voxel = true;  ///< normal radius 2 voxel_m, feature radius 5 voxel_m
};

/// One frame's outcome for one method.
struct ReceiverRegistrationResult {
  bool registered = false;  ///< false: "no registration" (too few points or correspondences)
  /// The receiver body frame R in the sensor's optical frame S (p_S = X_SR p_R); the seed pose
  /// when not registered.
  Eigen::Isometry3d X_SR = Eigen::Isometry3d::Identity();
  double mse_m2 = 0.0;              ///< Algorithm 1's MSE of X_SR, m^2 (NaN: no sensed points)
  std::size_t correspondences = 0;  ///< pairs of the final registration
  double fitness = 0.0;             ///< the registration's own inlier fraction, 0..1
  std::size_t cloud_points = 0;     ///< points of the (blurred) range image
  std::size_t boxed_points = 0;     ///< ... inside the box
  std::vector<Eigen::Vector3d> sensed_S;  ///< the voxel points registered, optical frame, m
  double run_time_s = 0.0;  ///< wall-clock seconds of the whole chain (not deterministic)
};

/// Sec. 3.4 and Eq. 4-7: the frame's points in its optical frame, metres, after the median blur
/// of the range image (kernel 0 = none, 3 or 5). The same for every method: a pipeline that runs
/// several builds it once per frame. Throws std::invalid_argument for another kernel.
std::vector<Eigen::Vector3d> receiver_frame_cloud(const FlashLidarFrame& frame, int median_kernel,
                                                  LidarProjection projection);

/// One method's receiver tracker.
class ReceiverRegistration {
 public:
  /// reference_R: points on the receiver's surface in its body frame (metres; dense, e.g.
  /// sampled from its mesh). Throws std::invalid_argument for an empty reference, a kernel other
  /// than 0, 3 or 5, a non-positive voxel or box side, or invalid ICP / FGR settings.
  ReceiverRegistration(RegistrationMethod method, const ReceiverRegistrationParams& params,
                       std::vector<Eigen::Vector3d> reference_R);

  /// Registers the receiver in `frame`. X_SR_expected: where navigation expects the receiver in
  /// the sensor frame (its attitude is the tanker's, seed 002 Sec. 1.3): the box is centred on it
  /// (or on the last registration when following) and ICP starts from its rotation with the
  /// box's translation. Deterministic apart from run_time_s.
  ReceiverRegistrationResult register_frame(const FlashLidarFrame& frame,
                                            const Eigen::Isometry3d& X_SR_expected);
  /// register_frame on the frame's receiver_frame_cloud (built with this tracker's kernel and
  /// projection); run_time_s then covers the box, voxels, registration and MSE only.
  ReceiverRegistrationResult register_cloud(const std::vector<Eigen::Vector3d>& cloud_S,
                                            const Eigen::Isometry3d& X_SR_expected);

  /// The method.
  RegistrationMethod method() const { return method_; }
  /// The last registered pose, if any.
  const std::optional<Eigen::Isometry3d>& last_estimate() const { return last_X_SR_; }
  /// The FGR reference (the reference thinned to voxel_m voxels), body frame, metres.
  const std::vector<Eigen::Vector3d>& voxel_reference() const { return voxel_reference_R_; }

 private:
  ReceiverRegistrationResult register_icp(std::vector<Eigen::Vector3d> sensed_S,
                                          const Eigen::Isometry3d& X_SR_seed) const;
  ReceiverRegistrationResult register_global(std::vector<Eigen::Vector3d> sensed_S,
                                             const Eigen::Isometry3d& X_SR_seed) const;

  RegistrationMethod method_;
  ReceiverRegistrationParams params_;
  std::vector<Eigen::Vector3d> reference_R_;
  std::vector<Eigen::Vector3d> voxel_reference_R_;
  std::optional<PreparedCloud> prepared_;  // the method's prepared reference
  std::optional<Eigen::Isometry3d> last_X_SR_;
};

}  // namespace vtr
