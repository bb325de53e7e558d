#include "pipelines/probe_drogue_approach.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "controllers/probe_drogue_guidance.h"
#include "engine/atomic_file.h"
#include "engine/input_error.h"
#include "engine/number_format.h"
#include "engine/scenario_writer.h"
#include "interfaces/units.h"
#include "models/drogue_target.h"
#include "models/hose_drogue.h"
#include "models/receiver_aircraft.h"
#include "onboard/probe_drogue_flight.h"
#include "perception/drogue_centre.h"
#include "perception/pixel_projection.h"
#include "pipelines/catch_criteria.h"
#include "pipelines/drogue_overlay.h"
#include "pipelines/estimate_log.h"
#include "pipelines/hose_trail_monitor.h"
#include "pipelines/onboard_link.h"
#include "pipelines/pipeline_config.h"

namespace vtr {
namespace {

struct ApproachParams {
  std::string sensor, receiver, drogue;
  DrogueCentreParams perception;
  ProbeDrogueGuidanceParams guidance;
  // The hold stage in the air, as seed 000 Sec. 3.5 has it: the Hold is 10 ft ahead of the
  // average drogue location, and the latched drogue (models/drogue_coupling_latch.h) goes with
  // the probe, so the depth is the probe's travel along the drogue axis from where it crossed the
  // plane. The guidance pushes in for 3 s at 1.2 m/s (3.6 m).
  CatchCriteriaParams catch_criteria{0.3429 - 0.1016, 0.6096, 3.048, HoldDepthFrom::kCrossingPoint};
  double end_after_contact_s = 4.0;
  OnboardLinkParams flight_code;  ///< in process, or in vtr-onboard over the sensor's bridge
};

void visit_guidance(ParamVisitor& v, ProbeDrogueGuidanceParams& g) {
  v.number("precontact_distance_m", g.precontact_distance_m, "m",
           "pre-contact station behind the drogue (12 ft)")
      .above(0);
  v.number("station_tolerance_m", g.station_tolerance_m, "m",
           "at station: along and cross errors below this")
      .above(0);
  v.number("closure_speed_mps", g.closure_speed_mps, "m/s", "closure rate relative to the drogue")
      .above(0);
  v.number("approach_speed_mps", g.approach_speed_mps, "m/s",
           "along-track speed limit before closure")
      .above(0);
  v.number("along_gain_per_s", g.along_gain_per_s, "1/s", "along-track position gain").above(0);
  v.number("push_in_s", g.push_in_s, "s", "keep closing this long after contact").above(0);
  v.number("settle_s", g.settle_s, "s", "time at station before closure").at_least(0);
  v.number("drogue_period_s", g.drogue_period_s, "s",
           "drogue estimator: pendulum period of the hose-drogue motion model")
      .within(0.5, 100);
  v.number("drogue_damping_ratio", g.drogue_damping_ratio, "",
           "drogue estimator: pendulum damping ratio of the motion model")
      .within(0, 5);
  v.number("drogue_force_sigma_mps2", g.drogue_force_sigma_mps2, "m/s^2",
           "drogue estimator: turbulence force per unit mass on the drogue, 1 sigma (a "
           "first-order Gauss-Markov process)")
      .above(0);
  v.number("drogue_force_time_s", g.drogue_force_time_s, "s",
           "drogue estimator: correlation time of the turbulence force")
      .within(0.01, 100);
  v.number("drogue_accel_psd_m2ps3", g.drogue_accel_psd_m2ps3, "m^2/s^3",
           "drogue estimator: spectral density of the white acceleration besides the force")
      .above(0);
  v.number("drogue_drift_psd_m2ps", g.drogue_drift_psd_m2ps, "m^2/s",
           "drogue estimator: spectral density of the mean trail position's drift")
      .above(0);
  v.number("cross_sigma_m", g.cross_sigma_m, "m", "drogue estimator: fix noise across the track")
      .above(0);
  v.number("range_sigma_m", g.range_sigma_m, "m",
           "drogue estimator: fix noise along the track (LiDAR range)")
      .above(0);
  v.number("lead_time_s", g.lead_time_s, "s",
           "aim at the drogue predicted this far ahead (frame latency)")
      .at_least(0);
  v.number("receiver_time_constant_s", g.receiver_time_constant_s, "s",
           "assumed time constant of the receiver's velocity loop (inverted by the command)")
      .within(0.01, 100);
  v.number("max_accel_mps2", g.max_accel_mps2, "m/s^2", "commanded acceleration limit").above(0);
  v.number("max_jerk_mps3", g.max_jerk_mps3, "m/s^3", "commanded acceleration rate limit").above(0);
  v.number("track_bandwidth_radps", g.track_bandwidth_radps, "rad/s",
           "natural frequency of the cross-track tracking loop")
      .within(0.01, 100);
  v.number("track_damping_ratio", g.track_damping_ratio, "",
           "damping ratio of the cross-track tracking loop")
      .above(0);
  v.number("along_velocity_gain_per_s", g.along_velocity_gain_per_s, "1/s",
           "along-track velocity gain")
      .above(0);
  v.number("push_gate_m", g.push_gate_m, "m",
           "closure starts only with the cross tracking error below this")
      .above(0);
  v.number("push_accel_fraction", g.push_accel_fraction, "",
           "closure starts only when the drogue's predicted acceleration until contact stays "
           "below this fraction of max_accel_mps2")
      .above(0);
  v.number("abort_cross_error_m", g.abort_cross_error_m, "m",
           "closure breaks off back to pre-contact above this cross error")
      .above(0);
  v.number("abort_distance_m", g.abort_distance_m, "m",
           "closure breaks off only while the probe is farther than this from the drogue")
      .at_least(0);
}

void visit_params(ParamVisitor& v, ApproachParams& p) {
  v.sensor("sensor", p.sensor, {OutputKind<FlashLidarFrame>::name},
           "the flash LiDAR whose frames are used");
  v.entity("receiver", p.receiver, {"receiver_aircraft"}, "the receiver that flies the probe");
  v.entity("drogue", p.drogue, {"hose_drogue"}, "the hose and drogue to engage");
  v.group("perception", "the seed 000 Sec. 3.4 drogue-centre estimator",
          [&] { visit_params(v, p.perception); });
  v.group("guidance", "the probe-and-drogue approach guidance",
          [&] { visit_guidance(v, p.guidance); });
  if (v.parsing()) {
    p.catch_criteria.capture_radius_m =
        0.5 * drogue_outer_diameter_m(*v.scenario()->find_entity(p.drogue)) - 4 * kInch;
  }
  v.group("catch", "the AARD catch criteria (seed 000 Sec. 3.6)",
          [&] { visit_params(v, p.catch_criteria); });
  v.number("end_after_contact_s", p.end_after_contact_s, "s",
           "the run ends this long after contact")
      .at_least(0);
  v.group("flight_code",
          "where the estimator and guidance run: in vtr, or in vtr-onboard (SIL/HIL)",
          [&] { visit_params(v, p.flight_code); });
  require_bridged_sensor(v, p.sensor, p.flight_code);
}

class ProbeDrogueApproach final : public SimPipeline {
 public:
  ProbeDrogueApproach(const PipelineSpec& spec, World& world, PipelineRuntime& runtime)
      : name_(spec.name),
        p_(spec.params.get<ApproachParams>()),
        flight_(p_.perception, p_.guidance),
        judge_(p_.catch_criteria),
        monitor_(world, p_.drogue, runtime.scenario, runtime.run_dir + "/hose.csv"),
        overlay_(runtime.scenario.record.overlay) {
    lidar_ = runtime.find_sensor(p_.sensor);
    frame_ = lidar_ == nullptr ? nullptr : lidar_->outputs().latest<FlashLidarFrame>();
    receiver_ = world.port<ReceiverAircraftPort>(p_.receiver);
    drogue_ = world.port<DrogueTarget>(p_.drogue);
    hose_ = world.port<HoseDroguePort>(p_.drogue + "/hose");
    coupling_ = world.port<DrogueCouplingState>(p_.drogue + "/coupling");
    if (frame_ == nullptr || !receiver_ || !drogue_ || !hose_ || !coupling_)
      throw RunFailure("pipeline '" + name_ + "': sensor, receiver or drogue port missing");
    overlay_ = overlay_ && lidar_->recording();
    if (p_.flight_code.onboard()) {
      OnboardConfig onboard;
      onboard.program = "probe_drogue_approach";
      onboard.perception = p_.perception;
      onboard.probe_guidance = p_.guidance;
      link_ = make_onboard_link(p_.flight_code, name_, lidar_, runtime.run_dir, onboard);
    }
    estimates_ = std::make_unique<StreamedFile>(runtime.run_dir + "/estimates.csv");
    estimates_->stream()
        << "t_s,frame,phase,valid,pixels_passed,inliers,u_px,v_px,radius_px,range_m,x_W_m,y_W_m,"
           "z_W_m,true_u_px,true_v_px,true_x_W_m,true_y_W_m,true_z_W_m,true_range_m,"
           "centre_error_px,centre_error_m,probe_along_m,probe_radial_m,cmd_vx_mps,cmd_vy_mps,"
           "cmd_vz_mps,kf_x_W_m,kf_y_W_m,kf_z_W_m,kf_vx_W_mps,kf_vy_W_mps,kf_vz_W_mps\n";
  }

