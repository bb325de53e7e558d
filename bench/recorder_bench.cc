// What recording one flash-LiDAR frame costs, piece by piece: the previews (range and intensity
// PNG), the .npy arrays and the Fig. 14-style overlay (its pixels, and pixels plus PNG). The frame
// is the ground test's: 128 x 128, a ring of tape returns on a floor of weak returns, the rest
// empty. The whole-run pair (default run against recording off) is in whole_run_bench.cc.
#include <benchmark/benchmark.h>

#include <cmath>

#include "engine/array_io.h"
#include "pipelines/drogue_overlay.h"
#include "sensors/lidar_frame_io.h"

namespace vtr {
namespace {

// 128 x 128 frame: floor returns in the lower half (8-12 m, weak), a tape ring of radius 20 px
// around the centre (6 m, strong), nothing above the horizon outside the ring.
FlashLidarFrame ground_test_like_frame() {
  FlashLidarFrame f;
  f.width = f.height = 128;
  f.range_m.assign(f.size(), std::nanf(""));
  f.intensity_counts.assign(f.size(), 0);
  f.flags.assign(f.size(), kLidarNoReturn);
  for (int row = 0; row < f.height; ++row) {
    for (int col = 0; col < f.width; ++col) {
      const std::size_t i = f.index(row, col);
      const double r = std::hypot(row - 64.0, col - 64.0);
      if (std::abs(r - 20.0) < 2.5) {
        f.range_m[i] = 6.0f + 0.01f * static_cast<float>(col % 7);
        f.intensity_counts[i] = static_cast<std::uint16_t>(3000 + 97 * (col % 9));
        f.flags[i] = kLidarValid;
      } else if (row >= 64) {
        f.range_m[i] = 12.0f - 4.0f * static_cast<float>(row - 64) / 64.0f;
        f.intensity_counts[i] = static_cast<std::uint16_t>(200 + (row * 31 + col * 17) % 150);
        f.flags[i] = kLidarValid;
      }
    }
  }
  return f;
}

DrogueCentreEstimate ring_estimate(const FlashLidarFrame& f) {
  DrogueCentreEstimate e;
  e.valid = true;
  e.centre_px = {64.0, 64.0};
  e.radius_px = 20.0;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (f.intensity_counts[i] >= 3000) e.passed_pixels.push_back(static_cast<int>(i));
  return e;
}

void BM_RangePng(benchmark::State& state) {
  const FlashLidarFrame f = ground_test_like_frame();
  for (auto _ : state) benchmark::DoNotOptimize(lidar_range_png(f, 30.0));
}

void BM_IntensityPng(benchmark::State& state) {
  const FlashLidarFrame f = ground_test_like_frame();
  for (auto _ : state) benchmark::DoNotOptimize(lidar_intensity_png(f));
}

void BM_RangeNpy(benchmark::State& state) {
  const FlashLidarFrame f = ground_test_like_frame();
  for (auto _ : state)
    benchmark::DoNotOptimize(npy_float32_bytes(lidar_range_image(f), f.height, f.width));
}

void BM_OverlayPixels(benchmark::State& state) {
  const FlashLidarFrame f = ground_test_like_frame();
  const DrogueCentreEstimate e = ring_estimate(f);
  for (auto _ : state) benchmark::DoNotOptimize(drogue_overlay_image(f, e));
}

void BM_OverlayPng(benchmark::State& state) {
  const FlashLidarFrame f = ground_test_like_frame();
  const DrogueCentreEstimate e = ring_estimate(f);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string png = drogue_overlay_png(f, e);
    bytes = png.size();
    benchmark::DoNotOptimize(png);
  }
  state.counters["png_bytes"] = static_cast<double>(bytes);
}

BENCHMARK(BM_RangePng)->Name("recorder/range_png_128x128")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IntensityPng)->Name("recorder/intensity_png_128x128")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RangeNpy)->Name("recorder/range_npy_128x128")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OverlayPixels)->Name("recorder/overlay_pixels_780x384")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OverlayPng)->Name("recorder/overlay_png_780x384")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace vtr

BENCHMARK_MAIN();
