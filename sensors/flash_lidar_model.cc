#include "sensors/flash_lidar_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "interfaces/lens_distortion.h"
#include "interfaces/pinhole.h"
#include "interfaces/units.h"

namespace vtr {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// K E g ND: the counts at 1 m from a perfect Lambertian target at normal incidence.
double transmitted_counts_m2(const LidarLaserParams& laser) {
  return laser.radiometric_constant_counts_m2 * laser.pulse_energy * laser.gain *
         laser.nd_transmission;
}

// lidar_return_amplitude with the transmitted counts already formed (once per frame).
double amplitude_at(double transmitted, const LidarLaserParams& laser,
                    const LidarMaterial& material, double cos_incidence, double range_m,
                    double extinction_per_m) {
  const double path = extinction_per_m > 0.0 ? std::exp(-2.0 * extinction_per_m * range_m) : 1.0;
  return transmitted * material.reflectivity *
         lidar_angular_factor(laser, material, cos_incidence) * path / (range_m * range_m);
}

// Round to nearest (ties to even) by the 2^52 + 2^51 shift: exact for |x| < 2^51, and a few
// additions instead of a libm call (x86-64's baseline has no roundsd).
double round_to_nearest(double x) {
  constexpr double kShift = 0x1.8p52;
  return (x + kShift) - kShift;  // not folded: vtr never builds with -ffast-math
}

}  // namespace

FlashLidarGeometry make_flash_lidar_geometry(const FlashLidarParams& p) {
  FlashLidarGeometry g;
  PinholeCamera& k = g.sensor;
  k.width = p.width;
  k.height = p.height;
  k.fx = focal_length_px(p.width, p.fov_horizontal_deg * kPi / 180.0);
  k.fy = focal_length_px(p.height, p.fov_vertical_deg * kPi / 180.0);
  k.cx = p.width / 2.0;
  k.cy = p.height / 2.0;
  k.near_m = std::min(0.05, 0.5 * p.min_range_m);
  k.far_m = p.max_range_m;
  const std::size_t n = static_cast<std::size_t>(p.width) * static_cast<std::size_t>(p.height);
  g.render_pixel.resize(n);
  const RadialDistortion distortion{p.k1, p.k2};
  if (distortion.is_zero()) {
    g.render = k;
    for (std::size_t i = 0; i < n; ++i) g.render_pixel[i] = static_cast<std::int32_t>(i);
    return g;
  }
  std::vector<Eigen::Vector2d> rays(n);
  double max_x = 0.0, max_y = 0.0;
  for (int r = 0; r < p.height; ++r) {
    for (int c = 0; c < p.width; ++c) {
      const Eigen::Vector2d d((c + 0.5 - k.cx) / k.fx, (r + 0.5 - k.cy) / k.fy);
      const Eigen::Vector2d u = undistort(d, distortion);
      rays[static_cast<std::size_t>(r) * p.width + c] = u;
      max_x = std::max(max_x, std::abs(u.x()));
      max_y = std::max(max_y, std::abs(u.y()));
    }
  }
  constexpr double kOversample = 2.0;
  PinholeCamera& rc = g.render;
  rc = k;
  rc.fx = kOversample * k.fx;
  rc.fy = kOversample * k.fy;
  rc.width = 2 * static_cast<int>(std::ceil(max_x * rc.fx)) + 2;
  rc.height = 2 * static_cast<int>(std::ceil(max_y * rc.fy)) + 2;
  rc.cx = rc.width / 2.0;
  rc.cy = rc.height / 2.0;
  for (std::size_t i = 0; i < n; ++i) {
    const int col = static_cast<int>(std::floor(rays[i].x() * rc.fx + rc.cx));
    const int row = static_cast<int>(std::floor(rays[i].y() * rc.fy + rc.cy));
    const bool inside = col >= 0 && col < rc.width && row >= 0 && row < rc.height;
    g.render_pixel[i] = inside ? row * rc.width + col : -1;
  }
  return g;
}

double lidar_angular_factor(const LidarLaserParams& laser, const LidarMaterial& material,
                            double cos_incidence) {
  const double c = std::clamp(cos_incidence, 0.0, 1.0);
  if (!material.retroreflective) return c;  // Lambertian
  // Retro-reflector: a strong lobe back towards the co-located source that tolerates wide
  // incidence angles, falling to 1/e at retro_acceptance_deg.
  const double theta = std::acos(c);
  const double acceptance = laser.retro_acceptance_deg * kPi / 180.0;
  return laser.retro_gain * std::exp(-(theta * theta) / (acceptance * acceptance));
}

double lidar_return_amplitude(const LidarLaserParams& laser, const LidarMaterial& material,
                              double cos_incidence, double range_m, double extinction_per_m) {
  return amplitude_at(transmitted_counts_m2(laser), laser, material, cos_incidence, range_m,
                      extinction_per_m);
}

double lidar_range_walk_m(double rise_time_s, double threshold_counts, double amplitude_counts) {
  return 0.5 * kSpeedOfLight_mps * rise_time_s * (threshold_counts / amplitude_counts);
}

LidarDefectMaps draw_lidar_defects(std::size_t pixels, const LidarNoiseParams& noise,
                                   RandomStream& stream) {
  LidarDefectMaps maps;
  maps.dead.resize(pixels);
  maps.hot.resize(pixels);
  maps.gain.resize(pixels);
  for (std::size_t i = 0; i < pixels; ++i) {
    maps.dead[i] = stream.uniform() < noise.dead_pixel_fraction;
    maps.hot[i] = !maps.dead[i] && stream.uniform() < noise.hot_pixel_fraction;
    maps.gain[i] =
        static_cast<float>(std::max(0.0, 1.0 + noise.gain_nonuniformity * stream.normal()));
  }
  return maps;
}

