#include "pipelines/dataset_capture.h"

#include <limits>

#include "engine/input_error.h"
#include "pipelines/camera_dataset_sample.h"
#include "pipelines/lidar_dataset_sample.h"
#include "sensors/camera_params.h"
#include "sensors/rgbd_params.h"

namespace vtr {
namespace {

class DatasetCapture final : public SimPipeline {
 public:
  using Sampler = std::function<DatasetSample(const World&)>;

  // `sequence` reads the sequence number of the sensor's latest frame; `sampler` labels it.
  DatasetCapture(const DatasetCaptureConfig& config, const SimSensor& sensor,
                 std::function<std::uint64_t()> sequence, Sampler sampler)
      : config_(config),
        sensor_(sensor),
        sequence_(std::move(sequence)),
        sampler_(std::move(sampler)) {}

  const std::string& name() const override { return name_; }

  void after_step(World& world) override {
    if (sensor_.frame_count() == frames_seen_ || finished()) return;
    frames_seen_ = sensor_.frame_count();
    if (sequence_() % config_.every != 0) return;
    DatasetSample sample = sampler_(world);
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
  const SimSensor& sensor_;
  std::function<std::uint64_t()> sequence_;
  Sampler sampler_;
  std::uint64_t frames_seen_ = 0;
  std::uint64_t captured_ = 0;
};

}  // namespace

std::unique_ptr<SimPipeline> make_dataset_capture(const DatasetCaptureConfig& config,
                                                  const PipelineRuntime& runtime,
                                                  const World& world) {
  const SimSensor* sensor = runtime.find_sensor(config.sensor);
  if (sensor != nullptr) {
    const FlashLidarFrame* frame = sensor->outputs().latest<FlashLidarFrame>();
    const FlashLidarTruth* truth = sensor->outputs().latest<FlashLidarTruth>();
    if (frame != nullptr && truth != nullptr) {
      const Scenario& scenario = runtime.scenario;
      const std::string name = config.sensor;
      return std::make_unique<DatasetCapture>(
          config, *sensor, [frame] { return frame->sequence; },
          [frame, truth, name, &scenario](const World& now) {
            return lidar_dataset_sample(*frame, *truth, name, now, scenario);
          });
    }
    const StereoCameraFrame* image = sensor->outputs().latest<StereoCameraFrame>();
    const CameraTruth* image_truth = sensor->outputs().latest<CameraTruth>();
    if (image != nullptr && image_truth != nullptr) {
      // The camera's mount entity is not labelled; its clip distances bound the silhouettes.
      std::string mount;
      double near_m = 0.0, far_m = std::numeric_limits<double>::infinity();
      for (const SensorSpec& spec : runtime.scenario.sensors) {
        if (spec.name != config.sensor) continue;
        if (spec.params.holds<CameraParams>()) {
          const CameraParams& p = spec.params.get<CameraParams>();
          mount = p.mount_entity, near_m = p.near_m, far_m = p.far_m;
        } else if (spec.params.holds<RgbdParams>()) {  // the colour imager's images
          const RgbdParams& p = spec.params.get<RgbdParams>();
          mount = p.mount_entity, near_m = p.near_m, far_m = p.far_m;
        }
      }
      // Labelled entities and their models, once per episode: the world as it starts.
      auto entities = std::make_shared<const std::vector<CameraLabelledEntity>>(
          camera_labelled_entities(world, runtime.scenario, mount));
      const std::string name = config.sensor;
      return std::make_unique<DatasetCapture>(
          config, *sensor, [image] { return image->sequence; },
          [image, image_truth, name, entities, near_m, far_m](const World& now) {
            return camera_dataset_sample(*image, *image_truth, name, *entities, now, near_m, far_m);
          });
    }
  }
  throw_option_error("--sensor", "the scenario has no sensor named '" + config.sensor +
                                     "' with flash-LiDAR or camera frames and their truth");
}

}  // namespace vtr
