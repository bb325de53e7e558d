// Roll-pitch-yaw conversions (degrees only at the YAML boundary, radians inside).
#pragma once

#include <Eigen/Geometry>
#include <array>

namespace vtr {

/// Degrees -> radians.
constexpr double deg_to_rad(double deg) {
  return deg * 0.017453292519943295;
}
/// Radians -> degrees.
constexpr double rad_to_deg(double rad) {
  return rad * 57.29577951308232;
}

/// Orientation from roll, pitch, yaw in radians: R = Rz(yaw) * Ry(pitch) * Rx(roll) (REP-103).
Eigen::Quaterniond quaternion_from_rpy(const Eigen::Vector3d& rpy_rad);

/// Orientation from roll, pitch, yaw in degrees (the YAML `rpy_deg`).
Eigen::Quaterniond quaternion_from_rpy_deg(const Eigen::Vector3d& rpy_deg);

/// Roll, pitch, yaw in degrees of a rotation matrix, the inverse of quaternion_from_rpy_deg:
/// yaw = atan2(R10, R00), pitch = atan2(-R20, hypot(R00, R10)) in [-90, 90], roll =
/// atan2(R21, R22). At pitch +-90 (gimbal lock, cos pitch < 1e-7) roll and yaw are not unique:
/// roll is taken as 0. The rotation it rebuilds is R to about 1e-7 rad near the lock.
Eigen::Vector3d rpy_deg_from_rotation(const Eigen::Matrix3d& R);

/// Pose from a position (metres) and roll-pitch-yaw (degrees).
Eigen::Isometry3d pose_from_xyz_rpy_deg(const Eigen::Vector3d& xyz_m,
                                        const Eigen::Vector3d& rpy_deg);

/// Pose from a position (metres) and a unit quaternion (w, x, y, z) as the sensor frames carry
/// them (FlashLidarFrame / camera frames p_WS_m, q_WS_wxyz); the quaternion is used as given.
Eigen::Isometry3d pose_from_p_q_wxyz(const std::array<double, 3>& p_m,
                                     const std::array<double, 4>& q_wxyz);

}  // namespace vtr
