// onboard/onboard_host.h: run_onboard in a thread against a test-side PeregrineCamera (vtr playing
// the camera, sensors/peregrine_camera.h) and a test-side UDP socket playing the vehicle. The
// reference is a local GroundTestFlight (onboard/ground_test_flight.h) fed the frames the codec
// reassembles, with the calibration applied and the lockstep stamps: its commands must come back
// bit for bit (and the airborne program's ProbeDrogueFlight its velocities). Loopback only,
// OS-chosen ports, every wait bounded (a hung host is stopped).
#include "onboard/onboard_host.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "interfaces/peregrine_codec.h"
#include "interfaces/vehicle_link.h"
#include "onboard/ground_test_flight.h"
#include "onboard/probe_drogue_flight.h"
#include "sensors/peregrine_camera.h"

namespace vtr {
namespace onboard_host_test {

constexpr int kWidth = 16, kHeight = 8, kPackets = 3;
constexpr double kRateHz = 10.0;

// A 16 x 8 frame: a bright ring (radii 1.2..2.6 px) around (cu, cv) at `range`, dim returns at 40 m
// elsewhere (below the 200-count threshold). The centre moves with the sequence.
FlashLidarFrame ring_frame(std::uint64_t sequence, float range = 25.f) {
  FlashLidarFrame f;
  f.sequence = sequence;
  f.width = kWidth;
  f.height = kHeight;
  f.range_m.assign(f.size(), 40.f);
  f.intensity_counts.assign(f.size(), 40);
  f.flags.assign(f.size(), kLidarValid);
  const double cu = 8.0 + 0.6 * std::sin(0.9 * static_cast<double>(sequence));
  const double cv = 4.0 + 0.3 * std::cos(0.7 * static_cast<double>(sequence));
  for (int r = 0; r < kHeight; ++r) {
    for (int c = 0; c < kWidth; ++c) {
      const double d = std::hypot(c + 0.5 - cu, r + 0.5 - cv);
      if (d >= 1.2 && d <= 2.6) {
        f.range_m[f.index(r, c)] = range + 0.01f * static_cast<float>(c);
        f.intensity_counts[f.index(r, c)] = 3000;
      }
    }
  }
  return f;
}

// The robot's readings at step j (each field moves, so a stale reading gives another command).
GroundRobotFeedback feedback_at(int j) {
  GroundRobotFeedback fb;
  fb.stamp_s = 0.1 * j;
  fb.turret_angle_rad = -0.03 + 0.02 * j;
  fb.lift_height_m = 0.1 + 0.01 * j;
  fb.odometry_x_m = 0.3 * j;
  fb.odometry_y_m = -0.05 * j;
  fb.odometry_yaw_rad = 0.01 * j;
  fb.base_speed_mps = 0.2;
  fb.lift_limit_low = j == 0;
  return fb;
}

std::uint64_t bits(double x) {
  std::uint64_t b = 0;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// Bit-for-bit equality of two commands (-0.0 and NaN payloads included).
bool same_bits(const GroundRobotCommand& a, const GroundRobotCommand& b) {
  return bits(a.base_speed_mps) == bits(b.base_speed_mps) &&
         bits(a.base_yaw_rate_radps) == bits(b.base_yaw_rate_radps) &&
         bits(a.turret_angle_rad) == bits(b.turret_angle_rad) &&
         bits(a.lift_height_m) == bits(b.lift_height_m);
}

std::string text(const GroundRobotCommand& c) {
  std::ostringstream s;
  s.precision(17);
  s << "{" << c.base_speed_mps << ", " << c.base_yaw_rate_radps << ", " << c.turret_angle_rad
    << ", " << c.lift_height_m << "}";
  return s.str();
}

// The frame the onboard host flies: the codec's reassembly of `f`, the calibration applied.
FlashLidarFrame as_received(const FlashLidarFrame& f, const OnboardCameraConfig& camera) {
  PeregrineFrameAssembler assembler({kWidth, kHeight, kPackets});
  for (const std::string& p : packetize_peregrine_frame(f, {kWidth, kHeight, kPackets}))
    EXPECT_EQ(assembler.accept(p), "");
  EXPECT_TRUE(assembler.complete());
  FlashLidarFrame out = assembler.frame();
  apply_camera_geometry(camera, out);
  return out;
}

std::string encode_all(const std::vector<VehicleMessage>& messages) {
  std::string bytes;
  for (const VehicleMessage& m : messages) bytes += encode_vehicle_message(m);
  return bytes;
}

// run_onboard on a thread of its own. The config is kept here: the host holds a reference to it.
class OnboardThread {
 public:
  explicit OnboardThread(const OnboardConfig& config) : config_(config) {
    thread_ = std::thread([this] {
      try {
        summary_ = run_onboard(config_, log_, stop_);
      } catch (const std::exception& e) {
        error_ = e.what();
      }
      done_.store(true);
    });
  }
  ~OnboardThread() {
    stop_.store(true);
    if (thread_.joinable()) thread_.join();
  }
  OnboardThread(const OnboardThread&) = delete;
  OnboardThread& operator=(const OnboardThread&) = delete;

  void stop() { stop_.store(true); }
  // Waits up to `seconds` for the host to return by itself, then stops it; true if it returned.
  bool join(double seconds = 5.0) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!done_.load() && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    const bool by_itself = done_.load();
    stop_.store(true);
    thread_.join();
    return by_itself;
  }
  // After join(): what run_onboard returned, its log, and an exception's message if it threw.
  const OnboardRunSummary& summary() const { return summary_; }
  std::string log() const { return log_.str(); }
  const std::string& error() const { return error_; }

 private:
  OnboardConfig config_;
  std::ostringstream log_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> done_{false};
  OnboardRunSummary summary_;
  std::string error_;
  std::thread thread_;
};

// The test's side: the camera, the vehicle socket, and the onboard host between them.
struct Rig {
  PeregrineCamera camera;
  UdpSocket vehicle;
  OnboardConfig config;
  std::unique_ptr<OnboardThread> onboard;
  UdpEndpoint onboard_address;  // the vehicle link's other end (the hello's sender)

