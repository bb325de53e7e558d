#include "onboard/onboard_host.h"

#include <algorithm>
#include <chrono>
#include <deque>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "interfaces/peregrine_host.h"
#include "interfaces/vehicle_link.h"
#include "onboard/ground_test_flight.h"
#include "onboard/probe_drogue_flight.h"
#include "onboard/vehicle_transport.h"

namespace vtr {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Seconds as a person writes them: "30", "0.25".
std::string seconds_text(double s) {
  std::ostringstream out;
  out << s;
  return out.str();
}

// A frame the simulation announced (lockstep) and what has come of it.
struct Announced {
  std::uint32_t sequence = 0;
  double stamp_s = 0.0;
  std::optional<VehicleMessage> feedback;  // robot_feedback or receiver_feedback
  Clock::time_point arrived;
};

class Host {
 public:
  Host(const OnboardConfig& config, std::ostream& log) : config_(config), log_(log) {
    PeregrineHostConfig camera;
    camera.camera = config.camera.camera;
    camera.local = config.camera.local;
    // A camera off this machine cannot answer a socket bound to loopback: listen everywhere.
    if (!is_loopback_address(camera.camera.address) && is_loopback_address(camera.local.address))
      camera.local.address = "0.0.0.0";
    camera.stream.width = config.camera.width;
    camera.stream.height = config.camera.height;
    camera.stream.packets_per_frame = config.camera.packets_per_frame;
    std::string error;
    std::optional<PeregrineHost> host = PeregrineHost::open(camera, &error);
    if (!host) throw std::runtime_error("camera link: " + error);
    host_.emplace(std::move(*host));
    vehicle_ = open_vehicle_transport(config.vehicle);
    if (config.program == "drogue_ground_test") {
      ground_.emplace(config.perception, config.guidance, 1.0 / config.camera.rate_hz);
    } else {
      probe_.emplace(config.perception, config.probe_guidance);
    }
  }

  OnboardRunSummary run(const std::atomic<bool>& stop) {
    start_ = Clock::now();
    log_ << "vtr-onboard: " << config_.program << ", camera " << config_.camera.camera.text()
         << " (host socket " << host_->local().text() << "), vehicle " << vehicle_->describe()
         << ", clock " << config_.clock << "\n";
    std::string error;
    Clock::time_point last_activity = Clock::now();
    Clock::time_point configured_at;
    bool started = false;
    while (!stop.load()) {
      // Until the first packet comes, a host keeps configuring the camera (it may boot after the
      // host) and greeting the vehicle (it learns the host's address from that hello).
      if (host_->stats().packets_received == 0 &&
          (!started || seconds_since(configured_at) > 1.0)) {
        send_status_then({});
        if (!host_->configure(&error) || !host_->start_run_at_rate(&error))
          return fail("cannot command the camera: " + error);
        configured_at = Clock::now();
        started = true;
      }
      bool activity = false;
      while (std::optional<PeregrineHostFrame> f =
                 host_->receive_frame(0, [&] { return seconds_since(start_); })) {
        activity = true;
        on_frame(std::move(*f));
      }
      bool closed = false;
      const std::string bytes = vehicle_->receive(1, &closed);
      if (closed) return fail("the vehicle link closed");
      if (!bytes.empty()) {
        activity = true;
        // A datagram is decoded on its own (a damaged one cannot hold back the next); a serial
        // line is one stream.
        if (vehicle_->datagrams()) end_datagram();
        decoder_.feed(bytes);
        while (std::optional<VehicleMessage> m = decoder_.next()) {
          if (const auto* end = std::get_if<EndOfRunMessage>(&*m)) return end_of_run(end->reason);
          on_message(*m);
        }
      }
      if (lockstep()) answer_announced();
      if (activity) {
        last_activity = Clock::now();
      } else if (seconds_since(last_activity) > config_.idle_timeout_s) {
        return fail("nothing from the camera or the vehicle for " +
                    seconds_text(config_.idle_timeout_s) + " s");
      }
    }
    log_ << "vtr-onboard: stopped\n";
    return finish(1);
  }

 private:
  bool lockstep() const { return config_.clock == "lockstep"; }

