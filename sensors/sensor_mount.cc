#include "sensors/sensor_mount.h"

#include "engine/input_error.h"
#include "engine/world.h"

#include <cmath>

namespace vtr {

namespace {
constexpr double kDegToRad = 0.017453292519943295;
}  // namespace

Eigen::Matrix3d optical_to_mount_rotation() {
  // Optical x (right) = mount -y, optical y (down) = mount -z, optical z (forward) = mount +x.
  Eigen::Matrix3d R_MO;
  R_MO.col(0) = -Eigen::Vector3d::UnitY();
  R_MO.col(1) = -Eigen::Vector3d::UnitZ();
  R_MO.col(2) = Eigen::Vector3d::UnitX();
  return R_MO;
}

SensorMount orbit_mount(const MountOrbit& orbit) {
  const double p = orbit.polar_deg * kDegToRad, a = orbit.azimuth_deg * kDegToRad;
  const Eigen::Vector3d radial(std::sin(p) * std::cos(a), std::sin(p) * std::sin(a), std::cos(p));
  const Eigen::Vector3d polar_tangent(std::cos(p) * std::cos(a), std::cos(p) * std::sin(a),
                                      -std::sin(p));
  Eigen::Matrix3d R_BM;
  R_BM.col(0) = -radial;
  R_BM.col(2) = -polar_tangent;
  R_BM.col(1) = R_BM.col(2).cross(R_BM.col(0));
  SensorMount mount;
  mount.p_BM_m = orbit.distance_m * radial;
  mount.R_BM = Eigen::Quaterniond(
      R_BM * Eigen::AngleAxisd(orbit.roll_deg * kDegToRad, Eigen::Vector3d::UnitX()));
  return mount;
}

Eigen::Isometry3d optical_pose_in_world(const Eigen::Isometry3d& X_WB, const SensorMount& mount) {
  Eigen::Isometry3d X_BM = Eigen::Isometry3d::Identity();
  X_BM.linear() = mount.R_BM.normalized().toRotationMatrix();
  X_BM.translation() = mount.p_BM_m;
  Eigen::Isometry3d X_MO = Eigen::Isometry3d::Identity();
  X_MO.linear() = optical_to_mount_rotation();
  return X_WB * X_BM * X_MO;
}

Eigen::Quaterniond w_positive(Eigen::Quaterniond q) {
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return q;
}

std::size_t mount_body(const World& world, const std::string& sensor,
                       const std::string& mount_entity) {
  const auto body = world.find_body(mount_entity);
  if (!body) {
    throw RunFailure("sensor '" + sensor + "': mount entity '" + mount_entity +
                     "' is not a body of the world (model parts are named ENTITY/PART)");
  }
  return *body;
}

}  // namespace vtr
