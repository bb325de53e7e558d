#include "engine/runner.h"

#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "engine/atomic_file.h"
#include "engine/input_error.h"
#include "engine/number_format.h"
#include "engine/render/gl_range_renderer.h"
#include "engine/spawn.h"
#include "engine/world.h"
#include "engine/world_render_scene.h"

namespace vtr {
namespace {

std::string format_vector(const Eigen::Vector3d& v) {
  return "[" + format_number(v.x()) + ", " + format_number(v.y()) + ", " + format_number(v.z()) +
         "]";
}

}  // namespace

void check_world_health(const World& world, const WorldSpec& bounds) {
  for (std::size_t i = 0; i < world.body_count(); ++i) {
    if (world.body_kind(i) == BodyKind::kStatic) continue;
    const BodyState s = world.state(i);
    const bool finite = s.p_WB_m.allFinite() && s.q_WB.coeffs().allFinite() &&
                        s.v_WB_mps.allFinite() && s.w_WB_radps.allFinite();
    if (world.body_simulation_disabled(i)) {
      throw RunFailure("body '" + world.body_name(i) +
                       "' was dropped by Bullet at t = " + format_number(world.time_s()) +
                       " s (its bounding box overflowed): physics blew up");
    }
    if (!finite) {
      throw RunFailure("body '" + world.body_name(i) +
                       "' has a non-finite state (NaN/Inf) at t = " +
                       format_number(world.time_s()) + " s: physics blew up");
    }
    const bool inside = (s.p_WB_m.array() >= bounds.bounds_min_m.array()).all() &&
                        (s.p_WB_m.array() <= bounds.bounds_max_m.array()).all();
    if (!inside) {
      throw RunFailure("body '" + world.body_name(i) + "' left the world bounds at t = " +
                       format_number(world.time_s()) + " s: position " + format_vector(s.p_WB_m) +
                       " m, bounds " + format_vector(bounds.bounds_min_m) + " .. " +
                       format_vector(bounds.bounds_max_m));
    }
  }
}

namespace {

nlohmann::json world_metrics(const World& world) {
  double max_speed = 0.0;
  int dynamic = 0;
  for (std::size_t i = 0; i < world.body_count(); ++i) {
    if (world.body_kind(i) != BodyKind::kDynamic) continue;
    ++dynamic;
    max_speed = std::max(max_speed, world.state(i).v_WB_mps.norm());
  }
  return {{"bodies", world.body_count()},
          {"dynamic_bodies", dynamic},
          {"final_max_speed_mps", max_speed}};
}

// The run's sensors and the renderer they share (created only when a sensor asks for it).
class SensorSet {
 public:
  SensorSet(const Scenario& scenario, const Extensions& extensions, World& world,
            const RunOptions& options)
      : runtime_{scenario, options.run_dir, {}, {}, {}} {
    for (const auto& [name, unused] : scenario.materials) runtime_.material_names.push_back(name);
    // Views are asked for by the sensors; the renderer is made for the first one.
    runtime_.add_render_view = [this, &world, &options](const RenderViewRequest& request) {
      if (!renderer_) {
        renderer_ = options.make_renderer ? options.make_renderer() : make_gl_range_renderer();
        scene_ = std::make_unique<WorldRenderScene>(world, runtime_.material_names, *renderer_);
      }
      const std::uint32_t missing = request.channels & ~renderer_->supported_channels();
      if (missing != 0) {
        throw RunFailure("the renderer cannot produce the image channels " +
                         render_channel_names(missing));
      }
      return renderer_->add_view(request);
    };
    // Jobs of one view are its layers (a stereo pair): they render in one pass.
    runtime_.render_views = [this](const World& w, const std::vector<RenderViewJob>& jobs) {
      scene_->sync(w);
      for (std::size_t first = 0; first < jobs.size();) {
        std::size_t last = first + 1;
        while (last < jobs.size() && jobs[last].view == jobs[first].view) ++last;
        std::array<Eigen::Isometry3d, 2> poses;
        std::array<IdealRangeImage*, 2> outs{};
        for (std::size_t i = first; i < last; ++i) {
          const auto layer = static_cast<std::size_t>(jobs[i].layer);
          if (last - first > poses.size() || layer >= last - first) {
            throw std::logic_error("render jobs of a view must be its layers 0 .. n-1");
          }
          poses[layer] = jobs[i].X_WC;
          outs[layer] = jobs[i].out;
        }
        renderer_->render_layers(jobs[first].view, poses.data(), outs.data(),
                                 static_cast<int>(last - first));
        first = last;
      }
    };
    for (const SensorSpec& spec : scenario.sensors) {
      sensors_.push_back(extensions.sensors.find(spec.type)->create_sensor(spec, world, runtime_));
    }
    skipped_.assign(sensors_.size(), 0);
  }

