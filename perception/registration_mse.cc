#include "perception/registration_mse.h"

#include <open3d/geometry/KDTreeFlann.h>
#include <open3d/geometry/PointCloud.h>

#include <cmath>
#include <limits>

namespace vtr {

double registration_mse_m2(const std::vector<Eigen::Vector3d>& reference_R,
                           const std::vector<Eigen::Vector3d>& sensed_S,
                           const Eigen::Isometry3d& X_SR) {
  if (reference_R.empty() || sensed_S.empty()) return std::numeric_limits<double>::quiet_NaN();
  // Lines 2-6: the reference transformed by r and t.
  open3d::geometry::PointCloud moved;
  moved.points_.reserve(reference_R.size());
  for (const Eigen::Vector3d& p : reference_R) moved.points_.push_back(X_SR * p);
  const open3d::geometry::KDTreeFlann tree(moved);
  // Lines 7-13: the nearest moved reference point of each sensed point, squared distances summed
  // and divided by the number of sensed points.
  double sum = 0.0;
  std::vector<int> index(1);
  std::vector<double> distance2(1);
  for (const Eigen::Vector3d& s : sensed_S) {
    tree.SearchKNN(s, 1, index, distance2);
    sum += (s - moved.points_[static_cast<std::size_t>(index[0])]).squaredNorm();
  }
  return sum / static_cast<double>(sensed_S.size());
}

}  // namespace vtr
