#include "perception/constant_acceleration_kalman.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vtr {

namespace {

void check_dt(double dt_s, const char* where) {
  if (!(std::isfinite(dt_s) && dt_s > 0.0))
    throw std::invalid_argument(std::string(where) + ": dt_s must be finite and > 0, got " +
                                std::to_string(dt_s));
}

void check_params(const ConstantAccelerationKalmanParams& params) {
  check_dt(params.dt_s, "ConstantAccelerationKalman: params.dt_s");
  if (!(std::isfinite(params.process_noise_sigma_mps2) && params.process_noise_sigma_mps2 >= 0.0))
    throw std::invalid_argument(
        "ConstantAccelerationKalman: params.process_noise_sigma_mps2 must be finite and >= 0");
  const Eigen::Matrix3d& R = params.measurement_covariance_m2;
  if (!R.allFinite() || (R - R.transpose()).cwiseAbs().maxCoeff() > 1e-12 * R.cwiseAbs().maxCoeff())
    throw std::invalid_argument(
        "ConstantAccelerationKalman: params.measurement_covariance_m2 must be finite and "
        "symmetric");
  if (Eigen::LLT<Eigen::Matrix3d>(R).info() != Eigen::Success)
    throw std::invalid_argument(
        "ConstantAccelerationKalman: params.measurement_covariance_m2 must be positive definite");
  const auto& d = params.initial_covariance_diag;
  if (!d.allFinite() || d.minCoeff() < 0.0)
    throw std::invalid_argument(
        "ConstantAccelerationKalman: params.initial_covariance_diag must be finite and >= 0");
}

}  // namespace

Eigen::Matrix<double, 9, 9> constant_acceleration_transition(double dt_s) {
  check_dt(dt_s, "constant_acceleration_transition");
  // Eq. 11: identity, Dt on the third super-diagonal (position <- velocity, velocity <-
  // acceleration), Dt^2/2 on the sixth (position <- acceleration).
  Eigen::Matrix<double, 9, 9> F = Eigen::Matrix<double, 9, 9>::Identity();
  for (int a = 0; a < 3; ++a) {
    F(a, 3 + a) = dt_s;
    F(3 + a, 6 + a) = dt_s;
    F(a, 6 + a) = 0.5 * dt_s * dt_s;
  }
  return F;
}

Eigen::Matrix<double, 9, 3> constant_acceleration_noise_input(double dt_s) {
  check_dt(dt_s, "constant_acceleration_noise_input");
  // Eq. 12, one column per axis: [Dt^2/2, Dt, 1] on that axis's position, velocity and
  // acceleration rows.
  Eigen::Matrix<double, 9, 3> G = Eigen::Matrix<double, 9, 3>::Zero();
  for (int a = 0; a < 3; ++a) {
    G(a, a) = 0.5 * dt_s * dt_s;
    G(3 + a, a) = dt_s;
    G(6 + a, a) = 1.0;
  }
  return G;
}

Eigen::Matrix<double, 9, 9> constant_acceleration_process_noise(double dt_s, double sigma_mps2) {
  if (!(std::isfinite(sigma_mps2) && sigma_mps2 >= 0.0))
    throw std::invalid_argument(
        "constant_acceleration_process_noise: sigma_mps2 must be finite and >= 0");
  const Eigen::Matrix<double, 9, 3> G = constant_acceleration_noise_input(dt_s);
  return (sigma_mps2 * sigma_mps2) * G * G.transpose();
}

Eigen::Matrix<double, 3, 9> constant_acceleration_observation() {
  Eigen::Matrix<double, 3, 9> H = Eigen::Matrix<double, 3, 9>::Zero();
  H.leftCols<3>().setIdentity();
  return H;
}

ConstantAccelerationKalman::ConstantAccelerationKalman(
    const State& x0, const Covariance& P0, const ConstantAccelerationKalmanParams& params)
    : params_(params), x_(x0), P_(P0) {
  check_params(params_);
  if (!x0.allFinite()) throw std::invalid_argument("ConstantAccelerationKalman: x0 must be finite");
  if (!P0.allFinite() || P0.diagonal().minCoeff() < 0.0 ||
      (P0 - P0.transpose()).cwiseAbs().maxCoeff() > 1e-12 * P0.cwiseAbs().maxCoeff())
    throw std::invalid_argument(
        "ConstantAccelerationKalman: P0 must be finite and symmetric with a diagonal >= 0");
  P_ = 0.5 * (P_ + P_.transpose()).eval();
}

ConstantAccelerationKalman ConstantAccelerationKalman::from_first_measurement(
    const Eigen::Vector3d& p_first_measured_m, const ConstantAccelerationKalmanParams& params) {
  if (!p_first_measured_m.allFinite())
    throw std::invalid_argument(
        "ConstantAccelerationKalman::from_first_measurement: the position must be finite");
  check_params(params);
  State x0 = State::Zero();
  x0.segment<3>(kPosition) = p_first_measured_m;
  return ConstantAccelerationKalman(x0, params.initial_covariance_diag.asDiagonal().toDenseMatrix(),
                                    params);
}

void ConstantAccelerationKalman::predict(double dt_s) {
  check_dt(dt_s, "ConstantAccelerationKalman::predict");
  const Covariance F = constant_acceleration_transition(dt_s);
  // Eq. 1: the linear model's prediction. Eq. 2: its covariance, plus Eq. 12's noise.
  x_ = F * x_;
  const Covariance P = F * P_ * F.transpose() +
                       constant_acceleration_process_noise(dt_s, params_.process_noise_sigma_mps2);
  P_ = 0.5 * (P + P.transpose());
}

void ConstantAccelerationKalman::update(const Eigen::Vector3d& p_measured_m) {
  if (!p_measured_m.allFinite())
    throw std::invalid_argument(
        "ConstantAccelerationKalman::update: the measurement must be finite");
  const Eigen::Matrix3d& R = params_.measurement_covariance_m2;
  // Eq. 3: residual (h(x) = H x = position). Eq. 4: S = H P H^T + R.
  const Eigen::Vector3d y = p_measured_m - x_.segment<3>(kPosition);
  const Eigen::Matrix3d S = P_.topLeftCorner<3, 3>() + R;
  const Eigen::LLT<Eigen::Matrix3d> llt(S);
  if (llt.info() != Eigen::Success)
    throw std::runtime_error("ConstantAccelerationKalman::update: S is not positive definite");
  // Eq. 5: K = P H^T S^-1, i.e. K^T = S^-1 (H P) with S symmetric.
  const Eigen::Matrix<double, 9, 3> K = llt.solve(P_.topRows<3>()).transpose();
  // Eq. 6.
  x_ += K * y;
  // Eq. 7 in Joseph form.
  Covariance I_KH = Covariance::Identity();
  I_KH.leftCols<3>() -= K;
  const Covariance P = I_KH * P_ * I_KH.transpose() + K * R * K.transpose();
  P_ = 0.5 * (P + P.transpose());
}

Eigen::Vector3d ConstantAccelerationKalman::step(const Eigen::Vector3d& p_measured_m, double dt_s) {
  check_dt(dt_s, "ConstantAccelerationKalman::step");
  if (!p_measured_m.allFinite())
    throw std::invalid_argument("ConstantAccelerationKalman::step: the measurement must be finite");
  predict(dt_s);
  update(p_measured_m);
  return position();
}

}  // namespace vtr
