// One headless run of a scenario: world, fixed-step loop, health checks, recording.
#pragma once

#include <atomic>
#include <functional>
#include <string>

#include "engine/extensions.h"
#include "engine/recorder.h"
#include "engine/render/range_renderer.h"
#include "engine/scenario.h"
#include "engine/sim_pipeline.h"
#include "engine/world.h"

namespace vtr {

/// How to run.
struct RunOptions {
  std::string run_dir;                      ///< created if missing; must not hold a finished run
  const std::atomic<bool>* stop = nullptr;  ///< set (e.g. by SIGINT) to end the run early
  /// Optional: called every ~1 % of the steps with last = false, and once more with last = true
  /// when the run has ended: with step == total for a complete run (also one that every pipeline
  /// finished early), else with the step where it stopped.
  std::function<void(std::int64_t step, std::int64_t total, bool last)> progress;
  /// Optional: pipelines added by the caller (not the scenario), stepped after the scenario's.
  std::function<std::vector<std::unique_ptr<SimPipeline>>(World&, const PipelineRuntime&)>
      extra_pipelines;
  /// Optional: makes the renderer the sensors' views use (default: OSMesa GL,
  /// make_gl_range_renderer; tests may pass the CPU ray caster).
  std::function<std::unique_ptr<RangeRenderer>()> make_renderer;
};

/// Runs the scenario to its end, to a runtime failure (outcome "error") or to a stop request
/// (outcome "interrupted"). Every file written is complete and readable in all three cases.
/// Throws std::runtime_error only for I/O failures of the run directory.
RunSummary run_scenario(const Scenario& scenario, const Extensions& extensions,
                        const RunOptions& options);

/// Throws RunFailure when a moving body holds NaN/Inf, was dropped by Bullet, or has left the
/// world bounds (checked after every step).
void check_world_health(const World& world, const WorldSpec& bounds);

/// Exit code for a summary: 0 ok, 1 error, 130 interrupted.
int exit_code_for(const RunSummary& summary);

}  // namespace vtr
