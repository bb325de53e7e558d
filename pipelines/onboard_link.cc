#include "pipelines/onboard_link.h"

#include <algorithm>
#include <cmath>
#include <iostream>

#include "engine/input_error.h"
#include "engine/number_format.h"
#include "engine/stop_request.h"
#include "pipelines/pipeline_config.h"
#include "sensors/peregrine_bridge_params.h"

namespace vtr {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

// The sequence a command-side message answers, if it is one.
std::optional<std::uint32_t> answered_sequence(const VehicleMessage& m, bool* skipped) {
  *skipped = false;
  if (const auto* c = std::get_if<RobotCommandMessage>(&m)) return c->frame_sequence;
  if (const auto* c = std::get_if<ReceiverCommandMessage>(&m)) return c->frame_sequence;
  if (const auto* s = std::get_if<FrameSkippedMessage>(&m)) {
    *skipped = true;
    return s->frame_sequence;
  }
  return std::nullopt;
}

}  // namespace

void visit_params(ParamVisitor& v, OnboardLinkParams& p) {
  v.choice(
      "run", p.run, {"in_process", "onboard"},
      "in_process: the flight code runs inside vtr; onboard: in a separate vtr-onboard process "
      "fed by the sensor's bridge (SIL/HIL), commands coming back on the vehicle link");
  v.choice("mode", p.mode, {"lockstep", "free_running"},
           "onboard, lockstep: the simulation waits for each frame's answer (deterministic); "
           "free_running: paced by the wall clock, commands act when they arrive");
  v.text("vehicle_address", p.vehicle_address,
         "onboard: IPv4 address of vtr's vehicle-link socket (loopback unless given)");
  v.integer("vehicle_port", p.vehicle_port, "",
            "onboard: port of the vehicle-link socket; 0 = the OS picks (written to onboard.json)")
      .within(0, 65535);
  v.number("latency_s", p.latency_s, "s",
           "onboard, lockstep: each command acts this long after its frame's time")
      .within(0, 10);
  v.number("connect_timeout_s", p.connect_timeout_s, "s",
           "onboard: give up when vtr-onboard has not started the camera within this")
      .above(0);
  v.number("command_timeout_s", p.command_timeout_s, "s",
           "onboard, lockstep: give up when a frame's answer has not come within this")
      .above(0);
  v.number("frame_wait_s", p.frame_wait_s, "s",
           "onboard, lockstep: vtr-onboard waits this long for a frame's packets, then drops it "
           "(at least the bridge's delay_s + delay_jitter_s + 0.05 s)")
      .within(0.001, 60);
  v.number("real_time_factor", p.real_time_factor, "",
           "onboard, free_running: simulated seconds per wall-clock second")
      .within(0.01, 100);
  if (v.parsing()) {
    v.require(is_ipv4_address(p.vehicle_address), "vehicle_address",
              "must be an IPv4 address such as 127.0.0.1, got '" + p.vehicle_address + "'");
  }
}

void require_bridged_sensor(ParamVisitor& v, const std::string& sensor,
                            const OnboardLinkParams& p) {
  if (!v.parsing() || !p.onboard()) return;
  const Scenario& scenario = *v.scenario();
  auto it = std::find_if(scenario.sensors.begin(), scenario.sensors.end(),
                         [&](const SensorSpec& s) { return s.name == sensor; });
  const bool bridged = it != scenario.sensors.end() && it->params.holds<FlashLidarParams>() &&
                       it->params.get<FlashLidarParams>().bridge.enabled();
  v.require(bridged, "flight_code",
            "run: onboard needs sensor '" + sensor +
                "' to be a flash_lidar with a bridge (bridge: {protocol: peregrine_udp})");
}

