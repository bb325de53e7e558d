// vtr's EO stereo camera (issue 16): the eo_gt1290c pair exactly as a run takes it, on the shared
// benchmark scenes (bench/bench_scene.h), and the whole seed-003 stereo pose pipeline.
//   vtr_eo_pair/VIEW/SCENE  the real CameraSensor::capture of a stereo pair (one layered draw of
//       both views with kRenderColor shading under the scenario-default sun and sky and the
//       default material, readback, then per image the path, the photon-transfer noise and the
//       8-bit sRGB encoding): the sensor is built from a scenario as a run builds it, its
//       renderer holds the bench scene, and the runtime's render hook times the render.
//   vtr_seed003_eo_run      stereo_pseudo_receiver_eo run in-process (frames not recorded):
//       wall time per camera frame, with the render, the stereo_pose pipeline (rectify, block
//       matching, cloud, crop, ICP) and the rest (noise, physics, truth) split out.
//   vtr_seed003_stages      rectify, block matching and cloud of one frame of that run.
// VTR_BENCH_SMOKE=1 (bench/run --smoke): only the 640x480 10k pair, and a one-frame run.
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>

#include <unistd.h>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_scene.h"
#include "engine/render/gl_range_renderer.h"
#include "engine/runner.h"
#include "engine/scenario_loader.h"
#include "engine/shipped_scenarios.h"
#include "engine/spawn.h"
#include "engine/world.h"
#include "interfaces/camera_frame.h"
#include "interfaces/camera_truth.h"
#include "models/builtin_models.h"
#include "perception/stereo_cloud.h"
#include "perception/stereo_disparity.h"
#include "perception/stereo_rectifier.h"
#include "pipelines/builtin_pipelines.h"
#include "pipelines/stereo_pose_pipeline.h"
#include "sensors/builtin_sensors.h"
#include "sensors/camera_sensor.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using vtr::bench::BenchScene;
using vtr::bench::eo_views;
using vtr::bench::EoView;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

bool smoke() {
  const char* s = std::getenv("VTR_BENCH_SMOKE");
  return s != nullptr && std::string(s) == "1";
}

const vtr::Extensions& extensions() {
  static const vtr::Extensions all = [] {
    vtr::Extensions e;
    vtr::register_builtin_models(e);
    vtr::register_builtin_sensors(e);
    vtr::register_builtin_pipelines(e);
    return e;
  }();
  return all;
}

