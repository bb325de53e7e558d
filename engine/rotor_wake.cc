#include "engine/rotor_wake.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vtr {

double hover_induced_velocity_mps(double thrust_n, double density_kgpm3, double disc_area_m2) {
  return std::sqrt(std::max(thrust_n, 0.0) / (2.0 * density_kgpm3 * disc_area_m2));
}

RotorWakeSection rotor_wake_section(double s_m, double radius_m, double induced_velocity_mps,
                                    double spreading_rate) {
  const double s = std::max(s_m, 0.0), R = radius_m;
  const double V = induced_velocity_mps * (1.0 + s / std::sqrt(s * s + R * R));
  // sqrt(2) a(s) with a = R sqrt(v_i / V) = R / sqrt(1 + s / sqrt(s^2 + R^2)).
  const double b_ideal = std::sqrt(2.0) * R / std::sqrt(1.0 + s / std::sqrt(s * s + R * R));
  const double b = b_ideal + spreading_rate / std::sqrt(std::numbers::ln2) *
                                 std::max(0.0, s - kWakeMixingStartRadii * R);
  return {V * b_ideal / b, b};
}

Eigen::Vector3d rotor_wake_velocity_W_mps(const RotorWakeDisc& disc, const Eigen::Vector3d& p_W) {
  if (disc.induced_velocity_mps <= 0.0) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d d = p_W - disc.p_W_m;
  const double s = -d.dot(disc.axis_W);  // downstream distance along the wake (-axis)
  if (s < 0.0) return Eigen::Vector3d::Zero();
  const double r2 = (d + s * disc.axis_W).squaredNorm();
  const RotorWakeSection section = rotor_wake_section(s, disc.radius_m, disc.induced_velocity_mps);
  const double q = r2 / (section.width_m * section.width_m);
  if (q > 49.0) return Eigen::Vector3d::Zero();
  return -section.centreline_mps * std::exp(-q) * disc.axis_W;
}

std::size_t RotorWake::add_source() {
  current_.emplace_back();
  pending_.emplace_back();
  return current_.size() - 1;
}

void RotorWake::set_source(std::size_t source, std::vector<RotorWakeDisc> discs) {
  if (source >= pending_.size()) throw std::out_of_range("RotorWake: no such source");
  pending_[source] = std::move(discs);
}

void RotorWake::commit() {
  current_ = pending_;
}

Eigen::Vector3d RotorWake::velocity_W_mps(const Eigen::Vector3d& p_W, std::size_t exclude) const {
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();  // sum |u_k| u_k
  double squares = 0.0;                                // sum |u_k|^2
  for (std::size_t source = 0; source < current_.size(); ++source) {
    if (source == exclude) continue;
    for (const RotorWakeDisc& disc : current_[source]) {
      const Eigen::Vector3d u = rotor_wake_velocity_W_mps(disc, p_W);
      const double speed2 = u.squaredNorm();
      if (speed2 == 0.0) continue;
      weighted += std::sqrt(speed2) * u;
      squares += speed2;
    }
  }
  return squares > 0.0 ? Eigen::Vector3d(weighted / std::sqrt(squares)) : Eigen::Vector3d::Zero();
}

}  // namespace vtr