  static PeregrineCameraConfig camera_config(const PeregrineFaults& faults) {
    PeregrineCameraConfig c;
    c.listen = {"127.0.0.1", 0};
    c.width = kWidth;
    c.height = kHeight;
    c.faults = faults;
    return c;
  }
  static UdpSocket bind_vehicle() {
    std::string error;
    std::optional<UdpSocket> s = UdpSocket::bind({"127.0.0.1", 0}, &error);
    if (!s) throw std::runtime_error(error);
    return std::move(*s);
  }

  explicit Rig(const std::string& clock, const PeregrineFaults& faults = {})
      : camera(camera_config(faults), RandomStream(2026, "sensors.lidar.peregrine_faults")),
        vehicle(bind_vehicle()) {
    config.clock = clock;
    config.frame_wait_s = 0.1;
    config.idle_timeout_s = 5.0;  // a test that goes wrong still ends
    config.camera.camera = camera.local();
    config.camera.width = kWidth;
    config.camera.height = kHeight;
    config.camera.packets_per_frame = kPackets;
    config.camera.rate_hz = kRateHz;
    const double f = 8.0 / std::tan(15.0 * M_PI / 180.0);  // 30 deg horizontal field of view
    config.camera.K = {f, 0, 8, 0, f, 4, 0, 0, 1};
    config.camera.fov_horizontal_rad = 30.0 * M_PI / 180.0;
    config.camera.fov_vertical_rad = 2.0 * std::atan(4.0 / f);
    config.vehicle.link = "udp";
    config.vehicle.address = vehicle.local();
    config.perception.min_pixels = 4;
    // Proportional-only steering: no integral or derivative state, so a command depends on the
    // frame and the feedback and not on the time step (which the wall clock makes unknown).
    config.guidance.yaw.ki = 0.0;
  }