fs::path scratch_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("vtr-camera-bench-" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The camera as a scenario gives it: preset eo_gt1290c with its defaults (56 deg, antialias 1,
// exposure, noise), the seed-003 0.5 m baseline without trigger skew, on a rig at the origin
// whose mount looks along world +x (the bench pose); default lighting and one default material
// (renderer material 0, which every bench object uses).
std::string camera_scenario(int width, int height) {
  return "name: camera_bench\nseed: 3\nduration_s: 1\nphysics: {dt_s: 0.01}\n"
         "materials:\n  bench: {}\n"
         "entities:\n  - name: rig\n    shape: {box: {size_m: [0.1, 0.1, 0.1]}}\n"
         "    material: bench\n"
         "sensors:\n  - name: eo\n    type: camera\n    preset: eo_gt1290c\n    band: visible\n"
         "    mount: {entity: rig}\n    resolution: [" +
         std::to_string(width) + ", " + std::to_string(height) +
         "]\n    rate_hz: 5\n    stereo: {baseline_m: 0.5, trigger_skew_s: 0}\n";
}

// The EO pair: CameraSensor::capture with the bench scene in the renderer behind the runtime.
void BM_EoPair(benchmark::State& state, const EoView* view, const BenchScene* scene) {
  const vtr::Scenario scenario = vtr::load_scenario_text(
      camera_scenario(view->width, view->height), "camera_bench.yaml", ".", {}, extensions());
  vtr::World world(scenario.physics);
  vtr::spawn_entities(scenario, extensions(), world);
  std::unique_ptr<vtr::RangeRenderer> renderer = vtr::make_gl_range_renderer();
  std::uint32_t id = 1;
  for (const auto& object : scene->objects) {
    const std::size_t o = renderer->add_object(renderer->add_mesh(object.mesh), id++, 0);
    renderer->set_object_pose(o, object.X_WO);
  }
  double render_s = 0;  // inside render_views
  vtr::SensorRuntime runtime{scenario, scratch_dir("pair").string(), {}, {}, {}};
  for (const auto& [name, unused] : scenario.materials) runtime.material_names.push_back(name);
  runtime.add_render_view = [&](const vtr::RenderViewRequest& request) {
    return renderer->add_view(request);
  };
  runtime.render_views = [&](const vtr::World&, const std::vector<vtr::RenderViewJob>& jobs) {
    const Clock::time_point start = Clock::now();
    if (jobs.size() != 2) throw std::logic_error("camera_bench: expected one stereo pair");
    const Eigen::Isometry3d poses[2] = {jobs[0].X_WC, jobs[1].X_WC};
    vtr::IdealRangeImage* outs[2] = {jobs[0].out, jobs[1].out};
    renderer->render_layers(jobs[0].view, poses, outs, 2);
    render_s += seconds_since(start);
  };
  vtr::CameraSensor sensor(scenario.sensors.at(0), world, runtime);
  // The views must be the bench's (MuJoCo renders the same two poses).
  const Eigen::Isometry3d X_WL = sensor.pose_in_world(world);
  if (!X_WL.isApprox(vtr::bench::bench_camera_pose(), 1e-12)) {
    state.SkipWithError("the camera's left pose is not the bench pose");
    return;
  }
  sensor.capture(world);  // warm-up: the buffers are sized and touched once, as in a run
  double draw_s = 0, readback_s = 0, unpack_s = 0, capture_s = 0;
  render_s = 0;
  for (auto _ : state) {
    const Clock::time_point start = Clock::now();
    sensor.capture(world);
    capture_s += seconds_since(start);
    const vtr::RenderStats stats = renderer->last_stats();
    draw_s += stats.draw_s;
    readback_s += stats.readback_s;
    unpack_s += stats.unpack_s;
    benchmark::DoNotOptimize(sensor.last_frame().right.pixels8.data());
  }
  const double n = static_cast<double>(state.iterations());
  const auto per_pair_us = [&](double total_s) { return benchmark::Counter(1e6 * total_s / n); };
  state.counters["draw_us"] = per_pair_us(draw_s);
  state.counters["readback_us"] = per_pair_us(readback_s);
  state.counters["unpack_us"] = per_pair_us(unpack_s);
  // noise: what capture() does after the render (both images: path, photon transfer, sRGB; the
  // left image's truth copies; the frame struct); other: the render's bookkeeping.
  state.counters["noise_us"] = per_pair_us(capture_s - render_s);
  state.counters["other_us"] = per_pair_us(render_s - draw_s - readback_s - unpack_s);
  state.counters["triangles"] = static_cast<double>(scene->triangles);
  state.counters["width"] = view->width;
  state.counters["height"] = view->height;
  std::size_t covered = 0;
  for (std::uint32_t o : sensor.last_truth().object_id) covered += o != 0;
  state.counters["covered_frac_left"] =
      static_cast<double>(covered) / static_cast<double>(sensor.last_truth().object_id.size());
  state.counters["pair_fps"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
  fs::remove_all(fs::path(runtime.run_dir).parent_path());
}

// A renderer that forwards to the GL renderer and adds up where its time goes.
class TimedRenderer final : public vtr::RangeRenderer {
 public:
  explicit TimedRenderer(std::unique_ptr<vtr::RangeRenderer> inner) : inner_(std::move(inner)) {}
  std::size_t add_mesh(const vtr::TriangleMesh& mesh) override { return inner_->add_mesh(mesh); }
  std::size_t add_object(std::size_t mesh, std::uint32_t object_id,
                         std::uint16_t material_index) override {
    return inner_->add_object(mesh, object_id, material_index);
  }
  void set_object_pose(std::size_t object, const Eigen::Isometry3d& X_WO) override {
    inner_->set_object_pose(object, X_WO);
  }
  std::size_t add_camera(const vtr::PinholeCamera& camera) override {
    return inner_->add_camera(camera);
  }
  void render(std::size_t camera, const Eigen::Isometry3d& X_WC,
              vtr::IdealRangeImage& out) override {
    const Clock::time_point start = Clock::now();
    inner_->render(camera, X_WC, out);
    add(start);
  }
  std::uint32_t supported_channels() const override { return inner_->supported_channels(); }
  std::size_t add_view(const vtr::RenderViewRequest& request) override {
    return inner_->add_view(request);
  }
  void render_layers(std::size_t view, const Eigen::Isometry3d* X_WC,
                     vtr::IdealRangeImage* const* out, int layers) override {
    const Clock::time_point start = Clock::now();
    inner_->render_layers(view, X_WC, out, layers);
    add(start);
  }
  vtr::RenderStats last_stats() const override { return inner_->last_stats(); }

  static inline double total_s = 0, draw_s = 0, readback_s = 0, unpack_s = 0;
  static inline int calls = 0;

 private:
  void add(Clock::time_point start) {
    total_s += seconds_since(start);
    const vtr::RenderStats s = inner_->last_stats();
    draw_s += s.draw_s;
    readback_s += s.readback_s;
    unpack_s += s.unpack_s;
    ++calls;
  }
  std::unique_ptr<vtr::RangeRenderer> inner_;
};

// The scenario's stereo_pose pipeline, timed; keeps the last frame for the stage benchmark.
class TimedPipeline final : public vtr::SimPipeline {
 public:
  TimedPipeline(std::unique_ptr<vtr::SimPipeline> inner, vtr::SimSensor* camera)
      : inner_(std::move(inner)), camera_(camera) {}
  const std::string& name() const override { return inner_->name(); }
  void after_step(vtr::World& world) override {
    const bool fresh = camera_->frame_count() != seen_;
    const Clock::time_point start = Clock::now();
    inner_->after_step(world);
    if (!fresh) return;
    total_s += seconds_since(start);
    seen_ = camera_->frame_count();
    ++frames;
    last_frame = *camera_->outputs().latest<vtr::StereoCameraFrame>();
  }
  bool finished() const override { return inner_->finished(); }
  nlohmann::json finish(const vtr::World& world) override { return inner_->finish(world); }

  static inline double total_s = 0;
  static inline int frames = 0;
  static inline vtr::StereoCameraFrame last_frame;

 private:
  std::unique_ptr<vtr::SimPipeline> inner_;
  vtr::SimSensor* camera_;
  std::uint64_t seen_ = 0;
};

vtr::Scenario seed003_scenario(int frames) {
  vtr::ScenarioOverrides overrides;
  // 5 Hz: frames at 0, 0.2, ... s; the shipped 13 s give 66.
  overrides.set = {"sensors.eo.record=false",
                   "duration_s=" + std::to_string(0.2 * (frames - 1) + 0.1)};
  return vtr::load_shipped_scenario(*vtr::find_shipped_scenario("stereo_pseudo_receiver_eo"),
                                    overrides, extensions());
}

vtr::StereoPoseParams seed003_pose_params() {
  const vtr::Scenario s = seed003_scenario(1);
  return s.pipelines.at(0).params.get<vtr::StereoPoseParams>();
}

// The whole seed-003 EO run: per camera frame, render + noise + rectify + block matching + cloud
// + crop + ICP (+ physics and truth at 100 Hz between frames).
void BM_Seed003Run(benchmark::State& state) {
  const int frames = smoke() ? 1 : 66;
  const vtr::Scenario full = seed003_scenario(frames);
  vtr::Scenario scenario = full;  // its stereo_pose pipeline is made below, inside a timer
  scenario.pipelines.clear();
  const fs::path dir = scratch_dir("seed003");
  double wall_s = 0, render_s = 0, draw_s = 0, readback_s = 0, unpack_s = 0, pipeline_s = 0;
  int camera_frames = 0;
  for (auto _ : state) {
    TimedRenderer::total_s = TimedRenderer::draw_s = TimedRenderer::readback_s =
        TimedRenderer::unpack_s = 0;
    TimedRenderer::calls = 0;
    TimedPipeline::total_s = 0;
    TimedPipeline::frames = 0;
    fs::remove_all(dir / "run");
    vtr::RunOptions options;
    options.run_dir = (dir / "run").string();
    options.make_renderer = [] {
      return std::make_unique<TimedRenderer>(vtr::make_gl_range_renderer());
    };
    options.extra_pipelines = [&full](vtr::World& world, const vtr::PipelineRuntime& runtime) {
      std::vector<std::unique_ptr<vtr::SimPipeline>> out;
      vtr::PipelineRuntime own = runtime;  // the pipeline only reads it while it is made
      const vtr::PipelineSpec& spec = full.pipelines.at(0);
      auto inner = extensions().pipelines.find(spec.type)->create_pipeline(spec, world, own);
      out.push_back(std::make_unique<TimedPipeline>(std::move(inner), runtime.find_sensor("eo")));
      return out;
    };
    const Clock::time_point start = Clock::now();
    const vtr::RunSummary summary = vtr::run_scenario(scenario, extensions(), options);
    wall_s += seconds_since(start);
    if (summary.outcome != "ok") {
      state.SkipWithError(("seed-003 run failed: " + summary.message).c_str());
      return;
    }
    state.counters["frames_estimated"] = summary.metrics.value("frames_estimated", 0.0);
    camera_frames += TimedPipeline::frames;
    render_s += TimedRenderer::total_s;
    draw_s += TimedRenderer::draw_s;
    readback_s += TimedRenderer::readback_s;
    unpack_s += TimedRenderer::unpack_s;
    pipeline_s += TimedPipeline::total_s;
  }
  if (camera_frames == 0) {
    state.SkipWithError("no camera frames");
    return;
  }
  const auto per_frame_us = [&](double s) { return 1e6 * s / camera_frames; };
  state.counters["frames"] = static_cast<double>(camera_frames) / state.iterations();
  state.counters["frame_us"] = per_frame_us(wall_s);
  state.counters["render_us"] = per_frame_us(render_s);
  state.counters["draw_us"] = per_frame_us(draw_s);
  state.counters["readback_us"] = per_frame_us(readback_s);
  state.counters["unpack_us"] = per_frame_us(unpack_s);
  state.counters["pipeline_us"] = per_frame_us(pipeline_s);
  state.counters["rest_us"] = per_frame_us(wall_s - render_s - pipeline_s);
  state.counters["frame_fps"] = camera_frames / wall_s;
  fs::remove_all(dir.parent_path());
}

// Rectify, block matching and cloud of the last frame of the run above (same parameters as the
// scenario's pipeline); crop + ICP is the rest of the pipeline's time per frame.
void BM_Seed003Stages(benchmark::State& state) {
  const vtr::StereoCameraFrame& frame = TimedPipeline::last_frame;
  if (frame.left.pixels8.empty()) {
    state.SkipWithError("run vtr_seed003_eo_run first (it provides the frame)");
    return;
  }
  const vtr::StereoPoseParams params = seed003_pose_params();
  const vtr::StereoRectifier rectifier(frame.calibration);
  double rectify_s = 0, match_s = 0, cloud_s = 0;
  std::size_t points = 0;
  for (auto _ : state) {
    Clock::time_point t = Clock::now();
    cv::Mat left, right;
    rectifier.rectify(frame.left, frame.right, left, right);
    rectify_s += seconds_since(t);
    t = Clock::now();
    const cv::Mat disparity = vtr::compute_disparity(left, right, params.stereo);
    match_s += seconds_since(t);
    t = Clock::now();
    points = vtr::disparity_to_points(disparity, rectifier, params.max_depth_m).size();
    cloud_s += seconds_since(t);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["rectify_us"] = 1e6 * rectify_s / n;
  state.counters["block_matching_us"] = 1e6 * match_s / n;
  state.counters["cloud_us"] = 1e6 * cloud_s / n;
  state.counters["cloud_points"] = static_cast<double>(points);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::AddCustomContext("gl_renderer", vtr::gl_renderer_description());
  for (const EoView& view : eo_views()) {
    for (const BenchScene& scene : vtr::bench::bench_scenes()) {
      if (scene.name == "500k") continue;                                   // issue 16: 10k and 50k
      if (smoke() && (view.width != 640 || scene.name != "10k")) continue;  // CI: one case
      const std::string name = "vtr_eo_pair/" + view.name + "/" + scene.name;
      benchmark::RegisterBenchmark(name.c_str(), BM_EoPair, &view, &scene)
          ->Unit(benchmark::kMicrosecond)
          ->UseRealTime();
    }
  }
  benchmark::RegisterBenchmark("vtr_seed003_eo_run", BM_Seed003Run)
      ->Iterations(1)
      ->Repetitions(1)  // 66 frames, over a minute: once, whatever --benchmark_repetitions says
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("vtr_seed003_stages", BM_Seed003Stages)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  return vtr::bench::run_benchmarks(argc, argv);
}
