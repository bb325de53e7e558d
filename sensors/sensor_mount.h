// Where a sensor sits on its carrier body, and the pose of its optical frame in the world.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <string>

namespace vtr {

/// Rigid mount of a sensor on a body. The mount frame M follows the body convention
/// (x forward along the boresight, y left, z up); the optical frame O is x right, y down,
/// z forward (REP-103).
struct SensorMount {
  Eigen::Vector3d p_BM_m = Eigen::Vector3d::Zero();  ///< mount origin in the body frame, metres
  Eigen::Quaterniond R_BM = Eigen::Quaterniond::Identity();  ///< mount orientation in the body
};

/// Rotation from the optical frame O to the mount frame M (columns are O's axes in M).
Eigen::Matrix3d optical_to_mount_rotation();

/// Pose of the optical frame in the world, X_WO = X_WB * X_BM * X_MO.
/// X_WB: pose of the carrier body in the world (metres).
Eigen::Isometry3d optical_pose_in_world(const Eigen::Isometry3d& X_WB, const SensorMount& mount);

/// The same rotation with w >= 0 (normalised): the one of q and -q that files record.
Eigen::Quaterniond w_positive(Eigen::Quaterniond q);

/// Index of the body `mount_entity` ("entity" or "entity/part") in `world`. Throws RunFailure
/// naming sensor `sensor` when there is no such body.
std::size_t mount_body(const class World& world, const std::string& sensor,
                       const std::string& mount_entity);

}  // namespace vtr
