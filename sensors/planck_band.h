// Planck's law for thermal (LWIR) cameras: spectral radiance of a black body, its integral over a
// wavelength band and the band integral's temperature derivative (for NETD). SI units throughout:
// wavelengths in metres, temperatures in kelvin, radiance in W m^-2 sr^-1.
#pragma once

namespace vtr {

inline constexpr double kPlanck_Js = 6.62607015e-34;          ///< Planck constant h, J s (exact)
inline constexpr double kBoltzmann_JpK = 1.380649e-23;        ///< Boltzmann constant k, J/K (exact)
inline constexpr double kLightSpeedPlanck_mps = 299792458.0;  ///< speed of light c, m/s (exact)
inline constexpr double kLwirBandLo_m = 8e-6;                 ///< LWIR band lower edge, m
inline constexpr double kLwirBandHi_m = 14e-6;                ///< LWIR band upper edge, m

/// Black-body spectral radiance L_lambda = 2 h c^2 / lambda^5 / (exp(h c / (lambda k T)) - 1),
/// W m^-2 sr^-1 per metre of wavelength. 0 for T <= 0 or lambda <= 0.
double planck_spectral_radiance(double wavelength_m, double temperature_k);

/// d L_lambda / dT = L_lambda x e^x / ((e^x - 1) T) with x = h c / (lambda k T),
/// W m^-2 sr^-1 m^-1 K^-1. 0 for T <= 0 or lambda <= 0.
double planck_spectral_radiance_dt(double wavelength_m, double temperature_k);

/// Band radiance: L_lambda integrated over [lambda_lo_m, lambda_hi_m] (0 < lo < hi), W m^-2 sr^-1.
/// Gauss-Legendre quadrature (20 nodes) on panels of at most 0.1 in ln(lambda); relative error
/// below 1e-12 for any band and temperature. Cost ~ 20 exp() per panel (8-14 um: 6 panels).
double planck_band_radiance(double temperature_k, double lambda_lo_m = kLwirBandLo_m,
                            double lambda_hi_m = kLwirBandHi_m);

/// dL/dT of planck_band_radiance: the analytic d L_lambda / dT integrated over the band by the
/// same quadrature (no finite differences), W m^-2 sr^-1 K^-1.
double planck_band_radiance_dt(double temperature_k, double lambda_lo_m = kLwirBandLo_m,
                               double lambda_hi_m = kLwirBandHi_m);

}  // namespace vtr
