// Kinematics of a UR10-class 6-DOF serial arm (flight code: Eigen only), for `model: robot_arm`
// and the visual servo (issue 20 item 4; seed 001 refuels a parked aircraft with such an arm).
//
// Standard Denavit-Hartenberg convention with Universal Robots' published UR10 parameters:
// frame i follows from frame i-1 by  X_{i-1,i}(theta_i) = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i),
// so joint i turns about z_{i-1}. Frame 0 is the base B (the mounting plate, z up along joint 1);
// frame 6 is the tool flange F (z_F out of the flange face). With every joint at zero the arm
// lies stretched along -x_B: the flange sits at
//   p_BF = (a2 + a3, -(d4 + d6), d1 - d5) = (-1.1843, -0.256141, 0.0116) m,
// with x_F = x_B, y_F = z_B and z_F = -y_B.
// Joint limits: +-360 deg on every joint (UR10); speed limits: 120 deg/s on the base and
// shoulder, 180 deg/s on the elbow and the three wrists (UR10 data sheet).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "interfaces/units.h"

namespace vtr {

/// Joint angles (rad) or joint rates (rad/s) of the six joints, base first.
using Ur10Joints = Eigen::Matrix<double, 6, 1>;
/// A geometric Jacobian: rows [v; w] (linear m/s, angular rad/s, base frame) per joint rate.
using Ur10Jacobian = Eigen::Matrix<double, 6, 6>;

namespace ur10 {

constexpr int kJointCount = 6;  ///< number of joints
/// DH link lengths a_i, metres (a2 = -0.612, a3 = -0.5723).
constexpr std::array<double, 6> kA_m = {0.0, -0.612, -0.5723, 0.0, 0.0, 0.0};
/// DH link offsets d_i, metres.
constexpr std::array<double, 6> kD_m = {0.1273, 0.0, 0.0, 0.163941, 0.1157, 0.0922};
/// DH link twists alpha_i, radians: [pi/2, 0, 0, pi/2, -pi/2, 0].
constexpr std::array<double, 6> kAlpha_rad = {kPi / 2, 0.0, 0.0, kPi / 2, -kPi / 2, 0.0};
/// Joint travel: every joint turns within +-this, radians (+-360 deg).
constexpr double kJointLimit_rad = 2.0 * kPi;
/// Joint speed limits, rad/s: base and shoulder 120 deg/s, elbow and wrists 180 deg/s.
constexpr std::array<double, 6> kMaxJointSpeed_radps = {120.0 * kPi / 180.0, 120.0 * kPi / 180.0,
                                                        180.0 * kPi / 180.0, 180.0 * kPi / 180.0,
                                                        180.0 * kPi / 180.0, 180.0 * kPi / 180.0};

}  // namespace ur10

/// One DH step X_{i-1,i} for joint i (1..6) at angle theta_rad (metres): Rz Tz(d) Tx(a) Rx(alpha).
/// Precondition: 1 <= i <= 6.
Eigen::Isometry3d ur10_dh_transform(int i, double theta_rad);

/// Poses of the DH frames 0..6 in the base frame (metres): [0] is the identity, [6] the flange.
std::array<Eigen::Isometry3d, 7> ur10_link_frames(const Ur10Joints& q_rad);

/// Forward kinematics: pose of the tool flange F in the base frame B, X_BF (metres).
Eigen::Isometry3d ur10_forward_kinematics(const Ur10Joints& q_rad);

/// Geometric Jacobian of a point fixed in DH frame `link` (0..6), given there as p_L_m (metres):
/// [v_B; w_B] = J q_dot, the point's velocity and frame `link`'s angular velocity, base frame.
/// Columns of joints beyond `link` are zero. Precondition: 0 <= link <= 6.
Ur10Jacobian ur10_point_jacobian(const Ur10Joints& q_rad, int link,
                                 const Eigen::Vector3d& p_L_m = Eigen::Vector3d::Zero());

/// Geometric Jacobian of the flange origin (base frame): ur10_point_jacobian(q, 6, 0).
Ur10Jacobian ur10_jacobian(const Ur10Joints& q_rad);

/// Rotation vector (axis * angle, radians, |angle| <= pi) of a rotation matrix: log(R).
Eigen::Vector3d rotation_vector_rad(const Eigen::Matrix3d& R);

}  // namespace vtr
