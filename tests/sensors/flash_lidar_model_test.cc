// Flash-LiDAR measurement model against its closed forms (no renderer needed).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

#include "sensors/flash_lidar_model.h"

namespace vtr {
namespace flash_lidar_model_test {

const LidarMaterial kDiffuse{0.5, false};
const LidarMaterial kTape{0.9, true};
const LidarMaterial kCarpet{0.08, false};

// A synthetic render: every pixel sees material 0 at `range` with normal incidence.
IdealRangeImage flat_render(int w, int h, float range, float cos_incidence = 1.f) {
  IdealRangeImage img;
  img.resize(w, h);
  std::fill(img.range_m.begin(), img.range_m.end(), range);
  std::fill(img.cos_incidence.begin(), img.cos_incidence.end(), cos_incidence);
  std::fill(img.material_index.begin(), img.material_index.end(), 0);
  std::fill(img.object_id.begin(), img.object_id.end(), 1u);
  return img;
}

struct Pipeline {
  FlashLidarParams params;
  FlashLidarGeometry geometry;
  FlashLidarFrame frame;
  FlashLidarTruth truth;
  LidarDefectMaps defects;
  std::vector<float> amplitude;

  explicit Pipeline(const FlashLidarParams& p, std::uint64_t seed = 1) : params(p) {
    geometry = make_flash_lidar_geometry(params);
    init_lidar_frame(params, geometry, frame, truth);
    RandomStream defect_stream(seed, "defects");
    defects = draw_lidar_defects(frame.size(), params.noise, defect_stream);
  }
  void run(const IdealRangeImage& img, const std::vector<LidarMaterial>& materials,
           RandomStream& rng, double extinction_per_m = 0.0) {
    lidar_ideal_stage(img, geometry, params, materials, extinction_per_m, amplitude, truth);
    lidar_detection_stage(amplitude, params, defects, rng, truth, frame);
  }
  // As FlashLidarSensor::capture: frame `sequence` of sensor "lidar" in the run seeded `seed`,
  // with its LUT bias. Returns the bias the detection stage applied.
  double run_with_lut_bias(const IdealRangeImage& img, const std::vector<LidarMaterial>& materials,
                           RandomStream& rng, std::uint64_t seed, std::uint64_t sequence) {
    lidar_ideal_stage(img, geometry, params, materials, 0.0, amplitude, truth);
    const double bias = lidar_lut_bias_m(params.noise, seed, "lidar", sequence);
    return lidar_detection_stage(amplitude, params, defects, rng, truth, frame, bias);
  }
};

FlashLidarParams quiet_params() {
  FlashLidarParams p = flash_lidar_preset("asc_128");
  p.noise.range_sigma_m = 0.0;
  p.noise.range_sigma_per_m = 0.0;
  p.noise.range_walk_enabled = false;
  p.noise.quantization_m = 0.0;
  p.noise.dead_pixel_fraction = 0.0;
  p.noise.gain_nonuniformity = 0.0;
  return p;
}

TEST(FlashLidarModel, AmplitudeFallsAsInverseSquareAndWithExtinction) {
  LidarLaserParams laser;
  const double a5 = lidar_return_amplitude(laser, kDiffuse, 1.0, 5.0, 0.0);
  const double a10 = lidar_return_amplitude(laser, kDiffuse, 1.0, 10.0, 0.0);
  EXPECT_NEAR(a5 / a10, 4.0, 1e-12);
  EXPECT_NEAR(a5, 2.0e5 * 0.5 / 25.0, 1e-9);  // K rho / r^2
  // Beer-Lambert, two-way: 0.905 /km (seed 002 Eq. 2) over 100 m -> exp(-2 * 0.0905).
  const double fog = lidar_return_amplitude(laser, kDiffuse, 1.0, 100.0, 0.905e-3);
  EXPECT_NEAR(fog / lidar_return_amplitude(laser, kDiffuse, 1.0, 100.0, 0.0), std::exp(-0.181),
              1e-12);
  // Lambert: cos 60 deg halves the return.
  EXPECT_NEAR(lidar_return_amplitude(laser, kDiffuse, 0.5, 5.0, 0.0) / a5, 0.5, 1e-12);
  // Gain, ND and energy multiply.
  laser.nd_transmission = 1e-4;
  laser.pulse_energy = 0.01;
  EXPECT_NEAR(lidar_return_amplitude(laser, kDiffuse, 1.0, 5.0, 0.0) / a5, 1e-6, 1e-18);
}

TEST(FlashLidarModel, RetroTapeOutshinesCarpetSoOnlyTheDrogueSurvivesLowGain) {
  LidarLaserParams laser;
  const double tape = lidar_return_amplitude(laser, kTape, std::cos(30 * M_PI / 180), 10.0, 0.0);
  const double carpet =
      lidar_return_amplitude(laser, kCarpet, std::cos(30 * M_PI / 180), 10.0, 0.0);
  EXPECT_GT(tape / carpet, 1000.0);  // orders of magnitude, seed 000 Fig. 6
  // Sensor-in-the-loop (seed 000 Sec. 2.4): attenuate until the carpet drops below threshold
  // while the tape still clears it with margin.
  laser.nd_transmission = 1e-3;
  const double threshold = laser.detection_threshold_counts;
  EXPECT_LT(lidar_return_amplitude(laser, kCarpet, 0.3, 3.0, 0.0), threshold);
  EXPECT_GT(lidar_return_amplitude(laser, kTape, 0.5, 15.24, 0.0), 3.0 * threshold);
}

// Mean and standard deviation (m) of the range error over `frames` 128x128 frames of a flat
// target at `range` (m).
std::pair<double, double> range_error_stats(const FlashLidarParams& p, double range, int frames) {
  Pipeline pipe(p);
  RandomStream rng(9, "noise");
  double sum = 0, sum2 = 0;
  std::size_t n = 0;
  for (int frame = 0; frame < frames; ++frame) {
    pipe.run(flat_render(128, 128, static_cast<float>(range)), {kDiffuse}, rng);
    for (std::size_t i = 0; i < pipe.frame.size(); ++i) {
      if (!std::isfinite(pipe.frame.range_m[i])) continue;
      const double e = pipe.frame.range_m[i] - range;
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  EXPECT_EQ(n, static_cast<std::size_t>(frames) * pipe.frame.size()) << "range " << range;
  const double mean = sum / static_cast<double>(n);
  return {mean, std::sqrt(sum2 / static_cast<double>(n) - mean * mean)};
}

TEST(FlashLidarModel, GaussianRangeNoiseSigmaIsAPlusBR) {
  // a and b chosen apart (a/b = 3.75 m, inside the ranges) so that the fit separates them.
  const double a = 0.03, b = 0.008;
  FlashLidarParams p = quiet_params();
  p.noise.range_sigma_m = a;
  p.noise.range_sigma_per_m = b;
  const int frames = 8;  // 8 x 16384 = 131072 samples per range: sigma to 1/sqrt(2n) = 0.2 %
  const double n = frames * 128.0 * 128.0;
  const std::vector<double> ranges{2.0, 8.0, 20.0};
  // Least-squares line sigma = a + b r through the measured sigmas.
  double sr = 0, ss = 0, srr = 0, srs = 0;
  for (const double range : ranges) {
    const auto [mean, sigma] = range_error_stats(p, range, frames);
    const double expected = a + b * range;
    EXPECT_NEAR(sigma, expected, 0.01 * expected) << "range " << range;  // 5 standard errors
    EXPECT_NEAR(mean, 0.0, 4.0 * expected / std::sqrt(n)) << "range " << range;
    sr += range;
    ss += sigma;
    srr += range * range;
    srs += range * sigma;
  }
  const double k = static_cast<double>(ranges.size());
  const double b_fit = (k * srs - sr * ss) / (k * srr - sr * sr);
  const double a_fit = (ss - b_fit * sr) / k;
  RecordProperty("a_fit_m", std::to_string(a_fit));
  RecordProperty("b_fit", std::to_string(b_fit));
  // Propagated standard errors: about 0.06 mm in a and 0.01 mm/m in b.
  EXPECT_NEAR(a_fit, a, 0.03 * a);
  EXPECT_NEAR(b_fit, b, 0.01 * b);
}

TEST(FlashLidarModel, RangeWalkReadsWeakReturnsLongAndSaturatedOnesWalkFree) {
  FlashLidarParams p = quiet_params();
  p.noise.range_walk_enabled = true;
  p.noise.rise_time_s = 2e-9;
  Pipeline pipe(p);
  RandomStream rng(1, "noise");
  // Amplitude 40 counts (2x threshold 20): walk = (c/2) 2 ns (20 / 40) = 0.14990 m.
  const double r = std::sqrt(2.0e5 * 0.5 / 40.0);
  pipe.run(flat_render(128, 128, static_cast<float>(r)), {kDiffuse}, rng);
  const double walk = 0.5 * 299792458.0 * 2e-9 * 0.5;
  EXPECT_NEAR(pipe.frame.range_m[100] - r, walk, 1e-5);
  EXPECT_GT(pipe.frame.range_m[100], r);  // reads long
  EXPECT_NEAR(lidar_range_walk_m(2e-9, 20, 40), walk, 1e-12);
  // Close in, the same target saturates: the interpolated estimate has no walk.
  pipe.run(flat_render(128, 128, 1.0f), {kDiffuse}, rng);
  EXPECT_TRUE(pipe.frame.flags[100] & kLidarSaturated);
  EXPECT_NEAR(pipe.frame.range_m[100], 1.0, 1e-6);
}

// Seed 002 Fig. 1-2: at the same 26 ft, a dark target (leather binder) reads longer than bright
// aluminium because its weak pulse crosses the leading-edge threshold later. The walk follows
// (c/2) t_rise (V_th / A) exactly; with the default 2 ns rise time it is at most 0.30 m (1 ft) at
// threshold, so the seed's ~6.8 ft gap needs t_rise ~ 12 ns near threshold.
TEST(FlashLidarModel, DarkTargetsReadLongAsInSeed002Figure2) {
  FlashLidarParams p = quiet_params();
  p.noise.range_walk_enabled = true;
  p.noise.rise_time_s = 12e-9;
  p.laser.gain = 0.132;  // puts the binder just above threshold at 26 ft
  Pipeline pipe(p);
  RandomStream rng(1, "noise");
  const float range = static_cast<float>(26 * 0.3048);
  const LidarMaterial aluminium{0.8, false}, leather{0.05, false};
  pipe.run(flat_render(128, 128, range), {aluminium}, rng);
  const double bright = pipe.frame.range_m[0];
  const double a_bright = pipe.amplitude[0];
  pipe.run(flat_render(128, 128, range), {leather}, rng);
  const double dark = pipe.frame.range_m[0];
  const double a_dark = pipe.amplitude[0];
  ASSERT_GT(a_dark, p.laser.detection_threshold_counts);
  const double walk_gap =
      lidar_range_walk_m(12e-9, 20, a_dark) - lidar_range_walk_m(12e-9, 20, a_bright);
  EXPECT_NEAR(dark - bright, walk_gap, 1e-5);
  EXPECT_GT((dark - bright) / 0.3048, 5.0);  // several feet long, as the binder in Fig. 2
}

TEST(FlashLidarModel, SaturationClipsAt12BitsAndIsFlagged) {
  FlashLidarParams p = quiet_params();
  Pipeline pipe(p);
  RandomStream rng(1, "noise");
  pipe.run(flat_render(128, 128, 2.0f), {kDiffuse}, rng);  // 2e5 * 0.5 / 4 = 25000 counts
  EXPECT_EQ(pipe.frame.intensity_counts[0], 4095);
  EXPECT_EQ(pipe.frame.flags[0], kLidarValid | kLidarSaturated);
  pipe.run(flat_render(128, 128, 20.0f), {kDiffuse}, rng);  // 250 counts
  EXPECT_EQ(pipe.frame.intensity_counts[0], 250);
  EXPECT_EQ(pipe.frame.flags[0], kLidarValid);
  pipe.run(flat_render(128, 128, 80.0f), {kDiffuse}, rng);  // 15.6 counts < threshold 20
  EXPECT_EQ(pipe.frame.flags[0], kLidarNoReturn);
  EXPECT_TRUE(std::isnan(pipe.frame.range_m[0]));
  EXPECT_NEAR(pipe.truth.ideal_range_m[0], 80.0, 1e-6);  // the truth is kept
}

TEST(FlashLidarModel, DeadPixelFractionAndDropouts) {
  FlashLidarParams p = quiet_params();
  p.width = p.height = 512;
  p.noise.dead_pixel_fraction = 0.01;
  Pipeline pipe(p);
  RandomStream rng(1, "noise");
  pipe.run(flat_render(512, 512, 10.0f), {kDiffuse}, rng);
  std::size_t dead = 0;
  for (auto f : pipe.frame.flags) dead += (f & kLidarDead) != 0;
  const double n = 512.0 * 512.0, expected = 0.01 * n;
  EXPECT_NEAR(dead, expected, 4.0 * std::sqrt(expected * 0.99));  // binomial, 4 sigma
  // The map is fixed: the next frame has the same dead pixels.
  const auto flags = pipe.frame.flags;
  pipe.run(flat_render(512, 512, 10.0f), {kDiffuse}, rng);
  EXPECT_EQ(flags, pipe.frame.flags);
  // Dropouts are drawn per frame.
  p.noise.dead_pixel_fraction = 0.0;
  p.noise.dropout_probability = 0.05;
  Pipeline drop(p);
  drop.run(flat_render(512, 512, 10.0f), {kDiffuse}, rng);
  std::size_t lost = 0;
  for (auto f : drop.frame.flags) lost += f == kLidarNoReturn;
  EXPECT_NEAR(lost, 0.05 * n, 4.0 * std::sqrt(0.05 * 0.95 * n));
}

TEST(FlashLidarModel, QuantisationSnapsToThe2ToMinus6FootQuantum) {
  FlashLidarParams p = quiet_params();
  p.noise.quantization_m = 0.0047625;
  Pipeline pipe(p);
  RandomStream rng(1, "noise");
  pipe.run(flat_render(128, 128, 10.0012f), {kDiffuse}, rng);
  const double q = pipe.frame.range_m[5] / 0.0047625;
  EXPECT_NEAR(q, std::round(q), 1e-3);
  EXPECT_NEAR(pipe.frame.range_m[5], 10.0012, 0.0047625 / 2 + 1e-6);
}

TEST(FlashLidarModel, SameSeedSameBytesOtherSeedOtherNoiseSameIdeal) {
  FlashLidarParams p = flash_lidar_preset("asc_128");
  auto run = [&](std::uint64_t seed) {
    Pipeline pipe(p, seed);
    RandomStream rng(seed, "sensor/lidar/noise");
    pipe.run(flat_render(128, 128, 12.0f, 0.8f), {kDiffuse}, rng);
    return std::pair{pipe.frame, pipe.truth};
  };
  const auto [a, a_truth] = run(3);
  const auto [b, b_truth] = run(3);
  const auto [c, c_truth] = run(4);
  EXPECT_EQ(0, std::memcmp(a.range_m.data(), b.range_m.data(), a.range_m.size() * sizeof(float)));
  EXPECT_EQ(a.flags, b.flags);
  EXPECT_EQ(a.intensity_counts, b.intensity_counts);
  EXPECT_NE(0, std::memcmp(a.range_m.data(), c.range_m.data(), a.range_m.size() * sizeof(float)));
  EXPECT_EQ(0, std::memcmp(a_truth.ideal_range_m.data(), c_truth.ideal_range_m.data(),
                           a.size() * sizeof(float)));
}

TEST(FlashLidarModel, DistortedGeometrySamplesTheUndistortedRay) {
  FlashLidarParams p = quiet_params();
  p.k1 = -0.15;  // barrel
  const FlashLidarGeometry g = make_flash_lidar_geometry(p);
  EXPECT_GT(g.render.width, p.width);  // the undistorted rays span more than the sensor grid
  for (std::int32_t index : g.render_pixel) ASSERT_GE(index, 0);
  // Corner pixel: its render pixel's ray direction matches undistort(distorted corner ray) to
  // within half a render pixel.
  const double xd = (0 + 0.5 - g.sensor.cx) / g.sensor.fx,
               yd = (0 + 0.5 - g.sensor.cy) / g.sensor.fy;
  const int render_col = g.render_pixel[0] % g.render.width,
            render_row = g.render_pixel[0] / g.render.width;
  const double xr = (render_col + 0.5 - g.render.cx) / g.render.fx;
  const double yr = (render_row + 0.5 - g.render.cy) / g.render.fy;
  const double r2 = xr * xr + yr * yr;
  EXPECT_NEAR(xr * (1 + p.k1 * r2), xd, 0.6 / g.render.fx);
  EXPECT_NEAR(yr * (1 + p.k1 * r2), yd, 0.6 / g.render.fy);
}

// Seed 002 Sec. 4.5: the generalised LUT leaves an offset that differs from test to test. With
// every other noise term off, each frame's returns all carry the same bias b, and across 2000
// frames b has the configured mean and standard deviation.
TEST(FlashLidarModel, LutBiasIsOneDrawPerFrameWithTheConfiguredMeanAndSigma) {
  FlashLidarParams p = quiet_params();
  p.width = p.height = 16;
  p.noise.lut_bias.enabled = true;
  p.noise.lut_bias.mean_m = -0.318;
  p.noise.lut_bias.sigma_m = 0.157;
  Pipeline pipe(p);
  RandomStream rng(5, "sensor/lidar/noise");
  const float range = 10.0f;
  const IdealRangeImage img = flat_render(16, 16, range);
  const int frames = 2000;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < frames; ++k) {
    const auto sequence = static_cast<std::uint64_t>(k);
    const double applied = pipe.run_with_lut_bias(img, {kDiffuse}, rng, 5, sequence);
    EXPECT_EQ(applied, lidar_lut_bias_m(p.noise, 5, "lidar", sequence));  // pure, recomputable
    const float first = pipe.frame.range_m[0];
    for (std::size_t i = 0; i < pipe.frame.size(); ++i) {
      ASSERT_TRUE(pipe.frame.is_valid(i));
      ASSERT_EQ(pipe.frame.range_m[i], first) << "frame " << k << " pixel " << i;  // one b
    }
    const double error = static_cast<double>(first) - range;
    ASSERT_NEAR(error, applied, 2e-6);  // float range
    sum += error;
    sum2 += error * error;
  }
  const double n = frames;
  const double mean = sum / n;
  const double sd = std::sqrt((sum2 - n * mean * mean) / (n - 1));
  RecordProperty("lut_bias_mean_m", std::to_string(mean));
  RecordProperty("lut_bias_sd_m", std::to_string(sd));
  EXPECT_NEAR(mean, -0.318, 4.0 * 0.157 / std::sqrt(n));           // 4 standard errors, 0.014 m
  EXPECT_NEAR(sd, 0.157, 4.0 * 0.157 / std::sqrt(2.0 * (n - 1)));  // 4 standard errors, 0.010 m
  // Frames differ: the bias is redrawn every frame, and other seeds or sensors get other streams.
  EXPECT_NE(lidar_lut_bias_m(p.noise, 5, "lidar", 0), lidar_lut_bias_m(p.noise, 5, "lidar", 1));
  EXPECT_NE(lidar_lut_bias_m(p.noise, 5, "lidar", 0), lidar_lut_bias_m(p.noise, 6, "lidar", 0));
  EXPECT_NE(lidar_lut_bias_m(p.noise, 5, "lidar", 0), lidar_lut_bias_m(p.noise, 5, "other", 0));
  EXPECT_EQ(lidar_lut_bias_stream_name("lidar", 12), "sensor/lidar/lut_bias/12");
}

// Disabled (the default) the frame is bit for bit the frame of the model without the bias, and
// enabled it shifts every return by b without touching the noise stream's draws.
TEST(FlashLidarModel, LutBiasDisabledIsBitExactAndEnabledLeavesTheNoiseStreamAlone) {
  FlashLidarParams p = flash_lidar_preset("peregrine_32x128");  // full noise, quantised
  p.noise.hot_pixel_fraction = 0.01;
  p.noise.dropout_probability = 0.02;
  ASSERT_FALSE(p.noise.lut_bias.enabled);
  const IdealRangeImage img = flat_render(128, 32, 12.0f, 0.8f);
  auto frames = [&](const FlashLidarParams& params, bool with_bias) {
    Pipeline pipe(params, 3);
    RandomStream rng(3, "sensor/lidar/noise");
    std::vector<FlashLidarFrame> out;
    for (std::uint64_t k = 0; k < 3; ++k) {
      if (with_bias)
        pipe.run_with_lut_bias(img, {kDiffuse}, rng, 3, k);
      else
        pipe.run(img, {kDiffuse}, rng);  // the model as it was, no bias argument
      out.push_back(pipe.frame);
    }
    return out;
  };
  const auto expect_same_bytes = [](const std::vector<FlashLidarFrame>& a,
                                    const std::vector<FlashLidarFrame>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(0, std::memcmp(a[k].range_m.data(), b[k].range_m.data(),
                               a[k].range_m.size() * sizeof(float)))
          << "frame " << k;
      EXPECT_EQ(a[k].flags, b[k].flags);
      EXPECT_EQ(a[k].intensity_counts, b[k].intensity_counts);
    }
  };
  const auto old_frames = frames(p, false);
  // Disabled with other numbers in mean_m / sigma_m: still exactly the old frames.
  FlashLidarParams disabled = p;
  disabled.noise.lut_bias.mean_m = 0.7;
  disabled.noise.lut_bias.sigma_m = 0.3;
  EXPECT_EQ(lidar_lut_bias_m(disabled.noise, 3, "lidar", 0), 0.0);
  expect_same_bytes(old_frames, frames(disabled, true));
  // noise.enabled = false (the ideal frame) turns the bias off too, even if passed in.
  FlashLidarParams ideal = p;
  ideal.noise.enabled = false;
  ideal.noise.lut_bias.enabled = true;
  EXPECT_EQ(lidar_lut_bias_m(ideal.noise, 3, "lidar", 0), 0.0);
  expect_same_bytes(frames(ideal, false), frames(ideal, true));
  {
    Pipeline pipe(ideal, 3);
    RandomStream rng(3, "sensor/lidar/noise");
    lidar_ideal_stage(img, pipe.geometry, ideal, {kDiffuse}, 0.0, pipe.amplitude, pipe.truth);
    EXPECT_EQ(0.0, lidar_detection_stage(pipe.amplitude, ideal, pipe.defects, rng, pipe.truth,
                                         pipe.frame, 0.5));
    EXPECT_EQ(pipe.frame.range_m[0], 12.0f);
  }
  // Enabled, unquantised: every non-hot return moves by exactly this frame's b; flags,
  // intensities and hot pixels' random ranges are those of the run without the bias.
  FlashLidarParams unquantised = p;
  unquantised.noise.quantization_m = 0.0;
  const auto plain = frames(unquantised, false);
  unquantised.noise.lut_bias.enabled = true;
  const auto biased = frames(unquantised, true);
  Pipeline defects(unquantised, 3);
  for (std::size_t k = 0; k < plain.size(); ++k) {
    const double b = lidar_lut_bias_m(unquantised.noise, 3, "lidar", k);
    EXPECT_EQ(plain[k].flags, biased[k].flags);
    EXPECT_EQ(plain[k].intensity_counts, biased[k].intensity_counts);
    std::size_t shifted = 0;
    for (std::size_t i = 0; i < plain[k].size(); ++i) {
      if (!plain[k].is_valid(i)) continue;
      if (defects.defects.hot[i]) {
        EXPECT_EQ(plain[k].range_m[i], biased[k].range_m[i]);
        continue;
      }
      ASSERT_NEAR(biased[k].range_m[i] - plain[k].range_m[i], b, 4e-6) << k << " " << i;
      ++shifted;
    }
    EXPECT_GT(shifted, plain[k].size() / 2);
  }
}

}  // namespace flash_lidar_model_test
}  // namespace vtr
