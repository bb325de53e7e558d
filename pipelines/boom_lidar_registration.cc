#include "pipelines/boom_lidar_registration.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>

#include "engine/atomic_file.h"
#include "engine/input_error.h"
#include "engine/number_format.h"
#include "engine/random_stream.h"
#include "engine/rotation.h"
#include "interfaces/units.h"
#include "models/c12_receiver.h"
#include "models/pseudo_receiver.h"
#include "pipelines/entity_surface.h"
#include "pipelines/estimate_log.h"
#include "pipelines/pipeline_config.h"
#include "pipelines/pose_error.h"
#include "sensors/flash_lidar_params.h"

namespace vtr {

void visit_params(ParamVisitor& v, BoomLidarRegistrationParams& p) {
  v.sensor("sensor", p.sensor, {OutputKind<FlashLidarFrame>::name},
           "the flash LiDAR on the tanker (seed 002: the Peregrine at the boom position)");
  v.entity("receiver", p.receiver, {}, "the receiver whose pose is estimated");
  v.entity("tanker", p.tanker, {}, "the body carrying the LiDAR (the receiver flies its attitude)");
  v.require(p.receiver != p.tanker, "tanker", "must differ from receiver");
  if (v.parsing()) {
    for (const SensorSpec& sensor : v.scenario()->sensors) {
      if (sensor.name != p.sensor || !sensor.params.holds<FlashLidarParams>()) continue;
      const std::string& mount = sensor.params.get<FlashLidarParams>().mount_entity;
      v.require(mount == p.tanker || mount.rfind(p.tanker + "/", 0) == 0, "tanker",
                "sensor '" + p.sensor + "' rides on '" + mount + "', not on tanker '" + p.tanker +
                    "' (the LiDAR is the tanker's)");
    }
  }
  v.vector3("imu_xyz_m", p.imu_xyz_m, "m",
            "receiver IMU point in its body frame: errors are "
            "measured there");
  const std::vector<std::string> names = registration_method_names();
  v.custom("methods",
           {"method or [methods]", "",
            "registrations run on every frame, each with its own track: icp_point_to_point, "
            "icp_point_to_plane, fgr",
            [&](const ConfigNode& node) {
              std::vector<ConfigNode> items;
              if (node.yaml().IsSequence())
                items = node.items();
              else
                items.push_back(node);
              if (items.empty()) node.fail("expected at least one method");
              p.methods.clear();
              for (const ConfigNode& item : items) {
                const std::string name = item.as_string();
                if (!registration_method_from_name(name))
                  item.fail("unknown method '" + name +
                            "' (expected icp_point_to_point, icp_point_to_plane or fgr)");
                if (std::find(p.methods.begin(), p.methods.end(), name) != p.methods.end())
                  item.fail("method '" + name + "' is listed twice");
                p.methods.push_back(name);
              }
            },
            [&] {
              YAML::Node out(YAML::NodeType::Sequence);
              for (const std::string& m : p.methods) out.push_back(m);
              out.SetStyle(YAML::EmitterStyle::Flow);
              return out;
            }});
  v.vector3("expected_xyz_m", p.expected_xyz_m, "m",
            "expected receiver position in the tanker frame: the static box centre, and the "
            "dynamic box's until the first registration");
  v.vector3("expected_rpy_deg", p.expected_rpy_deg, "deg",
            "expected receiver attitude relative to the tanker (0: the tanker's, seed 002 "
            "Sec. 1.3): the box's axes and ICP's starting rotation");
  v.integer("reference_points", p.reference_points, "points",
            "points sampled from the receiver's mesh (the reference cloud)")
      .within(10, 1000000);
  v.number("range_bin_m", p.range_bin_m, "m", "width of the summary's range bins").above(0);
  v.number("cloud_figure_range_m", p.cloud_figure_range_m, "m",
           "the sensed and registered clouds of the frame nearest this range go to "
           "registration_clouds.csv (the report's top and side views)")
      .at_least(0);
  v.flag("end_with_approach", p.end_with_approach,
         "end the run when the receiver's scripted approach is over (c12_receiver, "
         "pseudo_receiver); false: at duration_s");
  ReceiverRegistrationParams& c = p.chain;
  std::string projection = c.projection == LidarProjection::kPinhole ? "pinhole" : "equiangular";
  v.choice("projection", projection, {"pinhole", "equiangular"},
           "pixel directions: the renderer's pinhole, or seed 002 Eq. 4-5's equal angles");
  c.projection =
      projection == "pinhole" ? LidarProjection::kPinhole : LidarProjection::kEquiangular;
  v.integer("median_kernel", c.median_kernel, "px",
            "cv::medianBlur kernel on the range image (seed 002 Sec. 3.4): 0 = off, 3 or 5")
      .within(0, 5);
  v.require(c.median_kernel == 0 || c.median_kernel == 3 || c.median_kernel == 5, "median_kernel",
            "must be 0 (off), 3 or 5 (OpenCV's median blur of 32-bit floats)");
  v.group("box", "the box filter around the expected receiver (seed 002 Sec. 3.5)", [&] {
    v.flag("follow_estimate", c.follow_estimate,
           "the seed's dynamic filter: the box follows the last registration (false: static)");
    v.vector3("half_extent_m", c.box_half_extent_m, "m",
              "half sides along the receiver's expected axes, around its body origin");
    v.require(c.box_half_extent_m.minCoeff() > 0, "half_extent_m", "every side must be > 0");
    v.flag("oracle", p.oracle_box,
           "centre the box, and start ICP, on the receiver's true pose every frame: an oracle "
           "that separates registration from tracking (FGR's box otherwise never leaves "
           "expected_xyz_m, since it follows FGR's own registrations)");
  });
  v.number("voxel_m", c.voxel_m, "m", "voxel edge of the thinned clouds (seed 002 Sec. 3.6)")
      .above(0);
  std::int64_t min_points = static_cast<std::int64_t>(c.min_cloud_points);
  v.integer("min_cloud_points", min_points, "points",
            "fewer voxel points in the box: no registration this frame")
      .within(3, 10000000);
  c.min_cloud_points = static_cast<std::size_t>(min_points);
  v.group("icp", "both ICP methods (Open3D RegistrationICP)", [&] {
    v.number("max_correspondence_m", c.icp.max_correspondence_m, "m",
             "first pass: pairs farther apart are ignored")
        .above(0);
    v.integer("max_iterations", c.icp.max_iterations, "", "iterations at most per pass")
        .within(1, 10000);
    v.number("fine_correspondence_m", c.fine_correspondence_m, "m",
             "a second pass from the first's result with this gate; 0 = one pass")
        .at_least(0);
    std::int64_t min_pairs = static_cast<std::int64_t>(c.min_icp_correspondences);
    v.integer("min_correspondences", min_pairs, "pairs",
              "fewer sensed points paired in the final pass: no registration")
        .within(1, 10000000);
    c.min_icp_correspondences = static_cast<std::size_t>(min_pairs);
  });
  v.group("fgr", "Fast Global Registration on FPFH (seed 002 Sec. 3.6: the authors' defaults)",
          [&] {
            v.number("div_factor", c.fgr.division_factor, "",
                     "graduated non-convexity: the robust kernel's width shrinks by this")
                .above(1);
            v.flag("use_absolute_scale", c.fgr.use_absolute_scale,
                   "false: max_corr_dist is relative to the clouds' size");
            v.number("max_corr_dist", c.fgr.max_correspondence, "",
                     "final kernel width (relative unless use_absolute_scale)")
                .above(0);
            v.integer("iteration_number", c.fgr.iteration_number, "", "optimisation iterations")
                .within(1, 100000);
            v.number("tuple_scale", c.fgr.tuple_scale, "",
                     "tuple test: edge lengths must agree within this ratio")
                .within(0, 1, true, true);
            v.integer("tuple_max_count", c.fgr.tuple_max_count, "", "tuples at most")
                .within(1, 10000000);
            std::int64_t min_pairs = static_cast<std::int64_t>(c.fgr.min_correspondences);
            v.integer("min_correspondences", min_pairs, "pairs",
                      "fewer inlier pairs after the transform: no registration")
                .within(1, 10000000);
            c.fgr.min_correspondences = static_cast<std::size_t>(min_pairs);
            v.flag("radii_from_voxel", c.fgr_radii_from_voxel,
                   "normal radius 2 voxel_m and feature radius 5 voxel_m (the 1 : 2 : 5 rule); "
                   "false: the two keys below");
            v.number("normal_radius_m", c.fgr.normal_radius_m, "m",
                     "normals' neighbourhood radius when radii_from_voxel is false")
                .above(0);
            v.number("feature_radius_m", c.fgr.feature_radius_m, "m",
                     "FPFH radius when radii_from_voxel is false")
                .above(0);
          });
}

std::string range_bin_name(double range_m, double bin_m) {
  const double k = std::floor(range_m / bin_m);
  // Edges rounded to micrometres, so that 0.1 m bins read 16.4_16.5, not 16.400000000000002.
  const auto edge = [&](double n) { return format_number(std::round(n * bin_m * 1e6) / 1e6); };
  return "range_" + edge(k) + "_" + edge(k + 1) + "m";
}

std::optional<double> receiver_approach_end_s(const EntitySpec& receiver) {
  if (receiver.params.holds<C12ReceiverParams>())
    return c12_approach_end_time_s(receiver.params.get<C12ReceiverParams>());
  if (receiver.params.holds<PseudoReceiverParams>()) {
    const PseudoReceiverParams& p = receiver.params.get<PseudoReceiverParams>();
    return p.start_delay_s + p.approach_distance_m / p.approach_speed_mps;
  }
  return std::nullopt;
}

namespace {

double rotation_angle_deg(const Eigen::Matrix3d& R) {
  return Eigen::AngleAxisd(R).angle() * 180.0 / kPi;
}

// Per-method sums over frames (all, or one range bin).
struct MethodStats {
  std::int64_t frames = 0, registered = 0;
  std::vector<double> position_error_m, angle_error_deg, mse_m2, correspondences;
  double run_time_s = 0.0;