  // Starts the host; waits until the camera is configured and running and the hello came.
  void start() {
    onboard = std::make_unique<OnboardThread>(config);
    for (int i = 0; i < 400 && !(camera.configured() && camera.running_at_rate()); ++i)
      camera.poll(5);
    ASSERT_TRUE(camera.configured());
    ASSERT_TRUE(camera.running_at_rate());
    ASSERT_EQ(camera.stream()->packets_per_frame, kPackets);
    const std::optional<std::string> hello = vehicle.receive(3000, &onboard_address);
    ASSERT_TRUE(hello.has_value());
    EXPECT_EQ(*hello, encode_vehicle_message(HostStatusMessage{}));  // counters 0, trail
  }

  void send(const std::vector<VehicleMessage>& messages) {
    std::string error;
    ASSERT_TRUE(vehicle.send_to(encode_all(messages), onboard_address, &error)) << error;
  }

  // The messages of the next datagram from the host (empty after timeout_ms).
  std::vector<VehicleMessage> answer(int timeout_ms = 3000) {
    std::vector<VehicleMessage> out;
    UdpEndpoint from;
    const std::optional<std::string> d = vehicle.receive(timeout_ms, &from);
    if (!d) return out;
    EXPECT_EQ(from, onboard_address);
    VehicleLinkDecoder decoder;
    decoder.feed(*d);
    while (std::optional<VehicleMessage> m = decoder.next()) out.push_back(*m);
    EXPECT_EQ(decoder.buffered_bytes(), 0u);
    EXPECT_EQ(decoder.crc_errors() + decoder.malformed(), 0u);
    return out;
  }

