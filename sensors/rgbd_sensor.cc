#include "sensors/rgbd_sensor.h"

#include <cmath>
#include <filesystem>

#include "engine/array_io.h"
#include "engine/number_format.h"
#include "engine/rotation.h"
#include "engine/yaml_json.h"
#include "interfaces/units.h"
#include "sensors/camera_distortion.h"
#include "sensors/camera_sensor.h"
#include "sensors/png_encoder.h"

namespace vtr {
namespace {

RgbdIntrinsics intrinsics_of(const PinholeCamera& camera) {
  return {camera.width, camera.height, opencv_camera_matrix(camera)};
}

void set_pose(const Eigen::Isometry3d& X, std::array<double, 3>& p, std::array<double, 4>& q) {
  const Eigen::Quaterniond r = w_positive(Eigen::Quaterniond(X.linear()));
  p = {X.translation().x(), X.translation().y(), X.translation().z()};
  q = {r.w(), r.x(), r.y(), r.z()};
}

nlohmann::json intrinsics_json(const RgbdIntrinsics& in) {
  const Eigen::Matrix3d& K = in.K;
  return {
      {"width", in.width}, {"height", in.height},
      {"fx", K(0, 0)},     {"fy", K(1, 1)},
      {"ppx", K(0, 2)},    {"ppy", K(1, 2)},
      {"model", "none"},   {"K", {K(0, 0), 0.0, K(0, 2), 0.0, K(1, 1), K(1, 2), 0.0, 0.0, 1.0}}};
}

}  // namespace

RgbdSensor::RgbdSensor(const SensorSpec& spec, const World& world, SensorRuntime& runtime)
    : name_(spec.name),
      params_(spec.params.get<RgbdParams>()),
      runtime_(runtime),
      color_stream_(runtime.scenario.seed, "sensor/" + spec.name + "/color_noise") {
  body_ = mount_body(world, name_, params_.mount_entity);
  const Scenario& scenario = runtime.scenario;
  const double dt_s = scenario.physics.dt_s;
  color_stride_ = std::llround(1.0 / (params_.color.rate_hz * dt_s));
  depth_stride_ = std::llround(1.0 / (params_.depth.rate_hz * dt_s));
  // Mount frame M: origin at the left IR imager (the depth origin), x boresight, y left, z up.
  mount_left_.p_BM_m = params_.mount_xyz_m;
  mount_left_.R_BM = quaternion_from_rpy_deg(params_.mount_rpy_deg);
  mount_right_ = mount_left_;
  mount_right_.p_BM_m += mount_left_.R_BM * Eigen::Vector3d(0.0, -params_.depth.baseline_m, 0.0);
  mount_color_ = mount_left_;
  mount_color_.p_BM_m += mount_left_.R_BM * params_.color.xyz_m;

  color_camera_ = pinhole_from_fov(params_.color.width, params_.color.height,
                                   params_.color.fov_horizontal_deg * kPi / 180);
  depth_camera_ = pinhole_from_fov(params_.depth.width, params_.depth.height,
                                   params_.depth.fov_horizontal_deg * kPi / 180);
  for (PinholeCamera* c : {&color_camera_, &depth_camera_}) {
    c->near_m = params_.near_m;
    c->far_m = params_.far_m;
  }

  const CameraIrParams ir;  // the shading request's LWIR band (no view here asks for it)
  const EnvironmentSpec& env = scenario.environment;
  RenderViewRequest color_request;
  color_request.camera = color_camera_;
  color_request.channels = kRangeSensorChannels | kRenderDepth | kRenderColor;
  add_shading_materials_and_lighting(runtime, ir.band_lo_um * 1e-6, ir.band_hi_um * 1e-6,
                                     color_request);
  // Where nothing is hit: the uniform sky of the camera (radiance L gives a horizontal surface
  // the irradiance pi L).
  color_request.background_rgb = Eigen::Vector3d::Constant(env.lighting.ambient_fraction *
                                                           env.lighting.sun_irradiance_wpm2 / kPi);
  RenderViewRequest depth_request = color_request;
  depth_request.camera = depth_camera_;
  // The passive image is needed only by the emitter-off texture test.
  depth_request.channels =
      kRangeSensorChannels | kRenderDepth | (params_.depth.emitter ? 0u : kRenderColor);
  depth_request.layers = 2;
  materials_ = depth_materials(depth_request.materials);
  const std::size_t color_view = runtime.add_render_view(color_request);
  const std::size_t depth_view = runtime.add_render_view(depth_request);
  color_jobs_ = {{color_view, Eigen::Isometry3d::Identity(), &color_render_, 0}};
  depth_jobs_ = {{depth_view, Eigen::Isometry3d::Identity(), &left_render_, 0},
                 {depth_view, Eigen::Isometry3d::Identity(), &right_render_, 1}};

  extinction_per_m_ = env.atmosphere.extinction_per_km / 1000.0;
  EoOptics optics;
  optics.exposure_s = params_.color.exposure_s;
  optics.f_number = params_.color.f_number;
  optics.pixel_pitch_m = params_.color.optics.pixel_pitch_um * 1e-6;
  optics.quantum_efficiency = params_.color.optics.quantum_efficiency;
  optics.wavelength_m = params_.color.optics.wavelength_nm * 1e-9;
  optics.transmission = params_.color.optics.transmission;
  electrons_per_radiance_ = electrons_per_radiance(optics);
  const CameraNoiseParams& n = params_.color.noise;
  transfer_ = {n.read_sigma_e, n.full_well_e, n.shot_noise, n.prnu,
               n.dsnu_e,       n.bit_depth,   n.enabled};
  RandomStream defects(scenario.seed, "sensor/" + name_ + "/defects");
  maps_ = draw_photon_transfer_maps(
      static_cast<std::size_t>(params_.color.width) * params_.color.height, transfer_, defects);

  frame_.depth_unit_m = params_.depth.depth_unit_m;
  frame_.baseline_m = params_.depth.baseline_m;
  frame_.color_intrinsics = intrinsics_of(color_camera_);
  frame_.depth_intrinsics = intrinsics_of(depth_camera_);
  // X_color = X_depth - p_DC: the colour centre in the depth optical frame, the imagers parallel.
  const Eigen::Matrix3d R_OM = optical_to_mount_rotation().transpose();
  frame_.R_color_depth = Eigen::Matrix3d::Identity();
  frame_.T_color_depth = -(R_OM * params_.color.xyz_m);
  color_frame_.band = "visible";
  color_frame_.stereo = false;
  color_frame_.calibration.width = params_.color.width;
  color_frame_.calibration.height = params_.color.height;
  color_frame_.calibration.K1 = frame_.color_intrinsics.K;
  color_frame_.calibration.K2 = frame_.color_intrinsics.K;
  outputs_.publish(&frame_);
  outputs_.publish(&color_frame_);
  outputs_.publish(&truth_);
  if (params_.record) {
    frame_dir_ = runtime.run_dir + "/frames/" + name_;
    std::filesystem::create_directories(frame_dir_);
    write_meta();
    index_ = std::make_unique<StreamedFile>(frame_dir_ + "/index.csv");
    index_->stream() << "stream,seq,t_s,x_m,y_m,z_m,qw,qx,qy,qz,file\n";
  }
}

void RgbdSensor::capture(const World& world) {
  const std::int64_t step = world.step_index();
  const Eigen::Isometry3d X_WB = world.state(body_).pose();
  if (step % color_stride_ == 0) capture_color(world, X_WB);
  if (step % depth_stride_ == 0) capture_depth(world, X_WB);
  frame_.sequence = publications_++;
}

void RgbdSensor::capture_color(const World& world, const Eigen::Isometry3d& X_WB) {
  const Eigen::Isometry3d X_WC = optical_pose_in_world(X_WB, mount_color_);
  color_jobs_[0].X_WC = X_WC;
  runtime_.render_views(world, color_jobs_);
  const std::size_t n = color_render_.depth_z_m.size();
  // Ideal radiance at the camera: the surface's attenuated by the path; the sky as drawn.
  truth_.radiance.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool hit = color_render_.object_id[i] != 0;
    const double tau = hit ? std::exp(-extinction_per_m_ * color_render_.range_m[i]) : 1.0;
    for (int k = 0; k < 3; ++k)
      truth_.radiance[3 * i + k] = static_cast<float>(tau * color_render_.color_rgb[3 * i + k]);
  }
  scratch_electrons_.resize(truth_.radiance.size());
  for (std::size_t i = 0; i < truth_.radiance.size(); ++i)
    scratch_electrons_[i] = static_cast<float>(truth_.radiance[i] * electrons_per_radiance_);
  photon_transfer_stage(scratch_electrons_, 3, transfer_, maps_, color_stream_, scratch_dn_);
  CameraImage& image = frame_.color;
  image.width = params_.color.width;
  image.height = params_.color.height;
  image.channels = 3;
  image.bit_depth = 8;
  dn_to_srgb8(scratch_dn_, transfer_.bit_depth, image.pixels8);
  frame_.color_sequence = color_frames_++;
  frame_.color_stamp_s = world.time_s();
  frame_.has_color = true;
  set_pose(X_WC, frame_.p_WC_m, frame_.q_WC_wxyz);

