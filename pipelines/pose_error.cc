#include "pipelines/pose_error.h"

#include <algorithm>
#include <cmath>

namespace vtr {
namespace {

double wrap_pi(double a) {
  const double two_pi = 2.0 * M_PI;
  a = std::fmod(a, two_pi);
  if (a <= -M_PI) a += two_pi;
  if (a > M_PI) a -= two_pi;
  return a;
}

}  // namespace

Eigen::Vector3d ned_roll_pitch_yaw(const Eigen::Matrix3d& R_WB) {
  const Eigen::Matrix3d F = Eigen::Vector3d(1, -1, -1).asDiagonal();
  const Eigen::Matrix3d R = F * R_WB * F;
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return {roll, pitch, yaw};
}

PoseError pose_error(const Eigen::Isometry3d& X_WB_estimate, const Eigen::Isometry3d& X_WB_true,
                     const Eigen::Vector3d& p_BI_m) {
  PoseError e;
  const Eigen::Vector3d p_est = X_WB_estimate * p_BI_m, p_true = X_WB_true * p_BI_m;
  e.position_m = X_WB_true.linear().transpose() * (p_est - p_true);
  const Eigen::Vector3d a = ned_roll_pitch_yaw(X_WB_estimate.linear());
  const Eigen::Vector3d b = ned_roll_pitch_yaw(X_WB_true.linear());
  for (int i = 0; i < 3; ++i) e.rpy_rad[i] = wrap_pi(a[i] - b[i]);
  return e;
}

}  // namespace vtr
