// Seed 001 Eq. 10-13's constant-acceleration Kalman filter against a hand computation, a plain
// per-axis scalar filter, an exactly measured constant-acceleration trajectory and Eq. 11 as
// printed.
#include "perception/constant_acceleration_kalman.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace vtr {
namespace constant_acceleration_kalman_test {

using State = ConstantAccelerationKalman::State;
using Covariance = ConstantAccelerationKalman::Covariance;

// A 9x9 covariance whose per-axis 3x3 block (position, velocity, acceleration of one axis) is
// `block` for each of x, y, z and zero between axes, in the grouped state order.
Covariance per_axis_covariance(const std::array<std::array<double, 3>, 3>& block) {
  Covariance P = Covariance::Zero();
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) P(3 * i + a, 3 * j + a) = block[i][j];
  return P;
}

// Two steps by hand. dt = h = 1/2, per axis P0 = diag(1, 4, 8), sigma = 4 (sigma^2 = 16),
// R = I3, x0 = 0. The axes are decoupled (block-diagonal P0, diagonal R), so one 3x3 per-axis
// computation gives all three; the axes get different measurements.
//
// Per axis F = [1 h h^2/2; 0 1 h; 0 0 1] = [1 1/2 1/8; 0 1 1/2; 0 0 1], g = [1/8 1/2 1]^T and
// Q = 16 g g^T = [1/4 1 2; 1 4 8; 2 8 16]. For symmetric P, M = F P F^T is
//   M00 = P00 + 2h P01 + h^2 (P02 + P11) + h^3 P12 + h^4/4 P22,
//   M01 = P01 + h (P02 + P11) + 3h^2/2 P12 + h^3/2 P22,  M02 = P02 + h P12 + h^2/2 P22,
//   M11 = P11 + 2h P12 + h^2 P22,  M12 = P12 + h P22,  M22 = P22.
// Update (H = [1 0 0]): S = Pp00 + 1, K = Pp(:,0) / S, P = Pp - Pp(:,0) Pp(0,:) / S.
//
// Step 1: M = [1 + 1 + 1/8, 2 + 1/2, 1; ., 4 + 2, 4; ., ., 8] = [17/8 5/2 1; . 6 4; . . 8];
//   Pp1 = M + Q = [19/8 7/2 3; 7/2 10 12; 3 12 24]; S = 27/8; K1 = [19/27 28/27 8/9];
//   P1 = [19/27 28/27 8/9; 28/27 172/27 80/9; 8/9 80/9 64/3]
//   (e.g. 10 - (7/2)^2 (8/27) = 10 - 98/27 = 172/27; 24 - 9 (8/27) = 64/3).
//   State: x1 = K1 z1 (the prediction of x0 = 0 is 0).
// Step 2: with P1, M00 = 19/27 + 28/27 + 2/9 + 43/27 + 10/9 + 1/3 = 135/27 = 5,
//   M01 = 28/27 + 4/9 + 86/27 + 10/3 + 4/3 = 28/3, M02 = 8/9 + 40/9 + 8/3 = 8,
//   M11 = 172/27 + 80/9 + 16/3 = 556/27, M12 = 80/9 + 32/3 = 176/9, M22 = 64/3;
//   Pp2 = M + Q = [21/4 31/3 10; 31/3 664/27 248/9; 10 248/9 112/3]; S = 25/4;
//   K2 = [21/25 124/75 8/5];
//   P2 = [21/25 124/75 8/5; 124/75 5068/675 496/45; 8/5 496/45 64/3]
//   (664/27 - (31/3)^2 (4/25) = (16600 - 11532)/675 = 5068/675; 248/9 - 248/15 = 496/45;
//   112/3 - 100 (4/25) = 64/3).
//   State: x2 = F x1 + K2 (z2 - (F x1)_0).
// Axis x: z = (27, 30): x1 = [19 28 24]; F x1 = [19 + 14 + 3, 28 + 12, 24] = [36 40 24];
//   residual 30 - 36 = -6: x2 = [36 - 126/25, 40 - 744/75, 24 - 48/5] = [774/25 2256/75 72/5].
// Axis y: z = (0, 25): x1 = 0, residual 25: x2 = 25 K2 = [21 124/3 40].
// Axis z: z = (-27, -36): x1 = [-19 -28 -24]; F x1 = [-36 -40 -24], residual 0: x2 = F x1.
TEST(ConstantAccelerationKalman, TwoStepsMatchTheHandComputation) {
  ConstantAccelerationKalmanParams params;
  params.process_noise_sigma_mps2 = 4.0;
  params.measurement_covariance_m2 = Eigen::Matrix3d::Identity();
  ConstantAccelerationKalman filter(
      State::Zero(), per_axis_covariance({{{1, 0, 0}, {0, 4, 0}, {0, 0, 8}}}), params);

  filter.predict(0.5);
  EXPECT_LT((filter.covariance() -
             per_axis_covariance({{{19.0 / 8, 3.5, 3}, {3.5, 10, 12}, {3, 12, 24}}}))
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
  filter.update(Eigen::Vector3d(27.0, 0.0, -27.0));
  State x1;
  x1 << 19, 0, -19, 28, 0, -28, 24, 0, -24;
  EXPECT_LT((filter.state() - x1).cwiseAbs().maxCoeff(), 1e-12);
  const Covariance P1 = per_axis_covariance({{{19.0 / 27, 28.0 / 27, 8.0 / 9},
                                              {28.0 / 27, 172.0 / 27, 80.0 / 9},
                                              {8.0 / 9, 80.0 / 9, 64.0 / 3}}});
  EXPECT_LT((filter.covariance() - P1).cwiseAbs().maxCoeff(), 1e-12);

  const Eigen::Vector3d p2 = filter.step(Eigen::Vector3d(30.0, 25.0, -36.0), 0.5);
  State x2;
  x2 << 774.0 / 25, 21, -36, 2256.0 / 75, 124.0 / 3, -40, 72.0 / 5, 40, -24;
  const Covariance P2 = per_axis_covariance({{{21.0 / 25, 124.0 / 75, 8.0 / 5},
                                              {124.0 / 75, 5068.0 / 675, 496.0 / 45},
                                              {8.0 / 5, 496.0 / 45, 64.0 / 3}}});
  for (int i = 0; i < 9; ++i) {
    EXPECT_NEAR(filter.state()(i), x2(i), 1e-12) << "state " << i;
    for (int j = 0; j < 9; ++j)
      EXPECT_NEAR(filter.covariance()(i, j), P2(i, j), 1e-12) << "P(" << i << ", " << j << ")";
  }
  EXPECT_LT((p2 - x2.head<3>()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((filter.position() - x2.segment<3>(0)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((filter.velocity() - x2.segment<3>(3)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((filter.acceleration() - x2.segment<3>(6)).cwiseAbs().maxCoeff(), 1e-12);
}

// The textbook 1-D constant-acceleration Kalman filter (seed 001 Eq. 1-7 with a scalar
// measurement), written with plain arrays: one per axis.
struct ScalarAxisFilter {
  std::array<double, 3> x;                 // position, velocity, acceleration
  std::array<std::array<double, 3>, 3> P;  // their covariance
  double r;                                // measurement variance
  double sigma;                            // per-step acceleration change

  void step(double z, double dt) {
    const double F[3][3] = {{1, dt, 0.5 * dt * dt}, {0, 1, dt}, {0, 0, 1}};
    const double g[3] = {0.5 * dt * dt, dt, 1};
    std::array<double, 3> xp{};
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) xp[i] += F[i][k] * x[k];
    double FP[3][3] = {};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) FP[i][j] += F[i][k] * P[k][j];
    std::array<std::array<double, 3>, 3> Pp{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        for (int k = 0; k < 3; ++k) Pp[i][j] += FP[i][k] * F[j][k];
        Pp[i][j] += sigma * sigma * g[i] * g[j];
      }
    const double s = Pp[0][0] + r;
    double K[3];
    for (int i = 0; i < 3; ++i) K[i] = Pp[i][0] / s;
    const double y = z - xp[0];
    for (int i = 0; i < 3; ++i) x[i] = xp[i] + K[i] * y;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) P[i][j] = Pp[i][j] - K[i] * Pp[0][j];
  }
};

TEST(ConstantAccelerationKalman, MatchesThreeScalarFiltersOnRandomMeasurements) {
  std::mt19937_64 gen(20);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> dt_dist(0.005, 0.05);
  const std::array<double, 3> r = {0.5, 1.0, 2.0};
  const double sigma = 0.7;
  std::array<ScalarAxisFilter, 3> axes;
  State x0;
  Covariance P0 = Covariance::Zero();
  for (int a = 0; a < 3; ++a) {
    // A full (non-diagonal) per-axis P0 = A A^T + I.
    double A[3][3];
    for (auto& row : A)
      for (double& v : row) v = u(gen);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double v = i == j ? 1.0 : 0.0;
        for (int k = 0; k < 3; ++k) v += A[i][k] * A[j][k];
        axes[a].P[i][j] = v;
        P0(3 * i + a, 3 * j + a) = v;
      }
    for (int i = 0; i < 3; ++i) {
      axes[a].x[i] = 5.0 * u(gen);
      x0(3 * i + a) = axes[a].x[i];
    }
    axes[a].r = r[a];
    axes[a].sigma = sigma;
  }
  ConstantAccelerationKalmanParams params;
  params.process_noise_sigma_mps2 = sigma;
  params.measurement_covariance_m2 = Eigen::Vector3d(r[0], r[1], r[2]).asDiagonal();
  ConstantAccelerationKalman filter(x0, P0, params);
  double worst = 0.0;
  for (int k = 0; k < 500; ++k) {
    const double dt = dt_dist(gen);
    const Eigen::Vector3d z(10.0 * u(gen), 10.0 * u(gen), 30.0 + 10.0 * u(gen));
    filter.step(z, dt);
    for (int a = 0; a < 3; ++a) {
      axes[a].step(z(a), dt);
      for (int i = 0; i < 3; ++i) {
        worst = std::max(worst, std::abs(filter.state()(3 * i + a) - axes[a].x[i]));
        for (int j = 0; j < 3; ++j)
          worst = std::max(worst,
                           std::abs(filter.covariance()(3 * i + a, 3 * j + a) - axes[a].P[i][j]));
      }
    }
    // No covariance between axes appears.
    for (int i = 0; i < 9; ++i)
      for (int j = 0; j < 9; ++j)
        if (i % 3 != j % 3) {
          ASSERT_EQ(filter.covariance()(i, j), 0.0) << i << ", " << j;
        }
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(ConstantAccelerationKalman, TracksAnExactlyMeasuredConstantAcceleration) {
  const Eigen::Vector3d p0(1.0, -2.0, 30.0), v0(0.5, 0.2, -1.5), a(0.3, -0.1, 0.05);
  const auto truth = [&](double t) { return Eigen::Vector3d(p0 + v0 * t + 0.5 * a * t * t); };
  ConstantAccelerationKalmanParams params;
  params.dt_s = 0.01;
  params.process_noise_sigma_mps2 = 1e-3;
  params.measurement_covariance_m2 = 1e-4 * Eigen::Matrix3d::Identity();
  auto filter = ConstantAccelerationKalman::from_first_measurement(truth(0.0), params);
  double early_position = 0.0, early_acceleration = 0.0;
  for (int k = 1; k <= 2000; ++k) {
    const double t = k * params.dt_s;
    filter.step(truth(t));  // zero measurement noise
    if (k == 10) {
      early_position = (filter.position() - truth(t)).norm();
      early_acceleration = (filter.acceleration() - a).norm();
    }
  }
  const double t = 2000 * params.dt_s;
  const double position_error = (filter.position() - truth(t)).norm();
  const double velocity_error = (filter.velocity() - (v0 + a * t)).norm();
  const double acceleration_error = (filter.acceleration() - a).norm();
  EXPECT_GT(early_position, 1e-4);
  EXPECT_GT(early_acceleration, 0.1);
  EXPECT_LT(position_error, 1e-8);
  EXPECT_LT(velocity_error, 1e-8);
  EXPECT_LT(acceleration_error, 1e-8);
}

TEST(ConstantAccelerationKalman, TransitionMatchesEquation11) {
  const double dt = 0.25, h = 0.5 * dt * dt;
  // Eq. 11 as printed in seed 001, row by row.
  const double eq11[9][9] = {
      {1, 0, 0, dt, 0, 0, h, 0, 0}, {0, 1, 0, 0, dt, 0, 0, h, 0}, {0, 0, 1, 0, 0, dt, 0, 0, h},
      {0, 0, 0, 1, 0, 0, dt, 0, 0}, {0, 0, 0, 0, 1, 0, 0, dt, 0}, {0, 0, 0, 0, 0, 1, 0, 0, dt},
      {0, 0, 0, 0, 0, 0, 1, 0, 0},  {0, 0, 0, 0, 0, 0, 0, 1, 0},  {0, 0, 0, 0, 0, 0, 0, 0, 1}};
  const auto F = constant_acceleration_transition(dt);
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j) EXPECT_EQ(F(i, j), eq11[i][j]) << "F(" << i << ", " << j << ")";
  // Eq. 12: the per-axis columns of G sum to the printed 9-vector.
  const auto G = constant_acceleration_noise_input(dt);
  const double eq12[9] = {h, h, h, dt, dt, dt, 1, 1, 1};
  for (int i = 0; i < 9; ++i) EXPECT_EQ(G.row(i).sum(), eq12[i]) << "G row " << i;
  // Q = sigma^2 G G^T; H = [I3 0 0].
  const auto Q = constant_acceleration_process_noise(dt, 2.0);
  EXPECT_EQ(Q(0, 0), 4.0 * h * h);
  EXPECT_EQ(Q(0, 3), 4.0 * h * dt);
  EXPECT_EQ(Q(3, 6), 4.0 * dt);
  EXPECT_EQ(Q(8, 8), 4.0);
  EXPECT_EQ(Q(0, 1), 0.0);
  const auto H = constant_acceleration_observation();
  EXPECT_TRUE(H.leftCols<3>().isIdentity(0.0));
  EXPECT_TRUE(H.rightCols<6>().isZero(0.0));
}

TEST(ConstantAccelerationKalman, StartsFromTheFirstMeasurementWithTheSeedDefaults) {
  const auto filter = ConstantAccelerationKalman::from_first_measurement({0.1, -0.2, 1.5});
  EXPECT_EQ(filter.params().dt_s, 0.001);  // "0.001 which equals to 1000Hz"
  EXPECT_TRUE(filter.params().measurement_covariance_m2.isIdentity(0.0));  // Eq. 13
  State x0 = State::Zero();
  x0.head<3>() << 0.1, -0.2, 1.5;
  EXPECT_EQ(filter.state(), x0);
  EXPECT_TRUE(filter.covariance().isIdentity(0.0));
  // A predict without a dt uses the default one.
  auto moving = filter;
  moving.predict();
  const auto F = constant_acceleration_transition(0.001);
  const Covariance expected =
      F * filter.covariance() * F.transpose() + constant_acceleration_process_noise(0.001, 1.0);
  EXPECT_LT((moving.covariance() - expected).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((moving.state() - F * x0).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(ConstantAccelerationKalman, RejectsBadInputs) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto filter = ConstantAccelerationKalman::from_first_measurement({1.0, 2.0, 3.0});
  filter.step({1.1, 2.1, 3.1});
  const State x = filter.state();
  const Covariance P = filter.covariance();
  for (const double dt : {0.0, -0.01, nan, inf}) {
    EXPECT_THROW(filter.predict(dt), std::invalid_argument) << dt;
    EXPECT_THROW(filter.step({1.0, 2.0, 3.0}, dt), std::invalid_argument) << dt;
    EXPECT_THROW(constant_acceleration_transition(dt), std::invalid_argument) << dt;
  }
  for (const Eigen::Vector3d& z :
       {Eigen::Vector3d(nan, 0, 0), Eigen::Vector3d(0, inf, 0), Eigen::Vector3d(0, 0, -inf)}) {
    EXPECT_THROW(filter.update(z), std::invalid_argument);
    EXPECT_THROW(filter.step(z, 0.01), std::invalid_argument);
    EXPECT_THROW(ConstantAccelerationKalman::from_first_measurement(z), std::invalid_argument);
  }
  // Nothing changed.
  EXPECT_EQ(filter.state(), x);
  EXPECT_EQ(filter.covariance(), P);

  const auto make = [](const ConstantAccelerationKalmanParams& params) {
    return ConstantAccelerationKalman::from_first_measurement({0, 0, 0}, params);
  };
  ConstantAccelerationKalmanParams bad;
  bad.dt_s = 0.0;
  EXPECT_THROW(make(bad), std::invalid_argument);
  bad = {};
  bad.process_noise_sigma_mps2 = -1.0;
  EXPECT_THROW(make(bad), std::invalid_argument);
  bad = {};
  bad.measurement_covariance_m2 = Eigen::Vector3d(1.0, 0.0, 1.0).asDiagonal();  // singular
  EXPECT_THROW(make(bad), std::invalid_argument);
  bad = {};
  bad.measurement_covariance_m2(0, 1) = 0.5;  // not symmetric
  EXPECT_THROW(make(bad), std::invalid_argument);
  bad = {};
  bad.initial_covariance_diag(4) = -1.0;
  EXPECT_THROW(make(bad), std::invalid_argument);
  Covariance asymmetric = Covariance::Identity();
  asymmetric(0, 5) = 0.1;
  EXPECT_THROW(ConstantAccelerationKalman(State::Zero(), asymmetric), std::invalid_argument);
  State bad_state = State::Zero();
  bad_state(7) = nan;
  EXPECT_THROW(ConstantAccelerationKalman(bad_state, Covariance::Identity()),
               std::invalid_argument);
  EXPECT_THROW(constant_acceleration_process_noise(0.01, nan), std::invalid_argument);
}

}  // namespace constant_acceleration_kalman_test
}  // namespace vtr
