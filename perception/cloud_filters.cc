#include "perception/cloud_filters.h"

#include <open3d/geometry/PointCloud.h>

#include <cmath>
#include <stdexcept>

namespace vtr {

std::vector<Eigen::Vector3d> points_in_box(const std::vector<Eigen::Vector3d>& points,
                                           const Eigen::AlignedBox3d& box) {
  std::vector<Eigen::Vector3d> kept;
  for (const Eigen::Vector3d& p : points)
    if (box.contains(p)) kept.push_back(p);
  return kept;
}

std::vector<Eigen::Vector3d> points_in_oriented_box(const std::vector<Eigen::Vector3d>& points,
                                                    const Eigen::Isometry3d& centre,
                                                    const Eigen::Vector3d& half_extent_m) {
  const Eigen::Isometry3d to_box = centre.inverse();
  std::vector<Eigen::Vector3d> kept;
  for (const Eigen::Vector3d& p : points)
    if (((to_box * p).cwiseAbs() - half_extent_m).maxCoeff() <= 0.0) kept.push_back(p);
  return kept;
}

std::vector<Eigen::Vector3d> voxel_downsample(const std::vector<Eigen::Vector3d>& points,
                                              double voxel_m) {
  if (!(voxel_m > 0.0)) throw std::invalid_argument("voxel_downsample: voxel_m must be > 0");
  if (points.empty()) return {};
  open3d::geometry::PointCloud cloud;
  cloud.points_ = points;
  const double extent = (cloud.GetMaxBound() - cloud.GetMinBound()).maxCoeff() + voxel_m;
  if (!std::isfinite(extent) || extent / voxel_m >= 2147483647.0)
    throw std::invalid_argument(
        "voxel_downsample: the cloud spans too many voxels (or a point "
        "is not finite)");
  return cloud.VoxelDownSample(voxel_m)->points_;
}

}  // namespace vtr