  // Forgets what is left of the previous datagram, keeping the decoder's error counts.
  void end_datagram() {
    link_errors_ += decoder_.crc_errors() + decoder_.malformed();
    decoder_ = VehicleLinkDecoder();
  }

  void on_frame(PeregrineHostFrame received) {
    if (!lockstep()) {
      received.frame.stamp_s = received.first_packet_stamp_s;
      if (latest_feedback_) fly(received.frame, *latest_feedback_);
      return;
    }
    frames_.emplace(static_cast<std::uint32_t>(received.frame.sequence), std::move(received.frame));
    while (frames_.size() > 16) frames_.erase(frames_.begin());  // never announced: forget
  }

  void on_message(const VehicleMessage& m) {
    if (const auto* clock = std::get_if<FrameClockMessage>(&m)) {
      if (lockstep())
        announced_.push_back({clock->frame_sequence, clock->stamp_s, {}, Clock::now()});
    } else if (const std::optional<std::uint32_t> sequence = feedback_sequence(m)) {
      latest_feedback_ = m;
      for (Announced& a : announced_)
        if (a.sequence == *sequence) a.feedback = m;
    }
  }

  // Lockstep: answers the announced frames in order, each once its packets and feedback are here
  // or once it can no longer complete.
  void answer_announced() {
    while (!announced_.empty()) {
      Announced& a = announced_.front();
      auto frame = frames_.find(a.sequence);
      if (frame != frames_.end() && a.feedback) {
        frame->second.stamp_s = a.stamp_s;
        fly(frame->second, *a.feedback);
        const std::uint32_t answered = a.sequence;  // it and the frames before it are done
        std::erase_if(frames_, [&](const auto& entry) {
          return static_cast<std::int32_t>(answered - entry.first) >= 0;
        });
      } else if (frame == frames_.end() && newer_frame_started(a.sequence)) {
        skip(a.sequence, 1);  // the host dropped it when a newer frame's packets came
      } else if (std::chrono::duration<double>(Clock::now() - a.arrived).count() >
                 config_.frame_wait_s) {
        // Its packets (or its feedback) did not all come in time: give it up.
        const bool partial = frame == frames_.end() && host_->assembling_sequence() == a.sequence;
        if (partial) host_->drop_incomplete_frame();
        skip(a.sequence, partial ? 1 : 2);
      } else {
        return;
      }
      announced_.pop_front();
    }
  }

  // The frame a feedback message goes with (robot or receiver feedback of this program).
  std::optional<std::uint32_t> feedback_sequence(const VehicleMessage& m) const {
    if (const auto* fb = std::get_if<RobotFeedbackMessage>(&m); fb && ground_)
      return fb->frame_sequence;
    if (const auto* fb = std::get_if<ReceiverFeedbackMessage>(&m); fb && probe_)
      return fb->frame_sequence;
    return std::nullopt;
  }

  bool newer_frame_started(std::uint32_t sequence) const {
    // Serial-number order (RFC 1982): the 32-bit frame counter wraps.
    const auto newer = [&](std::uint32_t other) {
      return static_cast<std::int32_t>(other - sequence) > 0;
    };
    const std::optional<std::uint32_t> assembling = host_->assembling_sequence();
    if (assembling && newer(*assembling)) return true;
    return std::any_of(frames_.begin(), frames_.end(),
                       [&](const auto& entry) { return newer(entry.first); });
  }

  void fly(FlashLidarFrame& frame, const VehicleMessage& feedback) {
    apply_camera_geometry(config_.camera, frame);
    const auto sequence = static_cast<std::uint32_t>(frame.sequence);
    std::string answer;
    if (ground_) {
      const GroundTestFlightStep step =
          ground_->on_frame(frame, std::get<RobotFeedbackMessage>(feedback).feedback);
      answer = encode_vehicle_message(RobotCommandMessage{sequence, step.command});
    } else {
      const auto& fb = std::get<ReceiverFeedbackMessage>(feedback);
      Eigen::Isometry3d X_NS = Eigen::Isometry3d::Identity();
      for (int r = 0; r < 3; ++r) {
        X_NS.translation()(r) = fb.p_NS_m[r];
        for (int c = 0; c < 3; ++c) X_NS.linear()(r, c) = fb.R_NS[3 * r + c];
      }
      const auto vec = [](const std::array<double, 3>& a) {
        return Eigen::Vector3d(a[0], a[1], a[2]);
      };
      ReceiverNavigation nav;
      nav.p_probe_tip_N_m = vec(fb.p_probe_tip_N_m);
      nav.v_N_mps = vec(fb.v_N_mps);
      nav.track_axis_N = vec(fb.track_axis_N);
      nav.reference_velocity_N_mps = vec(fb.reference_velocity_N_mps);
      const ProbeDrogueFlightStep step = probe_->on_frame(frame, X_NS, nav);
      const Eigen::Vector3d& v = step.velocity_command_N_mps;
      answer = encode_vehicle_message(ReceiverCommandMessage{sequence, {v.x(), v.y(), v.z()}});
    }
    ++commands_sent_;
    send_status_then(answer);
  }

