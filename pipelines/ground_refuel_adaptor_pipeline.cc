#include "pipelines/ground_refuel_adaptor_pipeline.h"

#include <opencv2/core.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <random>

#include "engine/atomic_file.h"
#include "engine/input_error.h"
#include "engine/number_format.h"
#include "engine/random_stream.h"
#include "engine/rotation.h"
#include "interfaces/rgbd_frame.h"
#include "interfaces/units.h"
#include "models/refuelling_adaptor.h"
#include "models/robot_arm.h"
#include "pipelines/adaptor_pose_metrics.h"
#include "pipelines/entity_surface.h"
#include "pipelines/estimate_log.h"
#include "pipelines/pipeline_config.h"
#include "sensors/rgbd_params.h"

namespace vtr {

void visit_params(ParamVisitor& v, GroundRefuelAdaptorParams& p) {
  v.sensor("sensor", p.sensor, {OutputKind<RgbdFrame>::name, OutputKind<CameraTruth>::name},
           "the RGB-D camera (type: rgbd, with align_depth_to_color: true)");
  if (v.parsing()) {
    for (const SensorSpec& sensor : v.scenario()->sensors) {
      if (sensor.name != p.sensor || !sensor.params.holds<RgbdParams>()) continue;
      v.require(sensor.params.get<RgbdParams>().align_depth_to_color, "sensor",
                "sensor '" + p.sensor +
                    "' does not align its depth to the colour image; set its "
                    "align_depth_to_color: true (the read-out is in colour pixels, seed 001 "
                    "Sec. IV-C)");
    }
  }
  v.entity("adaptor", p.adaptor, {"refuelling_adaptor"}, "the adaptor (truth only)");
  v.text("arm", p.arm,
         "the robot_arm entity carrying the sensor, driven by the visual servo; empty: a fixed "
         "camera (no servo)");
  if (v.parsing() && !p.arm.empty()) {
    bool found = false;
    for (const EntitySpec& e : v.scenario()->entities)
      found = found || (e.name == p.arm && e.model == "robot_arm");
    v.require(found, "arm", "'" + p.arm + "' is not a robot_arm entity defined above");
  }
  v.choice("detector", p.detector, {"classical", "oracle"},
           "classical: Hough circles + template + lug test on the colour image; oracle: the "
           "ground-truth box with noise (the PnP features are still found inside it)");
  v.group("oracle", "the oracle detector", [&] {
    v.number("corner_sigma_px", p.oracle_corner_sigma_px, "px",
             "sigma of each box edge's Gaussian shift")
        .within(0, 1000);
  });
  v.group("classical", "the classical detector (perception/adaptor_detector.h)", [&] {
    v.number("min_distance_m", p.classical.min_distance_m, "m", "nearest face distance searched")
        .above(0);
    v.number("max_distance_m", p.classical.max_distance_m, "m", "furthest face distance searched")
        .above(0);
    v.require(p.classical.max_distance_m > p.classical.min_distance_m, "max_distance_m",
              "must be above min_distance_m");
    v.number("min_template_score", p.classical.min_template_score, "",
             "least template NCC to accept a candidate")
        .within(-1, 1);
    v.number("min_lug_score", p.classical.min_lug_score, "",
             "least lug-profile correlation to accept a candidate")
        .within(-1, 1);
    v.integer("max_candidates", p.classical.max_candidates, "", "Hough circles examined at most")
        .within(1, 1000);
    v.flag("ellipse_features", p.classical.ellipse_features,
           "PnP image points from the fitted face ellipse (tilt-aware) instead of the face-on "
           "circle model");
  });
  v.group("depth", "the position read-out: median of the face ring's valid aligned-depth pixels",
          [&] {
            v.integer("min_valid_pixels", p.depth.min_valid_pixels, "px",
                      "fewest valid pixels on the face for a position")
                .within(1, 10000000);
            v.number("gate_fraction", p.depth.gate_fraction, "",
                     "only depths within this fraction of the depth the face's image size "
                     "implies enter the median (occluders such as the nozzle are left out)")
                .above(0);
          });
  v.group("filters", "depth post-processing on the aligned depth (seed 001 Fig. 10)", [&] {
    v.flag("spatial", p.filters.spatial, "the spatial edge-preserving filter, Intel's defaults");
    v.flag("temporal", p.filters.temporal, "the temporal filter, Intel's defaults");
    v.choice("hole_filling", p.filters.hole_filling,
             {"none", "fill_from_left", "farest_from_around", "nearest_from_around"},
             "Intel's hole-filling rule (their spelling), or none");
  });
  v.group("pnp", "the orientation: cv::solvePnP on the lugs and the face ring", [&] {
    v.number("max_rms_reprojection_px", p.pnp.max_rms_reprojection_px, "px",
             "largest RMS reprojection error accepted")
        .above(0);
  });
  v.choice("orientation", p.orientation, {"pnp_depth_normal", "pnp"},
           "pnp_depth_normal: PnP's roll about the face normal with the normal of the plane "
           "fitted to the face ring's aligned depth; pnp: PnP alone (its tilt is poor at oblique "
           "views)");
  v.group("face_plane", "the face-ring plane fitted to the aligned depth (its normal)", [&] {
    v.integer("min_valid_pixels", p.face_plane.min_valid_pixels, "px",
              "fewest inlier pixels for a plane")
        .within(3, 10000000);
    v.number("gate_margin_m", p.face_plane.gate_margin_m, "m",
             "depths further than the ring's radius plus this from the median are left out")
        .at_least(0);
    v.number("max_normal_sigma_rad", p.max_normal_sigma_rad, "rad",
             "a plane whose normal's standard error exceeds this is not used: PnP's orientation "
             "as it is for that frame (far faces, few pixels)")
        .above(0);
    v.number("normal_gate_rad", p.normal_filter.gate_rad, "rad",
             "a frame's normal further than this from the running estimate is an outlier")
        .above(0);
    v.number("normal_gain", p.normal_filter.gain, "",
             "weight of a frame's normal in the running mean over frames (1: none)")
        .within(1e-6, 1);
    v.number("inlier_threshold_m_at_1m", p.face_plane.inlier_threshold_m_at_1m, "m",
             "RANSAC inlier band at 1 m range; it scales with the square of the range like the "
             "stereo depth error")
        .above(0);
  });
  v.group("kalman", "the Eq. 10-13 constant-acceleration filter of the position, in the arm base",
          [&] {
            v.number("process_sigma_mps2", p.kalman_process_sigma_mps2, "m/s^2",
                     "sigma of the acceleration change per colour frame (the seed gives none)")
                .at_least(0);
            v.number("measurement_sigma_m", p.kalman_measurement_sigma_m, "m",
                     "measurement sigma per axis: R = sigma^2 I (Eq. 13)")
                .above(0);
          });
  v.flag("servo", p.servo, "drive the arm with the visual servo (needs arm)");
  v.require(!p.servo || !p.arm.empty() || !v.parsing(), "servo",
            "the servo needs an arm; give `arm:` or set servo: false");
  v.group("servo_params", "the position-based visual servo (controllers/visual_servo.h)", [&] {
    VisualServoParams& s = p.servo_params;
    v.number("standoff_m", s.standoff_m, "m", "stand-off on the adaptor axis before insertion")
        .within(0, 5);
    v.number("gain_linear_1ps", s.gain_linear_1ps, "1/s", "gain on the position error").above(0);
    v.number("gain_angular_1ps", s.gain_angular_1ps, "1/s", "gain on the rotation error").above(0);
    v.number("max_linear_mps", s.max_linear_mps, "m/s", "tip speed cap").above(0);
    v.number("max_angular_radps", s.max_angular_radps, "rad/s", "tip angular speed cap").above(0);
    v.number("insert_max_linear_mps", s.insert_max_linear_mps, "m/s",
             "tip speed cap from the stand-off to the face")
        .above(0);
    v.number("align_tolerance_m", s.align_tolerance_m, "m", "phase switch: tip within this")
        .above(0);
    v.number("align_tolerance_rad", s.align_tolerance_rad, "rad",
             "phase switch: attitude within this")
        .above(0);
    v.number("max_estimate_age_s", s.max_estimate_age_s, "s", "older estimates are not fresh")
        .above(0);
    v.flag("align_roll", s.align_roll,
           "servo the nozzle's roll about its axis onto the adaptor's lugs too; false: the axis "
           "only (a coupling collar engages the lugs)");
    v.flag("blind_insert", s.blind_insert,
           "from the stand-off to the face, go on with the adaptor pose of the switch and ignore "
           "new estimates (the adaptor is parked; the nozzle hides it)");
  });
  v.flag("end_when_mated", p.end_when_mated,
         "end the run once the servo reaches the mated phase (the nozzle at the face)");
}

double adaptor_symmetric_angle_rad(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) {
  double best = kPi;
  for (int k = 0; k < refuelling_adaptor::kLugCount; ++k) {
    const Eigen::Matrix3d Rz =
        Eigen::AngleAxisd(k * refuelling_adaptor::kLugAngleStep_rad, Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
    best = std::min(best, rotation_angle_between_rad(R_a, R_b * Rz));
  }
  return best;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Summary statistics of per-frame values: null (not 0) when no frame gave one.
nlohmann::json mean_or_null(const std::vector<double>& v) {
  return v.empty() ? nlohmann::json(nullptr) : nlohmann::json(mean_of(v));
}
nlohmann::json p95_or_null(const std::vector<double>& v) {
  return v.empty() ? nlohmann::json(nullptr) : nlohmann::json(p95_of(v));
}

DepthHoleFill hole_fill_mode(const std::string& name) {
  if (name == "fill_from_left") return DepthHoleFill::kFillFromLeft;
  if (name == "nearest_from_around") return DepthHoleFill::kNearestFromAround;
  return DepthHoleFill::kFarestFromAround;
}

// The tight box of the pixels whose object id is `id` (continuous pixel coordinates: pixel
// (r, c) covers [c - 0.5, c + 0.5] x [r - 0.5, r + 0.5]); none when there are none.
std::optional<PixelBox> truth_box(const CameraTruth& truth, std::uint32_t id, int* pixels) {
  int c0 = truth.width, r0 = truth.height, c1 = -1, r1 = -1, n = 0;
  for (int r = 0; r < truth.height; ++r) {
    for (int c = 0; c < truth.width; ++c) {
      if (truth.object_id[static_cast<std::size_t>(r) * truth.width + c] != id) continue;
      c0 = std::min(c0, c), c1 = std::max(c1, c), r0 = std::min(r0, r), r1 = std::max(r1, r);
      ++n;
    }
  }
  *pixels = n;
  if (n == 0) return std::nullopt;
  return PixelBox{c0 - 0.5, r0 - 0.5, c1 + 0.5, r1 + 0.5};
}

PixelBox to_pixel_box(const cv::Rect2d& r) {
  return PixelBox{r.x, r.y, r.x + r.width, r.y + r.height};
}

cv::Mat color_mat(const CameraImage& image) {
  return cv::Mat(image.height, image.width, CV_8UC3,
                 const_cast<std::uint8_t*>(image.pixels8.data()));
}

cv::Mat depth_mat(const CameraImage& image) {
  return cv::Mat(image.height, image.width, CV_16UC1,
                 const_cast<std::uint16_t*>(image.pixels16.data()));
}

class GroundRefuelAdaptorPipeline final : public SimPipeline {
 public:
  GroundRefuelAdaptorPipeline(const PipelineSpec& spec, World& world, PipelineRuntime& runtime)
      : name_(spec.name),
        params_(spec.params.get<GroundRefuelAdaptorParams>()),
        temporal_(params_.filters.temporal_params),
        normal_filter_(params_.normal_filter) {
    sensor_ = runtime.find_sensor(params_.sensor);
    if (sensor_ == nullptr || sensor_->outputs().latest<RgbdFrame>() == nullptr)
      throw RunFailure("ground_refuel_adaptor: sensor '" + params_.sensor + "' is not rgbd");
    adaptor_ = entity_root_body(world, params_.adaptor, "ground_refuel_adaptor");
    if (!params_.arm.empty()) {
      arm_ = world.port<RobotArmPort>(params_.arm);
      if (!arm_) throw RunFailure("ground_refuel_adaptor: '" + params_.arm + "' has no arm port");
    }
    // The oracle's box noise comes from the pipeline's own stream (DESIGN.md determinism).
    RandomStream oracle_stream(runtime.scenario.seed, "pipeline/" + name_ + "/oracle");
    oracle_gen_.seed(oracle_stream.next_u64());
    estimates_ = std::make_unique<StreamedFile>(runtime.run_dir + "/estimates.csv");
    estimates_->stream()
        << "t_s,frame,range_m,view_angle_deg,visible_px,detected,box_x_px,box_y_px,box_w_px,"
           "box_h_px,iou,depth_valid_px,est_x_m,est_y_m,est_z_m,kf_x_m,kf_y_m,kf_z_m,true_x_m,"
           "true_y_m,true_z_m,ade_m,le_m,kf_ade_m,kf_le_m,pnp,pnp_rms_px,pnp_position_error_m,"
           "pnp_angle_error_deg,plane_inliers_px,normal_angle_error_deg,pose_angle_error_deg,"
           "servo_phase,nozzle_offset_m\n";
  }

  const std::string& name() const override { return name_; }
  bool finished() const override { return params_.end_when_mated && mated_; }

  void after_step(World& world) override {
    const RgbdFrame& frame = *sensor_->outputs().latest<RgbdFrame>();
    if (frame.has_color && frame.has_aligned &&
        (!last_color_ || *last_color_ != frame.color_sequence)) {
      last_color_ = frame.color_sequence;
      try {
        process(frame, world);
      } catch (const cv::Exception& e) {
        throw RunFailure("ground_refuel_adaptor '" + name_ + "': OpenCV failed on frame " +
                         std::to_string(frame.color_sequence) + ": " + e.err);
      } catch (const std::invalid_argument& e) {
        throw RunFailure("ground_refuel_adaptor '" + name_ + "': frame " +
                         std::to_string(frame.color_sequence) + ": " + e.what());
      }
    }
    if (arm_ && params_.servo) drive(world.time_s());
  }

  nlohmann::json finish(const World& world) override {
    if (estimates_) estimates_->commit();
    nlohmann::json m;
    m["frames"] = frames_;
    m["frames_visible"] = visible_frames_;
    m["detection_rate"] =
        visible_frames_ > 0 ? static_cast<double>(detected_) / visible_frames_ : 0.0;
    m["false_detections"] = false_detections_;
    m["iou_mean"] = mean_or_null(iou_);
    m["iou_min"] = iou_.empty() ? nlohmann::json(nullptr)
                                : nlohmann::json(*std::min_element(iou_.begin(), iou_.end()));
    m["position_rate"] =
        visible_frames_ > 0 ? static_cast<double>(ade_.size()) / visible_frames_ : 0.0;
    m["ade_m_mean"] = mean_or_null(ade_);
    m["ade_m_p95"] = p95_or_null(ade_);
    m["le_m_mean"] = mean_or_null(le_);
    m["le_m_p95"] = p95_or_null(le_);
    m["kf_ade_m_mean"] = mean_or_null(kf_ade_);
    m["kf_le_m_mean"] = mean_or_null(kf_le_);
    m["pnp_rate"] = visible_frames_ > 0 ? static_cast<double>(pnp_position_.size()) /
                                              static_cast<double>(visible_frames_)
                                        : 0.0;
    m["pnp_position_error_m_mean"] = mean_or_null(pnp_position_);
    m["pnp_position_error_m_p95"] = p95_or_null(pnp_position_);
    m["pnp_angle_error_deg_mean"] = mean_or_null(pnp_angle_);
    m["pnp_angle_error_deg_p95"] = p95_or_null(pnp_angle_);
    m["normal_angle_error_deg_mean"] = mean_or_null(normal_angle_);
    m["normal_angle_error_deg_p95"] = p95_or_null(normal_angle_);
    m["pose_angle_error_deg_mean"] = mean_or_null(pose_angle_);
    m["pose_angle_error_deg_p95"] = p95_or_null(pose_angle_);
    if (arm_) {
      const Eigen::Isometry3d X_WN = nozzle_in_world();
      const Eigen::Isometry3d X_WA = refuelling_adaptor_X_WA(world.state(adaptor_).pose());
      // The tip in frame A: lateral = off the adaptor axis, axial = in front of the face.
      const Eigen::Vector3d p_AN = X_WA.inverse() * X_WN.translation();
      m["final_nozzle_offset_m"] = p_AN.norm();
      m["final_nozzle_lateral_m"] = p_AN.head<2>().norm();
      m["final_nozzle_axial_m"] = p_AN.z();
      // The nozzle's axis +z_N should point along -z_A.
      const double c = -X_WN.linear().col(2).dot(X_WA.linear().col(2));
      m["final_nozzle_axis_angle_deg"] = std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / kPi;
      m["servo_phase"] = servo_ ? visual_servo_phase_name(servo_->phase()) : "approach";
      m["mated"] = mated_;
      m["mated_time_s"] = mated_ ? mated_time_s_ : kNaN;
    }
    return m;
  }

 private:
  Eigen::Isometry3d flange_in_world(const Ur10Joints& q) const {
    return arm_->X_WB * ur10_forward_kinematics(q);
  }
  Eigen::Isometry3d nozzle_in_world() const { return flange_in_world(arm_->q_rad) * arm_->X_FN; }

  // The navigation frame B in the world at the image: the arm base, or the first image's camera.
  Eigen::Isometry3d base_in_world(const Eigen::Isometry3d& X_WC) {
    if (arm_) return arm_->X_WB;
    if (!X_WB_fixed_) X_WB_fixed_ = X_WC;
    return *X_WB_fixed_;
  }

  // Detection: the classical detector on the whole image, or the oracle box with the detector's
  // feature stage run inside it (the PnP features).
  std::optional<AdaptorDetection> detect(const cv::Mat& color, const Eigen::Matrix3d& K,
                                         const std::optional<PixelBox>& truth, cv::Rect2d* box) {
    if (params_.detector == "classical") {
      std::optional<AdaptorDetection> d = detect_adaptor(color, K, params_.classical);
      if (d) *box = d->box_px;
      return d;
    }
    if (!truth) return std::nullopt;
    const cv::Rect2d truth_rect(truth->x_min, truth->y_min, truth->x_max - truth->x_min,
                                truth->y_max - truth->y_min);
    OracleBoxNoise noise;
    noise.corner_sigma_px = params_.oracle_corner_sigma_px;
    *box = oracle_adaptor_box(truth_rect, noise, oracle_gen_);
    // The features inside the box (grown by a quarter for the box noise), in crop coordinates.
    const cv::Rect2d grown(box->x - 0.25 * box->width, box->y - 0.25 * box->height,
                           1.5 * box->width, 1.5 * box->height);
    const cv::Rect roi =
        cv::Rect(static_cast<int>(std::floor(grown.x)), static_cast<int>(std::floor(grown.y)),
                 static_cast<int>(std::ceil(grown.width)) + 1,
                 static_cast<int>(std::ceil(grown.height)) + 1) &
        cv::Rect(0, 0, color.cols, color.rows);
    if (roi.width < 8 || roi.height < 8) return AdaptorDetection{};
    Eigen::Matrix3d K_roi = K;
    K_roi(0, 2) -= roi.x;
    K_roi(1, 2) -= roi.y;
    std::optional<AdaptorDetection> d = detect_adaptor(color(roi), K_roi, params_.classical);
    if (!d) return AdaptorDetection{};  // the box without features: position only
    const cv::Point2d shift(roi.x, roi.y);
    d->centre_px += shift;
    d->box_px.x += roi.x, d->box_px.y += roi.y;
    d->ellipse_px.center += cv::Point2f(static_cast<float>(roi.x), static_cast<float>(roi.y));
    for (int k = 0; k < 3; ++k) d->lug_centres_px[k] += shift, d->face_edge_px[k] += shift;
    return d;
  }

  void process(const RgbdFrame& frame, const World& world) {
    ++frames_;
    const CameraTruth& truth = *sensor_->outputs().latest<CameraTruth>();
    const Eigen::Matrix3d& K = frame.color_intrinsics.K;
    const Eigen::Isometry3d X_WC = pose_from_p_q_wxyz(frame.p_WC_m, frame.q_WC_wxyz);
    const Eigen::Isometry3d X_WA = refuelling_adaptor_X_WA(adaptor_ < truth.body_poses_W.size()
                                                               ? truth.body_poses_W[adaptor_]
                                                               : world.state(adaptor_).pose());
    const Eigen::Isometry3d X_CA_true = X_WC.inverse() * X_WA;
    const Eigen::Vector3d p_true = X_CA_true.translation();
    // Viewing angle: between the face normal and the direction from the face to the camera.
    const double view_angle_deg =
        std::acos(std::clamp((-p_true.normalized()).dot(X_CA_true.linear().col(2)), -1.0, 1.0)) *
        180.0 / kPi;
    int visible_px = 0;
    const std::optional<PixelBox> truth_px =
        truth_box(truth, static_cast<std::uint32_t>(adaptor_ + 1), &visible_px);
    if (truth_px) ++visible_frames_;

    const cv::Mat color = color_mat(frame.color);
    cv::Rect2d box;
    const std::optional<AdaptorDetection> detection = detect(color, K, truth_px, &box);
    std::ostream& out = estimates_->stream();
    out << format_number(frame.color_stamp_s) << ',' << frame.color_sequence << ','
        << csv_number(p_true.norm()) << ',' << csv_number(view_angle_deg) << ',' << visible_px;
    if (!detection) {
      out << ",0,,,,,,,,,,,,," << csv_number(p_true.x()) << ',' << csv_number(p_true.y()) << ','
          << csv_number(p_true.z()) << ",,,,,0,,,,0,,";
      end_row(out);
      return;
    }
    ++detected_;
    double iou = kNaN;
    if (truth_px) {
      iou = intersection_over_union(to_pixel_box(box), *truth_px);
      iou_.push_back(iou);
    } else {
      ++false_detections_;
    }
    out << ",1," << csv_number(box.x) << ',' << csv_number(box.y) << ',' << csv_number(box.width)
        << ',' << csv_number(box.height) << ',' << csv_number(iou);

    // Position: the aligned depth after the filter chain, the median on the face ring.
    cv::Mat depth = depth_mat(frame.aligned_depth);
    if (params_.filters.spatial)
      depth = spatial_filter_depth(depth, params_.filters.spatial_params);
    if (params_.filters.temporal) depth = temporal_.filter(depth);
    if (params_.filters.hole_filling != "none")
      depth = fill_depth_holes(depth, hole_fill_mode(params_.filters.hole_filling));
    AdaptorDepthParams depth_params = params_.depth;
    depth_params.depth_unit_m = frame.depth_unit_m;
    const bool has_circle = detection->radius_px > 0;
    std::optional<AdaptorDepthPosition> position =
        has_circle ? adaptor_position_in_circle(depth, K, detection->centre_px,
                                                detection->radius_px, depth_params)
                   : adaptor_position_in_box(depth, K, box, depth_params);
    const Eigen::Isometry3d X_WB = base_in_world(X_WC);
    const Eigen::Isometry3d X_BC = X_WB.inverse() * X_WC;
    Eigen::Vector3d kf_C = Eigen::Vector3d::Constant(kNaN);
    out << ',' << (position ? position->valid_pixels : 0);
    if (position) {
      const Eigen::Vector3d p_B = X_BC * position->p_CA_m;
      if (!kalman_) {
        ConstantAccelerationKalmanParams kp;
        kp.process_noise_sigma_mps2 = params_.kalman_process_sigma_mps2;
        kp.measurement_covariance_m2 = Eigen::Matrix3d::Identity() *
                                       params_.kalman_measurement_sigma_m *
                                       params_.kalman_measurement_sigma_m;
        kp.dt_s = 1.0;  // replaced by the frame interval at every step
        kalman_ = ConstantAccelerationKalman::from_first_measurement(p_B, kp);
      } else {
        kalman_->step(p_B, std::max(frame.color_stamp_s - last_position_stamp_s_, 1e-6));
      }
      last_position_stamp_s_ = frame.color_stamp_s;
      kf_C = X_BC.inverse() * kalman_->position();
      const double ade = absolute_distance_error_m(position->p_CA_m, p_true);
      const double le = lateral_error_m(position->p_CA_m, p_true);
      ade_.push_back(ade), le_.push_back(le);
      kf_ade_.push_back(absolute_distance_error_m(kf_C, p_true));
      kf_le_.push_back(lateral_error_m(kf_C, p_true));
      for (int k = 0; k < 3; ++k) out << ',' << csv_number(position->p_CA_m[k]);
      for (int k = 0; k < 3; ++k) out << ',' << csv_number(kf_C[k]);
      for (int k = 0; k < 3; ++k) out << ',' << csv_number(p_true[k]);
      out << ',' << csv_number(ade) << ',' << csv_number(le) << ',' << csv_number(kf_ade_.back())
          << ',' << csv_number(kf_le_.back());
    } else {
      out << ",,,,,,," << csv_number(p_true.x()) << ',' << csv_number(p_true.y()) << ','
          << csv_number(p_true.z()) << ",,,,";
    }

    // Orientation: PnP on the detection's features, the 120 deg ambiguity resolved towards the
    // last estimate.
    std::optional<AdaptorPose> pose;
    if (has_circle) {
      std::optional<Eigen::Matrix3d> prior;
      if (R_BA_) prior = X_BC.linear().transpose() * *R_BA_;
      pose = adaptor_pose_from_detection(*detection, K, prior, params_.pnp);
    }
    // The face plane from the aligned depth: the normal that replaces PnP's tilt.
    std::optional<AdaptorFacePlane> plane;
    if (has_circle) {
      AdaptorFacePlaneParams plane_params = params_.face_plane;
      plane_params.depth_unit_m = frame.depth_unit_m;
      plane = fit_adaptor_face_plane(depth, K, detection->ellipse_px, plane_params);
    }
    if (pose) {
      const double position_error = (pose->p_CA_m - p_true).norm();
      const double angle_error =
          adaptor_symmetric_angle_rad(pose->R_CA, X_CA_true.linear()) * 180.0 / kPi;
      pnp_position_.push_back(position_error);
      pnp_angle_.push_back(angle_error);
      out << ",1," << csv_number(pose->rms_reprojection_px) << ',' << csv_number(position_error)
          << ',' << csv_number(angle_error);
    } else {
      out << ",0,,,";
    }
    out << ',' << (plane ? plane->inlier_pixels : 0);
    if (plane) {
      const double normal_error =
          std::acos(std::clamp(plane->normal_C.dot(X_CA_true.linear().col(2)), -1.0, 1.0)) * 180.0 /
          kPi;
      normal_angle_.push_back(normal_error);
      out << ',' << csv_number(normal_error);
    } else {
      out << ',';
    }
    // The orientation used: PnP's, its tilt from the depth plane when asked and found.
    std::optional<Eigen::Matrix3d> R_CA;
    if (pose) {
      R_CA = pose->R_CA;
      if (params_.orientation == "pnp_depth_normal" && plane &&
          plane->normal_sigma_rad <= params_.max_normal_sigma_rad) {
        const Eigen::Vector3d n_B = normal_filter_.update(X_BC.linear() * plane->normal_C);
        R_CA = adaptor_orientation_with_normal(*R_CA, X_BC.linear().transpose() * n_B);
      }
    }
    if (R_CA) {
      const double angle_error =
          adaptor_symmetric_angle_rad(*R_CA, X_CA_true.linear()) * 180.0 / kPi;
      pose_angle_.push_back(angle_error);
      R_BA_ = X_BC.linear() * *R_CA;
      out << ',' << csv_number(angle_error);
    } else {
      out << ',';
    }
    // The servo's estimate: the filtered position and the last orientation, both in B.
    if (kalman_ && R_BA_) {
      X_BA_estimate_ = Eigen::Isometry3d::Identity();
      X_BA_estimate_->linear() = *R_BA_;
      X_BA_estimate_->translation() = kalman_->position();
      estimate_stamp_s_ = frame.color_stamp_s;
    }
    end_row(out);
  }

  void end_row(std::ostream& out) {
    out << ',' << (servo_ ? visual_servo_phase_name(servo_->phase()) : "");
    if (arm_) {
      out << ',' << csv_number(last_nozzle_offset_m_);
    } else {
      out << ',';
    }
    out << '\n';
  }

  // One servo update at the current joint angles: the adaptor estimate (kept in the base frame)
  // seen from the camera now.
  void drive(double t_s) {
    if (!servo_) {
      // The flight code's hand-eye calibration: the colour optical frame in the flange.
      const RgbdFrame& frame = *sensor_->outputs().latest<RgbdFrame>();
      if (!frame.has_color) return;
      const Eigen::Isometry3d X_WC = pose_from_p_q_wxyz(frame.p_WC_m, frame.q_WC_wxyz);
      X_FC_ = flange_in_world(arm_->q_rad).inverse() * X_WC;
      servo_ = std::make_unique<VisualServo>(params_.servo_params, X_FC_, arm_->X_FN);
    }
    VisualServoInput in;
    in.t_s = t_s;
    in.q_rad = arm_->q_rad;
    in.has_estimate = X_BA_estimate_.has_value();
    if (in.has_estimate) {
      in.estimate_stamp_s = estimate_stamp_s_;
      const Eigen::Isometry3d X_BC = ur10_forward_kinematics(arm_->q_rad) * X_FC_;
      in.X_CA = X_BC.inverse() * *X_BA_estimate_;
    }
    const VisualServoOutput cmd = servo_->update(in);
    arm_->command_radps = cmd.q_dot_radps;
    last_nozzle_offset_m_ = cmd.position_error_m;
    if (!mated_ && cmd.phase == VisualServoPhase::kMated) {
      mated_ = true;
      mated_time_s_ = t_s;
    }
  }

  std::string name_;
  GroundRefuelAdaptorParams params_;
  SimSensor* sensor_ = nullptr;
  std::size_t adaptor_ = 0;
  std::shared_ptr<RobotArmPort> arm_;
  std::mt19937_64 oracle_gen_;
  TemporalDepthFilter temporal_;
  AdaptorNormalFilter normal_filter_;
  std::unique_ptr<StreamedFile> estimates_;
  std::optional<std::uint64_t> last_color_;
  std::optional<Eigen::Isometry3d> X_WB_fixed_;
  std::optional<ConstantAccelerationKalman> kalman_;
  double last_position_stamp_s_ = 0.0;
  std::optional<Eigen::Matrix3d> R_BA_;
  std::optional<Eigen::Isometry3d> X_BA_estimate_;
  double estimate_stamp_s_ = 0.0;
  std::unique_ptr<VisualServo> servo_;
  Eigen::Isometry3d X_FC_ = Eigen::Isometry3d::Identity();
  double last_nozzle_offset_m_ = kNaN;
  bool mated_ = false;
  double mated_time_s_ = 0.0;
  std::int64_t frames_ = 0, visible_frames_ = 0, detected_ = 0, false_detections_ = 0;
  std::vector<double> iou_, ade_, le_, kf_ade_, kf_le_, pnp_position_, pnp_angle_, normal_angle_,
      pose_angle_;
};

}  // namespace

void register_ground_refuel_adaptor(Extensions& extensions) {
  ComponentType type;
  type.name = "ground_refuel_adaptor";
  type.run_files = {"estimates.csv"};
  type.description =
      "seed 001's ground refuelling: adaptor detection, median depth, Eq. 10-13 Kalman, PnP, "
      "visual servo of the arm's nozzle; ADE, LE, IoU";
  declare_params<GroundRefuelAdaptorParams>(type);
  type.create_pipeline = [](const PipelineSpec& spec, World& world, PipelineRuntime& runtime) {
    return std::make_unique<GroundRefuelAdaptorPipeline>(spec, world, runtime);
  };
  extensions.pipelines.add(std::move(type));
}

}  // namespace vtr