std::unique_ptr<OnboardLink> make_onboard_link(const OnboardLinkParams& params,
                                               const std::string& pipeline, SimSensor* sensor,
                                               const std::string& run_dir, OnboardConfig onboard) {
  auto* lidar = dynamic_cast<FlashLidarSensor*>(sensor);
  if (lidar == nullptr || lidar->camera_bridge() == nullptr)
    throw RunFailure("pipeline '" + pipeline + "': flight_code onboard: the sensor has no bridge");
  const FlashLidarFrame& f = lidar->last_frame();
  OnboardCameraConfig& c = onboard.camera;
  c.width = f.width;
  c.height = f.height;
  c.rate_hz = lidar->params().rate_hz;
  c.K = f.K;
  c.distortion = f.distortion;
  c.fov_horizontal_rad = f.fov_horizontal_rad;
  c.fov_vertical_rad = f.fov_vertical_rad;
  // The host waits for a frame's packets at least as long as the bridge delays them.
  const PeregrineBridgeParams& b = lidar->params().bridge;
  const double delayed = b.delay_s + b.delay_jitter_s;
  onboard.frame_wait_s = std::max(params.frame_wait_s, delayed > 0 ? delayed + 0.05 : 0.0);
  return std::make_unique<OnboardLink>(params, pipeline, *lidar->camera_bridge(), run_dir,
                                       std::move(onboard));
}

OnboardLink::OnboardLink(const OnboardLinkParams& params, const std::string& pipeline,
                         PeregrineCamera& camera, const std::string& run_dir, OnboardConfig onboard)
    : p_(params), pipeline_(pipeline), camera_(camera) {
  std::string error;
  socket_ =
      UdpSocket::bind({p_.vehicle_address, static_cast<std::uint16_t>(p_.vehicle_port)}, &error);
  if (!socket_) fail("vehicle link: " + error);
  onboard.camera.camera = camera_.local();
  onboard.vehicle.link = "udp";
  onboard.vehicle.address = socket_->local();
  onboard.clock = p_.mode == "lockstep" ? "lockstep" : "wall";
  onboard.idle_timeout_s = std::max(p_.connect_timeout_s, p_.command_timeout_s) + 5.0;
  const std::string config_path = run_dir + "/onboard.json";
  write_file_atomic(config_path, onboard_config_json(onboard));
  log_ = std::make_unique<StreamedFile>(run_dir + "/bridge.csv");
  log_->stream() << "frame,t_s,sent_wall_s,answer,answer_wall_s,latency_ms,late\n";
  std::cerr << "vtr: pipeline '" << pipeline_ << "' waits for the flight code: run\n"
            << "  vtr-onboard --config " << config_path << "\n"
            << "  (camera on " << camera_.local().text() << ", vehicle link on "
            << socket_->local().text() << ", " << p_.mode << ")\n";
  wall_start_ = Clock::now();
  const Clock::time_point deadline =
      wall_start_ + std::chrono::duration_cast<Clock::duration>(
                        std::chrono::duration<double>(p_.connect_timeout_s));
  while (!(onboard_ && camera_.configured() &&
           (camera_.running_at_rate() || camera_.one_shot_pending()))) {
    // A stop request ends the wait; the run then stops at its first step, files complete.
    if (stop_request().load()) return;
    if (Clock::now() > deadline) {
      fail("vtr-onboard did not connect within " + format_number(p_.connect_timeout_s) +
           " s (camera " + std::string(camera_.configured() ? "configured" : "not configured") +
           ", vehicle link " + (onboard_ ? "open" : "silent") + "); start it with `vtr-onboard " +
           "--config " + config_path + "`");
    }
    camera_.poll(5);
    receive_available(5);
  }
}

OnboardLink::~OnboardLink() {
  if (!finished_ && onboard_ && socket_) {
    std::string ignored;
    socket_->send_to(encode_vehicle_message(EndOfRunMessage{1}), *onboard_, &ignored);
  }
}

void OnboardLink::fail(const std::string& what) const {
  throw RunFailure("pipeline '" + pipeline_ + "': flight_code onboard: " + what);
}

