// The flash LiDAR as a run-time sensor: mount, render, measurement model, recording.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "engine/atomic_file.h"
#include "engine/extensions.h"
#include "engine/random_stream.h"
#include "sensors/flash_lidar_model.h"
#include "sensors/peregrine_camera.h"
#include "sensors/sensor_mount.h"

namespace vtr {

/// One flash LiDAR of a run. Buffers are allocated once; capture() allocates nothing unless the
/// frame is recorded.
class FlashLidarSensor final : public SimSensor {
 public:
  /// Throws RunFailure if the mount body does not exist in the world.
  FlashLidarSensor(const SensorSpec& spec, const World& world, SensorRuntime& runtime);

  const std::string& name() const override { return name_; }
  std::int64_t stride_steps() const override { return stride_; }
  void capture(const World& world) override;
  void finish() override;
  std::uint64_t frame_count() const override { return frames_; }

  double period_s() const override { return 1.0 / params_.rate_hz; }
  Eigen::Isometry3d pose_in_world(const World& world) const override;
  bool recording() const override { return params_.record; }
  bool records(std::uint64_t sequence) const override {
    return params_.record && sequence % static_cast<std::uint64_t>(params_.record_every) == 0;
  }
  std::string frame_file(std::uint64_t sequence, const std::string& suffix) const override;
  /// The last frame taken (also published as output "lidar_frame").
  const FlashLidarFrame& last_frame() const { return frame_; }
  /// Its ground truth (also published as output "lidar_truth").
  const FlashLidarTruth& last_truth() const { return truth_; }
  /// Resolved parameters.
  const FlashLidarParams& params() const { return params_; }
  /// The Peregrine camera on UDP (sensors/peregrine_camera.h) when `bridge` is configured, else
  /// null. Each captured frame is offered to it (sent when the host asked for frames).
  PeregrineCamera* camera_bridge() { return camera_.get(); }
  /// True when the last captured frame was sent over the bridge.
  bool last_frame_sent() const { return last_frame_sent_; }

 private:
  void record(const FlashLidarFrame& frame);
  void write_meta() const;

  std::string name_;
  FlashLidarParams params_;
  FlashLidarGeometry geometry_;
  SensorMount mount_;
  std::size_t body_ = 0;
  std::int64_t stride_ = 1;
  SensorRuntime& runtime_;
  std::vector<RenderViewJob> render_jobs_;  // the one view, its pose set per frame
  std::vector<LidarMaterial> materials_;
  double extinction_per_m_ = 0.0;
  RandomStream noise_stream_;
  LidarDefectMaps defects_;
  IdealRangeImage rendered_;
  std::vector<float> amplitude_;
  FlashLidarFrame frame_;
  FlashLidarTruth truth_;
  std::uint64_t frames_ = 0;
  std::string frame_dir_;
  std::unique_ptr<StreamedFile> index_;
  std::unique_ptr<PeregrineCamera> camera_;  // the bridge, if any
  bool last_frame_sent_ = false;
};

/// Registers `type: flash_lidar`.
void register_flash_lidar(Extensions& extensions);

}  // namespace vtr
