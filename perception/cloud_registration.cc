#include "perception/cloud_registration.h"

#include <open3d/geometry/KDTreeSearchParam.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/pipelines/registration/FastGlobalRegistration.h>
#include <open3d/pipelines/registration/Feature.h>
#include <open3d/pipelines/registration/Registration.h>
#include <open3d/pipelines/registration/TransformationEstimation.h>
#include <open3d/utility/Random.h>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "perception/single_thread_openmp.h"

// Determinism of Open3D's ICP: perception/single_thread_openmp.h.

namespace vtr {
namespace {

// Uniform double in [0, 1) from the top 53 bits of one 64-bit draw (no std:: distribution, whose
// algorithm the standard leaves to the library).
double unit_double(std::mt19937_64& gen) {
  return static_cast<double>(gen() >> 11) * 0x1.0p-53;
}

}  // namespace

struct PreparedCloud::Data {
  open3d::geometry::PointCloud cloud;
  std::shared_ptr<open3d::pipelines::registration::Feature> features;
};

PreparedCloud::PreparedCloud(std::shared_ptr<const Data> data) : data_(std::move(data)) {}

PreparedCloud::PreparedCloud(std::vector<Eigen::Vector3d> points) {
  auto data = std::make_shared<Data>();
  data->cloud.points_ = std::move(points);
  data_ = std::move(data);
}

PreparedCloud PreparedCloud::with_knn_normals(std::vector<Eigen::Vector3d> points,
                                              int normal_neighbours) {
  if (normal_neighbours < 3)
    throw std::invalid_argument("PreparedCloud: normal_neighbours must be >= 3");
  auto data = std::make_shared<Data>();
  data->cloud.points_ = std::move(points);
  if (!data->cloud.points_.empty()) {
    const SingleThreadOpenMp one_thread;
    data->cloud.EstimateNormals(open3d::geometry::KDTreeSearchParamKNN(normal_neighbours));
  }
  return PreparedCloud(std::move(data));
}

PreparedCloud PreparedCloud::with_fpfh(std::vector<Eigen::Vector3d> points,
                                       const FgrParams& params) {
  if (!(params.normal_radius_m > 0.0) || !(params.feature_radius_m > 0.0) ||
      params.max_neighbours < 3) {
    throw std::invalid_argument(
        "PreparedCloud: normal and feature radii must be > 0 and max_neighbours >= 3");
  }
  auto data = std::make_shared<Data>();
  data->cloud.points_ = std::move(points);
  {
    const SingleThreadOpenMp one_thread;
    data->cloud.EstimateNormals(
        open3d::geometry::KDTreeSearchParamHybrid(params.normal_radius_m, params.max_neighbours));
    data->features = open3d::pipelines::registration::ComputeFPFHFeature(
        data->cloud,
        open3d::geometry::KDTreeSearchParamHybrid(params.feature_radius_m, params.max_neighbours));
  }
  return PreparedCloud(std::move(data));
}

const std::vector<Eigen::Vector3d>& PreparedCloud::points() const {
  return data_->cloud.points_;
}
bool PreparedCloud::has_normals() const {
  return data_->cloud.HasNormals();
}
bool PreparedCloud::has_features() const {
  return data_->features != nullptr;
}

IcpResult register_icp(const std::vector<Eigen::Vector3d>& source_S, const PreparedCloud& target_T,
                       const Eigen::Isometry3d& X_TS_initial, const IcpParams& params) {
  if (!(params.max_correspondence_m > 0.0))
    throw std::invalid_argument("register_icp: max_correspondence_m must be > 0");
  if (params.max_iterations < 0)
    throw std::invalid_argument("register_icp: max_iterations must be >= 0");
  IcpResult result;
  result.X_SR = X_TS_initial;
  if (source_S.empty() || target_T.points().empty()) return result;
  if (params.point_to_plane && !target_T.has_normals())
    throw std::invalid_argument("register_icp: point-to-plane needs a target with normals");

  namespace reg = open3d::pipelines::registration;
  open3d::geometry::PointCloud source;
  source.points_ = source_S;
  const reg::ICPConvergenceCriteria criteria(params.relative_fitness, params.relative_rmse,
                                             params.max_iterations);
  reg::RegistrationResult icp;
  {
    const SingleThreadOpenMp one_thread;
    const open3d::geometry::PointCloud& target = target_T.data().cloud;
    if (params.point_to_plane) {
      icp = reg::RegistrationICP(source, target, params.max_correspondence_m, X_TS_initial.matrix(),
                                 reg::TransformationEstimationPointToPlane(), criteria);
    } else {
      icp = reg::RegistrationICP(source, target, params.max_correspondence_m, X_TS_initial.matrix(),
                                 reg::TransformationEstimationPointToPoint(false), criteria);
    }
  }
  result.X_SR = Eigen::Isometry3d(icp.transformation_);
  result.rms_m = icp.inlier_rmse_;
  result.fitness = icp.fitness_;
  result.correspondences = icp.correspondence_set_.size();
  return result;
}

IcpResult register_reference_to_sensed(const std::vector<Eigen::Vector3d>& reference_R,
                                       const std::vector<Eigen::Vector3d>& sensed_S,
                                       const Eigen::Isometry3d& X_SR_initial,
                                       const IcpParams& params) {
  if (!(params.max_correspondence_m > 0.0)) {
    throw std::invalid_argument("register_reference_to_sensed: max_correspondence_m must be > 0");
  }
  if (params.max_iterations < 0) {
    throw std::invalid_argument("register_reference_to_sensed: max_iterations must be >= 0");
  }
  if (params.point_to_plane && params.normal_neighbours < 3) {
    throw std::invalid_argument("register_reference_to_sensed: normal_neighbours must be >= 3");
  }
  if (reference_R.empty() || sensed_S.empty()) {
    IcpResult result;
    result.X_SR = X_SR_initial;
    return result;
  }
  const PreparedCloud target =
      params.point_to_plane ? PreparedCloud::with_knn_normals(sensed_S, params.normal_neighbours)
                            : PreparedCloud(sensed_S);
  return register_icp(reference_R, target, X_SR_initial, params);
}

namespace {

void check_fgr_params(const FgrParams& params) {
  if (!(params.normal_radius_m > 0.0) || !(params.feature_radius_m > 0.0) ||
      !(params.division_factor > 1.0) || !(params.max_correspondence > 0.0) ||
      !(params.tuple_scale > 0.0 && params.tuple_scale < 1.0) || params.max_neighbours < 3 ||
      params.iteration_number < 1 || params.tuple_max_count < 1) {
    throw std::invalid_argument(
        "register_fgr: radii and max_correspondence must be > 0, division_factor > 1, "
        "tuple_scale in (0, 1), max_neighbours >= 3, iteration_number and tuple_max_count >= 1");
  }
}

}  // namespace

FgrResult register_fgr(const PreparedCloud& reference_R,
                       const std::vector<Eigen::Vector3d>& sensed_S, const FgrParams& params) {
  check_fgr_params(params);
  if (!reference_R.has_features())
    throw std::invalid_argument("register_fgr: the reference has no FPFH features");
  FgrResult result;
  if (reference_R.points().size() < 3 || sensed_S.size() < 3) return result;
  namespace reg = open3d::pipelines::registration;
  const open3d::geometry::PointCloud& source = reference_R.data().cloud;
  open3d::geometry::PointCloud target;
  target.points_ = sensed_S;
  reg::FastGlobalRegistrationOption option(params.division_factor, params.use_absolute_scale, true,
                                           params.max_correspondence, params.iteration_number,
                                           params.tuple_scale, params.tuple_max_count, true);
  reg::RegistrationResult fgr;
  {
    const SingleThreadOpenMp one_thread;
    target.EstimateNormals(
        open3d::geometry::KDTreeSearchParamHybrid(params.normal_radius_m, params.max_neighbours));
    const auto target_features = reg::ComputeFPFHFeature(
        target,
        open3d::geometry::KDTreeSearchParamHybrid(params.feature_radius_m, params.max_neighbours));
    open3d::utility::random::Seed(static_cast<int>(params.seed & 0x7fffffff));
    try {
      fgr = reg::FastGlobalRegistrationBasedOnFeatureMatching(
          source, target, *reference_R.data().features, *target_features, option);
    } catch (const std::exception&) {
      // Open3D 0.16 throws when the feature matching leaves a single correspondence (its tuple
      // test then draws from an empty range): that is "too few correspondences" too.
      return result;
    }
  }
  result.X_SR = Eigen::Isometry3d(fgr.transformation_);
  result.rms_m = fgr.inlier_rmse_;
  result.fitness = fgr.fitness_;
  result.correspondences = fgr.correspondence_set_.size();
  // Open3D gives up below 10 tuple-tested correspondences and returns the translation between
  // the clouds' centroids with no rotation at all: that exact transform marks it (a result that
  // happens to be exactly it is reported as no registration too). The result must also hold
  // min_correspondences inliers.
  const Eigen::Vector3d mean_R = source.GetCenter(), mean_S = target.GetCenter();
  const bool gave_up = fgr.transformation_.block<3, 3>(0, 0) == Eigen::Matrix3d::Identity() &&
                       (fgr.transformation_.block<3, 1>(0, 3) - (mean_S - mean_R)).norm() <=
                           1e-9 * (1.0 + mean_S.norm() + mean_R.norm());
  result.registered = !gave_up && result.correspondences >= params.min_correspondences;
  return result;
}

FgrResult register_fgr(const std::vector<Eigen::Vector3d>& reference_R,
                       const std::vector<Eigen::Vector3d>& sensed_S, const FgrParams& params) {
  check_fgr_params(params);
  if (reference_R.size() < 3 || sensed_S.size() < 3) return FgrResult{};
  return register_fgr(PreparedCloud::with_fpfh(reference_R, params), sensed_S, params);
}

std::vector<Eigen::Vector3d> sample_mesh_surface(const std::vector<Eigen::Vector3d>& vertices,
                                                 const std::vector<std::array<int, 3>>& triangles,
                                                 std::size_t count, std::uint64_t seed) {
  std::vector<double> cumulative_area;
  cumulative_area.reserve(triangles.size());
  double total = 0.0;
  std::size_t last_positive = triangles.size();
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (const int v : triangles[t]) {
      if (v < 0 || static_cast<std::size_t>(v) >= vertices.size()) {
        throw std::invalid_argument("sample_mesh_surface: triangle " + std::to_string(t) +
                                    " indexes vertex " + std::to_string(v) + " of " +
                                    std::to_string(vertices.size()));
      }
    }
    const Eigen::Vector3d& a = vertices[static_cast<std::size_t>(triangles[t][0])];
    const Eigen::Vector3d& b = vertices[static_cast<std::size_t>(triangles[t][1])];
    const Eigen::Vector3d& c = vertices[static_cast<std::size_t>(triangles[t][2])];
    const double area = 0.5 * (b - a).cross(c - a).norm();
    if (area > 0.0) last_positive = t;
    total += area;
    cumulative_area.push_back(total);
  }
  std::vector<Eigen::Vector3d> points;
  if (count == 0) return points;
  if (!(total > 0.0) || !std::isfinite(total)) {
    throw std::invalid_argument("sample_mesh_surface: the mesh has no (finite) surface area");
  }
  std::mt19937_64 gen(seed);
  points.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    // First triangle whose cumulative area exceeds u * total: probability area / total.
    const double target = unit_double(gen) * total;
    auto t = static_cast<std::size_t>(
        std::upper_bound(cumulative_area.begin(), cumulative_area.end(), target) -
        cumulative_area.begin());
    if (t >= triangles.size()) t = last_positive;  // rounding at the very top of the range
    const Eigen::Vector3d& a = vertices[static_cast<std::size_t>(triangles[t][0])];
    const Eigen::Vector3d& b = vertices[static_cast<std::size_t>(triangles[t][1])];
    const Eigen::Vector3d& c = vertices[static_cast<std::size_t>(triangles[t][2])];
    // Uniform in the triangle: p = (1 - s) a + s (1 - r2) b + s r2 c with s = sqrt(r1).
    const double s = std::sqrt(unit_double(gen));
    const double r2 = unit_double(gen);
    points.push_back((1.0 - s) * a + s * (1.0 - r2) * b + s * r2 * c);
  }
  return points;
}

}  // namespace vtr
