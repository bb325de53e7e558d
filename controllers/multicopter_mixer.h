// The multicopter mixer: collective thrust and body torques to rotor speeds, and back (seed 004
// Eq. 3's U1..U4 for N = 4, 6 or 8 rotors in the x or plus layout of interfaces/multicopter.h).
// Each rotor i at (x_i, y_i) with spin s_i gives thrust f_i = k_F w_i^2 along +z_B, so
//   [T, tau_x, tau_y, tau_z]^T = A u,  u_i = w_i^2,  column i of A = k_F [1, y_i, -x_i, -s_i k_M].
// mix() inverts A with its pseudo-inverse (the minimum-norm split) and saturates each w_i^2 to
// [0, w_max^2] keeping attitude authority: the collective moves first (down when rotors would
// exceed w_max, up when they would go below zero), and only when the torque alone needs more than
// the whole speed range is the torque scaled down — all three axes together, so its direction
// is kept — and the collective then set to what is left.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "interfaces/multicopter.h"

namespace vtr {

/// Collective thrust and body torques of the rotors.
struct MulticopterWrench {
  double thrust_n = 0.0;                                  ///< along +z_B, newtons
  Eigen::Vector3d torque_B_nm = Eigen::Vector3d::Zero();  ///< about the body axes, N m
};

/// Result of one mix.
struct MixerOutput {
  std::vector<double> rotor_speed_radps;  ///< per rotor, rotor order, in [0, w_max], rad/s
  MulticopterWrench achieved;             ///< what these speeds give (A u)
  double torque_scale = 1.0;              ///< fraction of the torque kept (1 = all of it)
  bool saturated = false;                 ///< thrust or torque had to give way
};

/// Allocation for one airframe. Flight code: Eigen only.
class MulticopterMixer {
 public:
  /// Precondition: airframe.rotors is 4, 6 or 8, motor_constant, moment_constant_m,
  /// arm_length_m and max_rotor_speed_radps > 0.
  explicit MulticopterMixer(const MulticopterAirframe& airframe);

  /// Rotor speeds for a collective thrust (N, along +z_B) and body torques (N m), saturated as
  /// described in the header comment.
  MixerOutput mix(double thrust_n, const Eigen::Vector3d& torque_B_nm) const;
  /// Forward allocation: the thrust and torques of these rotor speeds (rad/s, rotor order).
  MulticopterWrench wrench(const std::vector<double>& rotor_speed_radps) const;
  /// Rotor speed at which N rotors carry a weight: sqrt(m g / (N k_F)), rad/s.
  double hover_rotor_speed_radps(double mass_kg, double gravity_mps2) const;
  /// A (4 x N): maps squared rotor speeds (rad^2/s^2) to [T (N), tau_B (N m)].
  const Eigen::MatrixXd& allocation() const { return A_; }

 private:
  MulticopterAirframe airframe_;
  Eigen::MatrixXd A_;       // 4 x N
  Eigen::MatrixXd A_pinv_;  // N x 4
};

}  // namespace vtr
