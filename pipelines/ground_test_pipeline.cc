#include "pipelines/ground_test_pipeline.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "engine/atomic_file.h"
#include "engine/input_error.h"
#include "engine/number_format.h"
#include "engine/scenario_loader.h"
#include "engine/scenario_writer.h"
#include "interfaces/units.h"
#include "models/drogue_target.h"
#include "models/ground_robot.h"
#include "onboard/ground_test_flight.h"
#include "perception/pixel_projection.h"
#include "pipelines/drogue_overlay.h"
#include "pipelines/estimate_log.h"
#include "pipelines/pipeline_config.h"
#include "sensors/flash_lidar_sensor.h"

namespace vtr {
namespace {

void visit_guidance(ParamVisitor& v, GroundTestGuidanceParams& g) {
  std::string mode = g.tracking ? "tracking" : "non_tracking";
  v.choice("mode", mode, {"non_tracking", "tracking"},
           "non_tracking: each frame stands alone (Sec. 3.4); tracking: predict + smooth");
  g.tracking = mode == "tracking";
  v.number("trail_distance_m", g.trail_distance_m, "m", "Trail: 70 ft from the drogue").above(0);
  v.number("precontact_distance_m", g.precontact_distance_m, "m",
           "Pre-contact: 20 ft behind the drogue")
      .above(0);
  v.number("cruise_speed_mps", g.cruise_speed_mps, "m/s", "speed toward Trail and Pre-contact")
      .above(0);
  v.number("braking_mps2", g.braking_mps2, "m/s^2", "planned deceleration into a station").above(0);
  v.number("station_tolerance_m", g.station_tolerance_m, "m", "\"at the station\" band").above(0);
  v.number("settle_s", g.settle_s, "s", "time held at each station before moving on").at_least(0);
  v.number("closure_speed_mps", g.closure_speed_mps, "m/s", "closure rate (1.5 ft/s)").above(0);
  v.number("distance_threshold_m", g.distance_threshold_m, "m",
           "Sec. 3.4 line 1: perception stops below it")
      .above(0);
  v.number("hold_speed_mps", g.hold_speed_mps, "m/s", "reduced speed after capture").above(0);
  v.number("hold_ahead_m", g.hold_ahead_m, "m",
           "Hold past the average drogue location (10 ft + 1 ft margin)")
      .above(0);
  v.number("smoothing_time_s", g.smoothing_time_s, "s",
           "tracking mode: alpha-beta filter time constant")
      .above(0);
  std::string average = g.average_from_precontact ? "precontact" : "closure";
  v.choice("hold_average_from", average, {"precontact", "closure"},
           "the average drogue location of Hold (its axis and height steer the blind hold stage) "
           "is taken from Pre-contact on, or over the closure alone");
  g.average_from_precontact = average == "precontact";
  v.number("capture_margin_m", g.capture_margin_m, "m",
           "the blind closure holds its line this far past the last estimate before turning to "
           "Hold (the mean range lies up to the centre body's 0.3 m short of the canopy)")
      .at_least(0);
  v.require(g.precontact_distance_m < g.trail_distance_m, "precontact_distance_m",
            "must be less than trail_distance_m");
  v.require(g.distance_threshold_m < g.precontact_distance_m, "distance_threshold_m",
            "must be less than precontact_distance_m");
}

}  // namespace

void visit_params(ParamVisitor& v, DrogueGroundTestParams& p) {
  v.sensor("sensor", p.sensor, {OutputKind<FlashLidarFrame>::name},
           "the flash LiDAR whose frames are used");
  v.entity("robot", p.robot, {"ground_robot"}, "the ground robot that carries the sensor");
  v.entity("drogue", p.drogue, {"mock_drogue", "ma3_drogue"}, "the drogue to catch");
  v.group("perception", "the Sec. 3.4 drogue-centre estimator",
          [&] { visit_params(v, p.perception); });
  v.group("guidance", "the Sec. 3.5 guidance", [&] { visit_guidance(v, p.guidance); });
  // Sec. 3.6: R_c is 4 in inside the canopy ring.
  if (v.parsing()) {
    p.catch_criteria.capture_radius_m =
        0.5 * drogue_outer_diameter_m(*v.scenario()->find_entity(p.drogue)) - 4 * kInch;
  }
  v.group("catch", "the AARD catch criteria (Sec. 3.6)",
          [&] { visit_params(v, p.catch_criteria); });
  v.number("end_after_hold_s", p.end_after_hold_s, "s",
           "the run ends this long after the robot stops at Hold")
      .at_least(0);
  v.group("flight_code",
          "where the estimator and guidance run: in vtr, or in vtr-onboard (SIL/HIL)",
          [&] { visit_params(v, p.flight_code); });
  require_bridged_sensor(v, p.sensor, p.flight_code);
}

namespace {

class DrogueGroundTest final : public SimPipeline {
 public:
  DrogueGroundTest(const PipelineSpec& spec, World& world, PipelineRuntime& runtime)
      : name_(spec.name),
        p_(spec.params.get<DrogueGroundTestParams>()),
        judge_(p_.catch_criteria),
        overlay_(runtime.scenario.record.overlay) {
    lidar_ = runtime.find_sensor(p_.sensor);
    frame_ = lidar_ == nullptr ? nullptr : lidar_->outputs().latest<FlashLidarFrame>();
    robot_ = world.port<GroundRobotPort>(p_.robot);
    drogue_ = world.port<DrogueTarget>(p_.drogue);
    if (frame_ == nullptr || !robot_ || !drogue_)
      throw RunFailure("pipeline '" + name_ + "': sensor, robot or drogue port missing");
    flight_.emplace(p_.perception, p_.guidance, lidar_->period_s());
    if (p_.flight_code.onboard()) {
      OnboardConfig onboard;
      onboard.program = "drogue_ground_test";
      onboard.perception = p_.perception;
      onboard.guidance = p_.guidance;
      link_ = make_onboard_link(p_.flight_code, name_, lidar_, runtime.run_dir, onboard);
    }
    overlay_ = overlay_ && lidar_->recording();
    estimates_ = std::make_unique<StreamedFile>(runtime.run_dir + "/estimates.csv");
    estimates_->stream()
        << "t_s,frame,phase,perceiving,valid,pixels_passed,inliers,u_px,v_px,radius_px,range_m,"
           "x_S_m,y_S_m,z_S_m,true_u_px,true_v_px,true_x_S_m,true_y_S_m,true_z_S_m,"
           "true_range_m,centre_error_px,centre_error_m,range_error_m,probe_along_m,"
           "probe_radial_m,cmd_speed_mps,cmd_yaw_rate_radps,cmd_turret_rad,cmd_lift_m,"
           "lateral_error_m,along_error_m\n";
  }

