// The RGB-D camera (`type: rgbd`, preset d435; issue 20 item 1, seed 001's RealSense D435) as a
// run-time sensor: a colour imager and an active-stereo IR pair on one unit, each stream at its
// own rate. The colour image goes through the camera's photon-transfer chain
// (sensors/camera_radiometry.h); the depth image through the D435 depth model
// (sensors/rgbd_depth_model.h) from a one-pass two-layer render of the IR imagers.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/atomic_file.h"
#include "engine/extensions.h"
#include "engine/random_stream.h"
#include "interfaces/rgbd_frame.h"
#include "sensors/camera_radiometry.h"
#include "sensors/rgbd_depth_model.h"
#include "sensors/rgbd_params.h"
#include "sensors/sensor_mount.h"

namespace vtr {

/// One RGB-D unit of a run. Publishes "rgbd_frame" (RgbdFrame), "camera_frame" (the colour
/// image as a mono StereoCameraFrame, so camera pipelines and datasets take it) and
/// "camera_truth" (the colour image's truth). The runner's frame period is the depth stream's;
/// frame_count() counts publications (a new colour or depth image, or both at one step).
class RgbdSensor final : public SimSensor {
 public:
  /// Throws RunFailure if the mount body does not exist in the world.
  RgbdSensor(const SensorSpec& spec, const World& world, SensorRuntime& runtime);

  const std::string& name() const override { return name_; }
  std::int64_t stride_steps() const override { return depth_stride_; }
  bool due_at(std::int64_t step) const override {
    return step % color_stride_ == 0 || step % depth_stride_ == 0;
  }
  void capture(const World& world) override;
  void finish() override;
  std::uint64_t frame_count() const override { return publications_; }
  std::uint64_t frames_triggered() const override { return depth_frames_; }
  double period_s() const override { return 1.0 / params_.depth.rate_hz; }
  /// The colour optical frame in the world (what camera overlays project into).
  Eigen::Isometry3d pose_in_world(const World& world) const override;
  bool recording() const override { return params_.record; }
  bool records(std::uint64_t sequence) const override {
    return params_.record && sequence % static_cast<std::uint64_t>(params_.record_every) == 0;
  }
  std::string frame_file(std::uint64_t sequence, const std::string& suffix) const override;
  /// The latest frame (also the output "rgbd_frame").
  const RgbdFrame& last_frame() const { return frame_; }
  /// Why each pixel of the latest depth image is invalid (DepthPixelReason), depth pixels.
  const std::vector<std::uint8_t>& last_depth_reasons() const { return reasons_; }
  /// The colour truth (also the output "camera_truth").
  const CameraTruth& last_truth() const { return truth_; }
  /// Resolved parameters.
  const RgbdParams& params() const { return params_; }
  /// The pinhole of the colour and of the depth stream (vtr pixel-centre convention).
  const PinholeCamera& color_camera() const { return color_camera_; }
  const PinholeCamera& depth_camera() const { return depth_camera_; }

 private:
  void capture_color(const World& world, const Eigen::Isometry3d& X_WB);
  void capture_depth(const World& world, const Eigen::Isometry3d& X_WB);
  void write_meta() const;

  std::string name_;
  RgbdParams params_;
  SensorRuntime& runtime_;
  std::size_t body_ = 0;
  SensorMount mount_color_, mount_left_, mount_right_;
  std::int64_t color_stride_ = 1, depth_stride_ = 1;
  PinholeCamera color_camera_, depth_camera_;
  std::vector<RenderViewJob> color_jobs_, depth_jobs_;
  IdealRangeImage color_render_, left_render_, right_render_;
  std::vector<DepthMaterial> materials_;
  double electrons_per_radiance_ = 0.0;
  double extinction_per_m_ = 0.0;
  PhotonTransferParams transfer_;
  PhotonTransferMaps maps_;
  RandomStream color_stream_;
  std::vector<float> scratch_electrons_;
  std::vector<std::uint16_t> scratch_dn_;
  std::vector<std::uint8_t> reasons_;
  RgbdFrame frame_;
  StereoCameraFrame color_frame_;
  CameraTruth truth_;
  std::uint64_t publications_ = 0, color_frames_ = 0, depth_frames_ = 0;
  std::string frame_dir_;
  std::unique_ptr<StreamedFile> index_;
};

/// Registers `type: rgbd`.
void register_rgbd(Extensions& extensions);

}  // namespace vtr