  truth_.sequence = frame_.color_sequence;
  truth_.width = image.width;
  truth_.height = image.height;
  truth_.channels = 3;
  truth_.depth_z_m = color_render_.depth_z_m;
  truth_.object_id = color_render_.object_id;
  truth_.body_poses_W.resize(world.body_count());
  for (std::size_t i = 0; i < world.body_count(); ++i)
    truth_.body_poses_W[i] = world.state(i).pose();
  color_frame_.sequence = frame_.color_sequence;
  color_frame_.stamp_s = color_frame_.stamp_right_s = frame_.color_stamp_s;
  color_frame_.left = image;
  color_frame_.p_WS_m = frame_.p_WC_m;
  color_frame_.q_WS_wxyz = frame_.q_WC_wxyz;

  if (records(frame_.color_sequence)) {
    const std::string file = sequence_stem(frame_.color_sequence) + "_color.png";
    write_file_atomic(frame_dir_ + "/" + file,
                      png_bytes(image.pixels8, image.width, image.height, 3));
    std::ostream& out = index_->stream();
    out << "color," << frame_.color_sequence << ',' << format_number(frame_.color_stamp_s);
    for (double v : frame_.p_WC_m) out << ',' << format_number(v);
    for (double v : frame_.q_WC_wxyz) out << ',' << format_number(v);
    out << ',' << file << '\n';
  }
}

