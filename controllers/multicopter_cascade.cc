#include "controllers/multicopter_cascade.h"

#include <algorithm>
#include <cmath>

namespace vtr {
namespace {

PidGains with_limits(PidGains gains, double lo, double hi) {
  gains.output_min = lo;
  gains.output_max = hi;
  return gains;
}

}  // namespace

MulticopterCascade::MulticopterCascade(const MulticopterPhysical& physical,
                                       const MulticopterCascadeParams& params)
    : phys_(physical),
      p_(params),
      velocity_pid_{Pid(PidGains{}), Pid(PidGains{}), Pid(PidGains{})},
      rate_pid_{Pid(PidGains{}), Pid(PidGains{}), Pid(PidGains{})} {
  const double g = phys_.gravity_mps2;
  // Per-axis acceleration limits: the tilt limit bounds the horizontal acceleration at level
  // flight, the thrust floor and the climb limit bound the vertical one.
  const double a_xy = g * std::tan(p_.max_tilt_rad);
  const double a_z_min = g * (p_.min_thrust_weight_ratio - 1.0);
  velocity_pid_[0] = Pid(with_limits(p_.velocity_xy, -a_xy, a_xy));
  velocity_pid_[1] = Pid(with_limits(p_.velocity_xy, -a_xy, a_xy));
  velocity_pid_[2] = Pid(with_limits(p_.velocity_z, a_z_min, p_.max_accel_z_mps2));
  // Angular-acceleration limits that match the torque limits.
  for (int i = 0; i < 3; ++i) {
    const double alpha_max = p_.max_torque_nm[i] / phys_.inertia_kgm2[i];
    const PidGains& gains = i < 2 ? p_.rate_roll_pitch : p_.rate_yaw;
    rate_pid_[i] = Pid(with_limits(gains, -alpha_max, alpha_max));
  }
}

void MulticopterCascade::reset() {
  for (Pid& pid : velocity_pid_) pid.reset();
  for (Pid& pid : rate_pid_) pid.reset();
}

double MulticopterCascade::tilt_rad(const Eigen::Vector3d& z_axis_W) {
  return std::atan2(z_axis_W.head<2>().norm(), z_axis_W.z());
}

MulticopterCommand MulticopterCascade::update(const MulticopterSetpoint& sp,
                                              const MulticopterState& s, double dt_s) {
  MulticopterCommand out;
  const double m = phys_.mass_kg;
  const double g = phys_.gravity_mps2;

  // Position -> velocity (P with feed-forward), then the speed limits.
  Eigen::Vector3d v_sp = sp.v_W_mps;
  if (!sp.velocity_mode) {
    const Eigen::Vector3d e_p = sp.p_W_m - s.p_W_m;
    v_sp.x() += p_.position_gain_xy_per_s * e_p.x();
    v_sp.y() += p_.position_gain_xy_per_s * e_p.y();
    v_sp.z() += p_.position_gain_z_per_s * e_p.z();
  }
  const double speed_xy = v_sp.head<2>().norm();
  if (speed_xy > p_.max_speed_xy_mps) v_sp.head<2>() *= p_.max_speed_xy_mps / speed_xy;
  v_sp.z() = std::clamp(v_sp.z(), -p_.max_speed_z_mps, p_.max_speed_z_mps);
  out.v_W_setpoint_mps = v_sp;

  // Velocity -> acceleration (PID per axis, anti-windup inside vtr::Pid).
  Eigen::Vector3d a_sp = sp.a_W_mps2;
  for (int i = 0; i < 3; ++i) a_sp[i] += velocity_pid_[i].update(v_sp[i], s.v_W_mps[i], dt_s);
  out.a_W_setpoint_mps2 = a_sp;

  // Acceleration -> thrust vector, with the thrust floor and the tilt limit (vertical first).
  Eigen::Vector3d f_W = m * (a_sp + Eigen::Vector3d(0.0, 0.0, g));
  f_W.z() = std::max(f_W.z(), p_.min_thrust_weight_ratio * m * g);
  const double f_xy = f_W.head<2>().norm();
  const double f_xy_max = f_W.z() * std::tan(p_.max_tilt_rad);
  if (f_xy > f_xy_max) f_W.head<2>() *= f_xy_max / f_xy;

  // Collective thrust: the thrust vector projected on the current body z axis.
  const Eigen::Matrix3d R_WB = s.q_WB.normalized().toRotationMatrix();
  out.thrust_n = std::clamp(f_W.dot(R_WB.col(2)), p_.min_thrust_weight_ratio * m * g,
                            p_.max_thrust_weight_ratio * m * g);

  // Desired attitude: z_B along the thrust vector, x_B as close to the yaw heading as it allows.
  // The tilt limit keeps z_B away from the horizontal heading, so the cross product is defined.
  const Eigen::Vector3d b3 = f_W.normalized();
  const Eigen::Vector3d heading(std::cos(sp.yaw_rad), std::sin(sp.yaw_rad), 0.0);
  const Eigen::Vector3d b2 = b3.cross(heading).normalized();
  const Eigen::Vector3d b1 = b2.cross(b3);
  Eigen::Matrix3d R_WD;
  R_WD << b1, b2, b3;
  const Eigen::Quaterniond q_WD(R_WD);
  out.q_WB_setpoint = q_WD;

  // Attitude error as the shortest rotation from B to D, in B: e = 2 sign(w) vec(q_BD).
  Eigen::Quaterniond q_BD = s.q_WB.normalized().conjugate() * q_WD;
  if (q_BD.w() < 0.0) q_BD.coeffs() = -q_BD.coeffs();
  const Eigen::Vector3d e_att = 2.0 * q_BD.vec();
  Eigen::Vector3d w_sp = p_.attitude_gain_per_s.cwiseProduct(e_att);
  w_sp.x() = std::clamp(w_sp.x(), -p_.max_rate_roll_pitch_radps, p_.max_rate_roll_pitch_radps);
  w_sp.y() = std::clamp(w_sp.y(), -p_.max_rate_roll_pitch_radps, p_.max_rate_roll_pitch_radps);
  w_sp.z() = std::clamp(w_sp.z(), -p_.max_rate_yaw_radps, p_.max_rate_yaw_radps);
  out.w_B_setpoint_radps = w_sp;

  // Rates -> angular acceleration (PID) -> torque, with the gyroscopic term of Euler's equation.
  Eigen::Vector3d alpha;
  for (int i = 0; i < 3; ++i) alpha[i] = rate_pid_[i].update(w_sp[i], s.w_B_radps[i], dt_s);
  const Eigen::Vector3d& J = phys_.inertia_kgm2;
  const Eigen::Vector3d tau =
      J.cwiseProduct(alpha) + s.w_B_radps.cross(J.cwiseProduct(s.w_B_radps));
  out.torque_B_nm = tau.cwiseMax(-p_.max_torque_nm).cwiseMin(p_.max_torque_nm);
  return out;
}

}  // namespace vtr