  const std::string& name() const override { return name_; }

  void after_step(World& world) override {
    const double t = world.time_s();
    const Eigen::Isometry3d X_WS = lidar_->pose_in_world(world);
    const Eigen::Isometry3d X_WD = world.state(drogue_->body).pose();
    judge_.update(t, X_WS.translation(), X_WD);
    if (lidar_->frame_count() != frames_seen_) {
      frames_seen_ = lidar_->frame_count();
      if (link_) {
        on_onboard_frame(t, *frame_, X_WS, X_WD);
      } else {
        on_frame(*frame_, X_WS, X_WD);
      }
    } else if (link_) {
      apply_onboard_commands(t);
    }
    if (phase() == ApproachPhase::kDone && !done_at_s_) done_at_s_ = t;
    finished_ = done_at_s_ && t >= *done_at_s_ + p_.end_after_hold_s - 1e-9;
  }

  bool finished() const override { return finished_; }

  nlohmann::json finish(const World&) override {
    estimates_->commit();
    nlohmann::json m;
    if (link_) m["bridge"] = link_->finish(true);
    m["outcome"] = judge_.outcome();
    m["miss_distance_m"] = number_or_null(judge_.miss_distance_m());
    m["time_to_capture_s"] = number_or_null(judge_.time_to_capture_s());
    m["left_tube"] = judge_.left_tube();
    m["capture_radius_m"] = p_.catch_criteria.capture_radius_m;
    m["hold_depth_m"] = p_.catch_criteria.hold_depth_m;
    m["left_hold_zone"] = judge_.left_hold_zone();
    m["hold_max_radial_m"] = judge_.hold_max_radial_m();
    m["max_depth_m"] = judge_.max_depth_m();
    m["time_to_hold_s"] = number_or_null(judge_.hold_reached_s());
    log_.write_metrics(m);
    m["range_error_m_mean"] = mean_of(range_error_m_);
    m["center_error_lateral_m_mean"] = mean_of(lateral_error_m_);
    m["center_error_along_m_mean"] = mean_of(along_error_m_);
    m["final_phase"] = approach_phase_name(phase());
    return m;
  }

