// Flash-LiDAR frame cost: render + readback + noise + frame struct, and the noise stage alone.
#include <benchmark/benchmark.h>

#include "engine/random_stream.h"
#include "engine/render/gl_range_renderer.h"
#include "engine/render/range_renderer.h"
#include "sensors/flash_lidar_model.h"

namespace {

// The scene-independent detection/noise stage on a 128x128 frame.
void BM_LidarNoiseStage(benchmark::State& state) {
  vtr::FlashLidarParams params = vtr::flash_lidar_preset("asc_128");
  const vtr::FlashLidarGeometry geometry = vtr::make_flash_lidar_geometry(params);
  vtr::FlashLidarFrame frame;
  vtr::init_lidar_frame(params, geometry, frame);
  vtr::RandomStream defects_stream(1, "defects"), rng(1, "noise");
  const vtr::LidarDefectMaps defects =
      vtr::draw_lidar_defects(frame.size(), params.noise, defects_stream);
  std::vector<float> amplitude(frame.size(), 500.f);
  std::fill(frame.ideal_range_m.begin(), frame.ideal_range_m.end(), 10.f);
  for (auto _ : state) {
    vtr::lidar_detection_stage(amplitude, params, defects, rng, frame);
    benchmark::DoNotOptimize(frame.range_m.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(frame.size()));
}
BENCHMARK(BM_LidarNoiseStage);

// A full frame of a plate + ring scene: render, readback, ideal and noise stages.
void BM_LidarFrame(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  vtr::FlashLidarParams params = vtr::flash_lidar_preset("asc_128");
  params.width = width;
  params.height = height;
  params.fov_horizontal_deg = static_cast<double>(state.range(2));
  params.fov_vertical_deg = params.fov_horizontal_deg * height / width;
  const vtr::FlashLidarGeometry geometry = vtr::make_flash_lidar_geometry(params);
  auto renderer = vtr::make_gl_range_renderer();
  vtr::TriangleMesh plate;
  plate.positions_m = {{20, -20, -20}, {20, 20, -20}, {20, 20, 20}, {20, -20, 20}};
  plate.triangles = {{0, 1, 2}, {0, 2, 3}};
  renderer->add_object(renderer->add_mesh(plate), 1, 0);
  const std::size_t camera = renderer->add_camera(geometry.render);
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // optical z along world x
  vtr::IdealRangeImage image;
  vtr::FlashLidarFrame frame;
  vtr::init_lidar_frame(params, geometry, frame);
  vtr::RandomStream defects_stream(1, "defects"), rng(1, "noise");
  const vtr::LidarDefectMaps defects =
      vtr::draw_lidar_defects(frame.size(), params.noise, defects_stream);
  std::vector<float> amplitude;
  const std::vector<vtr::LidarMaterial> materials = {{0.5, false}};
  for (auto _ : state) {
    renderer->render(camera, X_WC, image);
    vtr::lidar_ideal_stage(image, geometry, params, materials, 0.0, amplitude, frame);
    vtr::lidar_detection_stage(amplitude, params, defects, rng, frame);
    benchmark::DoNotOptimize(frame.range_m.data());
  }
}
BENCHMARK(BM_LidarFrame)
    ->Args({128, 32, 15})
    ->Args({128, 128, 30})
    ->Args({128, 128, 9})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