void OnboardLink::send(const VehicleMessage& message) {
  if (!onboard_) return;
  std::string error;
  socket_->send_to(encode_vehicle_message(message), *onboard_, &error);
}

void OnboardLink::receive_available(int timeout_ms) {
  UdpEndpoint from;
  for (std::optional<std::string> datagram = socket_->receive(timeout_ms, &from); datagram;
       datagram = socket_->receive(0, &from)) {
    if (!onboard_) onboard_ = from;
    if (!(from == *onboard_)) continue;  // one onboard process per link
    // Each datagram on its own: a damaged one cannot hold back the next.
    VehicleLinkDecoder decoder;
    decoder.feed(*datagram);
    const Clock::time_point now = Clock::now();
    while (std::optional<VehicleMessage> message = decoder.next()) handle(*message, now);
    crc_errors_ += decoder.crc_errors();
    malformed_ += decoder.malformed();
  }
}

void OnboardLink::handle(const VehicleMessage& message, Clock::time_point now) {
  if (const auto* status = std::get_if<HostStatusMessage>(&message)) {
    status_ = *status;
    return;
  }
  bool skipped = false;
  const std::optional<std::uint32_t> sequence = answered_sequence(message, &skipped);
  if (!sequence) return;  // feedback-side messages have no business coming from the onboard
  auto it = std::find_if(pending_.begin(), pending_.end(),
                         [&](const Pending& p) { return p.sequence == *sequence; });
  if (it == pending_.end() || it->answered) {
    ++late_;  // an answer to a frame already given up, or a second one
    return;
  }
  it->answered = true;
  ++answers_;
  if (skipped) ++skipped_;
  const double latency_ms = 1e3 * seconds_between(it->sent_wall, now);
  // Free-running: an answer that comes after the next frame went out is late. (Lockstep waits for
  // every answer by design.)
  const bool late = p_.mode != "lockstep" && newest_sent_ != it->sequence;
  if (late) ++late_;
  if (!skipped) {
    latency_ms_.push_back(latency_ms);
    ready_.push_back(message);
  }
  log_->stream() << it->sequence << ',' << format_number(it->due_s - p_.latency_s) << ','
                 << format_number(seconds_between(wall_start_, it->sent_wall)) << ','
                 << (skipped ? "skipped" : "command") << ','
                 << format_number(seconds_between(wall_start_, now)) << ','
                 << format_number(latency_ms) << ',' << (late ? 1 : 0) << '\n';
}

void OnboardLink::frame_captured(std::uint32_t sequence, double stamp_s, bool sent,
                                 VehicleMessage feedback) {
  if (!sent) {
    if (camera_.terminated()) {
      fail("vtr-onboard terminated the camera's run-at-rate before frame " +
           std::to_string(sequence) +
           " (it stopped?): the run cannot go on without its flight code");
    }
    ++frames_not_sent_;
    return;
  }
  if (auto* f = std::get_if<RobotFeedbackMessage>(&feedback)) f->frame_sequence = sequence;
  if (auto* f = std::get_if<ReceiverFeedbackMessage>(&feedback)) f->frame_sequence = sequence;
  // The clock and the feedback in one datagram: the onboard sees both or neither.
  std::string datagram;
  if (p_.mode == "lockstep")
    datagram += encode_vehicle_message(FrameClockMessage{sequence, stamp_s});
  datagram += encode_vehicle_message(feedback);
  std::string error;
  if (onboard_) socket_->send_to(datagram, *onboard_, &error);
  Pending pending;
  pending.sequence = sequence;
  pending.due_s = stamp_s + p_.latency_s;
  pending.sent_wall = Clock::now();
  pending_.push_back(pending);
  newest_sent_ = sequence;
  ++frames_sent_;
}

