#include "engine/rotation.h"

#include <algorithm>
#include <cmath>

namespace vtr {

Eigen::Quaterniond quaternion_from_rpy(const Eigen::Vector3d& rpy_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(rpy_rad.y(), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(rpy_rad.x(), Eigen::Vector3d::UnitX()));
}

Eigen::Quaterniond quaternion_from_rpy_deg(const Eigen::Vector3d& rpy_deg) {
  return quaternion_from_rpy(rpy_deg * deg_to_rad(1.0));
}

Eigen::Vector3d rpy_deg_from_rotation(const Eigen::Matrix3d& R) {
  const double cos_pitch = std::hypot(R(0, 0), R(1, 0));
  if (cos_pitch < 1e-7) {
    // Gimbal lock: R = Rz(yaw) Ry(+-90) with roll 0 (R01 = -sin(yaw), R11 = cos(yaw)).
    return Eigen::Vector3d(0.0, R(2, 0) < 0 ? 90.0 : -90.0,
                           rad_to_deg(std::atan2(-R(0, 1), R(1, 1))));
  }
  return Eigen::Vector3d(rad_to_deg(std::atan2(R(2, 1), R(2, 2))),
                         rad_to_deg(std::atan2(-R(2, 0), cos_pitch)),
                         rad_to_deg(std::atan2(R(1, 0), R(0, 0))));
}

Eigen::Isometry3d pose_from_xyz_rpy_deg(const Eigen::Vector3d& xyz_m,
                                        const Eigen::Vector3d& rpy_deg) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = quaternion_from_rpy_deg(rpy_deg).toRotationMatrix();
  X.translation() = xyz_m;
  return X;
}

Eigen::Isometry3d pose_from_p_q_wxyz(const std::array<double, 3>& p_m,
                                     const std::array<double, 4>& q_wxyz) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(q_wxyz[0], q_wxyz[1], q_wxyz[2], q_wxyz[3]).toRotationMatrix();
  X.translation() = Eigen::Vector3d(p_m[0], p_m[1], p_m[2]);
  return X;
}

}  // namespace vtr
