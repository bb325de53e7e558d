#include "pipelines/stereo_pose_pipeline.h"

#include <opencv2/core.hpp>

#include <cmath>
#include <memory>
#include <optional>

#include "engine/atomic_file.h"
#include "engine/input_error.h"
#include "engine/number_format.h"
#include "engine/random_stream.h"
#include "engine/rotation.h"
#include "interfaces/units.h"
#include "perception/stereo_cloud.h"
#include "perception/stereo_rectifier.h"
#include "pipelines/entity_surface.h"
#include "pipelines/estimate_log.h"
#include "pipelines/pipeline_config.h"
#include "pipelines/pose_error.h"
#include "sensors/camera_params.h"

namespace vtr {

void visit_params(ParamVisitor& v, StereoPoseParams& p) {
  v.sensor("sensor", p.sensor, {OutputKind<StereoCameraFrame>::name},
           "the stereo camera whose frames are used");
  if (v.parsing()) {
    for (const SensorSpec& sensor : v.scenario()->sensors) {
      if (sensor.name != p.sensor || !sensor.params.holds<CameraParams>()) continue;
      v.require(sensor.params.get<CameraParams>().stereo.enabled, "sensor",
                "sensor '" + p.sensor + "' is a mono camera; stereo_pose needs a `stereo:` pair");
    }
  }
  v.entity("receiver", p.receiver, {}, "the receiver whose pose is estimated");
  v.entity("tanker", p.tanker, {}, "the body carrying the cameras (its attitude seeds ICP)");
  v.vector3("imu_xyz_m", p.imu_xyz_m, "m",
            "receiver IMU point in its body frame: where errors are measured (seed 003 Sec. 4.1)");
  v.vector3("expected_xyz_m", p.expected_xyz_m, "m",
            "expected receiver position in the tanker frame: the first crop box centre");
  v.vector3("expected_rpy_deg", p.expected_rpy_deg, "deg",
            "expected receiver attitude relative to the tanker (0: flying the tanker's; the ICP "
            "seed, seed 003 Sec. 2.4)");
  v.vector3("crop_half_extent_m", p.crop_half_extent_m, "m",
            "crop box half sides along the tanker axes");
  v.require(p.crop_half_extent_m.minCoeff() > 0, "crop_half_extent_m", "every side must be > 0");
  v.flag("follow_estimate", p.follow_estimate, "re-centre the crop box on the last estimate");
  v.number("max_depth_m", p.max_depth_m, "m", "cloud points deeper than this are dropped").above(0);
  v.integer("reference_points", p.reference_points, "points",
            "points sampled from the receiver's mesh (the ICP reference)")
      .within(10, 1000000);
  v.integer("min_cloud_points", p.min_cloud_points, "points",
            "fewer cropped points: no estimate this frame")
      .within(3, 10000000);
  v.number("report_within_m", p.report_within_m, "m",
           "summary errors over frames with the receiver's IMU within this of the left camera")
      .above(0);
  v.group("stereo", "rectification is fixed; the matcher (seed 003 used block matching)", [&] {
    v.choice("method", p.stereo.method, {"bm", "sgbm"}, "cv::StereoBM or cv::StereoSGBM");
    v.integer("num_disparities", p.stereo.num_disparities, "px", "search range (multiple of 16)")
        .within(16, 1024);
    v.require(p.stereo.num_disparities % 16 == 0, "num_disparities", "must be a multiple of 16");
    v.integer("block_size", p.stereo.block_size, "px", "matched block side (odd)").within(3, 255);
    v.require(p.stereo.block_size % 2 == 1, "block_size", "must be odd");
    v.require(p.stereo.method != "bm" || p.stereo.block_size >= 5, "block_size",
              "cv::StereoBM needs at least 5");
    v.integer("min_disparity", p.stereo.min_disparity, "px", "smallest disparity searched")
        .within(-1024, 1024);
    v.integer("uniqueness_ratio", p.stereo.uniqueness_ratio, "%",
              "best cost must beat the second best by this much")
        .within(0, 100);
    v.integer("speckle_window", p.stereo.speckle_window, "px",
              "largest speckle region removed; 0 = off")
        .within(0, 100000);
    v.integer("speckle_range", p.stereo.speckle_range, "px", "disparity spread inside a region")
        .within(0, 1024);
    v.integer("texture_threshold", p.stereo.texture_threshold, "",
              "bm: minimum block texture, below it no match")
        .within(0, 100000);
  });
  v.group("icp", "registration of the reference to the sensed cloud (seed 003 Sec. 2.4)", [&] {
    v.number("max_correspondence_m", p.icp.max_correspondence_m, "m",
             "pairs farther apart are ignored")
        .above(0);
    v.integer("max_iterations", p.icp.max_iterations, "", "iterations at most").within(1, 10000);
    v.flag("point_to_plane", p.icp.point_to_plane, "point-to-plane instead of point-to-point");
    v.number("fine_correspondence_m", p.fine_correspondence_m, "m",
             "a second pass from the first's result with this gate; 0 = one pass")
        .at_least(0);
    v.choice("pairs", p.icp_pairs, {"sensed_to_reference", "reference_to_sensed"},
             "each sensed point pairs with the nearest reference point (the model's hidden faces "
             "stay unpaired), or each reference point with the nearest sensed one");
  });
}

namespace {

Eigen::Vector3d centroid(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : points) sum += p;
  return points.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(points.size()));
}