  void write(nlohmann::json& m, const std::string& prefix) const {
    m[prefix + "frames"] = frames;
    m[prefix + "registered_fraction"] =
        frames > 0 ? static_cast<double>(registered) / static_cast<double>(frames) : 0.0;
    // Errors of registered frames only: null (an empty results cell) when there are none.
    const auto or_null = [](const std::vector<double>& v, double value) {
      return v.empty() ? nlohmann::json() : nlohmann::json(value);
    };
    m[prefix + "position_error_m_mean"] = or_null(position_error_m, mean_of(position_error_m));
    m[prefix + "position_error_m_median"] =
        or_null(position_error_m, percentile_of(position_error_m, 0.5));
    m[prefix + "angle_error_deg_mean"] = or_null(angle_error_deg, mean_of(angle_error_deg));
    m[prefix + "mse_m2_mean"] = or_null(mse_m2, mean_of(mse_m2));
  }
};

// The clouds of one frame for the report's views, tanker frame.
struct KeptClouds {
  double range_m = std::numeric_limits<double>::infinity();
  std::uint64_t frame = 0;
  std::vector<Eigen::Vector3d> sensed_T, registered_T;
  bool registered = false;
};

class BoomLidarRegistrationPipeline final : public SimPipeline {
 public:
  BoomLidarRegistrationPipeline(const PipelineSpec& spec, World& world, PipelineRuntime& runtime)
      : name_(spec.name), params_(spec.params.get<BoomLidarRegistrationParams>()) {
    lidar_ = runtime.find_sensor(params_.sensor);
    if (lidar_ == nullptr || lidar_->outputs().latest<FlashLidarFrame>() == nullptr)
      throw RunFailure(who() + ": sensor '" + params_.sensor + "' is not a flash LiDAR");
    receiver_ = entity_root_body(world, params_.receiver, who());
    tanker_ = entity_root_body(world, params_.tanker, who());
    // The reference's sample points come from the pipeline's own stream (DESIGN.md determinism).
    RandomStream reference_stream(runtime.scenario.seed, "pipeline/" + name_ + "/reference");
    const std::vector<Eigen::Vector3d> reference = entity_surface_points(
        world, params_.receiver, receiver_, static_cast<std::size_t>(params_.reference_points),
        reference_stream.next_u64(), who());
    ReceiverRegistrationParams chain = params_.chain;
    if (params_.oracle_box) chain.follow_estimate = false;  // the box is the truth every frame
    for (const std::string& method : params_.methods) {
      try {
        trackers_.emplace_back(*registration_method_from_name(method), chain, reference);
      } catch (const std::invalid_argument& e) {
        throw RunFailure(who() + ": " + e.what());
      }
      totals_.emplace_back();
      bins_.emplace_back();
      clouds_.emplace_back();
    }
    estimates_ = std::make_unique<StreamedFile>(runtime.run_dir + "/estimates.csv");
    estimates_->stream()
        << "t_s,frame,method,range_m,registered,cloud_points,boxed_points,voxel_points,"
           "correspondences,fitness,mse_m2,position_error_m,angle_error_deg,x_err_m,y_err_m,"
           "z_err_m,roll_err_deg,pitch_err_deg,yaw_err_deg,est_x_m,est_y_m,est_z_m,true_x_m,"
           "true_y_m,true_z_m\n";
    timing_ = std::make_unique<StreamedFile>(runtime.run_dir + "/registration_timing.csv");
    timing_->stream() << "t_s,frame,method,run_time_ms\n";
    clouds_path_ = runtime.run_dir + "/registration_clouds.csv";
    if (params_.end_with_approach) {
      if (const EntitySpec* receiver = runtime.scenario.find_entity(params_.receiver))
        end_s_ = receiver_approach_end_s(*receiver);
    }
  }

