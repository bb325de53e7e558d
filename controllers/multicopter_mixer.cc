#include "controllers/multicopter_mixer.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace vtr {

MulticopterMixer::MulticopterMixer(const MulticopterAirframe& airframe) : airframe_(airframe) {
  const std::vector<RotorGeometry> rotors = multicopter_rotors(airframe);
  const Eigen::Index n = static_cast<Eigen::Index>(rotors.size());
  A_.resize(4, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const RotorGeometry& r = rotors[static_cast<std::size_t>(i)];
    A_.col(i) << 1.0, r.p_BR_m.y(), -r.p_BR_m.x(), -r.spin * airframe.moment_constant_m;
  }
  A_ *= airframe.motor_constant;
  A_pinv_ = A_.completeOrthogonalDecomposition().pseudoInverse();
}

MixerOutput MulticopterMixer::mix(double thrust_n, const Eigen::Vector3d& torque_B_nm) const {
  const double u_max = airframe_.max_rotor_speed_radps * airframe_.max_rotor_speed_radps;
  // Split: a collective part (equal on every rotor for these symmetric layouts) plus a torque
  // part that sums to zero thrust.
  const Eigen::VectorXd u_collective = A_pinv_.col(0) * std::max(thrust_n, 0.0);
  Eigen::VectorXd u_torque = A_pinv_.rightCols<3>() * torque_B_nm;
  const double collective = u_collective.mean();  // per-rotor u of the commanded thrust
  MixerOutput out;
  double lo = -u_torque.minCoeff(), hi = u_max - u_torque.maxCoeff();
  double c = collective;
  if (lo <= hi) {
    c = std::clamp(collective, lo, hi);  // move the collective only
  } else {
    out.torque_scale = u_max / (u_torque.maxCoeff() - u_torque.minCoeff());
    u_torque *= out.torque_scale;
    c = -u_torque.minCoeff();  // the lowest rotor at zero, the highest at w_max
  }
  out.saturated = out.torque_scale < 1.0 || c != collective;
  const Eigen::VectorXd u = (u_torque.array() + c).cwiseMax(0.0).cwiseMin(u_max);
  out.rotor_speed_radps.resize(static_cast<std::size_t>(u.size()));
  for (Eigen::Index i = 0; i < u.size(); ++i)
    out.rotor_speed_radps[static_cast<std::size_t>(i)] = std::sqrt(u(i));
  out.achieved = wrench(out.rotor_speed_radps);
  return out;
}

MulticopterWrench MulticopterMixer::wrench(const std::vector<double>& rotor_speed_radps) const {
  Eigen::VectorXd u(A_.cols());
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    const double w = rotor_speed_radps[static_cast<std::size_t>(i)];
    u(i) = w * w;
  }
  const Eigen::Vector4d w = A_ * u;
  MulticopterWrench out;
  out.thrust_n = w(0);
  out.torque_B_nm = w.tail<3>();
  return out;
}

double MulticopterMixer::hover_rotor_speed_radps(double mass_kg, double gravity_mps2) const {
  return std::sqrt(mass_kg * gravity_mps2 / (airframe_.rotors * airframe_.motor_constant));
}

}  // namespace vtr