class StereoPosePipeline final : public SimPipeline {
 public:
  StereoPosePipeline(const PipelineSpec& spec, World& world, PipelineRuntime& runtime)
      : name_(spec.name), params_(spec.params.get<StereoPoseParams>()) {
    camera_ = runtime.find_sensor(params_.sensor);
    if (camera_ == nullptr || camera_->outputs().latest<StereoCameraFrame>() == nullptr) {
      throw RunFailure("stereo_pose: sensor '" + params_.sensor + "' is not a camera");
    }
    receiver_ = entity_root_body(world, params_.receiver, "stereo_pose");
    tanker_ = entity_root_body(world, params_.tanker, "stereo_pose");
    // The reference's sample points come from the pipeline's own stream (DESIGN.md determinism).
    RandomStream reference_stream(runtime.scenario.seed, "pipeline/" + name_ + "/reference");
    reference_ = reference_cloud(world, reference_stream.next_u64());
    estimates_ = std::make_unique<StreamedFile>(runtime.run_dir + "/estimates.csv");
    estimates_->stream()
        << "t_s,frame,distance_m,valid,cloud_points,cropped_points,disparity_fill,icp_rms_m,"
           "icp_fitness,correspondences,x_err_m,y_err_m,z_err_m,roll_err_deg,pitch_err_deg,"
           "yaw_err_deg,est_x_m,est_y_m,est_z_m,true_x_m,true_y_m,true_z_m\n";
  }

  const std::string& name() const override { return name_; }
  bool finished() const override { return false; }

  void after_step(World& world) override {
    if (camera_->frame_count() == frames_seen_) return;
    frames_seen_ = camera_->frame_count();
    const StereoCameraFrame& frame = *camera_->outputs().latest<StereoCameraFrame>();
    if (!frame.stereo) throw RunFailure("stereo_pose: sensor '" + params_.sensor + "' is mono");
    try {
      process(frame, world);
    } catch (const cv::Exception& e) {
      throw RunFailure("stereo_pose '" + name_ + "': OpenCV failed on frame " +
                       std::to_string(frame.sequence) + ": " + e.err);
    } catch (const std::invalid_argument& e) {
      throw RunFailure("stereo_pose '" + name_ + "': frame " + std::to_string(frame.sequence) +
                       ": " + e.what());
    }
  }

  nlohmann::json finish(const World&) override {
    if (estimates_) estimates_->commit();
    nlohmann::json m;
    m["frames"] = frames_;
    m["frames_estimated"] = estimated_;
    m["estimate_rate"] = frames_ > 0 ? static_cast<double>(estimated_) / frames_ : 0.0;
    m["report_within_m"] = params_.report_within_m;
    m["frames_within"] = position_error_within_.size();
    m["position_error_m_mean"] = mean_of(position_error_within_);
    m["position_error_m_p95"] = p95_of(position_error_within_);
    m["position_error_m_max"] = max_of(position_error_within_);
    m["angle_error_deg_mean"] = mean_of(angle_error_within_);
    m["angle_error_deg_p95"] = p95_of(angle_error_within_);
    m["angle_error_deg_max"] = max_of(angle_error_within_);
    const char* axes[6] = {"x_err_m",      "y_err_m",       "z_err_m",
                           "roll_err_deg", "pitch_err_deg", "yaw_err_deg"};
    for (int k = 0; k < 6; ++k)
      m[std::string("abs_") + axes[k] + "_mean"] = mean_of(axis_within_[k]);
    m["icp_rms_m_mean"] = mean_of(icp_rms_);
    m["disparity_fill_mean"] = mean_of(fill_);
    m["cropped_points_mean"] = mean_of(cropped_points_);
    return m;
  }

