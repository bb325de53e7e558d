#include "sensors/camera_sensor.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "engine/air_mass.h"
#include "engine/array_io.h"
#include "engine/atmosphere.h"
#include "engine/input_error.h"
#include "engine/number_format.h"
#include "engine/rotation.h"
#include "engine/yaml_json.h"
#include "interfaces/units.h"
#include "sensors/planck_band.h"
#include "sensors/png_encoder.h"

namespace vtr {
namespace {

constexpr int kLeft = 0;
constexpr int kRight = 1;

std::uint32_t pattern_code(const std::string& type) {
  if (type == "checker") return kPatternChecker;
  if (type == "random_shapes") return kPatternRandomShapes;
  return kPatternNone;
}

cv::Mat to_cv(const Eigen::MatrixXd& m) {
  cv::Mat out(static_cast<int>(m.rows()), static_cast<int>(m.cols()), CV_64F);
  for (int r = 0; r < m.rows(); ++r)
    for (int c = 0; c < m.cols(); ++c) out.at<double>(r, c) = m(r, c);
  return out;
}

}  // namespace

void add_shading_materials_and_lighting(const SensorRuntime& runtime, double band_lo_m,
                                        double band_hi_m, RenderViewRequest& request) {
  const Scenario& scenario = runtime.scenario;
  const EnvironmentSpec& env = scenario.environment;
  for (const auto& material_name : runtime.material_names) {
    const MaterialSpec& m = scenario.materials.at(material_name);
    RenderMaterial r;
    r.albedo_rgb = m.color_rgb.cast<float>();
    r.specular = static_cast<float>(m.specular);
    r.shininess = static_cast<float>(m.shininess);
    r.pattern = pattern_code(m.pattern.type);
    r.pattern_size_m = static_cast<float>(m.pattern.type == "checker" ? m.pattern.square_m
                                                                      : m.pattern.feature_size_m);
    r.pattern_seed = static_cast<std::uint32_t>(m.pattern.seed);
    // What leaves the surface in the band: its emission and the sky it reflects (grey, diffuse).
    r.ir_radiance = static_cast<float>(ir_scene_radiance(
        m.temperature_k, m.emissivity, env.sky_temperature_k, 1.0, 0.0, band_lo_m, band_hi_m));
    // A pattern's paints differ in emissivity too: linearly from (1 - contrast) eps at pattern
    // level 0 to eps at level 1 (random shapes span 0.08..1, the checker 0.15 and 1).
    r.ir_radiance_dark = static_cast<float>(
        ir_scene_radiance(m.temperature_k, m.emissivity * (1.0 - m.pattern.emissivity_contrast),
                          env.sky_temperature_k, 1.0, 0.0, band_lo_m, band_hi_m));
    request.materials.push_back(r);
  }
  const double az = env.lighting.sun_azimuth_deg * kPi / 180;
  const double el = env.lighting.sun_elevation_deg * kPi / 180;
  request.lighting.sun_direction_W = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                      std::sin(el)};
  request.lighting.sun_irradiance_wpm2 = env.lighting.sun_irradiance_wpm2;
  request.lighting.ambient_fraction = env.lighting.ambient_fraction;
}

