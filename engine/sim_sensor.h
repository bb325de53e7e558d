// What the runner needs from a simulated sensor, and what a sensor may use from the run.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/render/range_renderer.h"
#include "engine/scenario.h"
#include "engine/world.h"

namespace vtr {

/// A sensor instance of one run.
class SimSensor {
 public:
  virtual ~SimSensor() = default;
  /// The sensor's scenario name.
  virtual const std::string& name() const = 0;
  /// Physics steps between two frames (rate_hz divides 1/dt_s).
  virtual std::int64_t stride_steps() const = 0;
  /// Takes one frame of the world as it is now (and records it if asked to).
  virtual void capture(const World& world) = 0;
  /// Completes the sensor's files (index.csv, ...). Called once, also after a failed run.
  virtual void finish() = 0;
  /// Frames taken so far.
  virtual std::uint64_t frame_count() const = 0;
};

/// Services of the run that sensors share.
struct SensorRuntime {
  const Scenario& scenario;                      ///< the resolved scenario
  std::string run_dir;                           ///< run directory (frames go below it)
  std::vector<std::string> material_names;       ///< renderer material index -> material name
  std::function<RangeRenderer&()> renderer;      ///< the shared range renderer (made on first use)
  std::function<void(const World&)> sync_scene;  ///< copies body poses into the renderer
};

}  // namespace vtr
