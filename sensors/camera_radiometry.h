// Camera radiometry and noise, as pure functions (no GL, no world): the EO camera equation
// (radiance -> electrons), the photon-transfer noise chain (shot noise, read noise, PRNU, DSNU,
// full well, quantisation) to digital numbers, sRGB encoding to 8 bits, and the LWIR chain
// (Planck band radiance of the scene -> 16-bit counts with NETD-style noise). Ideal values in,
// noisy values out, each noise stage drawing from the sensor's own RandomStream (DESIGN.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/random_stream.h"
#include "sensors/planck_band.h"

namespace vtr {

/// The EO camera's optics and exposure (what turns scene radiance into collected electrons).
struct EoOptics {
  double exposure_s = 0.01;         ///< integration time t_exp, s
  double f_number = 2.8;            ///< N = focal length / aperture diameter
  double pixel_pitch_m = 3.75e-6;   ///< pixel side; A_pixel = pitch^2, m
  double quantum_efficiency = 0.6;  ///< QE, electrons per photon
  double wavelength_m = 550e-9;     ///< effective wavelength of the band (photon energy), m
  double transmission = 0.9;        ///< lens transmission tau, 0..1
};

/// Electrons per unit band radiance (electrons per W m^-2 sr^-1) from the camera equation for an
/// on-axis pixel of a distant scene: focal-plane irradiance E = pi L tau / (4 N^2) (W m^-2),
/// power on the pixel E A_pixel, photons per second E A_pixel lambda / (h c), so
///   electrons = QE * (pi L tau / (4 N^2)) * A_pixel * t_exp * lambda / (h c).
/// No cos^4 fall-off or vignetting. Multiply by L (W m^-2 sr^-1 in the camera's band).
double electrons_per_radiance(const EoOptics& optics);

/// Photon-transfer (EMVA 1288) parameters of the EO sensor; keys of the camera's `noise` block.
struct PhotonTransferParams {
  double read_sigma_e = 5.0;     ///< temporal read noise, electrons rms
  double full_well_e = 20000.0;  ///< full-well capacity: electrons at the top DN, e-
  bool shot_noise = true;        ///< Poisson photon shot noise on the signal
  double prnu = 0.005;           ///< photo-response non-uniformity: gain spread (1 sigma), fraction
  double dsnu_e = 2.0;           ///< dark-signal non-uniformity: offset spread (1 sigma), e-
  int bit_depth = 8;             ///< ADC bits, 1..16
  bool enabled = true;           ///< false: noise-free mean -> DN (no maps, no noise)
};

/// System gain K = full_well_e / (2^bit_depth - 1), electrons per DN (full well = top DN).
double system_gain_e_per_dn(const PhotonTransferParams& params);

/// Threshold (mean electrons) above which shot noise uses the normal approximation
/// N(mu, sqrt(mu)); below it the Poisson variate is drawn exactly by inversion.
inline constexpr double kPoissonNormalThreshold_e = 20.0;

/// Fixed-pattern noise of one sensor, drawn once (not per frame). One entry per pixel; the
/// channels of a pixel share it.
struct PhotonTransferMaps {
  std::vector<float> prnu_gain;  ///< per-pixel gain 1 + prnu * N(0, 1) (>= 0)
  std::vector<float> dsnu_e;     ///< per-pixel dark offset dsnu_e * N(0, 1), electrons
};

/// Draws the fixed-pattern maps for `pixels` pixels from `stream` (the sensor's defect stream):
/// pixels gain draws, then pixels offset draws. Empty maps when params.enabled is false.
PhotonTransferMaps draw_photon_transfer_maps(std::size_t pixels, const PhotonTransferParams& params,
                                             RandomStream& stream);

/// Shot-noise variate for mean `mean_e` electrons (>= 0): exact Poisson by inversion of the
/// CDF with one uniform below kPoissonNormalThreshold_e, else mean + sqrt(mean) N(0, 1) (one
/// normal). Deterministic given the stream state.
double shot_noise_electrons(double mean_e, RandomStream& stream);

/// Photon-transfer stage: `mean_electrons` holds the ideal mean signal per sample (pixels x
/// channels, interleaved), pixel = sample / channels. Per sample
///   e = shot(max(0, mean * prnu_gain[pixel])) + dsnu_e[pixel] + N(0, read_sigma_e),
/// clipped to [0, full_well_e], then DN = round(e / K) clipped to [0, 2^bit_depth - 1].
/// shot() is the identity when shot_noise is false; the dark offset carries no temporal noise
/// of its own (fold dark-current shot noise into read_sigma_e). Where shot noise is normal
/// (signal >= kPoissonNormalThreshold_e) shot and read noise are one draw of their summed
/// variance, N(0, sqrt(signal + read_sigma_e^2)). Empty maps mean gain 1, offset 0;
/// otherwise they have one entry per pixel. Disabled: DN = round(mean / K), clipped, no draws.
/// Throws std::invalid_argument on a bad bit depth, channel count or map size.
void photon_transfer_stage(const std::vector<float>& mean_electrons, int channels,
                           const PhotonTransferParams& params, const PhotonTransferMaps& maps,
                           RandomStream& stream, std::vector<std::uint16_t>& dn);

/// IEC 61966-2-1 sRGB transfer curve of a linear value clipped to [0, 1]: 12.92 v for
/// v <= 0.0031308, else 1.055 v^(1/2.4) - 0.055. Result in [0, 1].
double srgb_encode(double linear);

/// srgb_encode scaled to 8 bits: round(255 * srgb_encode(linear)).
std::uint8_t srgb_encode_8bit(double linear);

/// 8-bit sRGB of each DN with linear = DN / (2^bit_depth - 1), through a 2^bit_depth-entry
/// table. `out` is resized to dn.size(). Throws std::invalid_argument on a bad bit depth.
void dn_to_srgb8(const std::vector<std::uint16_t>& dn, int bit_depth,
                 std::vector<std::uint8_t>& out);

/// LWIR counts: a linear gain and offset on in-band radiance, with NETD-style noise.
struct IrCountsParams {
  double gain_counts_per_radiance = 1000.0;  ///< counts per W m^-2 sr^-1
  double offset_counts = 0.0;                ///< counts at zero radiance
  double netd_k = 0.05;                      ///< noise-equivalent temperature difference, K
  double reference_temperature_k = 300.0;    ///< temperature at which the NETD is specified, K
  double band_lo_m = kLwirBandLo_m;          ///< band lower edge, m
  double band_hi_m = kLwirBandHi_m;          ///< band upper edge, m
  bool enabled = true;                       ///< false: no noise
};

/// Radiance noise sigma equivalent to the NETD: netd_k * dL/dT(reference_temperature_k) over the
/// band, W m^-2 sr^-1.
double ir_noise_sigma_radiance(const IrCountsParams& params);

/// Counts stage: counts = clamp(round(gain * (L + n) + offset), 0, 65535) per sample, with
/// n ~ N(0, ir_noise_sigma_radiance) (one normal per sample) when enabled, else n = 0.
/// `radiance` in W m^-2 sr^-1; `counts` is resized to radiance.size().
void ir_counts_stage(const std::vector<float>& radiance, const IrCountsParams& params,
                     RandomStream& stream, std::vector<std::uint16_t>& counts);

/// In-band radiance reaching the camera from an opaque grey surface, W m^-2 sr^-1:
///   L = tau (eps L(T) + (1 - eps) L(T_sky)) + (1 - tau) L(T_air),
/// the surface's emission plus the sky it reflects (diffuse, 1 - eps), attenuated along the path
/// of transmittance tau = exp(-alpha r), plus the path's own emission at the air temperature.
/// L(T) = planck_band_radiance(T, lo, hi). eps and tau in [0, 1], temperatures in K.
double ir_scene_radiance(double temperature_k, double emissivity, double sky_temperature_k,
                         double transmittance, double air_temperature_k,
                         double lambda_lo_m = kLwirBandLo_m, double lambda_hi_m = kLwirBandHi_m);

}  // namespace vtr