CameraSensor::CameraSensor(const SensorSpec& spec, const World& world, SensorRuntime& runtime)
    : name_(spec.name),
      params_(spec.params.get<CameraParams>()),
      runtime_(runtime),
      noise_stream_(runtime.scenario.seed, "sensor/" + spec.name + "/noise") {
  body_ = mount_body(world, name_, params_.mount_entity);
  const Scenario& scenario = runtime.scenario;
  const double dt_s = scenario.physics.dt_s;
  mount_left_.p_BM_m = params_.mount_xyz_m;
  mount_left_.R_BM = quaternion_from_rpy_deg(params_.mount_rpy_deg);
  mount_right_ = mount_left_;
  // The right camera sits at -baseline along the mount's y (mount frame: x boresight, y left).
  mount_right_.p_BM_m += mount_left_.R_BM * Eigen::Vector3d(0.0, -params_.stereo.baseline_m, 0.0);
  stride_ = std::llround(1.0 / (params_.rate_hz * dt_s));
  if (params_.stereo.enabled) skew_steps_ = std::llround(params_.stereo.trigger_skew_s / dt_s);

  output_ = pinhole_from_fov(params_.width, params_.height, params_.fov_horizontal_deg * kPi / 180);
  output_.near_m = params_.near_m;
  output_.far_m = params_.far_m;
  render_camera_ = covering_render_camera(output_, params_.distortion);
  remap_ = std::make_unique<DistortionRemap>(output_, params_.distortion, render_camera_);

  const bool visible = params_.band == "visible";
  const double band_lo_m = params_.ir.band_lo_um * 1e-6, band_hi_m = params_.ir.band_hi_um * 1e-6;
  const EnvironmentSpec& env = scenario.environment;
  RenderViewRequest request;
  request.camera = render_camera_;
  request.channels =
      kRangeSensorChannels | kRenderDepth | (visible ? kRenderColor : kRenderIrRadiance);
  request.layers = params_.stereo.enabled && skew_steps_ == 0 ? 2 : 1;
  request.antialias_samples = params_.antialias_samples;
  add_shading_materials_and_lighting(runtime, band_lo_m, band_hi_m, request);
  // What the camera sees where nothing is hit: a uniform sky (EO: radiance L gives a horizontal
  // surface the irradiance pi L) or the sky's LWIR emission.
  if (visible) {
    background_radiance_ = env.lighting.ambient_fraction * env.lighting.sun_irradiance_wpm2 / kPi;
    request.background_rgb = Eigen::Vector3d::Constant(background_radiance_);
  } else {
    background_radiance_ = planck_band_radiance(env.sky_temperature_k, band_lo_m, band_hi_m);
    request.background_ir = background_radiance_;
  }
  const std::size_t view = runtime.add_render_view(request);
  if (request.layers == 2) {
    pair_jobs_ = {{view, Eigen::Isometry3d::Identity(), &rendered_[kLeft], 0},
                  {view, Eigen::Isometry3d::Identity(), &rendered_[kRight], 1}};
  }
  left_jobs_ = {{view, Eigen::Isometry3d::Identity(), &rendered_[kLeft], 0}};
  right_jobs_ = {{view, Eigen::Isometry3d::Identity(), &rendered_[kRight], 0}};

  extinction_per_m_ = env.atmosphere.extinction_per_km / 1000.0;
  if (!visible) {
    // The path's own emission at the air temperature where the camera flies (the world frame's
    // altitude when a tanker flies it, see engine/air_mass.h).
    const auto air = world.port<AirMass>("air");
    const Eigen::Vector3d p_W = world.state(body_).pose().translation();
    const double air_temperature_k = air ? air->properties(p_W).temperature_k
                                         : isa_air(std::clamp(p_W.z(), 0.0, 20000.0)).temperature_k;
    air_radiance_ = planck_band_radiance(air_temperature_k, band_lo_m, band_hi_m);
  }
  EoOptics optics;
  optics.exposure_s = params_.exposure_s;
  optics.f_number = params_.f_number;
  optics.pixel_pitch_m = params_.optics.pixel_pitch_um * 1e-6;
  optics.quantum_efficiency = params_.optics.quantum_efficiency;
  optics.wavelength_m = params_.optics.wavelength_nm * 1e-9;
  optics.transmission = params_.optics.transmission;
  electrons_per_radiance_ = electrons_per_radiance(optics);
  const CameraNoiseParams& n = params_.noise;
  transfer_ = {n.read_sigma_e, n.full_well_e, n.shot_noise, n.prnu,
               n.dsnu_e,       n.bit_depth,   n.enabled};
  ir_counts_.gain_counts_per_radiance = params_.ir.gain_counts_per_radiance;
  ir_counts_.offset_counts = params_.ir.offset_counts;
  ir_counts_.netd_k = n.netd_k;
  ir_counts_.band_lo_m = band_lo_m;
  ir_counts_.band_hi_m = band_hi_m;
  ir_counts_.enabled = n.enabled;
  if (visible) {
    RandomStream defects(scenario.seed, "sensor/" + name_ + "/defects");
    const std::size_t pixels = static_cast<std::size_t>(params_.width) * params_.height;
    maps_[kLeft] = draw_photon_transfer_maps(pixels, transfer_, defects);
    if (params_.stereo.enabled)
      maps_[kRight] = draw_photon_transfer_maps(pixels, transfer_, defects);
  }

  frame_.band = params_.band;
  frame_.stereo = params_.stereo.enabled;
  StereoCalibration& cal = frame_.calibration;
  cal.width = params_.width;
  cal.height = params_.height;
  cal.K1 = opencv_camera_matrix(output_);
  cal.K2 = cal.K1;
  for (int i = 0; i < 5; ++i) cal.D1[i] = params_.distortion[static_cast<std::size_t>(i)];
  cal.D2 = cal.D1;
  cal.R = Eigen::Matrix3d::Identity();
  // X_right = X_left + T: the right optical centre is at +baseline along the left's optical x.
  cal.T = params_.stereo.enabled ? Eigen::Vector3d(-params_.stereo.baseline_m, 0, 0)
                                 : Eigen::Vector3d::Zero();
  outputs_.publish(&frame_);
  outputs_.publish(&truth_);
  if (params_.record) {
    frame_dir_ = runtime.run_dir + "/frames/" + name_;
    std::filesystem::create_directories(frame_dir_);
    write_meta();
    write_calibration();
    index_ = std::make_unique<StreamedFile>(frame_dir_ + "/index.csv");
    index_->stream() << "seq,t_s,t_right_s,x_m,y_m,z_m,qw,qx,qy,qz,left_png,right_png,depth_npy,"
                        "object_id_npy\n";
  }
}