  const std::string& name() const override { return name_; }

  void after_step(World& world) override {
    const double t = world.time_s();
    const Eigen::Isometry3d X_WR = world.state(drogue_->body).pose();
    const Eigen::Vector3d tip_W = world.state(receiver_->body).pose() * receiver_->probe_tip_B_m;
    const double previous_along = judge_.along_m();
    const bool crossed = judge_.crossing_s().has_value();
    judge_.update(t, tip_W, X_WR);
    if (!crossed && judge_.crossing_s() && world.step_index() > 0)
      closure_rate_mps_ = (previous_along - judge_.along_m()) / world.dt_s();
    monitor_.sample(world);
    if (coupling_->latched_body) coupling_loads_n_.push_back(coupling_->load_n);
    if (lidar_->frame_count() != frames_seen_) {
      frames_seen_ = lidar_->frame_count();
      if (link_) {
        on_onboard_frame(world, *frame_, X_WR, tip_W);
      } else {
        on_frame(world, *frame_, X_WR, tip_W);
      }
    } else if (link_) {
      world_time_s_ = t;
      apply_onboard_commands();
    }
    if (closure_started_s()) monitor_.end_free_trail(*closure_started_s());
    finished_ = judge_.crossing_s() && t >= *judge_.crossing_s() + p_.end_after_contact_s - 1e-9;
  }

