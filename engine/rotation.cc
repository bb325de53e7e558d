#include "engine/rotation.h"

namespace vtr {

Eigen::Quaterniond quaternion_from_rpy(const Eigen::Vector3d& rpy_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(rpy_rad.y(), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(rpy_rad.x(), Eigen::Vector3d::UnitX()));
}

Eigen::Quaterniond quaternion_from_rpy_deg(const Eigen::Vector3d& rpy_deg) {
  return quaternion_from_rpy(rpy_deg * deg_to_rad(1.0));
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
