// Test-only reference for black-body band radiance, independent of sensors/planck_band: the
// series of Widger & Woodall (1976), "Integration of the Planck blackbody radiation function",
// Bull. Am. Meteorol. Soc. 57(10), 1217-1219. With x = c2 / (lambda T),
//   int_x^inf t^3 / (e^t - 1) dt = sum_n e^(-n x) (x^3 / n + 3 x^2 / n^2 + 6 x / n^3 + 6 / n^4),
// and the radiance emitted below wavelength lambda is (2 k^4 T^4 / (h^3 c^2)) times that.
#pragma once

#include <cmath>

namespace vtr::test {

inline constexpr double kRefH = 6.62607015e-34;      // J s (CODATA 2018, exact)
inline constexpr double kRefK = 1.380649e-23;        // J/K (exact)
inline constexpr double kRefC = 299792458.0;         // m/s (exact)
inline constexpr double kRefSigma = 5.670374419e-8;  // Stefan-Boltzmann, W m^-2 K^-4 (CODATA)

// int_x^inf t^3 / (e^t - 1) dt by the Widger-Woodall series (x > 0; converges as e^(-n x)).
inline double widger_woodall_tail(double x) {
  double sum = 0.0;
  for (int n = 1; n < 100000; ++n) {
    const double dn = n;
    const double term = std::exp(-dn * x) * (x * x * x / dn + 3.0 * x * x / (dn * dn) +
                                             6.0 * x / (dn * dn * dn) + 6.0 / (dn * dn * dn * dn));
    sum += term;
    if (term < 1e-18 * sum) break;
  }
  return sum;
}

// x^4 / (e^x - 1): minus the derivative of the tail times x (used for dL/dT).
inline double widger_woodall_edge(double x) {
  return x * x * x * x / std::expm1(x);
}

// Black-body radiance between lo and hi (metres) at T (kelvin), W m^-2 sr^-1.
inline double reference_band_radiance(double temperature_k, double lo_m, double hi_m) {
  const double c2 = kRefH * kRefC / kRefK;
  const double a = c2 / (hi_m * temperature_k);  // small x: the long-wave edge
  const double b = c2 / (lo_m * temperature_k);
  const double scale =
      2.0 * std::pow(kRefK * temperature_k, 4) / (std::pow(kRefH, 3) * kRefC * kRefC);
  return scale * (widger_woodall_tail(a) - widger_woodall_tail(b));
}

// Closed-form d/dT of reference_band_radiance: with L = A T^4 [G(a) - G(b)], x = c2 / (lambda T),
// dL/dT = A T^3 [4 (G(a) - G(b)) + a^4 / (e^a - 1) - b^4 / (e^b - 1)], W m^-2 sr^-1 K^-1.
inline double reference_band_radiance_dt(double temperature_k, double lo_m, double hi_m) {
  const double c2 = kRefH * kRefC / kRefK;
  const double a = c2 / (hi_m * temperature_k);
  const double b = c2 / (lo_m * temperature_k);
  const double scale =
      2.0 * std::pow(kRefK, 4) * std::pow(temperature_k, 3) / (std::pow(kRefH, 3) * kRefC * kRefC);
  return scale * (4.0 * (widger_woodall_tail(a) - widger_woodall_tail(b)) + widger_woodall_edge(a) -
                  widger_woodall_edge(b));
}

}  // namespace vtr::test
