#include "controllers/ur10_kinematics.h"

#include <cassert>
#include <cmath>

namespace vtr {

Eigen::Isometry3d ur10_dh_transform(int i, double theta_rad) {
  assert(i >= 1 && i <= ur10::kJointCount);
  const auto k = static_cast<std::size_t>(i - 1);
  const double ct = std::cos(theta_rad), st = std::sin(theta_rad);
  const double ca = std::cos(ur10::kAlpha_rad[k]), sa = std::sin(ur10::kAlpha_rad[k]);
  const double a = ur10::kA_m[k], d = ur10::kD_m[k];
  // Rz(theta) Tz(d) Tx(a) Rx(alpha), multiplied out.
  Eigen::Matrix4d T;
  T << ct, -st * ca, st * sa, a * ct,  //
      st, ct * ca, -ct * sa, a * st,   //
      0.0, sa, ca, d,                  //
      0.0, 0.0, 0.0, 1.0;
  Eigen::Isometry3d X;
  X.matrix() = T;
  return X;
}

std::array<Eigen::Isometry3d, 7> ur10_link_frames(const Ur10Joints& q_rad) {
  std::array<Eigen::Isometry3d, 7> X;
  X[0] = Eigen::Isometry3d::Identity();
  for (int i = 1; i <= ur10::kJointCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    X[k] = X[k - 1] * ur10_dh_transform(i, q_rad(i - 1));
  }
  return X;
}

Eigen::Isometry3d ur10_forward_kinematics(const Ur10Joints& q_rad) {
  return ur10_link_frames(q_rad)[6];
}

Ur10Jacobian ur10_point_jacobian(const Ur10Joints& q_rad, int link, const Eigen::Vector3d& p_L_m) {
  assert(link >= 0 && link <= ur10::kJointCount);
  const std::array<Eigen::Isometry3d, 7> X = ur10_link_frames(q_rad);
  const Eigen::Vector3d p_B = X[static_cast<std::size_t>(link)] * p_L_m;
  Ur10Jacobian J = Ur10Jacobian::Zero();
  // Joint i (1..6) turns about z_{i-1} through o_{i-1}: column [z x (p - o); z].
  for (int i = 1; i <= link; ++i) {
    const Eigen::Isometry3d& X_prev = X[static_cast<std::size_t>(i - 1)];
    const Eigen::Vector3d z = X_prev.linear().col(2);
    J.block<3, 1>(0, i - 1) = z.cross(p_B - X_prev.translation());
    J.block<3, 1>(3, i - 1) = z;
  }
  return J;
}

Ur10Jacobian ur10_jacobian(const Ur10Joints& q_rad) {
  return ur10_point_jacobian(q_rad, 6);
}

Eigen::Vector3d rotation_vector_rad(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

}  // namespace vtr