  const std::string& name() const override { return name_; }
  bool finished() const override { return finished_; }

  void after_step(World& world) override {
    // Done once the approach is over and no frame of this step is left to process.
    if (end_s_ && world.time_s() > *end_s_ + 1e-9) finished_ = true;
    if (lidar_->frame_count() == frames_seen_ || finished_) return;
    frames_seen_ = lidar_->frame_count();
    const FlashLidarFrame& frame = *lidar_->outputs().latest<FlashLidarFrame>();
    try {
      process(frame, world);
    } catch (const std::invalid_argument& e) {
      throw RunFailure(who() + ": frame " + std::to_string(frame.sequence) + ": " + e.what());
    } catch (const RunFailure&) {
      throw;
    } catch (const WriteError&) {
      throw;  // the runner names the file and the OS reason
    } catch (const std::exception& e) {
      // The point-cloud library failed in a way the chain does not foresee: end the run as an
      // error with the files so far complete, rather than leave them half written.
      throw RunFailure(who() + ": frame " + std::to_string(frame.sequence) +
                       ": registration failed: " + e.what());
    }
  }

  nlohmann::json finish(const World&) override {
    if (estimates_) estimates_->commit();
    if (timing_) timing_->commit();
    write_clouds();
    nlohmann::json m;
    m["frames"] = frames_;
    for (std::size_t k = 0; k < trackers_.size(); ++k) {
      const std::string method = params_.methods[k];
      totals_[k].write(m, method + "_");
      m[method + "_correspondences_mean"] =
          totals_[k].correspondences.empty() ? nlohmann::json()
                                             : nlohmann::json(mean_of(totals_[k].correspondences));
      // Wall clock: named *_wall_ms so sweeps keep it apart from the deterministic metrics.
      m[method + "_frame_wall_ms"] =
          totals_[k].frames > 0 ? 1000.0 * totals_[k].run_time_s / totals_[k].frames : 0.0;
      for (const auto& [bin, stats] : bins_[k]) stats.write(m, method + "_" + bin + "_");
      if (k == 0) {  // the first method's metrics also unprefixed: one name across a sweep
        totals_[k].write(m, "");
        for (const auto& [bin, stats] : bins_[k]) stats.write(m, bin + "_");
      }
    }
    return m;
  }

