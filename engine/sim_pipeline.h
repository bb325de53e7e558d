// What the runner needs from a perception + control pipeline: the glue that feeds sensor frames
// to flight code, sends its commands to a model's port and judges the outcome.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <string>

#include "engine/scenario.h"
#include "engine/sim_sensor.h"
#include "engine/world.h"

namespace vtr {

/// A pipeline instance of one run.
class SimPipeline {
 public:
  virtual ~SimPipeline() = default;
  /// The pipeline's scenario name.
  virtual const std::string& name() const = 0;
  /// Called after every physics step, once the sensors due at this step have captured.
  virtual void after_step(World& world) = 0;
  /// True when the pipeline's task is over and the run may end before duration_s.
  virtual bool finished() const = 0;
  /// True when this pipeline's finishing ends the run by itself, whatever the others are doing
  /// (e.g. a dataset capture that has its frames). Default: the run ends when all have finished.
  virtual bool ends_run() const { return false; }
  /// Completes the pipeline's files. Returns metrics for summary.json "metrics". Called once,
  /// also after a failed run.
  virtual nlohmann::json finish(const World& world) = 0;
};

/// Services of the run that pipelines use.
struct PipelineRuntime {
  const Scenario& scenario;  ///< the resolved scenario
  std::string run_dir;       ///< run directory
  /// The run's sensor with this scenario name, or nullptr.
  std::function<SimSensor*(const std::string& name)> find_sensor;
};

}  // namespace vtr
