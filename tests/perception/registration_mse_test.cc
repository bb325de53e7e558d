// Seed 002 Algorithm 1 against a brute-force nearest-neighbour implementation.
#include "perception/registration_mse.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace vtr {
namespace registration_mse_test {

std::vector<Eigen::Vector3d> random_cloud(std::size_t n, double half_m, std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(-half_m, half_m);
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < n; ++i) points.emplace_back(u(gen), u(gen), u(gen));
  return points;
}

// Algorithm 1 written out with an exhaustive search.
double brute_force_mse(const std::vector<Eigen::Vector3d>& reference_R,
                       const std::vector<Eigen::Vector3d>& sensed_S,
                       const Eigen::Isometry3d& X_SR) {
  double sum = 0.0;
  for (const Eigen::Vector3d& s : sensed_S) {
    double best = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& r : reference_R)
      best = std::min(best, (s - X_SR * r).squaredNorm());
    sum += best;
  }
  return sum / static_cast<double>(sensed_S.size());
}

TEST(RegistrationMse, MatchesBruteForceNearestNeighbours) {
  const auto reference_R = random_cloud(2000, 2.0, 1);
  Eigen::Isometry3d X_SR = Eigen::Isometry3d::Identity();
  X_SR.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).matrix();
  X_SR.translation() = Eigen::Vector3d(3.0, -1.0, 25.0);
  // Sensed points near the moved model (a partial, noisy view) and a few far off it.
  auto sensed_S = random_cloud(300, 2.5, 2);
  for (Eigen::Vector3d& p : sensed_S) p = X_SR * p;
  const double mse = registration_mse_m2(reference_R, sensed_S, X_SR);
  const double reference = brute_force_mse(reference_R, sensed_S, X_SR);
  EXPECT_GT(reference, 1e-4);
  EXPECT_NEAR(mse, reference, 1e-12 * reference);
  // A different registration changes it the same way.
  const Eigen::Isometry3d off = X_SR * Eigen::Translation3d(0.3, 0.0, 0.0);
  EXPECT_NEAR(registration_mse_m2(reference_R, sensed_S, off),
              brute_force_mse(reference_R, sensed_S, off), 1e-12 * reference);
}

TEST(RegistrationMse, ZeroForASubsetOfTheModelAndNanForAnEmptyCloud) {
  const auto reference_R = random_cloud(500, 1.0, 3);
  Eigen::Isometry3d X_SR(Eigen::Translation3d(0, 0, 10));
  std::vector<Eigen::Vector3d> sensed_S;
  for (std::size_t i = 0; i < reference_R.size(); i += 7) sensed_S.push_back(X_SR * reference_R[i]);
  EXPECT_NEAR(registration_mse_m2(reference_R, sensed_S, X_SR), 0.0, 1e-24);
  // Every sensed point 5 cm off a one-point model: exactly 0.0025 m^2.
  const std::vector<Eigen::Vector3d> one{Eigen::Vector3d::Zero()};
  EXPECT_NEAR(
      registration_mse_m2(one, {Eigen::Vector3d(0.05, 0, 10), Eigen::Vector3d(0, 0, 9.95)}, X_SR),
      0.0025, 1e-15);
  EXPECT_TRUE(std::isnan(registration_mse_m2({}, sensed_S, X_SR)));
  EXPECT_TRUE(std::isnan(registration_mse_m2(reference_R, {}, X_SR)));
}

}  // namespace registration_mse_test
}  // namespace vtr
