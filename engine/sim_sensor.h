// What the runner needs from a simulated sensor, and what a sensor may use from the run.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "engine/render/render_view.h"
#include "engine/scenario.h"
#include "engine/sensor_outputs.h"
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
  /// True when the sensor captures at physics step `step`: every stride_steps() by default; a
  /// stereo camera with a trigger skew also at the right image's step.
  virtual bool due_at(std::int64_t step) const { return step % stride_steps() == 0; }
  /// Takes one frame of the world as it is now (and records it if asked to); called at every
  /// step due_at() names.
  virtual void capture(const World& world) = 0;
  /// Completes the sensor's files (index.csv, ...). Called once, also after a failed run.
  virtual void finish() = 0;
  /// Frames completed (published) so far.
  virtual std::uint64_t frame_count() const = 0;
  /// Frames started so far: frame_count() plus one while a skewed stereo frame waits for its
  /// right image.
  virtual std::uint64_t frames_triggered() const { return frame_count(); }
  /// Time between two frames, seconds.
  virtual double period_s() const = 0;
  /// Pose of the sensor's optical frame (x right, y down, z forward) in the world now, metres.
  virtual Eigen::Isometry3d pose_in_world(const World& world) const = 0;
  /// True when the sensor writes frames to frames/NAME/ at all.
  virtual bool recording() const = 0;
  /// True when frame `sequence` is (or will be) written to frames/NAME/.
  virtual bool records(std::uint64_t sequence) const = 0;
  /// Path of a file of recorded frame `sequence`: frames/NAME/NNNNNN + suffix (e.g.
  /// "_overlay.png").
  virtual std::string frame_file(std::uint64_t sequence, const std::string& suffix) const = 0;
  /// The typed outputs, holding the latest frame of each kind (see engine/sensor_outputs.h).
  const SensorOutputs& outputs() const { return outputs_; }

 protected:
  SensorOutputs outputs_;  ///< filled by the sensor's constructor with its buffers
};

/// Services of the run that sensors share.
struct SensorRuntime {
  const Scenario& scenario;                 ///< the resolved scenario
  std::string run_dir;                      ///< run directory (frames go below it)
  std::vector<std::string> material_names;  ///< renderer material index -> material name
  /// Creates a view of the run's renderer for what the sensor needs (the renderer is made on
  /// first use); returns its handle. Throws RunFailure when no renderer has those channels.
  std::function<std::size_t(const RenderViewRequest& request)> add_render_view;
  /// Renders the jobs (views at their poses; a stereo pair in one call) of the world as it is now.
  std::function<void(const World& world, const std::vector<RenderViewJob>& jobs)> render_views;
};

}  // namespace vtr
