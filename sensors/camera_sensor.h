// The EO / IR camera, mono or stereo, as a run-time sensor: mount, one-pass stereo render, ideal
// stage (radiance, path, distortion), noise stage (photon transfer or NETD), recording and the
// OpenCV calibration export.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/atomic_file.h"
#include "engine/extensions.h"
#include "engine/random_stream.h"
#include "sensors/camera_distortion.h"
#include "sensors/camera_params.h"
#include "sensors/camera_radiometry.h"
#include "sensors/sensor_mount.h"

namespace vtr {

/// One camera (pair) of a run. Publishes "camera_frame" (StereoCameraFrame) and "camera_truth".
class CameraSensor final : public SimSensor {
 public:
  /// Throws RunFailure if the mount body does not exist in the world.
  CameraSensor(const SensorSpec& spec, const World& world, SensorRuntime& runtime);

  const std::string& name() const override { return name_; }
  std::int64_t stride_steps() const override { return stride_; }
  bool due_at(std::int64_t step) const override;
  void capture(const World& world) override;
  void finish() override;
  std::uint64_t frame_count() const override { return frames_; }
  std::uint64_t frames_triggered() const override { return frames_ + (right_pending_ ? 1 : 0); }
  double period_s() const override { return 1.0 / params_.rate_hz; }
  Eigen::Isometry3d pose_in_world(const World& world) const override;
  bool recording() const override { return params_.record; }
  bool records(std::uint64_t sequence) const override {
    return params_.record && sequence % static_cast<std::uint64_t>(params_.record_every) == 0;
  }
  std::string frame_file(std::uint64_t sequence, const std::string& suffix) const override;
  /// The last completed frame (also the output "camera_frame").
  const StereoCameraFrame& last_frame() const { return frame_; }
  /// Its ground truth (also the output "camera_truth").
  const CameraTruth& last_truth() const { return truth_; }
  /// Resolved parameters.
  const CameraParams& params() const { return params_; }
  /// The pinhole model of the output images (vtr pixel-centre convention).
  const PinholeCamera& output_camera() const { return output_; }

 private:
  void render_and_expose(const World& world, int which);
  void expose(const IdealRangeImage& rendered, CameraImage& image, std::vector<float>* radiance);
  void publish(const World& world);
  void snapshot_bodies(const World& world);
  void record();
  void write_meta() const;
  void write_calibration() const;

  std::string name_;
  CameraParams params_;
  SensorRuntime& runtime_;
  std::size_t body_ = 0;
  SensorMount mount_left_, mount_right_;
  std::int64_t stride_ = 1;
  std::int64_t skew_steps_ = 0;
  PinholeCamera output_;
  PinholeCamera render_camera_;
  std::unique_ptr<DistortionRemap> remap_;
  std::vector<RenderViewJob> pair_jobs_;   // both layers in one pass (no skew)
  std::vector<RenderViewJob> left_jobs_;   // skewed: the left view alone
  std::vector<RenderViewJob> right_jobs_;  // skewed: the right view alone
  IdealRangeImage rendered_[2];
  double electrons_per_radiance_ = 0.0;
  double extinction_per_m_ = 0.0;
  double background_radiance_ = 0.0;  // sky radiance where nothing is hit, W m^-2 sr^-1
  double air_radiance_ = 0.0;         // IR path emission at the air temperature, W m^-2 sr^-1
  PhotonTransferParams transfer_;
  PhotonTransferMaps maps_[2];
  IrCountsParams ir_counts_;
  RandomStream noise_stream_;
  std::vector<float> scratch_radiance_, scratch_distorted_, scratch_electrons_;
  std::vector<std::uint16_t> scratch_dn_;
  StereoCameraFrame frame_;
  CameraTruth truth_;
  Eigen::Isometry3d X_WL_ = Eigen::Isometry3d::Identity();
  double left_stamp_s_ = 0.0;
  bool right_pending_ = false;
  std::uint64_t frames_ = 0;
  std::string frame_dir_;
  std::unique_ptr<StreamedFile> index_;
};

/// Appends to request.materials one RenderMaterial per renderer material of the run (albedo,
/// specular, pattern; the in-band LWIR radiance for a band of band_lo_m..band_hi_m metres) and
/// sets request.lighting from the scenario's sun and sky: what a shading view of any camera
/// (type: camera, type: rgbd) draws with.
void add_shading_materials_and_lighting(const SensorRuntime& runtime, double band_lo_m,
                                        double band_hi_m, RenderViewRequest& request);

/// meta.json's record of a sensor's optical frame S on its body: {body, xyz_m, q_wxyz (w >= 0),
/// frame}, X_BS of the mount (metres).
nlohmann::json mount_optical_pose_json(const SensorMount& mount, const std::string& body);

/// OpenCV FileStorage YAML of a calibration (K1, D1, K2, D2, R, T, image_size and, for a pair,
/// cv::stereoRectify's R1, R2, P1, P2, Q), as calibration.yaml holds it.
std::string calibration_yaml(const StereoCalibration& calibration, bool stereo);

/// Registers `type: camera`.
void register_camera(Extensions& extensions);

}  // namespace vtr
