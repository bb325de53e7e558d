#include "controllers/potential_field.h"

#include <algorithm>
#include <cmath>

namespace vtr {
namespace {

// u* = r_s^2 where the sigmoid pull 2 r s(1-s) peaks: d/dr [2 r s(1-s)] = 0 <=> 2 u tanh(u/2) = 1
// (s = 1/(1+exp(-u)), u = r^2). The left side grows monotonically on u > 0: bisection.
double sigmoid_peak_u() {
  double lo = 0.5, hi = 2.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (2.0 * mid * std::tanh(0.5 * mid) < 1.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// s(1-s) for s = 1/(1+exp(-u)), u >= 0, without overflow.
double logistic_slope(double u) {
  const double e = std::exp(-u);
  return e / ((1.0 + e) * (1.0 + e));
}

}  // namespace

PotentialField::PotentialField(const PotentialFieldParams& params) : p_(params) {
  const double u = sigmoid_peak_u();
  const double r = std::sqrt(u);
  rho_s_m_ = r * p_.rho_scale_m;
  pull_s_mps_ = p_.C_a * (2.0 * r / p_.rho_scale_m) * logistic_slope(u);
  u_s_ = p_.C_a * (0.5 - 1.0 / (1.0 + std::exp(u)));
}

double PotentialField::attraction_potential(const Eigen::Vector3d& q,
                                            const Eigen::Vector3d& q_goal) const {
  const double rho = (q - q_goal).norm();
  if (rho > rho_s_m_) return u_s_ + pull_s_mps_ * (rho - rho_s_m_);
  const double r = rho / p_.rho_scale_m;
  return p_.C_a * (0.5 - 1.0 / (1.0 + std::exp(r * r)));
}

Eigen::Vector3d PotentialField::attraction_force(const Eigen::Vector3d& q,
                                                 const Eigen::Vector3d& q_goal) const {
  const Eigen::Vector3d d = q_goal - q;
  const double rho = d.norm();
  if (rho > rho_s_m_) return pull_s_mps_ * d / rho;
  // -grad U = -(dU/drho) (q - q_goal)/rho = C_a (2/scale^2) s(1-s) (q_goal - q): no 1/rho.
  const double r = rho / p_.rho_scale_m;
  return p_.C_a * (2.0 / (p_.rho_scale_m * p_.rho_scale_m)) * logistic_slope(r * r) * d;
}

double PotentialField::repulsion_potential(const Eigen::Vector3d& q,
                                           const Eigen::Vector3d& q_obs) const {
  const double rho = (q - q_obs).norm();
  if (rho > p_.rho_0_m) return 0.0;
  const auto u_rep = [this](double x) {
    const double a = 1.0 / x - 1.0 / p_.rho_0_m;
    return 0.5 * p_.C_r * a * a;
  };
  if (rho >= p_.rho_min_m) return u_rep(rho);
  // Below the floor the potential continues linearly, so the push keeps its value at rho_min.
  const double slope = p_.C_r * (1.0 / p_.rho_min_m - 1.0 / p_.rho_0_m) /
                       (p_.rho_min_m * p_.rho_min_m);  // -dU/drho at rho_min
  return u_rep(p_.rho_min_m) + slope * (p_.rho_min_m - rho);
}

Eigen::Vector3d PotentialField::repulsion_force(const Eigen::Vector3d& q,
                                                const Eigen::Vector3d& q_obs) const {
  const Eigen::Vector3d d = q - q_obs;
  const double rho = d.norm();
  if (rho > p_.rho_0_m) return Eigen::Vector3d::Zero();
  const double x = std::max(rho, p_.rho_min_m);
  // Eq. 6: -dU/drho = C_r (1/rho - 1/rho_0) / rho^2, along (q - q_obs)/rho.
  const double push = p_.C_r * (1.0 / x - 1.0 / p_.rho_0_m) / (x * x);
  const Eigen::Vector3d dir = rho > 0.0 ? Eigen::Vector3d(d / rho) : -Eigen::Vector3d::UnitZ();
  return push * dir;
}

double PotentialField::total_potential(const Eigen::Vector3d& q, const Eigen::Vector3d& q_goal,
                                       const Eigen::Vector3d& q_obs) const {
  return attraction_potential(q, q_goal) + repulsion_potential(q, q_obs);
}

Eigen::Vector3d PotentialField::total_force(const Eigen::Vector3d& q, const Eigen::Vector3d& q_goal,
                                            const Eigen::Vector3d& q_obs) const {
  return attraction_force(q, q_goal) + repulsion_force(q, q_obs);
}

Eigen::Vector3d formation_velocity_command(const PotentialField& field,
                                           const FormationCommandParams& params,
                                           const Eigen::Vector3d& p_receiver_W_m,
                                           const Eigen::Vector3d& p_contact_W_m,
                                           const Eigen::Vector3d& p_tanker_W_m,
                                           const Eigen::Vector3d& v_tanker_W_mps) {
  Eigen::Vector3d v_rel = field.total_force(p_receiver_W_m, p_contact_W_m, p_tanker_W_m);
  const double speed = v_rel.norm();
  if (speed > params.max_relative_speed_mps) v_rel *= params.max_relative_speed_mps / speed;
  return v_tanker_W_mps + v_rel;
}

}  // namespace vtr
