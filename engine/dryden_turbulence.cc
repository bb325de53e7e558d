#include "engine/dryden_turbulence.h"
#include "interfaces/units.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

namespace vtr {
namespace {

// MIL-F-8785C Fig. 7 (MIL-HDBK-1797 Fig. 267): sigma (ft/s) against altitude (ft) for the
// exceedance probabilities 1e-2, 1e-3 and 1e-5.
constexpr std::array<double, 12> kTableAltitudeFt = {500,   1750,  3750,  7500,  15000, 25000,
                                                     35000, 45000, 55000, 65000, 75000, 80000};
constexpr std::array<std::array<double, 12>, 3> kTableSigmaFtps = {{
    {6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0},
    {8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0},
    {15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1},
}};

double table_sigma_ftps(double h_ft, TurbulenceSeverity severity) {
  const auto& row = kTableSigmaFtps[static_cast<int>(severity)];
  if (h_ft <= kTableAltitudeFt.front()) return row.front();
  for (std::size_t i = 1; i < kTableAltitudeFt.size(); ++i) {
    if (h_ft <= kTableAltitudeFt[i]) {
      const double s =
          (h_ft - kTableAltitudeFt[i - 1]) / (kTableAltitudeFt[i] - kTableAltitudeFt[i - 1]);
      return row[i - 1] + s * (row[i] - row[i - 1]);
    }
  }
  return row.back();
}

DrydenScales low_altitude_ft(double h_ft, TurbulenceSeverity severity) {
  const double w20_kt = 15.0 * (static_cast<int>(severity) + 1);
  const double k = 0.177 + 0.000823 * h_ft;
  DrydenScales s;
  const double sigma_w = 0.1 * w20_kt * kKnot;
  const double sigma_uv = sigma_w / std::pow(k, 0.4);
  s.sigma_mps = {sigma_uv, sigma_uv, sigma_w};
  const double l_uv = h_ft / std::pow(k, 1.2) * kFoot;
  s.length_m = {l_uv, l_uv, h_ft * kFoot};
  return s;
}

DrydenScales high_altitude_ft(double h_ft, TurbulenceSeverity severity) {
  DrydenScales s;
  s.sigma_mps = Eigen::Vector3d::Constant(table_sigma_ftps(h_ft, severity) * kFoot);
  s.length_m = Eigen::Vector3d::Constant(1750.0 * kFoot);
  return s;
}

}  // namespace

const char* turbulence_severity_name(TurbulenceSeverity severity) {
  switch (severity) {
    case TurbulenceSeverity::kLight:
      return "light";
    case TurbulenceSeverity::kModerate:
      return "moderate";
    case TurbulenceSeverity::kSevere:
      return "severe";
  }
  return "light";
}

DrydenScales dryden_scales(double altitude_m, TurbulenceSeverity severity) {
  const double h_ft = std::max(altitude_m, kDrydenMinAltitude_m) / kFoot;
  if (h_ft <= 1000.0) return low_altitude_ft(h_ft, severity);
  if (h_ft >= 2000.0) return high_altitude_ft(h_ft, severity);
  const DrydenScales lo = low_altitude_ft(1000.0, severity);
  const DrydenScales hi = high_altitude_ft(2000.0, severity);
  const double s = (h_ft - 1000.0) / 1000.0;
  DrydenScales out;
  out.sigma_mps = lo.sigma_mps + s * (hi.sigma_mps - lo.sigma_mps);
  out.length_m = lo.length_m + s * (hi.length_m - lo.length_m);
  return out;
}

double DrydenGust::SecondOrder::output() const {
  return std::sqrt(3.0) * x(0) + (1.0 - std::sqrt(3.0)) * x(1);
}

namespace {

// I_n(a) = integral_0^a x^n e^(-2x) dx: a series for small a (no cancellation), else closed form.
double exp_moment(int n, double a) {
  if (a < 0.1) {
    double sum = 0.0, term = 1.0;  // (-2)^k / k!
    for (int k = 0; k < 16; ++k) {
      sum += term * std::pow(a, n + k + 1) / (n + k + 1);
      term *= -2.0 / (k + 1);
    }
    return sum;
  }
  const double e = std::exp(-2.0 * a);
  if (n == 0) return (1.0 - e) / 2.0;
  if (n == 1) return (1.0 - e * (1.0 + 2.0 * a)) / 4.0;
  return (1.0 - e * (1.0 + 2.0 * a + 2.0 * a * a)) / 4.0;
}

}  // namespace

// The continuous system x1' = (K n - x1) / tau, x2' = (x1 - x2) / tau, driven by white noise of
// intensity pi (so that the one-sided |H|^2 integrates to sigma^2, with K^2 = sigma^2 tau / pi),
// has the stationary covariance P = sigma^2 / 2 [[1, 1/2], [1/2, 1/2]] (output variance sigma^2).
// The exact step is x <- Phi x + w with Phi = e^(-a) [[1, 0], [a, 1]], a = h / tau, and
// cov(w) = sigma^2 [[I0, I1], [I1, I2]] (which tends to P as a grows).
DrydenGust::SecondOrder DrydenGust::make_second_order(double sigma, double tau, double h,
                                                      RandomStream& rng) {
  SecondOrder f;
  const double a = h / tau, e = std::exp(-a);
  f.phi << e, 0.0, e * a, e;
  Eigen::Matrix2d Q;
  Q << exp_moment(0, a), exp_moment(1, a), exp_moment(1, a), exp_moment(2, a);
  f.noise = Eigen::LLT<Eigen::Matrix2d>(sigma * sigma * Q).matrixL();
  Eigen::Matrix2d P;
  P << 1.0, 0.5, 0.5, 0.5;
  const Eigen::Matrix2d start = Eigen::LLT<Eigen::Matrix2d>(0.5 * sigma * sigma * P).matrixL();
  const double n1 = rng.normal(), n2 = rng.normal();
  f.x = start * Eigen::Vector2d(n1, n2);
  return f;
}

DrydenGust::DrydenGust(const DrydenScales& scales, double airspeed_mps, double step_s,
                       std::uint64_t seed, const std::string& stream_name)
    : rng_(seed, stream_name) {
  assert(airspeed_mps > 0.0 && step_s > 0.0);
  const Eigen::Vector3d tau = scales.length_m / airspeed_mps;
  u_.a = std::exp(-step_s / tau(0));
  u_.noise = scales.sigma_mps(0) * std::sqrt(1.0 - u_.a * u_.a);
  u_.x = scales.sigma_mps(0) * rng_.normal();
  v_ = make_second_order(scales.sigma_mps(1), tau(1), step_s, rng_);
  w_ = make_second_order(scales.sigma_mps(2), tau(2), step_s, rng_);
  gust_ = {u_.x, v_.output(), w_.output()};
}

const Eigen::Vector3d& DrydenGust::step() {
  u_.x = u_.a * u_.x + u_.noise * rng_.normal();
  for (SecondOrder* f : {&v_, &w_}) {
    const double n1 = rng_.normal(), n2 = rng_.normal();
    f->x = f->phi * f->x + f->noise * Eigen::Vector2d(n1, n2);
  }
  gust_ = {u_.x, v_.output(), w_.output()};
  return gust_;
}

}  // namespace vtr