  bool finished() const override { return finished_; }

  nlohmann::json finish(const World& world) override {
    estimates_->commit();
    monitor_.commit();
    nlohmann::json m = monitor_.metrics();
    if (link_) m["bridge"] = link_->finish(true);
    m["outcome"] = judge_.outcome();
    m["miss_distance_m"] = number_or_null(judge_.miss_distance_m());
    m["closure_rate_mps_at_contact"] = number_or_null(closure_rate_mps_);
    m["time_to_contact_s"] = number_or_null(judge_.crossing_s());
    m["closure_started_s"] = number_or_null(closure_started_s());
    m["aborted_closures"] = flight_.guidance().aborted_closures();
    m["left_tube"] = judge_.left_tube();
    m["capture_radius_m"] = p_.catch_criteria.capture_radius_m;
    m["hold_depth_m"] = p_.catch_criteria.hold_depth_m;
    m["hold_progress_m"] = judge_.hold_progress_m();
    m["left_hold_zone"] = judge_.left_hold_zone();
    m["time_to_hold_s"] = number_or_null(judge_.hold_reached_s());
    // The reception coupling: latched time and the load through it (every step while latched).
    m["coupling_latches"] = coupling_->latches;
    m["coupling_releases"] = coupling_->releases;
    m["coupling_latched_s"] = static_cast<double>(coupling_loads_n_.size()) * world.dt_s();
    m["coupling_load_median_n"] = percentile_of(coupling_loads_n_, 0.5);
    m["coupling_load_p95_n"] = p95_of(coupling_loads_n_);
    m["coupling_load_max_n"] = percentile_of(coupling_loads_n_, 1.0);
    log_.write_metrics(m);
    m["final_phase"] = refuelling_phase_name(phase());
    return m;
  }

