// PID cascade for one multicopter (flight code: Eigen only; seed 004 Sec. 3.2, issue 17 item 6):
// position -> velocity -> attitude -> body rates -> collective thrust and body torques, which a
// mixer turns into rotor speeds. World frame W z up, body frame B x forward, y left, z up
// (REP-103); thrust acts along +z_B. The attitude error is taken on quaternions (shortest
// rotation, no Euler angles in the loop), the desired attitude comes from the thrust vector and
// the yaw setpoint. Limits: horizontal / vertical speed, tilt, body rates, thrust, torques; the
// integrators stop in saturation (vtr::Pid's conditional integration).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "controllers/pid.h"

namespace vtr {

/// Vehicle constants the cascade needs.
struct MulticopterPhysical {
  double mass_kg = 1.5;                                        ///< total mass, kg
  Eigen::Vector3d inertia_kgm2{0.0347563, 0.0458929, 0.0977};  ///< principal inertia, kg m^2
  double gravity_mps2 = 9.80665;                               ///< gravity magnitude, m/s^2
};

/// Gains and limits. Defaults: a well-damped 1.5 kg hexacopter (seed 004's receiver; inertia of
/// RotorS's firefly), rate loop ~20 rad/s, attitude ~6 rad/s, velocity ~3 rad/s, position ~1 /s.
struct MulticopterCascadeParams {
  double position_gain_xy_per_s = 1.0;  ///< horizontal position P gain, (m/s)/m
  double position_gain_z_per_s = 1.2;   ///< vertical position P gain, (m/s)/m
  /// Horizontal velocity PID, (m/s^2)/(m/s); its output limits are set from max_tilt_rad.
  PidGains velocity_xy{3.0, 0.6, 0.0};
  /// Vertical velocity PID, (m/s^2)/(m/s); output limits from the thrust floor, max_accel_z.
  PidGains velocity_z{4.0, 1.0, 0.0};
  /// Attitude P gain per body axis (roll, pitch, yaw), (rad/s)/rad.
  Eigen::Vector3d attitude_gain_per_s{6.0, 6.0, 3.0};
  /// Roll/pitch rate PID, (rad/s^2)/(rad/s); output limits from max_torque_nm / inertia.
  PidGains rate_roll_pitch{20.0, 5.0, 0.0};
  /// Yaw rate PID, (rad/s^2)/(rad/s); output limits from max_torque_nm / inertia.
  PidGains rate_yaw{10.0, 4.0, 0.0};
  double max_speed_xy_mps = 3.0;                 ///< horizontal velocity setpoint limit (norm), m/s
  double max_speed_z_mps = 1.5;                  ///< vertical velocity setpoint limit, m/s
  double max_accel_z_mps2 = 5.0;                 ///< upward acceleration command limit, m/s^2
  double max_tilt_rad = 0.6109;                  ///< thrust tilt limit from vertical, rad (35 deg)
  double max_rate_roll_pitch_radps = 3.0;        ///< roll/pitch rate setpoint limit, rad/s
  double max_rate_yaw_radps = 1.5;               ///< yaw rate setpoint limit, rad/s
  double min_thrust_weight_ratio = 0.1;          ///< collective thrust lower limit / (m g)
  double max_thrust_weight_ratio = 2.0;          ///< collective thrust upper limit / (m g)
  Eigen::Vector3d max_torque_nm{2.0, 2.0, 0.5};  ///< body torque limit per axis, N m
};

/// Estimated state of the vehicle.
struct MulticopterState {
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();           ///< position in W, m
  Eigen::Vector3d v_W_mps = Eigen::Vector3d::Zero();         ///< velocity in W, m/s
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  ///< attitude, body to world
  Eigen::Vector3d w_B_radps = Eigen::Vector3d::Zero();       ///< body angular rate in B, rad/s
};

/// What the cascade is asked to do.
struct MulticopterSetpoint {
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();     ///< position setpoint, m (position mode)
  Eigen::Vector3d v_W_mps = Eigen::Vector3d::Zero();   ///< velocity feed-forward (position mode)
                                                       ///< or the setpoint (velocity mode), m/s
  Eigen::Vector3d a_W_mps2 = Eigen::Vector3d::Zero();  ///< acceleration feed-forward, m/s^2
  double yaw_rad = 0.0;                                ///< heading of x_B about z_W, rad
  bool velocity_mode = false;  ///< true: skip the position loop and track v_W_mps
};

/// One control step's output and the intermediate setpoints (for logs and tests).
struct MulticopterCommand {
  double thrust_n = 0.0;                                        ///< collective thrust along +z_B, N
  Eigen::Vector3d torque_B_nm = Eigen::Vector3d::Zero();        ///< body torques, N m
  Eigen::Vector3d v_W_setpoint_mps = Eigen::Vector3d::Zero();   ///< after the speed limits, m/s
  Eigen::Vector3d a_W_setpoint_mps2 = Eigen::Vector3d::Zero();  ///< before the tilt limit, m/s^2
  Eigen::Quaterniond q_WB_setpoint = Eigen::Quaterniond::Identity();  ///< desired attitude
  Eigen::Vector3d w_B_setpoint_radps = Eigen::Vector3d::Zero();  ///< after the rate limits, rad/s
};

/// The cascade state machine. Call update() once per control period.
class MulticopterCascade {
 public:
  /// Preconditions: mass, inertia, gravity > 0; 0 < max_tilt_rad < pi/2; limits > 0.
  MulticopterCascade(const MulticopterPhysical& physical, const MulticopterCascadeParams& params);

  /// One step of dt_s > 0 seconds: thrust and torques for the mixer.
  MulticopterCommand update(const MulticopterSetpoint& setpoint, const MulticopterState& state,
                            double dt_s);

  /// Clears every integrator and derivative memory.
  void reset();

  /// Tilt of a thrust direction (or body z axis) from vertical, rad.
  static double tilt_rad(const Eigen::Vector3d& z_axis_W);

  /// The vehicle constants given at construction.
  const MulticopterPhysical& physical() const { return phys_; }
  /// The gains and limits given at construction.
  const MulticopterCascadeParams& params() const { return p_; }

 private:
  MulticopterPhysical phys_;
  MulticopterCascadeParams p_;
  std::array<Pid, 3> velocity_pid_;  // output: acceleration, m/s^2
  std::array<Pid, 3> rate_pid_;      // output: angular acceleration, rad/s^2
};

}  // namespace vtr
