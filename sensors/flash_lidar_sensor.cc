#include "sensors/flash_lidar_sensor.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "engine/input_error.h"
#include "engine/number_format.h"
#include "engine/rotation.h"
#include "engine/yaml_json.h"
#include "interfaces/peregrine_codec.h"
#include "interfaces/pixel_ray.h"
#include "sensors/lidar_frame_io.h"

namespace vtr {
namespace {

std::string frame_stem(std::uint64_t seq) {
  return sequence_stem(seq);
}

std::unique_ptr<PeregrineCamera> make_camera_bridge(const std::string& sensor,
                                                    const FlashLidarParams& params,
                                                    std::uint64_t seed) {
  const PeregrineBridgeParams& b = params.bridge;
  if (!b.enabled()) return nullptr;
  PeregrineCameraConfig config;
  config.listen = {b.camera_address, static_cast<std::uint16_t>(b.camera_port)};
  if (b.host_port != 0)
    config.host = UdpEndpoint{b.host_address, static_cast<std::uint16_t>(b.host_port)};
  config.width = params.width;
  config.height = params.height;
  config.faults = {b.loss_probability, b.duplicate_probability, b.reorder_probability, b.delay_s,
                   b.delay_jitter_s};
  try {
    return std::make_unique<PeregrineCamera>(config,
                                             RandomStream(seed, "sensor/" + sensor + "/bridge"));
  } catch (const std::exception& e) {
    throw RunFailure("sensor '" + sensor + "': bridge: " + e.what());
  }
}

}  // namespace

FlashLidarSensor::FlashLidarSensor(const SensorSpec& spec, const World& world,
                                   SensorRuntime& runtime)
    : name_(spec.name),
      params_(spec.params.get<FlashLidarParams>()),
      geometry_(make_flash_lidar_geometry(params_)),
      runtime_(runtime),
      noise_stream_(runtime.scenario.seed, "sensor/" + spec.name + "/noise") {
  body_ = mount_body(world, name_, params_.mount_entity);
  mount_.p_BM_m = params_.mount_xyz_m;
  mount_.R_BM = quaternion_from_rpy_deg(params_.mount_rpy_deg);
  stride_ = std::llround(1.0 / (params_.rate_hz * runtime.scenario.physics.dt_s));
  RenderViewRequest request;
  request.camera = geometry_.render;
  request.channels = kRangeSensorChannels;
  render_jobs_ = {{runtime.add_render_view(request), Eigen::Isometry3d::Identity(), &rendered_, 0}};
  for (const auto& material_name : runtime.material_names) {
    const MaterialSpec& m = runtime.scenario.materials.at(material_name);
    materials_.push_back({m.reflectivity, m.retroreflective});
  }
  extinction_per_m_ = runtime.scenario.environment.atmosphere.extinction_per_km / 1000.0;
  RandomStream defect_stream(runtime.scenario.seed, "sensor/" + spec.name + "/defects");
  defects_ = draw_lidar_defects(static_cast<std::size_t>(params_.width) * params_.height,
                                params_.noise, defect_stream);
  init_lidar_frame(params_, geometry_, frame_, truth_);
  camera_ = make_camera_bridge(name_, params_, runtime.scenario.seed);
  outputs_.publish(&frame_);
  outputs_.publish(&truth_);
  if (params_.record) {
    frame_dir_ = runtime.run_dir + "/frames/" + name_;
    std::filesystem::create_directories(frame_dir_);
    write_meta();
    index_ = std::make_unique<StreamedFile>(frame_dir_ + "/index.csv");
    index_->stream()
        << "seq,t_s,x_m,y_m,z_m,qw,qx,qy,qz,range_npy,intensity_npy,range_png,intensity_png,pcd\n";
  }
}

void FlashLidarSensor::capture(const World& world) {
  const Eigen::Isometry3d X_WS = optical_pose_in_world(world.state(body_).pose(), mount_);
  render_jobs_[0].X_WC = X_WS;
  runtime_.render_views(world, render_jobs_);
  lidar_ideal_stage(rendered_, geometry_, params_, materials_, extinction_per_m_, amplitude_,
                    truth_);
  // The frame's LUT bias comes from a stream of its own (0 and no draw when disabled).
  const double lut_bias_m = lidar_lut_bias_m(params_.noise, runtime_.scenario.seed, name_, frames_);
  lidar_detection_stage(amplitude_, params_, defects_, noise_stream_, truth_, frame_, lut_bias_m);
  frame_.sequence = frames_;
  truth_.sequence = frames_;
  frame_.stamp_s = world.time_s();
  if (params_.publishes_wire_format()) round_to_peregrine_wire(frame_);
  const Eigen::Quaterniond q = w_positive(Eigen::Quaterniond(X_WS.linear()));
  frame_.p_WS_m = {X_WS.translation().x(), X_WS.translation().y(), X_WS.translation().z()};
  frame_.q_WS_wxyz = {q.w(), q.x(), q.y(), q.z()};
  if (records(frames_)) record(frame_);
  if (camera_) {
    camera_->poll(0);
    last_frame_sent_ = camera_->offer_frame(frame_);
  }
  ++frames_;
}

Eigen::Isometry3d FlashLidarSensor::pose_in_world(const World& world) const {
  return optical_pose_in_world(world.state(body_).pose(), mount_);
}

std::string FlashLidarSensor::frame_file(std::uint64_t sequence, const std::string& suffix) const {
  return frame_dir_ + "/" + frame_stem(sequence) + suffix;
}

void FlashLidarSensor::record(const FlashLidarFrame& f) {
  const std::string stem = frame_stem(f.sequence);
  const std::string base = frame_file(f.sequence, "");
  write_file_atomic(base + "_range.npy",
                    npy_float32_bytes(lidar_range_image(f), f.height, f.width));
  write_file_atomic(base + "_intensity.npy",
                    npy_float32_bytes(lidar_intensity_image(f), f.height, f.width));
  write_file_atomic(base + "_range.png", lidar_range_png(f, params_.max_range_m));
  write_file_atomic(base + "_intensity.png", lidar_intensity_png(f));
  std::vector<Eigen::Vector3d> points;
  std::vector<float> intensity;
  for (int row = 0; row < f.height; ++row) {
    for (int col = 0; col < f.width; ++col) {
      const std::size_t i = f.index(row, col);
      if (!f.is_valid(i)) continue;
      // The ray of a distorted pixel: undistort its centre, then scale by the measured range.
      const Eigen::Vector3d d = lidar_pixel_ray(row, col, f);
      points.push_back(static_cast<double>(f.range_m[i]) * d);
      intensity.push_back(f.intensity_counts[i]);
    }
  }
  write_file_atomic(base + ".pcd", pcd_binary_bytes(points, intensity));
  if (params_.record_udp) {
    PeregrineStreamConfig stream;
    stream.width = f.width;
    stream.height = f.height;
    std::string lines;
    for (const std::string& payload : packetize_peregrine_frame(f, stream))
      lines += base64_text(payload) + "\n";
    write_file_atomic(base + "_udp.b64", lines);
  }
  std::ostream& out = index_->stream();
  out << f.sequence << ',' << format_number(f.stamp_s);
  for (double v : f.p_WS_m) out << ',' << format_number(v);
  for (double v : f.q_WS_wxyz) out << ',' << format_number(v);
  out << ',' << stem << "_range.npy," << stem << "_intensity.npy," << stem << "_range.png," << stem
      << "_intensity.png," << stem << ".pcd\n";
}

void FlashLidarSensor::write_meta() const {
  const PinholeCamera& k = geometry_.sensor;
  // Both quaternions with w >= 0, as index.csv writes X_WS.
  const Eigen::Quaterniond q = w_positive(mount_.R_BM);
  const Eigen::Isometry3d X_BS = optical_pose_in_world(Eigen::Isometry3d::Identity(), mount_);
  const Eigen::Vector3d p_BS = X_BS.translation();
  const Eigen::Quaterniond q_BS = w_positive(Eigen::Quaterniond(X_BS.linear()));
  nlohmann::json meta = {
      {"sensor", name_},
      {"type", "flash_lidar"},
      {"width", params_.width},
      {"height", params_.height},
      {"K", {k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0}},
      {"distortion", {{"model", "radial_k1_k2"}, {"k1", params_.k1}, {"k2", params_.k2}}},
      // Two frames, two names: X_BM is the mount frame M in the body (x along the boresight,
      // y left, z up), X_BS the optical frame S (x right, y down, z forward) in the body, the
      // frame of index.csv's X_WS and of the dataset labels.
      {"X_BM",
       {{"body", params_.mount_entity},
        {"xyz_m", {params_.mount_xyz_m.x(), params_.mount_xyz_m.y(), params_.mount_xyz_m.z()}},
        {"rpy_deg",
         {params_.mount_rpy_deg.x(), params_.mount_rpy_deg.y(), params_.mount_rpy_deg.z()}},
        {"q_wxyz", {q.w(), q.x(), q.y(), q.z()}},
        {"frame", "mount M: x along the boresight, y left, z up; rpy 0 looks along the body +x"}}},
      {"X_BS",
       {{"body", params_.mount_entity},
        {"xyz_m", {p_BS.x(), p_BS.y(), p_BS.z()}},
        {"q_wxyz", {q_BS.w(), q_BS.x(), q_BS.y(), q_BS.z()}},
        {"frame", "optical S: x right, y down, z forward (the frame of X_WS in index.csv)"}}},
      {"pixel_model", "pinhole (seed 000 Eq. 1-2): pixel centres uniform in the image plane"},
      {"units", {{"range", "m"}, {"intensity", "12-bit counts"}, {"no_return", "NaN"}}},
      {"params", yaml_to_json(emit_params(params_))}};
  write_file_atomic(frame_dir_ + "/meta.json", meta.dump(2) + "\n");
}

void FlashLidarSensor::finish() {
  if (index_) index_->commit();
}

void register_flash_lidar(Extensions& extensions) {
  ComponentType type;
  type.name = "flash_lidar";
  type.description = "3-D flash LiDAR (seed 000 ASC 128x128, seed 002 Peregrine 32x128)";
  declare_params<FlashLidarParams>(type);
  type.outputs = {OutputKind<FlashLidarFrame>::name, OutputKind<FlashLidarTruth>::name};
  type.create_sensor = [](const SensorSpec& spec, const World& world, SensorRuntime& runtime) {
    return std::make_unique<FlashLidarSensor>(spec, world, runtime);
  };
  extensions.sensors.add(std::move(type));
}

}  // namespace vtr