 private:
  void on_frame(const FlashLidarFrame& frame, const Eigen::Isometry3d& X_WS,
                const Eigen::Isometry3d& X_WD) {
    const GroundTestFlightStep step = flight_->on_frame(frame, robot_->feedback);
    robot_->command = step.command;
    const bool perceiving = step.perceiving;
    const DrogueCentreEstimate& estimate = step.estimate;
    const ApproachPhase phase = step.phase;

    // Truth: the canopy centre in the optical frame, projected with the frame's own model.
    const Eigen::Vector3d p_S = X_WS.inverse() * X_WD.translation();
    const Eigen::Vector2d uv = project_to_pixel(frame, p_S);
    // The 3-D error split along and across the line of sight to the truth. The estimate's range
    // is the mean over every passed pixel (Sec. 3.4 lines 10 and 14), the centre-body ring's
    // included, so it sits off the canopy centre along the line of sight (README, "Centre error
    // in metres"); the lateral part is what the pixel error measures (pixel error x range / f).
    double err_px = NAN, err_m = NAN, err_range = NAN, err_lateral = NAN, err_along = NAN;
    if (estimate.valid) {
      err_px = (estimate.centre_px - uv).norm();
      err_m = (estimate.centre_S_m - p_S).norm();
      err_range = std::abs(estimate.mean_range_m - p_S.norm());
      range_error_m_.push_back(err_range);
      const Eigen::Vector3d sight = p_S.normalized(), e = estimate.centre_S_m - p_S;
      err_along = e.dot(sight);
      err_lateral = (e - err_along * sight).norm();
      lateral_error_m_.push_back(err_lateral);
      along_error_m_.push_back(err_along);
    }
    if (perceiving) log_.add(estimate.valid, err_px, err_m);
    const auto num = csv_number;
    const GroundRobotCommand& c = robot_->command;
    std::ostream& out = estimates_->stream();
    out << format_number(frame.stamp_s) << ',' << frame.sequence << ','
        << approach_phase_name(phase) << ',' << perceiving << ',' << estimate.valid << ','
        << estimate.pixels_passed << ',' << estimate.inliers << ',';
    EstimateLog::write_estimate_cells(out, estimate, estimate.centre_S_m);
    out << num(uv.x()) << ',' << num(uv.y()) << ',' << num(p_S.x()) << ',' << num(p_S.y()) << ','
        << num(p_S.z()) << ',' << num(p_S.norm()) << ',' << num(err_px) << ',' << num(err_m) << ','
        << num(err_range) << ',' << num(judge_.along_m()) << ',' << num(judge_.radial_m()) << ','
        << num(c.base_speed_mps) << ',' << num(c.base_yaw_rate_radps) << ','
        << num(c.turret_angle_rad) << ',' << num(c.lift_height_m) << ',' << num(err_lateral) << ','
        << num(err_along) << '\n';
    if (overlay_ && lidar_->records(frame.sequence)) {
      write_file_atomic(lidar_->frame_file(frame.sequence, "_overlay.png"),
                        drogue_overlay_png(frame, estimate));
    }
  }

