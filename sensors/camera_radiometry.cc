#include "sensors/camera_radiometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "interfaces/units.h"

namespace vtr {
namespace {

void check_bit_depth(int bit_depth) {
  if (bit_depth < 1 || bit_depth > 16) {
    throw std::invalid_argument("camera bit_depth must be in [1, 16], got " +
                                std::to_string(bit_depth));
  }
}

double max_dn(int bit_depth) {
  return std::ldexp(1.0, bit_depth) - 1.0;
}

}  // namespace

double electrons_per_radiance(const EoOptics& o) {
  const double irradiance_per_radiance =
      kPi * o.transmission / (4.0 * o.f_number * o.f_number);  // (W m^-2) per (W m^-2 sr^-1)
  const double area = o.pixel_pitch_m * o.pixel_pitch_m;
  const double photon_energy = kPlanck_Js * kLightSpeedPlanck_mps / o.wavelength_m;  // J
  return o.quantum_efficiency * irradiance_per_radiance * area * o.exposure_s / photon_energy;
}

double system_gain_e_per_dn(const PhotonTransferParams& params) {
  check_bit_depth(params.bit_depth);
  return params.full_well_e / max_dn(params.bit_depth);
}

PhotonTransferMaps draw_photon_transfer_maps(std::size_t pixels, const PhotonTransferParams& params,
                                             RandomStream& stream) {
  PhotonTransferMaps maps;
  if (!params.enabled) return maps;
  maps.prnu_gain.resize(pixels);
  maps.dsnu_e.resize(pixels);
  for (float& g : maps.prnu_gain) {
    g = static_cast<float>(std::max(0.0, 1.0 + params.prnu * stream.normal()));
  }
  for (float& d : maps.dsnu_e) d = static_cast<float>(params.dsnu_e * stream.normal());
  return maps;
}

double shot_noise_electrons(double mean_e, RandomStream& stream) {
  if (!(mean_e > 0.0)) return 0.0;
  if (mean_e >= kPoissonNormalThreshold_e) return mean_e + std::sqrt(mean_e) * stream.normal();
  // Inversion: the smallest k with CDF(k) > u. Mean below 20, so ~mean + 1 steps; the cap only
  // guards against round-off leaving the summed CDF a hair below u near 1.
  const double u = stream.uniform();
  double p = std::exp(-mean_e);
  double cdf = p;
  int k = 0;
  while (u >= cdf && k < 200) {
    ++k;
    p *= mean_e / k;
    cdf += p;
  }
  return k;
}

void photon_transfer_stage(const std::vector<float>& mean_electrons, int channels,
                           const PhotonTransferParams& params, const PhotonTransferMaps& maps,
                           RandomStream& stream, std::vector<std::uint16_t>& dn) {
  if (channels < 1) throw std::invalid_argument("photon_transfer_stage: channels must be >= 1");
  if (mean_electrons.size() % static_cast<std::size_t>(channels) != 0) {
    throw std::invalid_argument("photon_transfer_stage: sample count not a multiple of channels");
  }
  const double k = system_gain_e_per_dn(params);  // checks the bit depth
  const double inv_k = 1.0 / k;
  const double top = max_dn(params.bit_depth);
  const std::size_t n = mean_electrons.size();
  const std::size_t pixels = n / static_cast<std::size_t>(channels);
  dn.resize(n);
  const auto to_dn = [&](double e) {
    const double d = std::floor(e * inv_k + 0.5);
    return static_cast<std::uint16_t>(std::clamp(d, 0.0, top));
  };
  if (!params.enabled) {
    for (std::size_t i = 0; i < n; ++i) {
      dn[i] = to_dn(std::clamp(static_cast<double>(mean_electrons[i]), 0.0, params.full_well_e));
    }
    return;
  }
  const bool has_gain = !maps.prnu_gain.empty();
  const bool has_offset = !maps.dsnu_e.empty();
  if ((has_gain && maps.prnu_gain.size() != pixels) ||
      (has_offset && maps.dsnu_e.size() != pixels)) {
    throw std::invalid_argument("photon_transfer_stage: fixed-pattern maps hold " +
                                std::to_string(maps.prnu_gain.size()) + " pixels, frame has " +
                                std::to_string(pixels));
  }
  const double read_sigma = params.read_sigma_e;
  std::size_t i = 0;
  for (std::size_t p = 0; p < pixels; ++p) {
    const double gain = has_gain ? maps.prnu_gain[p] : 1.0;
    const double offset = has_offset ? maps.dsnu_e[p] : 0.0;
    for (int c = 0; c < channels; ++c, ++i) {
      const double signal = std::max(0.0, mean_electrons[i] * gain);
      double e;
      if (params.shot_noise && signal >= kPoissonNormalThreshold_e) {
        // Shot noise is normal here and read noise is normal and independent of it: their sum
        // is one normal of the summed variance (the same distribution, half the draws).
        e = signal + offset + std::sqrt(signal + read_sigma * read_sigma) * stream.normal();
      } else {
        e = (params.shot_noise ? shot_noise_electrons(signal, stream) : signal) + offset;
        if (read_sigma > 0.0) e += read_sigma * stream.normal();
      }
      dn[i] = to_dn(std::clamp(e, 0.0, params.full_well_e));
    }
  }
}

double srgb_encode(double linear) {
  if (std::isnan(linear)) return 0.0;
  const double v = std::clamp(linear, 0.0, 1.0);
  if (v <= 0.0031308) return 12.92 * v;
  return 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

std::uint8_t srgb_encode_8bit(double linear) {
  return static_cast<std::uint8_t>(std::lround(255.0 * srgb_encode(linear)));
}

void dn_to_srgb8(const std::vector<std::uint16_t>& dn, int bit_depth,
                 std::vector<std::uint8_t>& out) {
  check_bit_depth(bit_depth);
  const std::size_t entries = std::size_t{1} << bit_depth;
  const double top = max_dn(bit_depth);
  std::vector<std::uint8_t> table(entries);
  for (std::size_t d = 0; d < entries; ++d) table[d] = srgb_encode_8bit(d / top);
  out.resize(dn.size());
  const std::size_t last = entries - 1;
  for (std::size_t i = 0; i < dn.size(); ++i) out[i] = table[std::min<std::size_t>(dn[i], last)];
}

double ir_noise_sigma_radiance(const IrCountsParams& params) {
  return params.netd_k * planck_band_radiance_dt(params.reference_temperature_k, params.band_lo_m,
                                                 params.band_hi_m);
}

void ir_counts_stage(const std::vector<float>& radiance, const IrCountsParams& params,
                     RandomStream& stream, std::vector<std::uint16_t>& counts) {
  const double sigma = params.enabled ? ir_noise_sigma_radiance(params) : 0.0;
  const double gain = params.gain_counts_per_radiance;
  counts.resize(radiance.size());
  for (std::size_t i = 0; i < radiance.size(); ++i) {
    double l = radiance[i];
    if (sigma > 0.0) l += sigma * stream.normal();
    const double c = std::floor(gain * l + params.offset_counts + 0.5);
    counts[i] = static_cast<std::uint16_t>(std::clamp(std::isnan(c) ? 0.0 : c, 0.0, 65535.0));
  }
}

double ir_scene_radiance(double temperature_k, double emissivity, double sky_temperature_k,
                         double transmittance, double air_temperature_k, double lambda_lo_m,
                         double lambda_hi_m) {
  const double eps = std::clamp(emissivity, 0.0, 1.0);
  const double tau = std::clamp(transmittance, 0.0, 1.0);
  const double surface =
      eps * planck_band_radiance(temperature_k, lambda_lo_m, lambda_hi_m) +
      (1.0 - eps) * planck_band_radiance(sky_temperature_k, lambda_lo_m, lambda_hi_m);
  const double path =
      tau < 1.0 ? (1.0 - tau) * planck_band_radiance(air_temperature_k, lambda_lo_m, lambda_hi_m)
                : 0.0;
  return tau * surface + path;
}

}  // namespace vtr
