#include "sensors/planck_band.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "interfaces/units.h"

namespace vtr {
namespace {

constexpr int kNodes = 20;              // Gauss-Legendre nodes per panel
constexpr double kMaxPanelWidth = 0.1;  // panel width in ln(lambda)

// c1 = 2 h c^2 (W m^2 sr^-1) and c2 = h c / k (m K), the radiation constants.
constexpr double kC1 = 2.0 * kPlanck_Js * kLightSpeedPlanck_mps * kLightSpeedPlanck_mps;
constexpr double kC2 = kPlanck_Js * kLightSpeedPlanck_mps / kBoltzmann_JpK;

struct GaussLegendre {
  std::array<double, kNodes> x{};  // nodes on [-1, 1]
  std::array<double, kNodes> w{};  // weights
};

// Nodes and weights by Newton's iteration on P_n (Golub-Welsch free, as in Numerical Recipes'
// gauleg): converged to machine precision.
GaussLegendre make_gauss_legendre() {
  GaussLegendre g;
  const int n = kNodes;
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int iter = 0; iter < 100; ++iter) {
      double p0 = 1.0, p1 = 0.0;
      for (int j = 1; j <= n; ++j) {
        const double p2 = p1;
        p1 = p0;
        p0 = ((2.0 * j - 1.0) * z * p1 - (j - 1.0) * p2) / j;
      }
      dp = n * (z * p0 - p1) / (z * z - 1.0);
      const double dz = p0 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    g.x[i] = -z;
    g.x[n - 1 - i] = z;
    g.w[i] = g.w[n - 1 - i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
  return g;
}

const GaussLegendre& gauss_legendre() {
  static const GaussLegendre g = make_gauss_legendre();
  return g;
}

// Integral of f(lambda) d lambda over [lo, hi], substituting lambda = e^u (d lambda = lambda du)
// so that panels are uniform in ln(lambda).
template <typename F>
double integrate_band(F f, double lo, double hi) {
  if (!(lo > 0.0) || !(hi > lo)) return 0.0;
  const double u0 = std::log(lo), u1 = std::log(hi);
  const int panels = std::max(1, static_cast<int>(std::ceil((u1 - u0) / kMaxPanelWidth)));
  const double h = (u1 - u0) / panels;
  const GaussLegendre& g = gauss_legendre();
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double mid = u0 + (p + 0.5) * h;
    double panel = 0.0;
    for (int i = 0; i < kNodes; ++i) {
      const double lambda = std::exp(mid + 0.5 * h * g.x[i]);
      panel += g.w[i] * f(lambda) * lambda;
    }
    sum += 0.5 * h * panel;
  }
  return sum;
}

}  // namespace

double planck_spectral_radiance(double wavelength_m, double temperature_k) {
  if (!(wavelength_m > 0.0) || !(temperature_k > 0.0)) return 0.0;
  const double x = kC2 / (wavelength_m * temperature_k);
  if (x > 700.0) return 0.0;  // exp(x) would overflow; the radiance is below 1e-300
  const double l5 = std::pow(wavelength_m, 5);
  return kC1 / l5 / std::expm1(x);
}

double planck_spectral_radiance_dt(double wavelength_m, double temperature_k) {
  if (!(wavelength_m > 0.0) || !(temperature_k > 0.0)) return 0.0;
  const double x = kC2 / (wavelength_m * temperature_k);
  if (x > 700.0) return 0.0;
  const double em1 = std::expm1(x);
  const double l5 = std::pow(wavelength_m, 5);
  // dL/dT = L x e^x / ((e^x - 1) T), written with e^x / (e^x - 1) = 1 + 1 / (e^x - 1).
  return kC1 / l5 / em1 * x * (1.0 + 1.0 / em1) / temperature_k;
}

double planck_band_radiance(double temperature_k, double lambda_lo_m, double lambda_hi_m) {
  if (!(temperature_k > 0.0)) return 0.0;
  return integrate_band([&](double l) { return planck_spectral_radiance(l, temperature_k); },
                        lambda_lo_m, lambda_hi_m);
}

double planck_band_radiance_dt(double temperature_k, double lambda_lo_m, double lambda_hi_m) {
  if (!(temperature_k > 0.0)) return 0.0;
  return integrate_band([&](double l) { return planck_spectral_radiance_dt(l, temperature_k); },
                        lambda_lo_m, lambda_hi_m);
}

}  // namespace vtr