std::vector<VehicleMessage> OnboardLink::commands_due(double t_s) {
  if (p_.mode == "lockstep") {
    receive_available(0);
    while (!pending_.empty() && pending_.front().due_s <= t_s + 1e-9) {
      const Clock::time_point deadline =
          Clock::now() + std::chrono::duration_cast<Clock::duration>(
                             std::chrono::duration<double>(p_.command_timeout_s));
      while (!pending_.front().answered) {
        throw_if_stop_requested("waiting for vtr-onboard");
        if (Clock::now() > deadline) {
          fail("no answer to frame " + std::to_string(pending_.front().sequence) + " within " +
               format_number(p_.command_timeout_s) +
               " s: the vtr-onboard process stopped or lost its link");
        }
        camera_.poll(0);
        receive_available(2);
        if (!pending_.front().answered && camera_.terminated()) {
          fail("vtr-onboard terminated the camera's run-at-rate while frame " +
               std::to_string(pending_.front().sequence) +
               " waited for its answer (it stopped?): the run cannot go on without its flight "
               "code");
        }
      }
      pending_.pop_front();
    }
  } else {
    if (sim_start_s_ < 0) {
      sim_start_s_ = t_s;
      wall_start_ = Clock::now();
    }
    const Clock::time_point target =
        wall_start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                          (t_s - sim_start_s_) / p_.real_time_factor));
    do {
      throw_if_stop_requested("free-running bridge");
      camera_.poll(0);
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(target - Clock::now());
      receive_available(static_cast<int>(std::clamp<long long>(left.count(), 0, 5)));
    } while (Clock::now() < target);
    // Frames older than the newest answered one will not be answered any more.
    while (!pending_.empty()) {
      const bool newer_answered = std::any_of(pending_.begin() + 1, pending_.end(),
                                              [](const Pending& p) { return p.answered; });
      if (pending_.front().answered) {
        pending_.pop_front();
      } else if (newer_answered) {
        ++unanswered_;
        pending_.pop_front();
      } else {
        break;
      }
    }
  }
  std::vector<VehicleMessage> out;
  out.swap(ready_);
  return out;
}

nlohmann::json OnboardLink::finish(bool ok) {
  nlohmann::json m;
  if (!finished_) {
    finished_ = true;
    send(EndOfRunMessage{static_cast<std::uint8_t>(ok ? 0 : 1)});
    log_->commit();
  }
  unanswered_ += static_cast<std::uint64_t>(std::count_if(
      pending_.begin(), pending_.end(), [](const Pending& p) { return !p.answered; }));
  pending_.clear();
  m["mode"] = p_.mode;
  m["frames_sent"] = frames_sent_;
  m["frames_not_sent"] = frames_not_sent_;
  m["answers"] = answers_;
  m["frames_skipped_by_host"] = skipped_;
  m["commands_late"] = late_;
  m["frames_unanswered"] = unanswered_;
  m["latency_ms_mean"] = mean_of(latency_ms_);
  m["latency_ms_p95"] = p95_of(latency_ms_);
  m["latency_ms_max"] = percentile_of(latency_ms_, 1.0);
  double var = 0.0;
  const double mean = mean_of(latency_ms_);
  for (double x : latency_ms_) var += (x - mean) * (x - mean);
  m["latency_jitter_ms"] = latency_ms_.size() > 1 ? std::sqrt(var / (latency_ms_.size() - 1)) : 0.0;
  const PeregrineCameraStats& c = camera_.stats();
  m["camera_packets_sent"] = c.packets_sent;
  m["camera_packets_lost"] = c.packets_lost;
  m["camera_packets_duplicated"] = c.packets_duplicated;
  m["camera_packets_reordered"] = c.packets_reordered;
  m["camera_datagrams_rejected"] = c.datagrams_rejected;
  m["host_frames_completed"] = status_.frames_completed;
  m["host_frames_dropped"] = status_.frames_dropped;
  m["host_packets_rejected"] = status_.packets_rejected;
  m["host_commands_sent"] = status_.commands_sent;
  m["link_crc_errors"] = crc_errors_;
  m["link_malformed"] = malformed_;
  return m;
}

}  // namespace vtr
