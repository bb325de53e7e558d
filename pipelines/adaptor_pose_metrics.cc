#include "pipelines/adaptor_pose_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vtr {

namespace {

void check_box(const PixelBox& box, const char* name) {
  if (!(std::isfinite(box.x_min) && std::isfinite(box.y_min) && std::isfinite(box.x_max) &&
        std::isfinite(box.y_max)))
    throw std::invalid_argument(std::string("intersection_over_union: box ") + name +
                                " has a non-finite coordinate");
  if (box.x_max < box.x_min || box.y_max < box.y_min)
    throw std::invalid_argument(std::string("intersection_over_union: box ") + name +
                                " is inverted (x_max < x_min or y_max < y_min)");
}

}  // namespace

double absolute_distance_error_m(const Eigen::Vector3d& p_CA_estimate_m,
                                 const Eigen::Vector3d& p_CA_true_m) {
  // Eq. 28.
  return std::abs(p_CA_estimate_m.norm() - p_CA_true_m.norm());
}

double lateral_error_m(const Eigen::Vector3d& p_CA_estimate_m, const Eigen::Vector3d& p_CA_true_m) {
  // Eq. 29: the optical frame's x (right) and y (down).
  const Eigen::Vector3d& p = p_CA_estimate_m;
  const Eigen::Vector3d& p0 = p_CA_true_m;
  return std::abs(std::sqrt(p.x() * p.x() + p.y() * p.y()) -
                  std::sqrt(p0.x() * p0.x() + p0.y() * p0.y()));
}

double intersection_over_union(const PixelBox& a, const PixelBox& b) {
  check_box(a, "a");
  check_box(b, "b");
  const double w = std::min(a.x_max, b.x_max) - std::max(a.x_min, b.x_min);
  const double h = std::min(a.y_max, b.y_max) - std::max(a.y_min, b.y_min);
  if (!(w > 0.0 && h > 0.0)) return 0.0;
  const double intersection = w * h;
  const double area_a = (a.x_max - a.x_min) * (a.y_max - a.y_min);
  const double area_b = (b.x_max - b.x_min) * (b.y_max - b.y_min);
  return intersection / (area_a + area_b - intersection);
}

}  // namespace vtr