 private:
  static double max_of(const std::vector<double>& v) {
    double out = 0.0;
    for (double x : v) out = std::max(out, x);
    return out;
  }

  // Points on the receiver's visual meshes, in the receiver's root body frame.
  std::vector<Eigen::Vector3d> reference_cloud(const World& world, std::uint64_t seed) const {
    return entity_surface_points(world, params_.receiver, receiver_,
                                 static_cast<std::size_t>(params_.reference_points), seed,
                                 "stereo_pose");
  }

  void process(const StereoCameraFrame& frame, const World& world) {
    ++frames_;
    if (!rectifier_) rectifier_ = std::make_unique<StereoRectifier>(frame.calibration);
    cv::Mat left, right;
    rectifier_->rectify(frame.left, frame.right, left, right);
    const cv::Mat disparity = compute_disparity(left, right, params_.stereo);
    const double fill = disparity_fill_rate(disparity);
    const std::vector<Eigen::Vector3d> cloud_C =
        disparity_to_points(disparity, *rectifier_, params_.max_depth_m);
    // The flight side knows its own pose (the tanker's navigation and the camera lever arm).
    const Eigen::Isometry3d X_WC = pose_from_p_q_wxyz(frame.p_WS_m, frame.q_WS_wxyz);
    const Eigen::Isometry3d X_CW = X_WC.inverse();
    // Poses at the left exposure (a skewed pair is published at its right image's time).
    const CameraTruth* truth = camera_->outputs().latest<CameraTruth>();
    const auto pose_at_exposure = [&](std::size_t body) {
      return truth != nullptr && body < truth->body_poses_W.size() ? truth->body_poses_W[body]
                                                                   : world.state(body).pose();
    };
    const Eigen::Isometry3d X_WT = pose_at_exposure(tanker_);
    const Eigen::Vector3d box_centre_W = params_.follow_estimate && last_estimate_W_
                                             ? *last_estimate_W_
                                             : Eigen::Vector3d(X_WT * params_.expected_xyz_m);
    CropBox box;
    box.centre_m = X_CW * box_centre_W;
    box.half_extent_m = params_.crop_half_extent_m;
    box.R = X_CW.linear() * X_WT.linear();
    const std::vector<Eigen::Vector3d> sensed_C = crop_points(cloud_C, box);

    const Eigen::Isometry3d X_WR_true = pose_at_exposure(receiver_);
    const Eigen::Vector3d p_imu_true = X_WR_true * params_.imu_xyz_m;
    const double distance = (p_imu_true - X_WC.translation()).norm();
    std::ostream& out = estimates_->stream();
    out << format_number(frame.stamp_s) << ',' << frame.sequence << ',' << format_number(distance);
    const bool enough = sensed_C.size() >= static_cast<std::size_t>(params_.min_cloud_points);
    if (!enough) {
      out << ",0," << cloud_C.size() << ',' << sensed_C.size() << ',' << csv_number(fill)
          << ",,,,,,,,,,,,";
      for (int k = 0; k < 3; ++k) out << ',' << csv_number(p_imu_true[k]);
      out << '\n';
      return;
    }
    // Seed: the receiver flies the tanker's attitude (seed 003 Sec. 2.4: ICP seeded by the
    // tanker's orientation), its reference centroid on the sensed one.
    Eigen::Isometry3d X_CR0 = Eigen::Isometry3d::Identity();
    X_CR0.linear() = X_CW.linear() * X_WT.linear() *
                     quaternion_from_rpy_deg(params_.expected_rpy_deg).toRotationMatrix();
    X_CR0.translation() = centroid(sensed_C) - X_CR0.linear() * centroid(reference_);
    const IcpResult icp = register_icp(sensed_C, X_CR0);
    const Eigen::Isometry3d X_WR_est = X_WC * icp.X_SR;
    const PoseError e = pose_error(X_WR_est, X_WR_true, params_.imu_xyz_m);
    const Eigen::Vector3d p_est = X_WR_est * params_.imu_xyz_m;
    last_estimate_W_ = X_WR_est * centroid(reference_);
    ++estimated_;
    icp_rms_.push_back(icp.rms_m);
    fill_.push_back(fill);
    cropped_points_.push_back(static_cast<double>(sensed_C.size()));
    const Eigen::Vector3d rpy_deg = e.rpy_rad * 180.0 / kPi;
    if (distance <= params_.report_within_m) {
      position_error_within_.push_back(e.position_m.norm());
      angle_error_within_.push_back(rpy_deg.cwiseAbs().maxCoeff());
      for (int k = 0; k < 3; ++k) {
        axis_within_[k].push_back(std::abs(e.position_m[k]));
        axis_within_[3 + k].push_back(std::abs(rpy_deg[k]));
      }
    }
    out << ",1," << cloud_C.size() << ',' << sensed_C.size() << ',' << csv_number(fill) << ','
        << csv_number(icp.rms_m) << ',' << csv_number(icp.fitness) << ',' << icp.correspondences;
    for (int k = 0; k < 3; ++k) out << ',' << csv_number(e.position_m[k]);
    for (int k = 0; k < 3; ++k) out << ',' << csv_number(rpy_deg[k]);
    for (int k = 0; k < 3; ++k) out << ',' << csv_number(p_est[k]);
    for (int k = 0; k < 3; ++k) out << ',' << csv_number(p_imu_true[k]);
    out << '\n';
  }