void CameraSensor::snapshot_bodies(const World& world) {
  truth_.body_poses_W.resize(world.body_count());
  for (std::size_t i = 0; i < world.body_count(); ++i)
    truth_.body_poses_W[i] = world.state(i).pose();
}

bool CameraSensor::due_at(std::int64_t step) const {
  const std::int64_t phase = step % stride_;
  return phase == 0 || (skew_steps_ > 0 && phase == skew_steps_);
}

void CameraSensor::capture(const World& world) {
  const Eigen::Isometry3d X_WB = world.state(body_).pose();
  if (!pair_jobs_.empty()) {
    X_WL_ = optical_pose_in_world(X_WB, mount_left_);
    pair_jobs_[0].X_WC = X_WL_;
    pair_jobs_[1].X_WC = optical_pose_in_world(X_WB, mount_right_);
    runtime_.render_views(world, pair_jobs_);
    left_stamp_s_ = world.time_s();
    snapshot_bodies(world);
    expose(rendered_[kLeft], frame_.left, &truth_.radiance);
    expose(rendered_[kRight], frame_.right, nullptr);
    frame_.stamp_right_s = world.time_s();
    publish(world);
    return;
  }
  if (!right_pending_) {
    X_WL_ = optical_pose_in_world(X_WB, mount_left_);
    left_jobs_[0].X_WC = X_WL_;
    runtime_.render_views(world, left_jobs_);
    left_stamp_s_ = world.time_s();
    snapshot_bodies(world);
    expose(rendered_[kLeft], frame_.left, &truth_.radiance);
    if (params_.stereo.enabled) {
      right_pending_ = true;  // the right image follows skew_steps_ later
      return;
    }
    publish(world);
    return;
  }
  right_jobs_[0].X_WC = optical_pose_in_world(X_WB, mount_right_);
  runtime_.render_views(world, right_jobs_);
  expose(rendered_[kRight], frame_.right, nullptr);
  frame_.stamp_right_s = world.time_s();
  right_pending_ = false;
  publish(world);
}

void CameraSensor::expose(const IdealRangeImage& rendered, CameraImage& image,
                          std::vector<float>* radiance) {
  const bool visible = params_.band == "visible";
  const int channels = visible ? 3 : 1;
  const std::size_t n_render = rendered.range_m.size();
  const std::size_t n_out = static_cast<std::size_t>(params_.width) * params_.height;
  const bool is_left = &image == &frame_.left;
  // Ideal radiance at the camera: the surface's attenuated by the path (plus, in the LWIR, the
  // path's own emission).
  scratch_radiance_.resize(n_render * channels);
  for (std::size_t i = 0; i < n_render; ++i) {
    const float r = rendered.range_m[i];
    const bool hit = rendered.object_id[i] != 0;
    const double tau = hit ? std::exp(-extinction_per_m_ * r) : 1.0;
    // Where nothing was hit the renderer drew the sky (and, with antialiasing, edges blended
    // with it): take it as drawn.
    if (visible) {
      for (int k = 0; k < 3; ++k) {
        const float c = rendered.color_rgb[3 * i + k];
        scratch_radiance_[3 * i + k] = hit ? static_cast<float>(tau * c) : c;
      }
    } else {
      const float c = rendered.ir_radiance[i];
      scratch_radiance_[i] = hit ? static_cast<float>(tau * c + (1.0 - tau) * air_radiance_) : c;
    }
  }
  scratch_distorted_.resize(n_out * channels);
  remap_->apply_linear(scratch_radiance_.data(), channels, scratch_distorted_.data());
  if (radiance != nullptr) *radiance = scratch_distorted_;
  image.width = params_.width;
  image.height = params_.height;
  image.channels = channels;
  if (visible) {
    image.bit_depth = 8;
    scratch_electrons_.resize(scratch_distorted_.size());
    for (std::size_t i = 0; i < scratch_distorted_.size(); ++i) {
      scratch_electrons_[i] = static_cast<float>(scratch_distorted_[i] * electrons_per_radiance_);
    }
    photon_transfer_stage(scratch_electrons_, 3, transfer_, maps_[is_left ? kLeft : kRight],
                          noise_stream_, scratch_dn_);
    dn_to_srgb8(scratch_dn_, transfer_.bit_depth, image.pixels8);
    image.pixels16.clear();
  } else {
    image.bit_depth = 16;
    ir_counts_stage(scratch_distorted_, ir_counts_, noise_stream_, image.pixels16);
    image.pixels8.clear();
  }
  if (is_left) {
    truth_.width = params_.width;
    truth_.height = params_.height;
    truth_.channels = channels;
    truth_.depth_z_m.resize(n_out);
    truth_.object_id.resize(n_out);
    remap_->apply_nearest(rendered.depth_z_m.data(), 1, truth_.depth_z_m.data());
    remap_->apply_nearest(rendered.object_id.data(), 1, truth_.object_id.data());
  }
}

