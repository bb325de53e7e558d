#include "pipelines/dataset_capture.h"

#include "engine/input_error.h"
#include "pipelines/lidar_dataset_sample.h"
#include "sensors/flash_lidar_sensor.h"

namespace vtr {
namespace {

class DatasetCapture final : public SimPipeline {
 public:
  DatasetCapture(const DatasetCaptureConfig& config, const PipelineRuntime& runtime,
                 const FlashLidarSensor& lidar)
      : config_(config), scenario_(runtime.scenario), lidar_(lidar) {}

  const std::string& name() const override { return name_; }

  void after_step(World& world) override {
    if (lidar_.frame_count() == frames_seen_ || finished()) return;
    frames_seen_ = lidar_.frame_count();
    const FlashLidarFrame& frame = lidar_.last_frame();
    if (frame.sequence % config_.every != 0) return;
    DatasetSample sample = lidar_dataset_sample(frame, config_.sensor, world, scenario_);
    sample.index = config_.first_index + captured_;
    sample.episode = config_.episode;
    sample.seed = config_.seed;
    sample.randomised = config_.randomised;
    config_.writer->write(sample);
    ++captured_;
    if (config_.on_sample) config_.on_sample(sample);
  }

  bool finished() const override { return captured_ >= config_.max_samples; }
  bool ends_run() const override { return true; }

  nlohmann::json finish(const World&) override { return {{"dataset_samples", captured_}}; }

 private:
  std::string name_ = "dataset_capture";
  DatasetCaptureConfig config_;
  const Scenario& scenario_;
  const FlashLidarSensor& lidar_;
  std::uint64_t frames_seen_ = 0;
  std::uint64_t captured_ = 0;
};

}  // namespace

std::unique_ptr<SimPipeline> make_dataset_capture(const DatasetCaptureConfig& config,
                                                  const PipelineRuntime& runtime) {
  const auto* lidar = dynamic_cast<const FlashLidarSensor*>(runtime.find_sensor(config.sensor));
  if (lidar == nullptr) {
    throw_option_error("--sensor",
                       "the scenario has no flash_lidar sensor named '" + config.sensor + "'");
  }
  return std::make_unique<DatasetCapture>(config, runtime, *lidar);
}

}  // namespace vtr