 private:
  void on_frame(World& world, const FlashLidarFrame& frame, const Eigen::Isometry3d& X_WR,
                const Eigen::Vector3d& tip_W) {
    const Eigen::Isometry3d X_WS = lidar_->pose_in_world(world);
    // Navigation: the simulation's world frame is N (a perfect INS).
    ReceiverNavigation nav;
    nav.p_probe_tip_N_m = tip_W;
    nav.v_N_mps = world.state(receiver_->body).v_WB_mps;
    nav.track_axis_N = world.state(hose_->tanker_body).pose().linear().col(0);
    const ProbeDrogueFlightStep step = flight_.on_frame(frame, X_WS, nav);
    const DrogueCentreEstimate& estimate = step.estimate;
    const Eigen::Vector3d& p_W = step.p_N_m;
    const RefuellingPhase phase = step.phase;
    const Eigen::Vector3d& command = step.velocity_command_N_mps;
    receiver_->velocity_command_W_mps = command;

    const Eigen::Vector3d p_S = X_WS.inverse() * X_WR.translation();
    const Eigen::Vector2d uv = project_to_pixel(frame, p_S);
    double err_px = NAN, err_m = NAN;
    if (estimate.valid) {
      err_px = (estimate.centre_px - uv).norm();
      err_m = (p_W - X_WR.translation()).norm();
    }
    log_.add(estimate.valid, err_px, err_m);
    const auto num = csv_number;
    std::ostream& out = estimates_->stream();
    out << format_number(frame.stamp_s) << ',' << frame.sequence << ','
        << refuelling_phase_name(phase) << ',' << estimate.valid << ',' << estimate.pixels_passed
        << ',' << estimate.inliers << ',';
    EstimateLog::write_estimate_cells(out, estimate, p_W);
    const Eigen::Vector3d& truth = X_WR.translation();
    out << num(uv.x()) << ',' << num(uv.y()) << ',' << num(truth.x()) << ',' << num(truth.y())
        << ',' << num(truth.z()) << ',' << num(p_S.norm()) << ',' << num(err_px) << ','
        << num(err_m) << ',' << num(judge_.along_m()) << ',' << num(judge_.radial_m()) << ','
        << num(command.x()) << ',' << num(command.y()) << ',' << num(command.z());
    // The guidance's filtered drogue (Kalman filter): position and velocity.
    Eigen::Vector3d kf_p = Eigen::Vector3d::Constant(NAN), kf_v = kf_p;
    if (flight_.guidance().drogue_estimate_N_m())
      flight_.guidance().predict_drogue(0.0, &kf_p, &kf_v, nullptr);
    for (int k = 0; k < 3; ++k) out << ',' << num(kf_p(k));
    for (int k = 0; k < 3; ++k) out << ',' << num(kf_v(k));
    out << '\n';
    if (overlay_ && lidar_->records(frame.sequence)) {
      write_file_atomic(lidar_->frame_file(frame.sequence, "_overlay.png"),
                        drogue_overlay_png(frame, estimate));
    }
  }

  // The guidance's phase: the in-process one, or what vtr-onboard last reported.
  RefuellingPhase phase() const {
    if (!link_) return flight_.guidance().phase();
    return static_cast<RefuellingPhase>(
        std::min<int>(link_->host_status().flight_state, static_cast<int>(RefuellingPhase::kDone)));
  }
  // When the (last) closure began: the guidance's, or onboard the stamp of the frame whose answer
  // first reported the closure.
  std::optional<double> closure_started_s() const {
    return link_ ? onboard_closure_s_ : flight_.guidance().closure_started_s();
  }

  void apply_onboard_commands() {
    for (const VehicleMessage& m : link_->commands_due(world_time_s_)) {
      const auto* c = std::get_if<ReceiverCommandMessage>(&m);
      if (c == nullptr) continue;
      receiver_->velocity_command_W_mps =
          Eigen::Vector3d(c->velocity_N_mps[0], c->velocity_N_mps[1], c->velocity_N_mps[2]);
      const bool closing = phase() == RefuellingPhase::kClosure;
      if (closing && !was_closing_) onboard_closure_s_ = frame_stamps_.at(c->frame_sequence);
      // Answers come in frame order: this frame's stamp and older ones are needed no more.
      frame_stamps_.erase(frame_stamps_.begin(), frame_stamps_.upper_bound(c->frame_sequence));
      was_closing_ = closing;
    }
  }