  // Captures every sensor due at the world's current step, and counts the frames a sensor's
  // period asked for by now that it did not take (a period that is not a whole number of steps).
  void capture_due(World& world) {
    for (std::size_t i = 0; i < sensors_.size(); ++i) {
      SimSensor& sensor = *sensors_[i];
      if (!sensor.due_at(world.step_index())) continue;
      sensor.capture(world);
      if (world.step_index() % sensor.stride_steps() != 0) continue;  // a skewed second image
      const auto asked =
          static_cast<std::int64_t>(std::floor(world.time_s() / sensor.period_s() + 1e-6) + 1);
      const std::int64_t missed =
          asked - static_cast<std::int64_t>(sensor.frames_triggered()) - skipped_[i];
      if (missed > 0) {
        skipped_[i] += missed;
        world.warnings().warn(
            warning_kind::kFrameSkipped, missed,
            "sensor '" + sensor.name() + "' asked for a frame every " +
                format_number(sensor.period_s()) + " s but captures every " +
                std::to_string(sensor.stride_steps()) + " steps (" +
                format_number(static_cast<double>(sensor.stride_steps()) * world.dt_s()) +
                " s): " + std::to_string(missed) +
                " frame(s) missed by t = " + format_number(world.time_s()) + " s");
      }
    }
  }

  SimSensor* find(const std::string& name) {
    for (auto& sensor : sensors_)
      if (sensor->name() == name) return sensor.get();
    return nullptr;
  }

  nlohmann::json finish() {
    nlohmann::json frames = nlohmann::json::object();
    for (auto& sensor : sensors_) {
      sensor->finish();
      frames[sensor->name()] = sensor->frame_count();
    }
    return frames;
  }

 private:
  SensorRuntime runtime_;
  std::unique_ptr<RangeRenderer> renderer_;
  std::unique_ptr<WorldRenderScene> scene_;
  std::vector<std::unique_ptr<SimSensor>> sensors_;
  std::vector<std::int64_t> skipped_;  // frames counted as skipped, per sensor
};

// The run's pipelines, stepped after the sensors.
class PipelineSet {
 public:
  PipelineSet(const Scenario& scenario, const Extensions& extensions, World& world,
              const RunOptions& options, SensorSet& sensors)
      : runtime_{scenario, options.run_dir,
                 [&sensors](const std::string& n) { return sensors.find(n); }} {
    for (const PipelineSpec& spec : scenario.pipelines) {
      pipelines_.push_back(
          extensions.pipelines.find(spec.type)->create_pipeline(spec, world, runtime_));
    }
    if (options.extra_pipelines) {
      for (auto& extra : options.extra_pipelines(world, runtime_))
        pipelines_.push_back(std::move(extra));
    }
  }

  void after_step(World& world) {
    for (auto& pipeline : pipelines_) pipeline->after_step(world);
  }

  // True when there are pipelines and every one has finished its task, or when one that ends
  // the run by itself has finished.
  bool all_finished() const {
    if (pipelines_.empty()) return false;
    for (const auto& pipeline : pipelines_)
      if (pipeline->ends_run() && pipeline->finished()) return true;
    for (const auto& pipeline : pipelines_)
      if (!pipeline->finished()) return false;
    return true;
  }

  // Finishes every pipeline and merges their metrics (each key once).
  void finish(const World& world, nlohmann::json& metrics) {
    for (auto& pipeline : pipelines_) {
      const nlohmann::json own = pipeline->finish(world);
      for (auto it = own.begin(); it != own.end(); ++it) {
        const std::string merged =
            metrics.contains(it.key()) ? pipeline->name() + "." + it.key() : it.key();
        metrics[merged] = it.value();
      }
    }
  }

