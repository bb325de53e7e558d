// vtr's sensor frames over the shared benchmark cases (bench/bench_scene.h): a full flash-LiDAR
// frame (render + readback + ideal stage + detection/noise stage + frame struct), vtr's range
// pass alone at depth-camera resolutions, and the scene-independent noise stage.
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "bench/bench_scene.h"
#include "engine/random_stream.h"
#include "engine/render/gl_range_renderer.h"
#include "sensors/flash_lidar_model.h"

namespace {

using vtr::bench::BenchScene;
using vtr::bench::BenchView;

// The scene-independent detection/noise stage on a 128x128 frame with every pixel returning.
void BM_LidarNoiseStage(benchmark::State& state) {
  vtr::FlashLidarParams params = vtr::flash_lidar_preset("asc_128");
  const vtr::FlashLidarGeometry geometry = vtr::make_flash_lidar_geometry(params);
  vtr::FlashLidarFrame frame;
  vtr::FlashLidarTruth truth;
  vtr::init_lidar_frame(params, geometry, frame, truth);
  vtr::RandomStream defects_stream(1, "defects"), rng(1, "noise");
  const vtr::LidarDefectMaps defects =
      vtr::draw_lidar_defects(frame.size(), params.noise, defects_stream);
  std::vector<float> amplitude(frame.size(), 500.f);
  std::fill(truth.ideal_range_m.begin(), truth.ideal_range_m.end(), 10.f);
  for (auto _ : state) {
    vtr::lidar_detection_stage(amplitude, params, defects, rng, truth, frame);
    benchmark::DoNotOptimize(frame.range_m.data());
  }
  state.counters["px_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(frame.size()),
      benchmark::Counter::kIsRate);
}

// A renderer holding every object of `scene` (object ids from 1, material 0).
std::unique_ptr<vtr::RangeRenderer> scene_renderer(const BenchScene& scene) {
  auto renderer = vtr::make_gl_range_renderer();
  std::uint32_t id = 1;
  for (const auto& object : scene.objects) {
    const std::size_t o = renderer->add_object(renderer->add_mesh(object.mesh), id++, 0);
    renderer->set_object_pose(o, object.X_WO);
  }
  return renderer;
}

void report_scene(benchmark::State& state, const BenchScene& scene, const vtr::RenderStats& stats) {
  state.counters["triangles"] = static_cast<double>(scene.triangles);
  state.counters["objects_drawn"] = static_cast<double>(stats.objects_drawn);
  state.counters["objects_culled"] = static_cast<double>(stats.objects_culled);
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// A full flash-LiDAR frame: the asc_128 preset at the view's size and field of view.
void BM_LidarFrame(benchmark::State& state, const BenchView* view_case,
                   const BenchScene* scene_case) {
  const BenchView& view = *view_case;
  const BenchScene& scene = *scene_case;
  vtr::FlashLidarParams params = vtr::flash_lidar_preset("asc_128");
  params.width = view.width;
  params.height = view.height;
  params.fov_horizontal_deg = view.fov_h_deg;
  params.fov_vertical_deg = vtr::bench::vertical_fov_deg(view);
  const vtr::FlashLidarGeometry geometry = vtr::make_flash_lidar_geometry(params);
  auto renderer = scene_renderer(scene);
  const std::size_t camera = renderer->add_camera(geometry.render);
  const Eigen::Isometry3d X_WC = vtr::bench::bench_camera_pose();
  vtr::IdealRangeImage image;
  vtr::FlashLidarFrame frame;
  vtr::FlashLidarTruth truth;
  vtr::init_lidar_frame(params, geometry, frame, truth);
  vtr::RandomStream defects_stream(1, "defects"), rng(1, "noise");
  const vtr::LidarDefectMaps defects =
      vtr::draw_lidar_defects(frame.size(), params.noise, defects_stream);
  std::vector<float> amplitude;
  const std::vector<vtr::LidarMaterial> materials = {{0.5, false}};
  std::uint64_t sequence = 0;
  using Clock = std::chrono::steady_clock;
  double draw_s = 0, readback_s = 0, unpack_s = 0, ideal_s = 0, noise_s = 0, frame_s = 0;
  for (auto _ : state) {
    const Clock::time_point start = Clock::now();
    renderer->render(camera, X_WC, image);
    const Clock::time_point rendered = Clock::now();
    vtr::lidar_ideal_stage(image, geometry, params, materials, 0.0, amplitude, truth);
    const Clock::time_point ideal = Clock::now();
    vtr::lidar_detection_stage(amplitude, params, defects, rng, truth, frame);
    const Clock::time_point detected = Clock::now();
    frame.sequence = sequence++;
    benchmark::DoNotOptimize(frame.range_m.data());
    const vtr::RenderStats stats = renderer->last_stats();
    draw_s += stats.draw_s;
    readback_s += stats.readback_s;
    unpack_s += stats.unpack_s;
    ideal_s += std::chrono::duration<double>(ideal - rendered).count();
    noise_s += std::chrono::duration<double>(detected - ideal).count();
    frame_s += std::chrono::duration<double>(detected - start).count();
  }
  report_scene(state, scene, renderer->last_stats());
  // Where one frame's time goes, microseconds per frame; "other" is the bookkeeping (context,
  // uniforms, frustum tests, frame struct) between the timed parts.
  const auto per_frame_us = [&](double total_s) {
    return benchmark::Counter(1e6 * total_s, benchmark::Counter::kAvgIterations);
  };
  state.counters["draw_us"] = per_frame_us(draw_s);
  state.counters["readback_us"] = per_frame_us(readback_s);
  state.counters["unpack_us"] = per_frame_us(unpack_s);
  state.counters["ideal_us"] = per_frame_us(ideal_s);
  state.counters["noise_us"] = per_frame_us(noise_s);
  state.counters["other_us"] =
      per_frame_us(frame_s - draw_s - readback_s - unpack_s - ideal_s - noise_s);
}

// vtr's range pass alone (render + readback into an IdealRangeImage) at a camera resolution.
void BM_RangePass(benchmark::State& state, const BenchView* view_case,
                  const BenchScene* scene_case) {
  const BenchView& view = *view_case;
  const BenchScene& scene = *scene_case;
  auto renderer = scene_renderer(scene);
  const std::size_t camera = renderer->add_camera(vtr::bench::bench_pinhole(view));
  const Eigen::Isometry3d X_WC = vtr::bench::bench_camera_pose();
  vtr::IdealRangeImage image;
  for (auto _ : state) {
    renderer->render(camera, X_WC, image);
    benchmark::DoNotOptimize(image.range_m.data());
  }
  report_scene(state, scene, renderer->last_stats());
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::AddCustomContext("gl_renderer", vtr::gl_renderer_description());
  benchmark::RegisterBenchmark("vtr_noise_stage/lidar_128x128", BM_LidarNoiseStage)
      ->Unit(benchmark::kMicrosecond);
  vtr::bench::register_render_cases("vtr_lidar_frame", BM_LidarFrame, "vtr_range_pass",
                                    BM_RangePass);
  return vtr::bench::run_benchmarks(argc, argv);
}