  // The flight code's phase: the in-process guidance's, or the one vtr-onboard last reported.
  ApproachPhase phase() const {
    if (!link_) return flight_->guidance().phase();
    return static_cast<ApproachPhase>(
        std::min<int>(link_->host_status().flight_state, static_cast<int>(ApproachPhase::kDone)));
  }

  void apply_onboard_commands(double t) {
    for (const VehicleMessage& m : link_->commands_due(t)) {
      if (const auto* c = std::get_if<RobotCommandMessage>(&m)) robot_->command = c->command;
    }
  }

  // Onboard: the frame went over the bridge; its feedback goes on the vehicle link, and (lockstep,
  // no latency) the answer is applied in this same step, as the in-process code would. The row
  // keeps the truth and the command in effect; the estimate lives in vtr-onboard.
  void on_onboard_frame(double t, const FlashLidarFrame& frame, const Eigen::Isometry3d& X_WS,
                        const Eigen::Isometry3d& X_WD) {
    const ApproachPhase before = phase();
    auto* lidar = static_cast<FlashLidarSensor*>(lidar_);
    link_->frame_captured(static_cast<std::uint32_t>(frame.sequence), frame.stamp_s,
                          lidar->last_frame_sent(), RobotFeedbackMessage{0, robot_->feedback});
    apply_onboard_commands(t);
    const Eigen::Vector3d p_S = X_WS.inverse() * X_WD.translation();
    const Eigen::Vector2d uv = project_to_pixel(frame, p_S);
    const auto num = csv_number;
    const GroundRobotCommand& c = robot_->command;
    std::ostream& out = estimates_->stream();
    out << format_number(frame.stamp_s) << ',' << frame.sequence << ','
        << approach_phase_name(before) << ",,,,,,,,,,,," << num(uv.x()) << ',' << num(uv.y()) << ','
        << num(p_S.x()) << ',' << num(p_S.y()) << ',' << num(p_S.z()) << ',' << num(p_S.norm())
        << ",,,," << num(judge_.along_m()) << ',' << num(judge_.radial_m()) << ','
        << num(c.base_speed_mps) << ',' << num(c.base_yaw_rate_radps) << ','
        << num(c.turret_angle_rad) << ',' << num(c.lift_height_m) << ",,\n";
  }

  std::string name_;
  DrogueGroundTestParams p_;
  std::optional<GroundTestFlight> flight_;  // the flight code, made once the sensor is known
  CatchJudge judge_;
  bool overlay_;
  SimSensor* lidar_ = nullptr;              // the sensor (typed output below)
  const FlashLidarFrame* frame_ = nullptr;  // its latest "lidar_frame" output
  std::shared_ptr<GroundRobotPort> robot_;
  std::shared_ptr<DrogueTarget> drogue_;
  std::unique_ptr<StreamedFile> estimates_;
  std::unique_ptr<OnboardLink> link_;  // flight_code onboard: the vehicle link
  std::uint64_t frames_seen_ = 0;
  std::optional<double> done_at_s_;
  bool finished_ = false;
  EstimateLog log_;
  std::vector<double> range_error_m_;
  std::vector<double> lateral_error_m_, along_error_m_;  // per valid estimate, metres
};

}  // namespace

void register_drogue_ground_test(Extensions& extensions) {
  ComponentType type;
  type.name = "drogue_ground_test";
  type.run_files = {"estimates.csv", "onboard.json", "bridge.csv"};
  type.description =
      "seed 000 ground test: Sec. 3.4 drogue centre -> Sec. 3.5 guidance -> robot, AARD catch";
  declare_params<DrogueGroundTestParams>(type);
  type.create_pipeline = [](const PipelineSpec& spec, World& world, PipelineRuntime& runtime) {
    return std::unique_ptr<SimPipeline>(std::make_unique<DrogueGroundTest>(spec, world, runtime));
  };
  extensions.pipelines.add(std::move(type));
}

}  // namespace vtr
