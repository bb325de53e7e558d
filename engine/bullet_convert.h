// Conversions between Eigen and Bullet types (Bullet is built in double precision).
#pragma once

#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>

namespace vtr {

/// Eigen vector -> Bullet vector.
inline btVector3 to_bt(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}
/// Bullet vector -> Eigen vector.
inline Eigen::Vector3d to_eigen(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}
/// Eigen quaternion -> Bullet quaternion.
inline btQuaternion to_bt(const Eigen::Quaterniond& q) {
  return {q.x(), q.y(), q.z(), q.w()};
}
/// Bullet quaternion -> Eigen quaternion.
inline Eigen::Quaterniond to_eigen(const btQuaternion& q) {
  return {q.w(), q.x(), q.y(), q.z()};
}
/// Eigen pose -> Bullet transform.
inline btTransform to_bt(const Eigen::Isometry3d& X) {
  return btTransform(to_bt(Eigen::Quaterniond(X.linear())),
                     to_bt(Eigen::Vector3d(X.translation())));
}

}  // namespace vtr