  void skip(std::uint32_t sequence, std::uint8_t reason) {
    ++skipped_;
    send_status_then(encode_vehicle_message(FrameSkippedMessage{sequence, reason}));
  }

  // The status first, then the answer, in one datagram: the vehicle sees the flight state that
  // goes with the command.
  void send_status_then(const std::string& answer) {
    const PeregrineHostStats& s = host_->stats();
    HostStatusMessage status;
    status.frames_completed = static_cast<std::uint32_t>(s.frames_completed);
    status.frames_dropped = static_cast<std::uint32_t>(s.frames_dropped);
    status.packets_rejected = static_cast<std::uint32_t>(s.packets_rejected);
    status.commands_sent = static_cast<std::uint32_t>(commands_sent_);
    status.flight_state =
        static_cast<std::uint8_t>(ground_ ? static_cast<int>(ground_->guidance().phase())
                                          : static_cast<int>(probe_->guidance().phase()));
    std::string error;
    if (!vehicle_->send(encode_vehicle_message(status) + answer, &error))
      log_ << "vtr-onboard: vehicle link: " << error << "\n";
  }

  OnboardRunSummary end_of_run(std::uint8_t reason) {
    log_ << "vtr-onboard: the vehicle ended the run" << (reason == 0 ? "" : " (it failed)") << "\n";
    return finish(reason == 0 ? 0 : 1);
  }

  OnboardRunSummary fail(const std::string& why) {
    log_ << "vtr-onboard: error: " << why << "\n";
    return finish(1);
  }

  OnboardRunSummary finish(int exit_code) {
    std::string ignored;
    host_->terminate_run_at_rate(&ignored);
    OnboardRunSummary s;
    s.exit_code = exit_code;
    s.frames_completed = host_->stats().frames_completed;
    s.frames_dropped = host_->stats().frames_dropped;
    s.packets_rejected = host_->stats().packets_rejected;
    s.commands_sent = commands_sent_;
    s.frames_skipped = skipped_;
    end_datagram();
    s.link_errors = link_errors_;
    log_ << "vtr-onboard: " << s.frames_completed << " frames, " << s.frames_dropped
         << " dropped incomplete, " << s.packets_rejected << " packets rejected, "
         << s.commands_sent << " commands, " << s.frames_skipped << " frames skipped, "
         << s.link_errors << " link errors\n";
    return s;
  }

  const OnboardConfig& config_;
  std::ostream& log_;
  std::optional<PeregrineHost> host_;
  std::unique_ptr<VehicleTransport> vehicle_;
  std::optional<GroundTestFlight> ground_;  // program drogue_ground_test
  std::optional<ProbeDrogueFlight> probe_;  // program probe_drogue_approach
  VehicleLinkDecoder decoder_;
  Clock::time_point start_;
  std::map<std::uint32_t, FlashLidarFrame> frames_;  // lockstep: complete, not yet answered
  std::deque<Announced> announced_;
  std::optional<VehicleMessage> latest_feedback_;
  std::uint64_t commands_sent_ = 0, skipped_ = 0;
  std::uint64_t link_errors_ = 0;  // vehicle-link frames with a bad CRC or form, before decoder_
};

}  // namespace

OnboardRunSummary run_onboard(const OnboardConfig& config, std::ostream& log,
                              const std::atomic<bool>& stop) {
  Host host(config, log);
  return host.run(stop);
}

}  // namespace vtr
