// Seed 001 Sec. IV-C (Eq. 1-13): the linear Kalman filter that smooths the refuelling adaptor's
// 3-D position (from the aligned depth stream) with a constant-acceleration model in x, y and z.
//
// State order. Eq. 10 lists the state axis by axis, [x, x', x'', y, y', y'', z, z', z''], but the
// transition matrix of Eq. 11 (Dt at row 0 column 3, Dt^2/2 at row 0 column 6, Dt at row 3 column
// 6, ...) and the noise input of Eq. 12 (three Dt^2/2, then three Dt, then three 1) are only a
// constant-acceleration model with the grouped order [x, y, z, x', y', z', x'', y'', z'']: with
// Eq. 10's order Eq. 11 would make x depend on y' and z''. vtr implements the grouped order, so F
// and G are exactly Eq. 11 and Eq. 12 and Eq. 10 is read as the list of the state's components.
// Position is rows 0-2, velocity rows 3-5, acceleration rows 6-8 (kPosition, kVelocity,
// kAcceleration below).
//
// Process noise. The seed prints G (Eq. 12) but no Q. Eq. 12's column is the 1-D noise input
// g = [Dt^2/2, Dt, 1]^T of the discrete "acceleration increment" model (a white acceleration
// change w per step, the acceleration a random walk) repeated for x, y and z. vtr applies it to
// each axis with its own independent w ~ N(0, sigma^2): G is the 9x3 matrix g (x) I3 (its three
// columns sum to Eq. 12's 9-vector) and Q = sigma^2 G G^T, i.e. Q(3i+a, 3j+b) = sigma^2 g_i g_j
// for a == b and 0 between different axes. (Reading Eq. 12 literally as one 9x1 column, Q =
// sigma^2 G G^T would drive x, y and z with the same noise sample and correlate the axes fully;
// that is not a model of an adaptor that moves independently along each axis, so vtr does not.)
// sigma is in m/s^2 per step: for a fixed sigma the acceleration's random walk grows with the
// step rate.
//
// Measurement: the 3-D position, H = [I3 0 0] (Eq. 9), R = I3 m^2 by default (Eq. 13). The seed
// runs the filter at Dt = 0.001 s ("equals to 1000Hz"); predict() takes any step, so a pipeline
// can use its frame time. Units: metres and seconds in whatever frame the measurements are in
// (seed 001: the camera frame of rs2_deproject_pixel_to_point).
#pragma once

#include <Eigen/Core>

namespace vtr {

/// Parameters of ConstantAccelerationKalman.
struct ConstantAccelerationKalmanParams {
  double dt_s = 0.001;  ///< step of predict() / step() without a dt, s (seed: 1000 Hz); > 0
  double process_noise_sigma_mps2 = 1.0;  ///< sigma of the per-step acceleration change, m/s^2
                                          ///< (>= 0; the seed gives none)
  /// R (Eq. 13), m^2: symmetric positive definite.
  Eigen::Matrix3d measurement_covariance_m2 = Eigen::Matrix3d::Identity();
  /// Diagonal of P0 for from_first_measurement: position m^2, velocity (m/s)^2, acceleration
  /// (m/s^2)^2, grouped order; each >= 0 (the seed gives none).
  Eigen::Matrix<double, 9, 1> initial_covariance_diag = Eigen::Matrix<double, 9, 1>::Ones();
};

/// Eq. 11: the 9x9 transition matrix for a step dt_s (seconds) in the grouped state order.
Eigen::Matrix<double, 9, 9> constant_acceleration_transition(double dt_s);

/// Eq. 12 per axis: the 9x3 noise input g (x) I3 with g = [dt^2/2, dt, 1]^T (dt_s in seconds);
/// its columns sum to Eq. 12's 9-vector.
Eigen::Matrix<double, 9, 3> constant_acceleration_noise_input(double dt_s);

/// Q = sigma^2 G G^T with G = constant_acceleration_noise_input(dt_s); sigma in m/s^2 (>= 0).
Eigen::Matrix<double, 9, 9> constant_acceleration_process_noise(double dt_s, double sigma_mps2);

/// Eq. 9's observation matrix H = [I3 0 0] (3x9).
Eigen::Matrix<double, 3, 9> constant_acceleration_observation();

/// The 9-state constant-acceleration Kalman filter of seed 001 Eq. 1-13. Deterministic; not
/// thread-safe. Every throwing member leaves the filter unchanged.
class ConstantAccelerationKalman {
 public:
  using State = Eigen::Matrix<double, 9, 1>;
  using Covariance = Eigen::Matrix<double, 9, 9>;
  static constexpr int kPosition = 0;      ///< first row of x, y, z (m)
  static constexpr int kVelocity = 3;      ///< first row of x', y', z' (m/s)
  static constexpr int kAcceleration = 6;  ///< first row of x'', y'', z'' (m/s^2)

  /// An explicit initial state x0 (grouped order, SI) and covariance P0 (finite, symmetric, with
  /// a non-negative diagonal). Throws std::invalid_argument on bad x0, P0 or params.
  ConstantAccelerationKalman(const State& x0, const Covariance& P0,
                             const ConstantAccelerationKalmanParams& params = {});

  /// Starts at the first measured position p_first_measured_m (metres) with zero velocity and
  /// acceleration and P0 = diag(params.initial_covariance_diag). Throws std::invalid_argument on
  /// a non-finite position or bad params.
  static ConstantAccelerationKalman from_first_measurement(
      const Eigen::Vector3d& p_first_measured_m,
      const ConstantAccelerationKalmanParams& params = {});

  /// Eq. 1-2 over dt_s seconds: x = F x, P = F P F^T + Q. Throws std::invalid_argument unless
  /// dt_s is finite and > 0.
  void predict(double dt_s);
  /// predict(params().dt_s).
  void predict() { predict(params_.dt_s); }

  /// Eq. 3-7 with a measured position p_measured_m (metres). The covariance is updated in
  /// Joseph form, (I - K H) P (I - K H)^T + K R K^T, which equals Eq. 7's (I - K H) P for the
  /// optimal gain and stays symmetric positive semi-definite under rounding. Throws
  /// std::invalid_argument on a non-finite measurement.
  void update(const Eigen::Vector3d& p_measured_m);

  /// predict(dt_s) then update(p_measured_m); returns the filtered position, metres. Throws (and
  /// changes nothing) on a bad dt_s or measurement.
  Eigen::Vector3d step(const Eigen::Vector3d& p_measured_m, double dt_s);
  /// step(p_measured_m, params().dt_s).
  Eigen::Vector3d step(const Eigen::Vector3d& p_measured_m) {
    return step(p_measured_m, params_.dt_s);
  }

  /// The state estimate, grouped order [x y z x' y' z' x'' y'' z''], SI units.
  const State& state() const { return x_; }
  /// Its covariance P (SI units squared).
  const Covariance& covariance() const { return P_; }
  /// The position estimate, metres.
  Eigen::Vector3d position() const { return x_.segment<3>(kPosition); }
  /// The velocity estimate, m/s.
  Eigen::Vector3d velocity() const { return x_.segment<3>(kVelocity); }
  /// The acceleration estimate, m/s^2.
  Eigen::Vector3d acceleration() const { return x_.segment<3>(kAcceleration); }
  /// The parameters the filter was made with.
  const ConstantAccelerationKalmanParams& params() const { return params_; }

 private:
  ConstantAccelerationKalmanParams params_;
  State x_;
  Covariance P_;
};

}  // namespace vtr