void RgbdSensor::capture_depth(const World& world, const Eigen::Isometry3d& X_WB) {
  const Eigen::Isometry3d X_WL = optical_pose_in_world(X_WB, mount_left_);
  depth_jobs_[0].X_WC = X_WL;
  depth_jobs_[1].X_WC = optical_pose_in_world(X_WB, mount_right_);
  runtime_.render_views(world, depth_jobs_);
  // One stream per depth image: frame k's noise does not depend on the colour stream's draws.
  RandomStream stream(runtime_.scenario.seed,
                      "sensor/" + name_ + "/depth/" + std::to_string(depth_frames_));
  CameraImage& depth = frame_.depth;
  depth.width = params_.depth.width;
  depth.height = params_.depth.height;
  depth.channels = 1;
  depth.bit_depth = 16;
  d435_depth_image(left_render_, right_render_, depth_camera_, params_.depth, materials_, stream,
                   depth.pixels16, &reasons_);
  frame_.depth_sequence = depth_frames_++;
  frame_.depth_stamp_s = world.time_s();
  frame_.has_depth = true;
  set_pose(X_WL, frame_.p_WD_m, frame_.q_WD_wxyz);
  if (params_.align_depth_to_color) {
    CameraImage& aligned = frame_.aligned_depth;
    aligned.width = params_.color.width;
    aligned.height = params_.color.height;
    aligned.channels = 1;
    aligned.bit_depth = 16;
    align_depth_to_color(depth.pixels16, frame_.depth_intrinsics, frame_.color_intrinsics,
                         frame_.R_color_depth, frame_.T_color_depth, frame_.depth_unit_m,
                         aligned.pixels16);
    frame_.has_aligned = true;
  }
  if (records(frame_.depth_sequence)) {
    const std::string stem = sequence_stem(frame_.depth_sequence);
    std::ostream& out = index_->stream();
    const auto row = [&](const char* stream_name, const std::string& file) {
      out << stream_name << ',' << frame_.depth_sequence << ','
          << format_number(frame_.depth_stamp_s);
      for (double v : frame_.p_WD_m) out << ',' << format_number(v);
      for (double v : frame_.q_WD_wxyz) out << ',' << format_number(v);
      out << ',' << file << '\n';
    };
    write_file_atomic(frame_dir_ + "/" + stem + "_depth.png",
                      png16_gray_bytes(depth.pixels16, depth.width, depth.height));
    row("depth", stem + "_depth.png");
    if (frame_.has_aligned) {
      const CameraImage& a = frame_.aligned_depth;
      write_file_atomic(frame_dir_ + "/" + stem + "_aligned_depth.png",
                        png16_gray_bytes(a.pixels16, a.width, a.height));
      row("aligned_depth", stem + "_aligned_depth.png");
    }
  }
}

