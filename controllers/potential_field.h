// Artificial potential field for the receiver's formation keeping (seed 004 Sec. 3.3, Eq. 4-6;
// flight code: Eigen only). F = -grad U; the output is a velocity command for the cascade.
//
// Sign and far field of Eq. 4. As printed, U_att = C_a / (1 + exp(rho^2)) is largest at the goal
// and falls with rho, so -grad U would push the receiver away, and it vanishes (like
// exp(-rho^2)) beyond a few metres. vtr implements the intent, a sigmoid well:
//   U_att(rho) = C_a (1/2 - 1/(1 + exp(r^2))),  r = rho / rho_scale_m,   for rho <= rho_s,
// i.e. Eq. 4 negated and shifted to U_att(0) = 0. Its pull |F| = C_a (2 r / rho_scale) s (1 - s),
// s = 1 / (1 + exp(-r^2)), grows linearly near the goal (stiffness C_a / (2 rho_scale^2)) and
// peaks at r_s^2 = u* with 2 u* tanh(u*/2) = 1 (u* = 1.0436, r_s = 1.0216). Beyond rho_s = r_s
// rho_scale_m the potential continues linearly with that peak slope, so the pull stays at its
// maximum and never vanishes; U and grad U are continuous there and so is d|F|/drho (zero on both
// sides). The repulsion is Eq. 5 as printed, with rho clamped below at rho_min_m.
// Seed 004 designs the field separately for horizontal and vertical motion; here rho is the
// 3-D distance (isotropic), which the cascade's own xy/z limits then shape.
#pragma once

#include <Eigen/Core>

namespace vtr {

/// Field constants, named after seed 004 Eq. 4-5. With U in m^2/s, F = -grad U is in m/s.
struct PotentialFieldParams {
  double C_a = 3.6;  ///< attraction gain C_a, m^2/s (near-goal stiffness C_a/(2 rho_scale^2))
  double rho_scale_m = 1.5;  ///< length scale of the sigmoid well (Eq. 4 assumes 1 m), m
  double C_r = 0.5;          ///< repulsion gain C_r, m^4/s
  double rho_0_m = 1.5;      ///< repulsion range rho_0 around the obstacle (tanker), m
  double rho_min_m = 0.05;   ///< repulsion distance floor (keeps F finite at the obstacle), m
};

/// Attraction to q_goal and repulsion from q_obs (both in the same frame as q, metres).
class PotentialField {
 public:
  /// Preconditions: C_a >= 0, C_r >= 0, rho_scale_m > 0, 0 < rho_min_m < rho_0_m.
  explicit PotentialField(const PotentialFieldParams& params);

  /// Attractive potential U_att(q) (Eq. 4, sign-corrected, linear far field), m^2/s.
  double attraction_potential(const Eigen::Vector3d& q, const Eigen::Vector3d& q_goal) const;
  /// F_att = -grad U_att: points from q to q_goal, zero at the goal, m/s.
  Eigen::Vector3d attraction_force(const Eigen::Vector3d& q, const Eigen::Vector3d& q_goal) const;

  /// Repulsive potential U_rep(q) (Eq. 5), zero beyond rho_0, m^2/s.
  double repulsion_potential(const Eigen::Vector3d& q, const Eigen::Vector3d& q_obs) const;
  /// F_rep = -grad U_rep (Eq. 6): points from q_obs to q, zero beyond rho_0, m/s. At q = q_obs
  /// exactly the direction is -z (down, away from a tanker above).
  Eigen::Vector3d repulsion_force(const Eigen::Vector3d& q, const Eigen::Vector3d& q_obs) const;

  /// U_total = U_att + U_rep, m^2/s.
  double total_potential(const Eigen::Vector3d& q, const Eigen::Vector3d& q_goal,
                         const Eigen::Vector3d& q_obs) const;
  /// F_total = F_att + F_rep, m/s.
  Eigen::Vector3d total_force(const Eigen::Vector3d& q, const Eigen::Vector3d& q_goal,
                              const Eigen::Vector3d& q_obs) const;

  /// Distance rho_s = r_s rho_scale_m where the sigmoid pull peaks and the linear far field
  /// begins, m.
  double far_field_radius_m() const { return rho_s_m_; }
  /// The far-field (maximum) pull |dU_att/drho| at rho_s, m/s.
  double far_field_pull_mps() const { return pull_s_mps_; }

  /// The constants given at construction.
  const PotentialFieldParams& params() const { return p_; }

 private:
  PotentialFieldParams p_;
  double rho_s_m_ = 0.0;
  double pull_s_mps_ = 0.0;
  double u_s_ = 0.0;  // U_att at rho_s
};

/// Receiver formation command from the field.
struct FormationCommandParams {
  double max_relative_speed_mps = 2.0;  ///< limit on |F_total| used as relative velocity, m/s
};

/// Velocity command for the cascade (MulticopterSetpoint with velocity_mode = true), in W:
/// v = v_tanker + saturate(F_total(p_receiver)), so the receiver moves with the tanker and the
/// field acts on the relative motion. Positions in W, metres; velocities m/s.
Eigen::Vector3d formation_velocity_command(const PotentialField& field,
                                           const FormationCommandParams& params,
                                           const Eigen::Vector3d& p_receiver_W_m,
                                           const Eigen::Vector3d& p_contact_W_m,
                                           const Eigen::Vector3d& p_tanker_W_m,
                                           const Eigen::Vector3d& v_tanker_W_mps);

}  // namespace vtr