 private:
  std::string who() const { return "boom_lidar_registration '" + name_ + "'"; }

  void process(const FlashLidarFrame& frame, const World& world) {
    ++frames_;
    // The flight side knows its own pose (the tanker's navigation and the LiDAR's lever arm) and
    // assumes the receiver flies the tanker's attitude near its expected position.
    const Eigen::Isometry3d X_WS = pose_from_p_q_wxyz(frame.p_WS_m, frame.q_WS_wxyz);
    const Eigen::Isometry3d X_SW = X_WS.inverse();
    const Eigen::Isometry3d X_WT = world.state(tanker_).pose();
    const Eigen::Isometry3d X_TW = X_WT.inverse();
    const Eigen::Isometry3d X_TR_expected =
        pose_from_xyz_rpy_deg(params_.expected_xyz_m, params_.expected_rpy_deg);
    const Eigen::Isometry3d X_SR_expected = X_SW * X_WT * X_TR_expected;
    // Truth at the frame's exposure: the frame is taken at this step's state.
    const Eigen::Isometry3d X_WR_true = world.state(receiver_).pose();
    const Eigen::Vector3d p_imu_true_W = X_WR_true * params_.imu_xyz_m;
    const double range = (p_imu_true_W - X_WS.translation()).norm();
    const Eigen::Vector3d p_imu_true_T = X_TW * p_imu_true_W;
    const std::string bin = range_bin_name(range, params_.range_bin_m);
    const Eigen::Isometry3d X_SR_box = params_.oracle_box ? X_SW * X_WR_true : X_SR_expected;
    // The blurred range image's cloud is the same for every method: built once, and its time
    // counted in each method's, as if each ran on its own computer.
    const auto start = std::chrono::steady_clock::now();
    const std::vector<Eigen::Vector3d> cloud_S =
        receiver_frame_cloud(frame, params_.chain.median_kernel, params_.chain.projection);
    const double cloud_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (std::size_t k = 0; k < trackers_.size(); ++k) {
      ReceiverRegistrationResult r = trackers_[k].register_cloud(cloud_S, X_SR_box);
      r.run_time_s += cloud_s;
      MethodStats& total = totals_[k];
      MethodStats& binned = bins_[k][bin];
      ++total.frames, ++binned.frames;
      total.run_time_s += r.run_time_s;
      std::ostream& out = estimates_->stream();
      out << format_number(frame.stamp_s) << ',' << frame.sequence << ',' << params_.methods[k]
          << ',' << format_number(range) << ',' << (r.registered ? 1 : 0) << ',' << r.cloud_points
          << ',' << r.boxed_points << ',' << r.sensed_S.size() << ',' << r.correspondences << ','
          << csv_number(r.fitness) << ',' << csv_number(r.mse_m2);
      timing_->stream() << format_number(frame.stamp_s) << ',' << frame.sequence << ','
                        << params_.methods[k] << ',' << format_number(1000.0 * r.run_time_s)
                        << '\n';
      const Eigen::Isometry3d X_WR_est = X_WS * r.X_SR;
      if (r.registered) {
        const PoseError e = pose_error(X_WR_est, X_WR_true, params_.imu_xyz_m);
        const Eigen::Vector3d rpy_deg = e.rpy_rad * 180.0 / kPi;
        const double position = e.position_m.norm();
        const double angle = rotation_angle_deg(X_WR_est.linear().transpose() * X_WR_true.linear());
        for (MethodStats* s : {&total, &binned}) {
          ++s->registered;
          s->position_error_m.push_back(position);
          s->angle_error_deg.push_back(angle);
          s->mse_m2.push_back(r.mse_m2);
          s->correspondences.push_back(static_cast<double>(r.correspondences));
        }
        const Eigen::Vector3d p_est_T = X_TW * (X_WR_est * params_.imu_xyz_m);
        out << ',' << csv_number(position) << ',' << csv_number(angle);
        for (int i = 0; i < 3; ++i) out << ',' << csv_number(e.position_m[i]);
        for (int i = 0; i < 3; ++i) out << ',' << csv_number(rpy_deg[i]);
        for (int i = 0; i < 3; ++i) out << ',' << csv_number(p_est_T[i]);
      } else {
        out << ",,,,,,,,,,,";
      }
      for (int i = 0; i < 3; ++i) out << ',' << csv_number(p_imu_true_T[i]);
      out << '\n';
      keep_clouds(k, frame.sequence, range, r, X_TW * X_WS, X_TW * X_WR_est);
    }
  }