  // Ends the run with end_of_run{reason}; the host's summary.
  OnboardRunSummary end(std::uint8_t reason) {
    send({EndOfRunMessage{reason}});
    EXPECT_TRUE(onboard->join()) << onboard->log();
    EXPECT_EQ(onboard->error(), "");
    return onboard->summary();
  }
};

// Lockstep: frame k is offered, then clock + feedback in one datagram; the answer must be the
// status and the reference flight's command. Returns the step's status.
HostStatusMessage fly_lockstep_frame(Rig& rig, GroundTestFlight& reference, std::uint32_t k,
                                     int feedback_index,
                                     std::vector<GroundRobotCommand>* commands = nullptr) {
  const FlashLidarFrame f = ring_frame(k);
  EXPECT_TRUE(rig.camera.offer_frame(f));
  const double stamp_s = 0.1 * k + 0.0123;
  const GroundRobotFeedback fb = feedback_at(feedback_index);
  rig.send({FrameClockMessage{k, stamp_s}, RobotFeedbackMessage{k, fb}});
  const std::vector<VehicleMessage> got = rig.answer();
  EXPECT_EQ(got.size(), 2u);
  if (got.size() != 2u) return {};
  FlashLidarFrame expected = as_received(f, rig.config.camera);
  expected.stamp_s = stamp_s;
  const GroundTestFlightStep step = reference.on_frame(expected, fb);
  EXPECT_TRUE(step.estimate.valid) << "frame " << k << ": the ring should be found";
  const auto* status = std::get_if<HostStatusMessage>(&got[0]);
  const auto* command = std::get_if<RobotCommandMessage>(&got[1]);
  EXPECT_TRUE(status != nullptr && command != nullptr);
  if (status == nullptr || command == nullptr) return {};
  if (commands != nullptr) commands->push_back(command->command);
  EXPECT_EQ(command->frame_sequence, k);
  EXPECT_TRUE(same_bits(command->command, step.command))
      << "frame " << k << ": got " << text(command->command) << ", want " << text(step.command);
  EXPECT_EQ(status->flight_state, static_cast<std::uint8_t>(reference.guidance().phase()));
  return *status;
}

TEST(OnboardHost, LockstepAnswersEveryFrameWithTheReferenceFlightsCommand) {
  Rig rig("lockstep");
  ASSERT_NO_FATAL_FAILURE(rig.start());
  GroundTestFlight reference(rig.config.perception, rig.config.guidance, 1.0 / kRateHz);
  constexpr std::uint32_t kFrames = 8;
  std::vector<GroundRobotCommand> commands;
  for (std::uint32_t k = 0; k < kFrames; ++k) {
    const HostStatusMessage status =
        fly_lockstep_frame(rig, reference, k, static_cast<int>(k), &commands);
    EXPECT_EQ(status.commands_sent, k + 1);
    EXPECT_EQ(status.frames_completed, k + 1);
    EXPECT_EQ(status.frames_dropped, 0u);
    EXPECT_EQ(status.packets_rejected, 0u);
  }
  // Not a constant command: the speeds and yaw rates vary with the frames and the feedback.
  std::set<std::uint64_t> speeds, yaw_rates;
  for (const GroundRobotCommand& c : commands) {
    speeds.insert(bits(c.base_speed_mps));
    yaw_rates.insert(bits(c.base_yaw_rate_radps));
  }
  EXPECT_GT(speeds.size() + yaw_rates.size(), 4u);
  const OnboardRunSummary s = rig.end(0);
  EXPECT_EQ(s.exit_code, 0);
  EXPECT_EQ(s.commands_sent, kFrames);
  EXPECT_EQ(s.frames_completed, kFrames);
  EXPECT_EQ(s.frames_dropped, 0u);
  EXPECT_EQ(s.frames_skipped, 0u);
  EXPECT_EQ(s.link_errors, 0u);
  // At the end the host stops the camera's run-at-rate (Table 3).
  for (int i = 0; i < 200 && rig.camera.running_at_rate(); ++i) rig.camera.poll(5);
  EXPECT_FALSE(rig.camera.running_at_rate());
  EXPECT_NE(rig.onboard->log().find("the vehicle ended the run\n"), std::string::npos);
}

// The airborne program: receiver feedback (navigation and the LiDAR's pose in N) in, a velocity
// command in N out, equal bit for bit to a local ProbeDrogueFlight's.
TEST(OnboardHost, LockstepProbeDrogueProgramAnswersWithTheReferenceVelocity) {
  Rig rig("lockstep");
  rig.config.program = "probe_drogue_approach";
  ASSERT_NO_FATAL_FAILURE(rig.start());
  ProbeDrogueFlight reference(rig.config.perception, rig.config.probe_guidance);
  // The LiDAR looks along N's +x (optical z = body x), 2 m behind the probe tip.
  const std::array<double, 9> R_NS = {0, 0, 1, -1, 0, 0, 0, -1, 0};
  Eigen::Isometry3d X_NS = Eigen::Isometry3d::Identity();
  X_NS.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  std::set<std::uint64_t> vx;
  for (std::uint32_t k = 0; k < 5; ++k) {
    ReceiverFeedbackMessage fb;
    fb.frame_sequence = k;
    fb.stamp_s = 0.04 * k;
    fb.p_NS_m = {100.0 + 0.1 * k, -2.0, -3000.0};
    fb.R_NS = R_NS;
    fb.p_probe_tip_N_m = {102.0 + 0.1 * k, -2.0, -3000.2};
    fb.v_N_mps = {150.0, 0.1 * k, 0.0};
    fb.track_axis_N = {1, 0, 0};
    fb.reference_velocity_N_mps = {150.0, 0.0, 0.0};
    const FlashLidarFrame f = ring_frame(k, 20.f - k);
    ASSERT_TRUE(rig.camera.offer_frame(f));
    rig.send({FrameClockMessage{k, fb.stamp_s}, fb});
    const std::vector<VehicleMessage> got = rig.answer();
    ASSERT_EQ(got.size(), 2u) << "frame " << k;
    const auto* status = std::get_if<HostStatusMessage>(&got[0]);
    const auto* command = std::get_if<ReceiverCommandMessage>(&got[1]);
    ASSERT_TRUE(status != nullptr && command != nullptr) << "frame " << k;
    FlashLidarFrame expected = as_received(f, rig.config.camera);
    expected.stamp_s = fb.stamp_s;
    X_NS.translation() << fb.p_NS_m[0], fb.p_NS_m[1], fb.p_NS_m[2];
    ReceiverNavigation nav;
    nav.p_probe_tip_N_m = {fb.p_probe_tip_N_m[0], fb.p_probe_tip_N_m[1], fb.p_probe_tip_N_m[2]};
    nav.v_N_mps = {fb.v_N_mps[0], fb.v_N_mps[1], fb.v_N_mps[2]};
    nav.track_axis_N = {1, 0, 0};
    nav.reference_velocity_N_mps = {150.0, 0.0, 0.0};
    const ProbeDrogueFlightStep step = reference.on_frame(expected, X_NS, nav);
    EXPECT_TRUE(step.estimate.valid) << "frame " << k;
    EXPECT_EQ(command->frame_sequence, k);
    for (int i = 0; i < 3; ++i)
      EXPECT_EQ(bits(command->velocity_N_mps[i]), bits(step.velocity_command_N_mps(i)))
          << "frame " << k << " axis " << i << ": got " << command->velocity_N_mps[i] << ", want "
          << step.velocity_command_N_mps(i);
    EXPECT_EQ(status->flight_state, static_cast<std::uint8_t>(reference.guidance().phase()));
    EXPECT_EQ(status->commands_sent, k + 1);
    vx.insert(bits(command->velocity_N_mps[0]));
  }
  EXPECT_GT(vx.size(), 1u);  // the command follows the frames and the navigation
  EXPECT_EQ(rig.end(0).commands_sent, 5u);
}

TEST(OnboardHost, LostAndPartialFramesAreSkippedWithTheirReasons) {
  PeregrineFaults faults;
  faults.loss_probability = 0.5;  // 3 packets a frame: all, some or none arrive
  Rig rig("lockstep", faults);
  ASSERT_NO_FATAL_FAILURE(rig.start());
  GroundTestFlight reference(rig.config.perception, rig.config.guidance, 1.0 / kRateHz);
  int complete = 0, partial = 0, lost = 0;
  std::uint32_t dropped = 0, commands = 0;
  for (std::uint32_t k = 0; k < 12; ++k) {
    const std::uint64_t lost_before = rig.camera.stats().packets_lost;
    const FlashLidarFrame f = ring_frame(k);
    EXPECT_TRUE(rig.camera.offer_frame(f));
    const std::uint64_t packets_lost = rig.camera.stats().packets_lost - lost_before;
    const double stamp_s = 0.1 * k;
    const GroundRobotFeedback fb = feedback_at(static_cast<int>(k));
    rig.send({FrameClockMessage{k, stamp_s}, RobotFeedbackMessage{k, fb}});
    const std::vector<VehicleMessage> got = rig.answer();
    ASSERT_EQ(got.size(), 2u) << "frame " << k;
    const auto* status = std::get_if<HostStatusMessage>(&got[0]);
    ASSERT_NE(status, nullptr);
    if (packets_lost == 0) {
      ++complete;
      ++commands;
      const auto* command = std::get_if<RobotCommandMessage>(&got[1]);
      ASSERT_NE(command, nullptr) << "frame " << k;
      FlashLidarFrame expected = as_received(f, rig.config.camera);
      expected.stamp_s = stamp_s;
      const GroundTestFlightStep step = reference.on_frame(expected, fb);
      EXPECT_EQ(command->frame_sequence, k);
      EXPECT_TRUE(same_bits(command->command, step.command)) << "frame " << k;
    } else {
      const auto* skipped = std::get_if<FrameSkippedMessage>(&got[1]);
      ASSERT_NE(skipped, nullptr) << "frame " << k;
      EXPECT_EQ(skipped->frame_sequence, k);
      if (packets_lost == static_cast<std::uint64_t>(kPackets)) {
        ++lost;
        EXPECT_EQ(skipped->reason, 2) << "frame " << k << ": no packet arrived";
      } else {
        ++partial;
        ++dropped;
        EXPECT_EQ(skipped->reason, 1) << "frame " << k << ": " << packets_lost << " lost";
      }
    }
    EXPECT_EQ(status->frames_dropped, dropped) << "frame " << k;
    EXPECT_EQ(status->commands_sent, commands) << "frame " << k;
  }
  // The fixed fault stream gives every case (else the seed or the stream changed).
  EXPECT_GT(complete, 0);
  EXPECT_GT(partial, 0);
  EXPECT_GT(lost, 0);
  const OnboardRunSummary s = rig.end(0);
  EXPECT_EQ(s.exit_code, 0);
  EXPECT_EQ(s.frames_skipped, static_cast<std::uint64_t>(partial + lost));
  EXPECT_EQ(s.frames_dropped, static_cast<std::uint64_t>(partial));
  EXPECT_EQ(s.commands_sent, static_cast<std::uint64_t>(complete));
}

TEST(OnboardHost, EveryPacketLostIsReasonTwo) {
  PeregrineFaults faults;
  faults.loss_probability = 1.0;
  Rig rig("lockstep", faults);
  ASSERT_NO_FATAL_FAILURE(rig.start());
  ASSERT_TRUE(rig.camera.offer_frame(ring_frame(5)));
  rig.send({FrameClockMessage{5, 0.5}, RobotFeedbackMessage{5, feedback_at(1)}});
  const std::vector<VehicleMessage> got = rig.answer();
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(std::get<HostStatusMessage>(got[0]), (HostStatusMessage{0, 0, 0, 0, 0}));
  EXPECT_EQ(std::get<FrameSkippedMessage>(got[1]), (FrameSkippedMessage{5, 2}));
  EXPECT_EQ(rig.end(0).frames_skipped, 1u);
}

TEST(OnboardHost, EndOfRunReasonGivesTheExitCode) {
  for (const std::uint8_t reason : {0, 1}) {
    Rig rig("lockstep");
    ASSERT_NO_FATAL_FAILURE(rig.start());
    const OnboardRunSummary s = rig.end(reason);
    EXPECT_EQ(s.exit_code, reason) << int(reason);
    EXPECT_EQ(rig.onboard->log().find("(it failed)") != std::string::npos, reason == 1);
  }
}

TEST(OnboardHost, NothingArrivingEndsTheRunWithAnError) {
  Rig rig("lockstep");
  rig.config.idle_timeout_s = 0.3;
  ASSERT_NO_FATAL_FAILURE(rig.start());
  ASSERT_TRUE(rig.onboard->join(10.0)) << "the host did not give up by itself";
  EXPECT_EQ(rig.onboard->summary().exit_code, 1);
  EXPECT_EQ(rig.onboard->summary().commands_sent, 0u);
  EXPECT_NE(rig.onboard->log().find("error: nothing from the camera or the vehicle for 0.3"),
            std::string::npos)
      << rig.onboard->log();
}

TEST(OnboardHost, TheStopFlagEndsTheRun) {
  Rig rig("lockstep");
  ASSERT_NO_FATAL_FAILURE(rig.start());
  rig.onboard->stop();
  ASSERT_TRUE(rig.onboard->join());
  EXPECT_EQ(rig.onboard->summary().exit_code, 1);
  EXPECT_NE(rig.onboard->log().find("vtr-onboard: stopped\n"), std::string::npos);
  EXPECT_EQ(rig.onboard->error(), "");
}

TEST(OnboardHost, HostileVehicleBytesAreCountedAndLaterMessagesStillWork) {
  Rig rig("lockstep");
  ASSERT_NO_FATAL_FAILURE(rig.start());
  // Random datagrams, many with start bytes and plausible lengths, and frames with a broken CRC.
  std::mt19937 random(21);
  std::vector<std::string> garbage;
  std::uint64_t refused = 0;  // what a decoder per datagram (as the host decodes UDP) refuses
  for (int i = 0; i < 60; ++i) {
    std::string d(1 + random() % 300, '\0');
    for (char& c : d) c = static_cast<char>(random() % 4 == 0 ? 0xA5 : random() & 0xFF);
    garbage.push_back(d);
  }
  std::string corrupt = encode_vehicle_message(EndOfRunMessage{0});
  corrupt.back() = static_cast<char>(corrupt.back() ^ 0x01);  // an end_of_run with a bad CRC
  garbage.push_back(corrupt);
  // The last one ends in a header claiming a long payload: on a byte stream it would hold the
  // next 259 bytes back (vehicle_link.h); on UDP each datagram is decoded on its own, so the valid
  // messages below must still come through at once.
  garbage.push_back(std::string("\x01\x02\xA5\xFF", 4));
  std::string error;
  for (const std::string& d : garbage) {
    VehicleLinkDecoder check;
    check.feed(d);
    ASSERT_FALSE(check.next().has_value()) << "the garbage holds a valid message";
    refused += check.crc_errors() + check.malformed();
    ASSERT_TRUE(rig.vehicle.send_to(d, rig.onboard_address, &error)) << error;
  }
  ASSERT_GT(refused, 0u);
  // Garbage into the host's camera socket from a stranger is refused and counted.
  UdpSocket stranger = Rig::bind_vehicle();
  ASSERT_TRUE(rig.camera.host().has_value());
  for (const char* d : {"x", "\x10\x02\x03", "not a peregrine packet"})
    ASSERT_TRUE(stranger.send_to(d, *rig.camera.host(), &error)) << error;
  GroundTestFlight reference(rig.config.perception, rig.config.guidance, 1.0 / kRateHz);
  for (std::uint32_t k = 0; k < 3; ++k) {
    const HostStatusMessage status = fly_lockstep_frame(rig, reference, k, static_cast<int>(k));
    EXPECT_EQ(status.commands_sent, k + 1);
    EXPECT_EQ(status.packets_rejected, 3u);  // read before frame 0's packets
  }
  const OnboardRunSummary s = rig.end(0);
  EXPECT_EQ(s.exit_code, 0);
  EXPECT_EQ(s.commands_sent, 3u);
  EXPECT_EQ(s.packets_rejected, 3u);
  EXPECT_EQ(s.link_errors, refused);
}

// Wall clock: frames fly as they arrive, with the latest feedback. The host reads the camera
// before the vehicle link in each loop pass, so a frame offered right after feedback j may fly
// with j - 1; which one it used is not a matter of the verdict (both are accepted, anything else
// fails), but every frame must be answered, with its own sequence, and over the run the latest
// feedback must be the one used (frame B of each pair is offered 20 ms after frame A's answer,
// when the host has long read feedback j). Commands do not depend on the (unknown) wall-clock
// time step with these gains: checked first against flights with other steps.
TEST(OnboardHost, WallClockAnswersEachFrameWithTheLatestFeedback) {
  Rig rig("wall");
  ASSERT_NO_FATAL_FAILURE(rig.start());
  const auto fresh_command = [&](const FlashLidarFrame& f, int j) {
    GroundTestFlight flight(rig.config.perception, rig.config.guidance, 1.0 / kRateHz);
    return flight.on_frame(f, feedback_at(j)).command;
  };
  // A flight over a sequence of frames, at two different time steps, gives the fresh
  // single-frame flights' commands, and feedback j - 1 gives another command than j.
  {
    GroundTestFlight a(rig.config.perception, rig.config.guidance, 1.0 / kRateHz);
    GroundTestFlight b(rig.config.perception, rig.config.guidance, 0.0371);
    for (int k = 0; k < 10; ++k) {
      FlashLidarFrame f = as_received(ring_frame(100 + k), rig.config.camera);
      f.stamp_s = 0.1 * k;
      const GroundRobotCommand ca = a.on_frame(f, feedback_at(k / 2)).command;
      f.stamp_s = 0.0371 * k * k;
      const GroundRobotCommand cb = b.on_frame(f, feedback_at(k / 2)).command;
      ASSERT_TRUE(same_bits(ca, cb)) << k;
      ASSERT_TRUE(same_bits(ca, fresh_command(f, k / 2))) << k;
      if (k >= 2) {
        ASSERT_FALSE(same_bits(ca, fresh_command(f, k / 2 - 1))) << k;
      }
    }
  }
  std::map<std::uint32_t, std::vector<int>> allowed;  // frame -> feedback indices, latest first
  std::map<std::uint32_t, FlashLidarFrame> offered;
  std::map<std::uint32_t, int> used;  // frame -> the feedback index its command matched
  std::uint32_t answered = 0, commands = 0;
  // Reads answers until the one for `sequence` (earlier frames' answers are checked on the way);
  // false on a timeout.
  const auto await_answer = [&](std::uint32_t sequence, int timeout_ms) {
    while (true) {
      const std::vector<VehicleMessage> got = rig.answer(timeout_ms);
      if (got.empty()) return false;
      EXPECT_EQ(got.size(), 2u);
      if (got.size() != 2u) return false;
      const auto* command = std::get_if<RobotCommandMessage>(&got[1]);
      EXPECT_NE(command, nullptr);
      if (command == nullptr) return false;
      ++commands;
      EXPECT_EQ(std::get<HostStatusMessage>(got[0]).commands_sent, commands);
      const std::uint32_t s = command->frame_sequence;
      EXPECT_TRUE(offered.count(s) == 1 && s > answered) << s;
      if (offered.count(s) == 0) return false;
      answered = s;
      for (const int j : allowed[s]) {
        if (same_bits(command->command, fresh_command(offered[s], j))) {
          used[s] = j;
          break;
        }
      }
      EXPECT_EQ(used.count(s), 1u) << "frame " << s << ": " << text(command->command);
      if (s == sequence) return true;
    }
  };
  const auto offer = [&](std::uint32_t sequence, std::vector<int> feedbacks) {
    const FlashLidarFrame f = ring_frame(sequence);
    offered[sequence] = as_received(f, rig.config.camera);
    allowed[sequence] = std::move(feedbacks);
    EXPECT_TRUE(rig.camera.offer_frame(f));
  };
  // Before any feedback a frame does not fly; once feedback 0 is in, the frames that fly use it.
  rig.send({RobotFeedbackMessage{0, feedback_at(0)}});
  std::uint32_t sequence = 100;
  bool primed = false;
  for (int tries = 0; tries < 20 && !primed; ++tries) {
    offer(sequence, {0});
    primed = await_answer(sequence++, 200);
  }
  ASSERT_TRUE(primed);
  int b_latest = 0;
  for (int j = 1; j <= 4; ++j) {
    rig.send({RobotFeedbackMessage{static_cast<std::uint32_t>(j), feedback_at(j)}});
    offer(sequence, {j, j - 1});  // A: right after the feedback
    ASSERT_TRUE(await_answer(sequence++, 3000));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    offer(sequence, {j, j - 1});  // B
    ASSERT_TRUE(await_answer(sequence, 3000));
    b_latest += used[sequence++] == j ? 1 : 0;
  }
  EXPECT_GE(b_latest, 1) << "no frame flew with the feedback sent before it";
  const OnboardRunSummary s = rig.end(0);
  EXPECT_EQ(s.exit_code, 0);
  EXPECT_EQ(s.commands_sent, commands);
  EXPECT_EQ(s.frames_skipped, 0u);
}

}  // namespace onboard_host_test
}  // namespace vtr