void CameraSensor::publish(const World& world) {
  frame_.sequence = frames_;
  truth_.sequence = frames_;
  frame_.stamp_s = left_stamp_s_;
  if (!params_.stereo.enabled) frame_.stamp_right_s = left_stamp_s_;
  const Eigen::Quaterniond q = w_positive(Eigen::Quaterniond(X_WL_.linear()));
  frame_.p_WS_m = {X_WL_.translation().x(), X_WL_.translation().y(), X_WL_.translation().z()};
  frame_.q_WS_wxyz = {q.w(), q.x(), q.y(), q.z()};
  if (params_.stereo.enabled) {
    const Eigen::Isometry3d X_WR = optical_pose_in_world(world.state(body_).pose(), mount_right_);
    const Eigen::Quaterniond qr = w_positive(Eigen::Quaterniond(X_WR.linear()));
    truth_.p_WR_m = {X_WR.translation().x(), X_WR.translation().y(), X_WR.translation().z()};
    truth_.q_WR_wxyz = {qr.w(), qr.x(), qr.y(), qr.z()};
  }
  if (records(frames_)) record();
  ++frames_;
}

Eigen::Isometry3d CameraSensor::pose_in_world(const World& world) const {
  return optical_pose_in_world(world.state(body_).pose(), mount_left_);
}

std::string CameraSensor::frame_file(std::uint64_t sequence, const std::string& suffix) const {
  return frame_dir_ + "/" + sequence_stem(sequence) + suffix;
}

void CameraSensor::record() {
  const std::string stem = sequence_stem(frame_.sequence);
  const std::string base = frame_file(frame_.sequence, "");
  const auto image_png = [](const CameraImage& image) {
    return image.bit_depth == 16 ? png16_gray_bytes(image.pixels16, image.width, image.height)
                                 : png_bytes(image.pixels8, image.width, image.height, 3);
  };
  write_file_atomic(base + "_left.png", image_png(frame_.left));
  if (frame_.stereo) write_file_atomic(base + "_right.png", image_png(frame_.right));
  write_file_atomic(base + "_depth.npy",
                    npy_float32_bytes(truth_.depth_z_m, truth_.height, truth_.width));
  write_file_atomic(base + "_object_id.npy",
                    npy_uint32_bytes(truth_.object_id, truth_.height, truth_.width));
  std::ostream& out = index_->stream();
  out << frame_.sequence << ',' << format_number(frame_.stamp_s) << ','
      << format_number(frame_.stamp_right_s);
  for (double v : frame_.p_WS_m) out << ',' << format_number(v);
  for (double v : frame_.q_WS_wxyz) out << ',' << format_number(v);
  out << ',' << stem << "_left.png," << (frame_.stereo ? stem + "_right.png" : std::string()) << ','
      << stem << "_depth.npy," << stem << "_object_id.npy\n";
}