  // Keeps the frame nearest cloud_figure_range_m (the earliest of equals), registered preferred.
  void keep_clouds(std::size_t k, std::uint64_t sequence, double range,
                   const ReceiverRegistrationResult& r, const Eigen::Isometry3d& X_TS,
                   const Eigen::Isometry3d& X_TR_est) {
    KeptClouds& kept = clouds_[k];
    const double distance = std::abs(range - params_.cloud_figure_range_m);
    const double kept_distance = std::abs(kept.range_m - params_.cloud_figure_range_m);
    const bool better = (r.registered && !kept.registered) ||
                        (r.registered == kept.registered && distance < kept_distance);
    if (!better || r.sensed_S.empty()) return;
    kept.range_m = range;
    kept.frame = sequence;
    kept.registered = r.registered;
    kept.sensed_T.clear();
    kept.registered_T.clear();
    for (const Eigen::Vector3d& p : r.sensed_S) kept.sensed_T.push_back(X_TS * p);
    if (r.registered) {
      for (const Eigen::Vector3d& p : trackers_[k].voxel_reference())
        kept.registered_T.push_back(X_TR_est * p);
    }
  }

  void write_clouds() {
    StreamedFile file(clouds_path_);
    file.stream() << "method,frame,range_m,cloud,x_m,y_m,z_m\n";
    for (std::size_t k = 0; k < clouds_.size(); ++k) {
      const KeptClouds& kept = clouds_[k];
      const auto rows = [&](const std::vector<Eigen::Vector3d>& points, const char* cloud) {
        for (const Eigen::Vector3d& p : points) {
          file.stream() << params_.methods[k] << ',' << kept.frame << ','
                        << format_number(kept.range_m) << ',' << cloud << ',' << csv_number(p.x())
                        << ',' << csv_number(p.y()) << ',' << csv_number(p.z()) << '\n';
        }
      };
      rows(kept.sensed_T, "sensed");
      rows(kept.registered_T, "registered_reference");
    }
    file.commit();
  }

