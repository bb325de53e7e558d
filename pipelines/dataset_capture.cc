#include "pipelines/dataset_capture.h"

#include "engine/input_error.h"
#include "pipelines/lidar_dataset_sample.h"

namespace vtr {
namespace {

class DatasetCapture final : public SimPipeline {
 public:
  DatasetCapture(const DatasetCaptureConfig& config, const PipelineRuntime& runtime,
                 const SimSensor& lidar, const FlashLidarFrame& frame, const FlashLidarTruth& truth)
      : config_(config), scenario_(runtime.scenario), lidar_(lidar), frame_(frame), truth_(truth) {}

  const std::string& name() const override { return name_; }

  void after_step(World& world) override {
    if (lidar_.frame_count() == frames_seen_ || finished()) return;
    frames_seen_ = lidar_.frame_count();
    if (frame_.sequence % config_.every != 0) return;
    DatasetSample sample = lidar_dataset_sample(frame_, truth_, config_.sensor, world, scenario_);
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
  const SimSensor& lidar_;
  const FlashLidarFrame& frame_;  // the sensor's "lidar_frame" output
  const FlashLidarTruth& truth_;  // its "lidar_truth" output
  std::uint64_t frames_seen_ = 0;
  std::uint64_t captured_ = 0;
};

}  // namespace

std::unique_ptr<SimPipeline> make_dataset_capture(const DatasetCaptureConfig& config,
                                                  const PipelineRuntime& runtime) {
  const SimSensor* lidar = runtime.find_sensor(config.sensor);
  const FlashLidarFrame* frame =
      lidar == nullptr ? nullptr : lidar->outputs().latest<FlashLidarFrame>();
  const FlashLidarTruth* truth =
      lidar == nullptr ? nullptr : lidar->outputs().latest<FlashLidarTruth>();
  if (frame == nullptr || truth == nullptr) {
    throw_option_error("--sensor", "the scenario has no sensor named '" + config.sensor +
                                       "' with flash-LiDAR frames and their truth");
  }
  return std::make_unique<DatasetCapture>(config, runtime, *lidar, *frame, *truth);
}

}  // namespace vtr