void init_lidar_frame(const FlashLidarParams& p, const FlashLidarGeometry& g, FlashLidarFrame& f,
                      FlashLidarTruth& truth) {
  f.width = p.width;
  f.height = p.height;
  f.fov_horizontal_rad = p.fov_horizontal_deg * kPi / 180.0;
  f.fov_vertical_rad = p.fov_vertical_deg * kPi / 180.0;
  f.K = {g.sensor.fx, 0, g.sensor.cx, 0, g.sensor.fy, g.sensor.cy, 0, 0, 1};
  f.distortion = {p.k1, p.k2};
  const std::size_t n = f.size();
  f.range_m.assign(n, kNaN);
  f.intensity_counts.assign(n, 0);
  f.flags.assign(n, kLidarNoReturn);
  truth.width = p.width;
  truth.height = p.height;
  truth.ideal_range_m.assign(n, kNaN);
  truth.object_id.assign(n, 0);
}

void lidar_ideal_stage(const IdealRangeImage& rendered, const FlashLidarGeometry& g,
                       const FlashLidarParams& p, const std::vector<LidarMaterial>& materials,
                       double extinction_per_m, std::vector<float>& amplitude, FlashLidarTruth& f) {
  const std::size_t n = f.size();
  amplitude.resize(n);
  const double transmitted = transmitted_counts_m2(p.laser);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t j = g.render_pixel[i];
    const bool hit = j >= 0 && rendered.object_id[static_cast<std::size_t>(j)] != 0;
    const double range = hit ? rendered.range_m[static_cast<std::size_t>(j)] : 0.0;
    if (!hit || range < p.min_range_m || range > p.max_range_m) {
      f.ideal_range_m[i] = kNaN;
      f.object_id[i] = 0;
      amplitude[i] = 0.f;
      continue;
    }
    const auto jj = static_cast<std::size_t>(j);
    f.ideal_range_m[i] = static_cast<float>(range);
    f.object_id[i] = rendered.object_id[jj];
    const LidarMaterial& material = materials[rendered.material_index[jj]];
    amplitude[i] = static_cast<float>(amplitude_at(
        transmitted, p.laser, material, rendered.cos_incidence[jj], range, extinction_per_m));
  }
}

std::string lidar_lut_bias_stream_name(std::string_view sensor_name, std::uint64_t sequence) {
  std::string name = "sensor/";
  name += sensor_name;
  name += "/lut_bias/";
  name += std::to_string(sequence);
  return name;
}

double lidar_lut_bias_m(const LidarNoiseParams& noise, std::uint64_t root_seed,
                        std::string_view sensor_name, std::uint64_t sequence) {
  const LidarLutBiasParams& b = noise.lut_bias;
  if (!noise.enabled || !b.enabled) return 0.0;
  RandomStream stream(root_seed, lidar_lut_bias_stream_name(sensor_name, sequence));
  return b.mean_m + b.sigma_m * stream.normal();  // exactly one normal per frame
}

double lidar_detection_stage(const std::vector<float>& amplitude, const FlashLidarParams& p,
                             const LidarDefectMaps& defects, RandomStream& rng,
                             const FlashLidarTruth& truth, FlashLidarFrame& f, double lut_bias_m) {
  const LidarNoiseParams& z = p.noise;
  // The ideal frame is noise free: no bias either.
  const double bias = z.enabled ? lut_bias_m : 0.0;
  const double threshold = p.laser.detection_threshold_counts;
  const double saturation = p.laser.saturation_level_counts;
  const std::size_t n = f.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (z.enabled && defects.dead[i]) {
      f.range_m[i] = kNaN;
      f.intensity_counts[i] = 0;
      f.flags[i] = kLidarDead;
      continue;
    }
    if (z.enabled && defects.hot[i]) {  // a hot pixel fires every frame at a random range
      f.range_m[i] = static_cast<float>(rng.uniform(p.min_range_m, p.max_range_m));
      f.intensity_counts[i] = static_cast<std::uint16_t>(rng.uniform(threshold, saturation));
      f.flags[i] = kLidarValid;
      continue;
    }
    const double a = z.enabled ? amplitude[i] * defects.gain[i] : amplitude[i];
    const bool dropped = a >= threshold && z.enabled && z.dropout_probability > 0.0 &&
                         rng.uniform() < z.dropout_probability;
    if (a < threshold || a <= 0.0 || dropped) {
      f.range_m[i] = kNaN;
      f.intensity_counts[i] = 0;
      f.flags[i] = kLidarNoReturn;
      continue;
    }
    const bool saturated = a >= saturation;
    const double ideal = truth.ideal_range_m[i];
    double range = ideal;
    if (z.enabled) {
      // Saturated returns use the interpolated, walk-free time of flight (seed 000 Sec. 2.3).
      if (z.range_walk_enabled && !saturated)
        range += lidar_range_walk_m(z.rise_time_s, threshold, a);
      const double sigma = z.range_sigma_m + z.range_sigma_per_m * ideal;
      if (sigma > 0.0) range += sigma * rng.normal();
      // The frame's LUT bias (seed 002 Sec. 4.5): the same offset on every return, after the
      // other noise terms and before quantisation. Skipped at 0 so that disabled is bit-exact.
      if (bias != 0.0) range += bias;
      if (z.quantization_m > 0.0)
        range = round_to_nearest(range / z.quantization_m) * z.quantization_m;
    }
    f.range_m[i] = static_cast<float>(range);
    // a > 0 here, so adding one half and truncating rounds to nearest.
    f.intensity_counts[i] = static_cast<std::uint16_t>(std::min(a, saturation) + 0.5);
    f.flags[i] = saturated ? (kLidarValid | kLidarSaturated) : kLidarValid;
  }
  return bias;
}

}  // namespace vtr