  // ICP (seed 003 Sec. 2.4) from the seed X_CR0, then the fine pass; X_SR of the result is the
  // reference's pose in the camera frame either way.
  IcpResult register_icp(const std::vector<Eigen::Vector3d>& sensed_C,
                         const Eigen::Isometry3d& X_CR0) const {
    const bool sensed_seeks = params_.icp_pairs == "sensed_to_reference";
    const auto pass = [&](const Eigen::Isometry3d& X_CR, double gate) {
      IcpParams icp = params_.icp;
      icp.max_correspondence_m = gate;
      if (!sensed_seeks) return register_reference_to_sensed(reference_, sensed_C, X_CR, icp);
      IcpResult r = register_reference_to_sensed(sensed_C, reference_, X_CR.inverse(), icp);
      r.X_SR = r.X_SR.inverse();
      return r;
    };
    IcpResult result = pass(X_CR0, params_.icp.max_correspondence_m);
    if (params_.fine_correspondence_m > 0)
      result = pass(result.X_SR, params_.fine_correspondence_m);
    return result;
  }

  std::string name_;
  StereoPoseParams params_;
  SimSensor* camera_ = nullptr;
  std::size_t receiver_ = 0, tanker_ = 0;
  std::vector<Eigen::Vector3d> reference_;
  std::unique_ptr<StereoRectifier> rectifier_;
  std::unique_ptr<StreamedFile> estimates_;
  std::uint64_t frames_seen_ = 0;
  std::int64_t frames_ = 0, estimated_ = 0;
  std::optional<Eigen::Vector3d> last_estimate_W_;
  std::vector<double> position_error_within_, angle_error_within_, axis_within_[6];
  std::vector<double> icp_rms_, fill_, cropped_points_;
};

}  // namespace

void register_stereo_pose(Extensions& extensions) {
  ComponentType type;
  type.name = "stereo_pose";
  type.run_files = {"estimates.csv"};
  type.description =
      "seed 003's stereo pose: rectify, block-match, cloud, crop, ICP to the receiver's mesh";
  declare_params<StereoPoseParams>(type);
  type.create_pipeline = [](const PipelineSpec& spec, World& world, PipelineRuntime& runtime) {
    return std::make_unique<StereoPosePipeline>(spec, world, runtime);
  };
  extensions.pipelines.add(std::move(type));
}

}  // namespace vtr
