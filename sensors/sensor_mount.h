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

/// A mount placed on a sphere around the body's origin, looking at it (MuJoCo's camera
/// `mode="targetbody"` fixed at one place; CARLA's spectator orbits): the mount origin sits at
/// distance_m from the body origin in direction (sin p cos a, sin p sin a, cos p) of the body
/// frame, p = polar_deg from the body +z, a = azimuth_deg about +z from +x. The mount's x
/// (boresight) points at the origin; its z (up) is minus the polar tangent
/// (cos p cos a, cos p sin a, -sin p), i.e. towards the pole; roll_deg then turns it about the
/// boresight.
struct MountOrbit {
  double distance_m = 1.0;   ///< distance of the mount origin from the body origin, metres (> 0)
  double polar_deg = 0.0;    ///< angle of the direction from the body +z, degrees [0, 180]
  double azimuth_deg = 0.0;  ///< angle about the body +z from +x, degrees
  double roll_deg = 0.0;     ///< turn about the boresight, degrees
};

/// The mount of an orbit: its origin and orientation in the body frame (metres).
SensorMount orbit_mount(const MountOrbit& orbit);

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