  std::string name_;
  BoomLidarRegistrationParams params_;
  SimSensor* lidar_ = nullptr;
  std::size_t receiver_ = 0, tanker_ = 0;
  std::vector<ReceiverRegistration> trackers_;
  std::vector<MethodStats> totals_;
  std::vector<std::map<std::string, MethodStats>> bins_;
  std::vector<KeptClouds> clouds_;
  std::unique_ptr<StreamedFile> estimates_, timing_;
  std::string clouds_path_;
  std::uint64_t frames_seen_ = 0;
  std::int64_t frames_ = 0;
  std::optional<double> end_s_;
  bool finished_ = false;
};

}  // namespace

void register_boom_lidar_registration(Extensions& extensions) {
  ComponentType type;
  type.name = "boom_lidar_registration";
  type.run_files = {"estimates.csv", "registration_timing.csv", "registration_clouds.csv"};
  type.description =
      "seed 002's boom LiDAR registration: median blur, box, voxels, ICP / FGR of the receiver";
  declare_params<BoomLidarRegistrationParams>(type);
  type.create_pipeline = [](const PipelineSpec& spec, World& world, PipelineRuntime& runtime) {
    return std::make_unique<BoomLidarRegistrationPipeline>(spec, world, runtime);
  };
  extensions.pipelines.add(std::move(type));
}

}  // namespace vtr