 private:
  PipelineRuntime runtime_;
  std::vector<std::unique_ptr<SimPipeline>> pipelines_;
};

}  // namespace

int exit_code_for(const RunSummary& summary) {
  if (summary.outcome == "ok") return 0;
  if (summary.outcome == "interrupted") return 130;
  return 1;
}

RunSummary run_scenario(const Scenario& scenario, const Extensions& extensions,
                        const RunOptions& options) {
  std::filesystem::create_directories(options.run_dir);
  const auto wall_start = std::chrono::steady_clock::now();
  World world(scenario.physics);
  spawn_entities(scenario, extensions, world);
  RunRecorder recorder(options.run_dir, scenario, world);
  recorder.record_event(0.0, "run_start",
                        {{"scenario", scenario.name},
                         {"seed", scenario.seed},
                         {"steps", scenario.step_count()},
                         {"bodies", world.body_count()}});

  RunSummary summary;
  const std::int64_t total = scenario.step_count();
  const std::int64_t stride = scenario.truth_stride_steps();
  const std::int64_t progress_every = std::max<std::int64_t>(1, total / 100);
  std::unique_ptr<SensorSet> sensor_set;
  std::unique_ptr<PipelineSet> pipeline_set;
  // The progress line is ended also when an exception other than those below leaves the run, so
  // that the message printed next starts on a line of its own.
  struct EndProgress {
    const RunOptions& options;
    const World& world;
    std::int64_t total;
    bool done = false;
    void operator()(std::int64_t step) {
      if (!done && options.progress) options.progress(step, total, true);
      done = true;
    }
    ~EndProgress() { (*this)(world.step_index()); }
  } end_progress{options, world, total, false};
  try {
    sensor_set = std::make_unique<SensorSet>(scenario, extensions, world, options);
    SensorSet& sensors = *sensor_set;
    pipeline_set = std::make_unique<PipelineSet>(scenario, extensions, world, options, sensors);
    PipelineSet& pipelines = *pipeline_set;
    check_world_health(world, scenario.world);
    recorder.record_truth(world);
    sensors.capture_due(world);
    pipelines.after_step(world);
    while (world.step_index() < total) {
      if (pipelines.all_finished()) {
        summary.message = "every pipeline finished at t = " + format_number(world.time_s()) + " s";
        recorder.record_event(world.time_s(), "pipelines_finished", nlohmann::json::object());
        break;
      }
      if (options.stop != nullptr && options.stop->load()) {
        summary.outcome = "interrupted";
        summary.message = "stopped by a signal at t = " + format_number(world.time_s()) + " s";
        break;
      }
      world.step();
      check_world_health(world, scenario.world);
      if (world.step_index() % stride == 0) recorder.record_truth(world);
      sensors.capture_due(world);
      pipelines.after_step(world);
      if (options.progress && world.step_index() % progress_every == 0) {
        options.progress(world.step_index(), total, false);
      }
    }
  } catch (const RunFailure& failure) {
    summary.outcome = "error";
    summary.message = failure.what();
    recorder.record_event(world.time_s(), "error", {{"message", summary.message}});
  } catch (const WriteError& failure) {
    // A full disk (or another write fault) ends the run as an error that names the file and the
    // OS reason; every file already complete stays, the one cut short keeps its .partial name.
    summary.outcome = "error";
    summary.message = failure.what();
  }
  summary.steps = world.step_index();
  end_progress(summary.outcome == "ok" ? total : summary.steps);
  summary.sim_time_s = world.time_s();
  summary.metrics = world_metrics(world);
  const auto note_write_error = [&summary](const WriteError& failure) {
    if (summary.outcome != "error") summary.message = failure.what();
    summary.outcome = "error";
  };
  try {
    if (pipeline_set) pipeline_set->finish(world, summary.metrics);
  } catch (const WriteError& failure) {
    note_write_error(failure);
  }
  // A pipeline's "timeout" means the run reached its end without a verdict; a run cut short by a
  // signal or an error did not, so the verdict says what happened instead.
  if (summary.outcome != "ok" && summary.metrics.contains("outcome") &&
      summary.metrics["outcome"] == "timeout") {
    summary.metrics["outcome"] = summary.outcome;
  }
  try {
    if (sensor_set) summary.frames = sensor_set->finish();
  } catch (const WriteError& failure) {
    note_write_error(failure);
  }
  for (const auto& [kind, count] : world.warnings().counts()) summary.warnings[kind] = count;
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  recorder.finish(summary);
  return summary;
}

}  // namespace vtr