Eigen::Isometry3d RgbdSensor::pose_in_world(const World& world) const {
  return optical_pose_in_world(world.state(body_).pose(), mount_color_);
}

std::string RgbdSensor::frame_file(std::uint64_t sequence, const std::string& suffix) const {
  return frame_dir_ + "/" + sequence_stem(sequence) + suffix;
}

void RgbdSensor::write_meta() const {
  const auto pose_json = [&](const SensorMount& mount) {
    return mount_optical_pose_json(mount, params_.mount_entity);
  };
  const Eigen::Matrix3d& R = frame_.R_color_depth;
  const Eigen::Vector3d& T = frame_.T_color_depth;
  nlohmann::json meta = {
      {"sensor", name_},
      {"type", "rgbd"},
      {"preset", params_.preset},
      {"depth_unit_m", frame_.depth_unit_m},
      {"depth_scale", frame_.depth_unit_m},
      {"baseline_m", frame_.baseline_m},
      {"color_intrinsics", intrinsics_json(frame_.color_intrinsics)},
      {"depth_intrinsics", intrinsics_json(frame_.depth_intrinsics)},
      {"intrinsics_convention", "OpenCV / librealsense: pixel centres at integer coordinates"},
      {"depth_to_color_extrinsics",
       {{"rotation_row_major",
         {R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)}},
        {"translation_m", {T.x(), T.y(), T.z()}},
        {"convention", "X_color = R X_depth + T (rs2_extrinsics; rotation row-major here)"}}},
      {"X_BS_color", pose_json(mount_color_)},
      {"X_BS_depth", pose_json(mount_left_)},
      {"X_BS_right_ir", pose_json(mount_right_)},
      {"aligned_depth", params_.align_depth_to_color},
      {"units",
       {{"color_png", "8-bit sRGB"},
        {"depth_png",
         "16-bit z-depth along the optical axis in depth_unit_m counts; 0 = invalid (depth "
         "frame, origin the left IR imager)"},
        {"aligned_depth_png",
         "16-bit depth counts in the colour image's pixels (rs2::align); 0 = no depth"}}},
      {"params", yaml_to_json(emit_params(params_))}};
  write_file_atomic(frame_dir_ + "/meta.json", meta.dump(2) + "\n");
}

void RgbdSensor::finish() {
  if (index_) index_->commit();
}

void register_rgbd(Extensions& extensions) {
  ComponentType type;
  type.name = "rgbd";
  type.description =
      "RGB-D camera: colour imager + active-stereo depth pair (seed 001: Intel RealSense D435)";
  declare_params<RgbdParams>(type, rgbd_preset("d435"));
  type.outputs = {OutputKind<RgbdFrame>::name, OutputKind<StereoCameraFrame>::name,
                  OutputKind<CameraTruth>::name};
  type.create_sensor = [](const SensorSpec& spec, const World& world, SensorRuntime& runtime) {
    return std::make_unique<RgbdSensor>(spec, world, runtime);
  };
  extensions.sensors.add(std::move(type));
}

}  // namespace vtr