nlohmann::json mount_optical_pose_json(const SensorMount& mount, const std::string& body) {
  const Eigen::Isometry3d X_BS = optical_pose_in_world(Eigen::Isometry3d::Identity(), mount);
  const Eigen::Quaterniond q = w_positive(Eigen::Quaterniond(X_BS.linear()));
  return nlohmann::json{
      {"body", body},
      {"xyz_m", {X_BS.translation().x(), X_BS.translation().y(), X_BS.translation().z()}},
      {"q_wxyz", {q.w(), q.x(), q.y(), q.z()}},
      {"frame", "optical S: x right, y down, z forward"}};
}

void CameraSensor::write_meta() const {
  const auto pose_json = [&](const SensorMount& mount) {
    return mount_optical_pose_json(mount, params_.mount_entity);
  };
  const Eigen::Quaterniond q_BM = w_positive(mount_left_.R_BM);
  const Eigen::Matrix3d K = frame_.calibration.K1;
  nlohmann::json meta = {
      {"sensor", name_},
      {"type", "camera"},
      {"band", params_.band},
      {"stereo", params_.stereo.enabled},
      {"width", params_.width},
      {"height", params_.height},
      {"K", {K(0, 0), 0.0, K(0, 2), 0.0, K(1, 1), K(1, 2), 0.0, 0.0, 1.0}},
      {"K_convention", "OpenCV: pixel centres at integer coordinates"},
      {"distortion",
       {{"model", "opencv k1 k2 p1 p2 k3"},
        {"coefficients",
         std::vector<double>(params_.distortion.begin(), params_.distortion.end())}}},
      {"X_BM",
       {{"body", params_.mount_entity},
        {"xyz_m", {params_.mount_xyz_m.x(), params_.mount_xyz_m.y(), params_.mount_xyz_m.z()}},
        {"rpy_deg",
         {params_.mount_rpy_deg.x(), params_.mount_rpy_deg.y(), params_.mount_rpy_deg.z()}},
        {"q_wxyz", {q_BM.w(), q_BM.x(), q_BM.y(), q_BM.z()}},
        {"frame", "mount M: x along the boresight, y left, z up; rpy 0 looks along the body +x"}}},
      {"X_BS_left", pose_json(mount_left_)},
      {"units",
       {{"left_png", params_.band == "visible" ? "8-bit sRGB" : "16-bit counts"},
        {"depth_npy", "z-depth along the optical axis, m; 0 = background (left view)"},
        {"object_id_npy", "body index + 1; 0 = background (left view)"}}},
      {"params", yaml_to_json(emit_params(params_))}};
  if (params_.stereo.enabled) meta["X_BS_right"] = pose_json(mount_right_);
  write_file_atomic(frame_dir_ + "/meta.json", meta.dump(2) + "\n");
}

void CameraSensor::write_calibration() const {
  write_file_atomic(frame_dir_ + "/calibration.yaml",
                    calibration_yaml(frame_.calibration, params_.stereo.enabled));
}

std::string calibration_yaml(const StereoCalibration& c, bool stereo) {
  cv::FileStorage fs("calibration.yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY |
                                             cv::FileStorage::FORMAT_YAML);
  const cv::Size size(c.width, c.height);
  const cv::Mat K1 = to_cv(c.K1), D1 = to_cv(c.D1.transpose());
  fs << "image_size" << size << "K1" << K1 << "D1" << D1;
  if (stereo) {
    const cv::Mat K2 = to_cv(c.K2), D2 = to_cv(c.D2.transpose()), R = to_cv(c.R), T = to_cv(c.T);
    cv::Mat R1, R2, P1, P2, Q;
    cv::stereoRectify(K1, D1, K2, D2, size, R, T, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0);
    fs << "K2" << K2 << "D2" << D2 << "R" << R << "T" << T << "R1" << R1 << "R2" << R2 << "P1" << P1
       << "P2" << P2 << "Q" << Q;
  }
  return fs.releaseAndGetString();
}

void CameraSensor::finish() {
  if (index_) index_->commit();
}

void register_camera(Extensions& extensions) {
  ComponentType type;
  type.name = "camera";
  type.description = "EO or LWIR camera, mono or stereo (seed 003: 1280x960 EO, 1024x768 IR)";
  declare_params<CameraParams>(type, camera_preset("eo_gt1290c"));
  type.outputs = {OutputKind<StereoCameraFrame>::name, OutputKind<CameraTruth>::name};
  type.create_sensor = [](const SensorSpec& spec, const World& world, SensorRuntime& runtime) {
    return std::make_unique<CameraSensor>(spec, world, runtime);
  };
  extensions.sensors.add(std::move(type));
}

}  // namespace vtr