  // Onboard: the frame went over the bridge; the receiver's navigation (here the truth: the world
  // is N) goes on the vehicle link and the velocity command that comes back flies the receiver.
  void on_onboard_frame(World& world, const FlashLidarFrame& frame, const Eigen::Isometry3d& X_WR,
                        const Eigen::Vector3d& tip_W) {
    world_time_s_ = world.time_s();
    const RefuellingPhase before = phase();
    const Eigen::Isometry3d X_WS = lidar_->pose_in_world(world);
    ReceiverFeedbackMessage nav;
    nav.stamp_s = frame.stamp_s;
    const Eigen::Vector3d v = world.state(receiver_->body).v_WB_mps;
    const Eigen::Vector3d axis = world.state(hose_->tanker_body).pose().linear().col(0);
    for (int r = 0; r < 3; ++r) {
      nav.p_probe_tip_N_m[r] = tip_W(r);
      nav.v_N_mps[r] = v(r);
      nav.track_axis_N[r] = axis(r);
      nav.p_NS_m[r] = X_WS.translation()(r);
      for (int c = 0; c < 3; ++c) nav.R_NS[3 * r + c] = X_WS.linear()(r, c);
    }
    const auto sequence = static_cast<std::uint32_t>(frame.sequence);
    frame_stamps_[sequence] = frame.stamp_s;
    link_->frame_captured(sequence, frame.stamp_s,
                          static_cast<FlashLidarSensor*>(lidar_)->last_frame_sent(), nav);
    apply_onboard_commands();
    const Eigen::Vector3d p_S = X_WS.inverse() * X_WR.translation();
    const Eigen::Vector2d uv = project_to_pixel(frame, p_S);
    const auto num = csv_number;
    const Eigen::Vector3d& truth = X_WR.translation();
    const Eigen::Vector3d& command = receiver_->velocity_command_W_mps;
    estimates_->stream() << format_number(frame.stamp_s) << ',' << frame.sequence << ','
                         << refuelling_phase_name(before) << ",,,,,,,,,,," << num(uv.x()) << ','
                         << num(uv.y()) << ',' << num(truth.x()) << ',' << num(truth.y()) << ','
                         << num(truth.z()) << ',' << num(p_S.norm()) << ",,,"
                         << num(judge_.along_m()) << ',' << num(judge_.radial_m()) << ','
                         << num(command.x()) << ',' << num(command.y()) << ',' << num(command.z())
                         << ",,,,,,\n";
  }

  std::string name_;
  ApproachParams p_;
  ProbeDrogueFlight flight_;  // the flight code
  CatchJudge judge_;
  HoseTrailMonitor monitor_;
  bool overlay_;
  SimSensor* lidar_ = nullptr;              // the sensor (typed output below)
  const FlashLidarFrame* frame_ = nullptr;  // its latest "lidar_frame" output
  std::shared_ptr<ReceiverAircraftPort> receiver_;
  std::shared_ptr<DrogueTarget> drogue_;
  std::shared_ptr<HoseDroguePort> hose_;
  std::shared_ptr<DrogueCouplingState> coupling_;
  std::vector<double> coupling_loads_n_;  // load through the latched coupling each step, N
  std::unique_ptr<StreamedFile> estimates_;
  std::unique_ptr<OnboardLink> link_;             // flight_code onboard: the vehicle link
  std::map<std::uint32_t, double> frame_stamps_;  // onboard: unanswered frames' stamps, seconds
  std::optional<double> onboard_closure_s_;
  bool was_closing_ = false;
  double world_time_s_ = 0.0;  // onboard: the time of the step being handled
  std::uint64_t frames_seen_ = 0;
  bool finished_ = false;
  std::optional<double> closure_rate_mps_;
  EstimateLog log_;
};

}  // namespace

void register_probe_drogue_approach(Extensions& extensions) {
  ComponentType type;
  type.name = "probe_drogue_approach";
  type.run_files = {"estimates.csv", "hose.csv", "onboard.json", "bridge.csv"};
  type.description =
      "airborne probe and drogue: nose LiDAR -> Sec. 3.4 estimator -> guidance -> receiver";
  declare_params<ApproachParams>(type);
  type.create_pipeline = [](const PipelineSpec& spec, World& world, PipelineRuntime& runtime) {
    return std::unique_ptr<SimPipeline>(
        std::make_unique<ProbeDrogueApproach>(spec, world, runtime));
  };
  extensions.pipelines.add(std::move(type));
}

}  // namespace vtr
