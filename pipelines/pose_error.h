// 6-DOF error of a pose estimate the way seed 003 Sec. 4.1 reports it: the position error of the
// receiver's IMU point in the receiver's (true) IMU frame, and roll / pitch / yaw errors in a
// north-east-down convention. vtr's world is taken as north-west-up (x north, y west, z up; the
// seed's IMU frame) and bodies as x forward, y left, z up.
#pragma once

#include <Eigen/Geometry>

namespace vtr {

/// Roll, pitch, yaw (ZYX Tait-Bryan, radians) of body B in a north-east-down convention:
/// R_NED_FRD = F R_WB F with F = diag(1, -1, -1) (NWU -> NED, FLU -> FRD).
Eigen::Vector3d ned_roll_pitch_yaw(const Eigen::Matrix3d& R_WB);

/// One pose error.
struct PoseError {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< (est - true) IMU point, true IMU frame
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();     ///< NED roll, pitch, yaw: est - true,
                                                         ///< each wrapped to (-pi, pi]
};

/// Error of X_WB_estimate against X_WB_true at the point p_BI (the IMU, body frame, metres).
PoseError pose_error(const Eigen::Isometry3d& X_WB_estimate, const Eigen::Isometry3d& X_WB_true,
                     const Eigen::Vector3d& p_BI_m);

}  // namespace vtr
