#include "perception/receiver_registration.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "perception/cloud_filters.h"
#include "perception/range_median_filter.h"
#include "perception/registration_mse.h"

namespace vtr {

const char* registration_method_name(RegistrationMethod method) {
  switch (method) {
    case RegistrationMethod::kIcpPointToPoint:
      return "icp_point_to_point";
    case RegistrationMethod::kIcpPointToPlane:
      return "icp_point_to_plane";
    case RegistrationMethod::kFgr:
      return "fgr";
  }
  return "";
}

std::optional<RegistrationMethod> registration_method_from_name(const std::string& name) {
  for (const RegistrationMethod m :
       {RegistrationMethod::kIcpPointToPoint, RegistrationMethod::kIcpPointToPlane,
        RegistrationMethod::kFgr})
    if (name == registration_method_name(m)) return m;
  return std::nullopt;
}

std::vector<std::string> registration_method_names() {
  return {"icp_point_to_point", "icp_point_to_plane", "fgr"};
}

ReceiverRegistration::ReceiverRegistration(RegistrationMethod method,
                                           const ReceiverRegistrationParams& params,
                                           std::vector<Eigen::Vector3d> reference_R)
    : method_(method), params_(params), reference_R_(std::move(reference_R)) {
  if (reference_R_.empty())
    throw std::invalid_argument("ReceiverRegistration: the reference cloud is empty");
  if (params_.median_kernel != 0 && params_.median_kernel != 3 && params_.median_kernel != 5)
    throw std::invalid_argument("ReceiverRegistration: median_kernel must be 0, 3 or 5");
  if (!(params_.box_half_extent_m.minCoeff() > 0.0))
    throw std::invalid_argument("ReceiverRegistration: every box side must be > 0");
  if (!(params_.fine_correspondence_m >= 0.0))
    throw std::invalid_argument("ReceiverRegistration: fine_correspondence_m must be >= 0");
  if (params_.fgr_radii_from_voxel) {
    params_.fgr.normal_radius_m = 2.0 * params_.voxel_m;
    params_.fgr.feature_radius_m = 5.0 * params_.voxel_m;
  }
  voxel_reference_R_ = voxel_downsample(reference_R_, params_.voxel_m);  // checks voxel_m > 0
  // The reference is fixed: its normals (point-to-plane) and FPFH features (FGR) are prepared
  // once, not per frame.
  if (method_ == RegistrationMethod::kFgr)
    prepared_ = PreparedCloud::with_fpfh(voxel_reference_R_, params_.fgr);
  else if (method_ == RegistrationMethod::kIcpPointToPlane)
    prepared_ = PreparedCloud::with_knn_normals(reference_R_, params_.icp.normal_neighbours);
  else
    prepared_ = PreparedCloud(reference_R_);
}

std::vector<Eigen::Vector3d> receiver_frame_cloud(const FlashLidarFrame& frame, int median_kernel,
                                                  LidarProjection projection) {
  // Sec. 3.4: the median blur works on the range image, before the cloud (Eq. 4-7).
  return median_kernel == 0
             ? lidar_frame_to_points(frame, projection)
             : lidar_frame_to_points(median_blur_range(frame, median_kernel), projection);
}

ReceiverRegistrationResult ReceiverRegistration::register_frame(
    const FlashLidarFrame& frame, const Eigen::Isometry3d& X_SR_expected) {
  const auto start = std::chrono::steady_clock::now();
  ReceiverRegistrationResult result = register_cloud(
      receiver_frame_cloud(frame, params_.median_kernel, params_.projection), X_SR_expected);
  result.run_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

ReceiverRegistrationResult ReceiverRegistration::register_cloud(
    const std::vector<Eigen::Vector3d>& cloud_S, const Eigen::Isometry3d& X_SR_expected) {
  const auto start = std::chrono::steady_clock::now();
  // Sec. 3.5: the box around the expected receiver (the dynamic filter: around the last estimate),
  // turned to the expected attitude: the tanker's (Sec. 1.3).
  Eigen::Isometry3d box = X_SR_expected;
  if (params_.follow_estimate && last_X_SR_) box.translation() = last_X_SR_->translation();
  std::vector<Eigen::Vector3d> boxed_S =
      points_in_oriented_box(cloud_S, box, params_.box_half_extent_m);
  const std::size_t boxed = boxed_S.size();
  // Sec. 3.6: voxels thin the cloud (the seed's 0.2 m).
  std::vector<Eigen::Vector3d> sensed_S =
      boxed_S.empty() ? std::vector<Eigen::Vector3d>{} : voxel_downsample(boxed_S, params_.voxel_m);

  ReceiverRegistrationResult result;
  if (sensed_S.size() < params_.min_cloud_points) {
    result.X_SR = box;
    result.sensed_S = std::move(sensed_S);
    result.mse_m2 = result.sensed_S.empty()
                        ? std::numeric_limits<double>::quiet_NaN()
                        : registration_mse_m2(reference_R_, result.sensed_S, result.X_SR);
  } else if (method_ == RegistrationMethod::kFgr) {
    result = register_global(std::move(sensed_S), box);
  } else {
    result = register_icp(std::move(sensed_S), box);
  }
  result.cloud_points = cloud_S.size();
  result.boxed_points = boxed;
  if (result.registered) last_X_SR_ = result.X_SR;
  result.run_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

// ICP with each sensed point seeking its nearest reference point (the sensed cloud sees only
// part of the receiver, Sec. 1.3; the model's hidden faces then stay unpaired), seeded with the
// box pose; a second pass with the fine gate when set.
ReceiverRegistrationResult ReceiverRegistration::register_icp(
    std::vector<Eigen::Vector3d> sensed_S, const Eigen::Isometry3d& X_SR_seed) const {
  IcpParams icp = params_.icp;
  icp.point_to_plane = method_ == RegistrationMethod::kIcpPointToPlane;
  IcpResult pass = vtr::register_icp(sensed_S, *prepared_, X_SR_seed.inverse(), icp);
  if (params_.fine_correspondence_m > 0.0) {
    icp.max_correspondence_m = params_.fine_correspondence_m;
    pass = vtr::register_icp(sensed_S, *prepared_, pass.X_SR, icp);
  }
  ReceiverRegistrationResult result;
  result.X_SR = pass.X_SR.inverse();  // pass.X_SR moved the sensed points onto the reference
  result.correspondences = pass.correspondences;
  result.fitness = pass.fitness;
  result.registered = pass.correspondences >= params_.min_icp_correspondences;
  if (!result.registered) result.X_SR = X_SR_seed;
  result.mse_m2 = registration_mse_m2(reference_R_, sensed_S, result.X_SR);
  result.sensed_S = std::move(sensed_S);
  return result;
}

// FGR of the voxel reference onto the voxel sensed cloud (Sec. 3.6): global, the seed is only
// what is reported when it fails.
ReceiverRegistrationResult ReceiverRegistration::register_global(
    std::vector<Eigen::Vector3d> sensed_S, const Eigen::Isometry3d& X_SR_seed) const {
  const FgrResult fgr = register_fgr(*prepared_, sensed_S, params_.fgr);
  ReceiverRegistrationResult result;
  result.registered = fgr.registered;
  result.X_SR = fgr.registered ? fgr.X_SR : X_SR_seed;
  result.correspondences = fgr.correspondences;
  result.fitness = fgr.fitness;
  result.mse_m2 = registration_mse_m2(reference_R_, sensed_S, result.X_SR);
  result.sensed_S = std::move(sensed_S);
  return result;
}

}  // namespace vtr
