// PeregrineCamera (sensors/peregrine_camera.h) with a PeregrineHost on loopback: configuration,
// one-shot / run-at-rate / terminate, bit-exact frames, injected loss, duplication, reordering and
// delay, hostile datagrams, bind errors. Ports are chosen by the OS; every loop is bounded.
#include "sensors/peregrine_camera.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "interfaces/peregrine_host.h"

namespace vtr {
namespace peregrine_camera_test {

FlashLidarFrame test_frame(int width, int height, std::uint64_t sequence) {
  FlashLidarFrame f;
  f.sequence = sequence;
  f.width = width;
  f.height = height;
  const std::size_t n = f.size();
  f.range_m.resize(n);
  f.intensity_counts.resize(n);
  f.flags.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    f.range_m[i] = 2.0f + 0.017f * static_cast<float>((i * 13 + sequence * 5) % 1201);
    f.intensity_counts[i] = static_cast<std::uint16_t>((i * 29 + sequence) % 4096);
    f.flags[i] = (i % 17 == 0) ? kLidarNoReturn : kLidarValid;
  }
  return f;
}

/// The frame the codec itself reassembles from packetize (the bit-exact reference).
FlashLidarFrame codec_round_trip(const FlashLidarFrame& f, const PeregrineStreamConfig& stream) {
  PeregrineFrameAssembler assembler(stream);
  for (const std::string& p : packetize_peregrine_frame(f, stream)) assembler.accept(p);
  return assembler.frame();
}

bool same_pixels(const FlashLidarFrame& a, const FlashLidarFrame& b) {
  return a.sequence == b.sequence && a.width == b.width && a.height == b.height &&
         a.range_m.size() == b.range_m.size() &&
         std::memcmp(a.range_m.data(), b.range_m.data(), a.range_m.size() * 4) == 0 &&
         a.intensity_counts == b.intensity_counts && a.flags == b.flags;
}

/// Polls the camera until pred() holds, at most 200 times 5 ms.
bool pump_until(PeregrineCamera& camera, const std::function<bool()>& pred) {
  for (int i = 0; i < 200 && !pred(); ++i) camera.poll(5);
  return pred();
}

PeregrineHost open_host(const PeregrineCamera& camera, PeregrineStreamConfig stream = {}) {
  PeregrineHostConfig config;
  config.camera = camera.local();
  config.stream = stream;
  std::string error;
  std::optional<PeregrineHost> host = PeregrineHost::open(config, &error);
  if (!host) throw std::runtime_error(error);
  return std::move(*host);
}

PeregrineCameraConfig camera_config(PeregrineFaults faults = {}, int width = 128, int height = 32) {
  PeregrineCameraConfig config;
  config.listen = {"127.0.0.1", 0};
  config.width = width;
  config.height = height;
  config.faults = faults;
  return config;
}

RandomStream fault_stream() {
  return RandomStream(2026, "sensors.lidar.peregrine_faults");
}

/// Configures the camera from the host and starts run-at-rate.
void configure_and_run(PeregrineCamera& camera, PeregrineHost& host) {
  std::string error;
  ASSERT_TRUE(host.configure(&error)) << error;
  ASSERT_TRUE(pump_until(camera, [&] { return camera.configured(); }));
  ASSERT_TRUE(host.start_run_at_rate(&error)) << error;
  ASSERT_TRUE(pump_until(camera, [&] { return camera.running_at_rate(); }));
}

struct CountingClock {
  int reads = 0;
  double operator()() { return ++reads; }
};

TEST(PeregrineCamera, ConfigureAndRunAtRateDeliverBitEqualFrames) {
  PeregrineCamera camera(camera_config(), fault_stream());
  PeregrineHost host = open_host(camera);
  EXPECT_FALSE(camera.configured());
  EXPECT_FALSE(camera.host().has_value());
  configure_and_run(camera, host);
  EXPECT_EQ(camera.host(), host.local());  // the sender of message 1
  EXPECT_EQ(camera.requested_pixels_per_packet(), 373u);
  EXPECT_EQ(camera.stream()->packets_per_frame, 11);
  EXPECT_EQ(camera.stats().commands, 6u);
  EXPECT_EQ(camera.stats().datagrams_rejected, 0u);
  CountingClock clock;
  for (std::uint64_t k = 0; k < 5; ++k) {
    const FlashLidarFrame f = test_frame(128, 32, k + 1);
    ASSERT_TRUE(camera.offer_frame(f));
    const auto got = host.receive_frame(1000, std::ref(clock));
    ASSERT_TRUE(got.has_value());
    EXPECT_TRUE(same_pixels(got->frame, codec_round_trip(f, {})));
    EXPECT_EQ(got->first_packet_stamp_s, static_cast<double>(k + 1));
  }
  EXPECT_EQ(clock.reads, 5);
  EXPECT_EQ(camera.stats().frames_offered, 5u);
  EXPECT_EQ(camera.stats().frames_sent, 5u);
  EXPECT_EQ(camera.stats().packets_sent, 55u);
  EXPECT_EQ(host.stats().packets_received, 55u);
  EXPECT_EQ(host.stats().frames_completed, 5u);
}

TEST(PeregrineCamera, A128x128CameraFillsElevenPacketsOf1490Pixels) {
  PeregrineCamera camera(camera_config({}, 128, 128), fault_stream());
  const PeregrineStreamConfig stream{128, 128, 11};
  PeregrineHost host = open_host(camera, stream);
  configure_and_run(camera, host);
  EXPECT_EQ(camera.requested_pixels_per_packet(), 1490u);
  const FlashLidarFrame f = test_frame(128, 128, 3);
  ASSERT_TRUE(camera.offer_frame(f));
  const auto got = host.receive_frame(1000, [] { return 0.0; });
  ASSERT_TRUE(got.has_value());
  EXPECT_TRUE(same_pixels(got->frame, codec_round_trip(f, stream)));
}

TEST(PeregrineCamera, OneShotSendsExactlyOneFramePerRequest) {
  PeregrineCamera camera(camera_config(), fault_stream());
  PeregrineHost host = open_host(camera);
  std::string error;
  ASSERT_TRUE(host.configure(&error)) << error;
  ASSERT_TRUE(pump_until(camera, [&] { return camera.configured(); }));
  EXPECT_FALSE(camera.offer_frame(test_frame(128, 32, 1)));  // nobody asked
  for (std::uint64_t request = 0; request < 3; ++request) {
    ASSERT_TRUE(host.request_one_shot(&error)) << error;
    ASSERT_TRUE(pump_until(camera, [&] { return camera.one_shot_pending(); }));
    const FlashLidarFrame f = test_frame(128, 32, 10 + request);
    EXPECT_TRUE(camera.offer_frame(f));
    EXPECT_FALSE(camera.one_shot_pending());
    EXPECT_FALSE(camera.offer_frame(test_frame(128, 32, 20 + request)));
    const auto got = host.receive_frame(1000, [] { return 0.0; });
    ASSERT_TRUE(got.has_value());
    EXPECT_TRUE(same_pixels(got->frame, codec_round_trip(f, {})));
    EXPECT_FALSE(host.receive_frame(20, [] { return 0.0; }).has_value());
  }
  EXPECT_EQ(camera.stats().frames_offered, 7u);
  EXPECT_EQ(camera.stats().frames_sent, 3u);
  EXPECT_EQ(host.stats().packets_received, 33u);
  EXPECT_EQ(host.stats().frames_completed, 3u);
}

TEST(PeregrineCamera, TerminateStopsRunAtRate) {
  PeregrineCamera camera(camera_config(), fault_stream());
  PeregrineHost host = open_host(camera);
  configure_and_run(camera, host);
  EXPECT_TRUE(camera.offer_frame(test_frame(128, 32, 1)));
  EXPECT_TRUE(camera.offer_frame(test_frame(128, 32, 2)));
  std::string error;
  ASSERT_TRUE(host.terminate_run_at_rate(&error)) << error;
  ASSERT_TRUE(pump_until(camera, [&] { return !camera.running_at_rate(); }));
  EXPECT_FALSE(camera.offer_frame(test_frame(128, 32, 3)));
  for (std::uint64_t k = 1; k <= 2; ++k) {
    const auto got = host.receive_frame(1000, [] { return 0.0; });
    ASSERT_TRUE(got.has_value());
    EXPECT_EQ(got->frame.sequence, k);
  }
  EXPECT_FALSE(host.receive_frame(20, [] { return 0.0; }).has_value());
  EXPECT_EQ(camera.stats().frames_sent, 2u);
  EXPECT_EQ(host.stats().packets_received, 22u);
}

TEST(PeregrineCamera, OnceHeldOnlyItsHostCommandsIt) {
  PeregrineCamera camera(camera_config(), fault_stream());
  PeregrineHost host = open_host(camera);
  configure_and_run(camera, host);
  EXPECT_FALSE(camera.terminated());
  std::string error;
  std::optional<UdpSocket> intruder = UdpSocket::bind({"127.0.0.1", 0}, &error);
  ASSERT_TRUE(intruder.has_value()) << error;
  // A stray terminate and a second "host ports" (which would take the frames) are refused.
  for (const PeregrineCommand& c :
       {peregrine_terminate_run_at_rate(), peregrine_configuration_commands()[0]})
    ASSERT_TRUE(intruder->send_to(encode_peregrine_command(c), camera.local(), &error)) << error;
  ASSERT_TRUE(pump_until(camera, [&] { return camera.stats().datagrams_rejected == 2; }));
  EXPECT_NE(camera.stats().last_rejection.find("the camera is held by the host at " +
                                               host.local().text()),
            std::string::npos)
      << camera.stats().last_rejection;
  EXPECT_TRUE(camera.running_at_rate());
  EXPECT_EQ(camera.host(), host.local());
  // The host's own terminate is obeyed, and remembered as such.
  ASSERT_TRUE(host.terminate_run_at_rate(&error)) << error;
  ASSERT_TRUE(pump_until(camera, [&] { return !camera.running_at_rate(); }));
  EXPECT_TRUE(camera.terminated());
  ASSERT_TRUE(host.start_run_at_rate(&error)) << error;
  ASSERT_TRUE(pump_until(camera, [&] { return camera.running_at_rate(); }));
  EXPECT_FALSE(camera.terminated());
}

TEST(PeregrineCamera, FrameRequestsBeforeConfigurationAreRejected) {
  PeregrineCamera camera(camera_config(), fault_stream());
  PeregrineHost host = open_host(camera);
  std::string error;
  ASSERT_TRUE(host.request_one_shot(&error)) << error;
  ASSERT_TRUE(pump_until(camera, [&] { return camera.stats().datagrams_rejected == 1; }));
  EXPECT_FALSE(camera.one_shot_pending());
  EXPECT_EQ(camera.stats().last_rejection,
            "frame request 0x00000099 before configuration messages 1 and 5");
  EXPECT_FALSE(camera.offer_frame(test_frame(128, 32, 1)));
}

TEST(PeregrineCamera, AnExplicitHostGetsTheFrames) {
  std::string error;
  std::optional<UdpSocket> elsewhere = UdpSocket::bind({"127.0.0.1", 0}, &error);
  ASSERT_TRUE(elsewhere.has_value()) << error;
  PeregrineCameraConfig config = camera_config();
  config.host = elsewhere->local();
  PeregrineCamera camera(config, fault_stream());
  PeregrineHost host = open_host(camera);
  configure_and_run(camera, host);
  EXPECT_EQ(camera.host(), elsewhere->local());
  ASSERT_TRUE(camera.offer_frame(test_frame(128, 32, 1)));
  for (int p = 0; p < 11; ++p) EXPECT_TRUE(elsewhere->receive(1000).has_value()) << p;
  EXPECT_FALSE(host.receive_frame(20, [] { return 0.0; }).has_value());
}

TEST(PeregrineCamera, RunAtRateAcrossThreadsDeliversConsecutiveFrames) {
  // The camera on its own thread, as in vtr: poll for commands, offer a new frame every 2 ms.
  PeregrineCamera camera(camera_config(), fault_stream());
  const UdpEndpoint camera_at = camera.local();
  std::atomic<bool> stop{false};
  std::thread camera_thread([&] {
    std::uint64_t next = 0;
    bool started = false;
    for (int i = 0; i < 5000 && !stop; ++i) {  // at most about 10 s
      camera.poll(2);
      if (camera.offer_frame(test_frame(128, 32, next))) {
        ++next;
        started = true;
      }
      if (started && !camera.running_at_rate()) break;  // terminated
    }
  });
  struct JoinOnExit {  // an early ASSERT return still stops and joins the camera thread
    std::atomic<bool>& stop;
    std::thread& thread;
    ~JoinOnExit() {
      stop = true;
      if (thread.joinable()) thread.join();
    }
  } join_on_exit{stop, camera_thread};
  PeregrineHostConfig config;
  config.camera = camera_at;
  std::string error;
  std::optional<PeregrineHost> host = PeregrineHost::open(config, &error);
  ASSERT_TRUE(host.has_value()) << error;
  ASSERT_TRUE(host->configure(&error)) << error;
  ASSERT_TRUE(host->start_run_at_rate(&error)) << error;
  std::vector<std::uint64_t> sequences;
  for (int i = 0; i < 500 && sequences.size() < 20; ++i) {
    const auto got = host->receive_frame(50, [] { return 0.0; });
    if (!got) continue;
    EXPECT_TRUE(
        same_pixels(got->frame, codec_round_trip(test_frame(128, 32, got->frame.sequence), {})));
    sequences.push_back(got->frame.sequence);
  }
  ASSERT_TRUE(host->terminate_run_at_rate(&error)) << error;
  camera_thread.join();  // ends on terminate (or after its bounded loop)
  ASSERT_EQ(sequences.size(), 20u);
  for (std::size_t i = 0; i < sequences.size(); ++i) EXPECT_EQ(sequences[i], i);  // none lost
  EXPECT_EQ(host->stats().frames_dropped, 0u);
  EXPECT_EQ(host->stats().packets_rejected, 0u);
  EXPECT_FALSE(camera.running_at_rate());
}

TEST(PeregrineCamera, LossOneSendsNothing) {
  PeregrineCamera camera(camera_config({.loss_probability = 1.0}), fault_stream());
  PeregrineHost host = open_host(camera);
  configure_and_run(camera, host);
  for (std::uint64_t k = 0; k < 10; ++k) EXPECT_TRUE(camera.offer_frame(test_frame(128, 32, k)));
  EXPECT_EQ(camera.stats().frames_sent, 10u);
  EXPECT_EQ(camera.stats().packets_lost, 110u);
  EXPECT_EQ(camera.stats().packets_sent, 0u);
  EXPECT_FALSE(host.receive_frame(30, [] { return 0.0; }).has_value());
  EXPECT_EQ(host.stats().packets_received, 0u);
}

TEST(PeregrineCamera, PartialLossDropsExactlyTheFramesThatLostPackets) {
  constexpr double p = 0.1;
  constexpr int frames = 100;
  PeregrineCamera camera(camera_config({.loss_probability = p}), fault_stream());
  PeregrineHost host = open_host(camera);
  configure_and_run(camera, host);
  // Independent reference: the same stream, four draws per packet, the first decides loss.
  RandomStream reference = fault_stream();
  std::uint64_t expected_lost = 0;
  int whole = 0, partial = 0;
  for (int k = 0; k < frames; ++k) {
    int lost_here = 0;
    for (int packet = 0; packet < 11; ++packet) {
      lost_here += reference.uniform() < p ? 1 : 0;
      for (int d = 0; d < 3; ++d) (void)reference.uniform();
    }
    expected_lost += static_cast<std::uint64_t>(lost_here);
    const std::uint64_t before = camera.stats().packets_lost;
    const FlashLidarFrame f = test_frame(128, 32, static_cast<std::uint64_t>(k));
    ASSERT_TRUE(camera.offer_frame(f));
    ASSERT_EQ(camera.stats().packets_lost - before, static_cast<std::uint64_t>(lost_here));
    if (lost_here == 0) {
      ++whole;
      const auto got = host.receive_frame(1000, [] { return 0.0; });
      ASSERT_TRUE(got.has_value()) << k;
      EXPECT_TRUE(same_pixels(got->frame, codec_round_trip(f, {}))) << k;
    } else {
      if (lost_here < 11) ++partial;
      EXPECT_FALSE(host.receive_frame(5, [] { return 0.0; }).has_value()) << k;
    }
  }
  host.drop_incomplete_frame();  // the last one, if it lost a packet
  EXPECT_FALSE(host.receive_frame(20, [] { return 0.0; }).has_value());
  const double n = 11.0 * frames;
  EXPECT_EQ(camera.stats().packets_lost, expected_lost);
  EXPECT_LE(std::abs(static_cast<double>(expected_lost) - n * p), 4.0 * std::sqrt(n * p * (1 - p)));
  EXPECT_EQ(camera.stats().packets_sent, 11u * frames - expected_lost);
  EXPECT_EQ(host.stats().packets_received, camera.stats().packets_sent);
  EXPECT_EQ(host.stats().frames_completed, static_cast<std::uint64_t>(whole));
  EXPECT_EQ(host.stats().frames_dropped, static_cast<std::uint64_t>(partial));
  EXPECT_GT(whole, 0);
  EXPECT_GT(partial, 0);
}

TEST(PeregrineCamera, DuplicatesAreCountedAndFramesStayExact) {
  PeregrineCamera camera(camera_config({.duplicate_probability = 1.0}), fault_stream());
  PeregrineHost host = open_host(camera);
  configure_and_run(camera, host);
  for (std::uint64_t k = 0; k < 5; ++k) {
    const FlashLidarFrame f = test_frame(128, 32, k);
    ASSERT_TRUE(camera.offer_frame(f));
    const auto got = host.receive_frame(1000, [] { return 0.0; });
    ASSERT_TRUE(got.has_value());
    EXPECT_TRUE(same_pixels(got->frame, codec_round_trip(f, {})));
  }
  EXPECT_FALSE(host.receive_frame(20, [] { return 0.0; }).has_value());  // the last copy
  EXPECT_EQ(camera.stats().packets_duplicated, 55u);
  EXPECT_EQ(camera.stats().packets_sent, 110u);
  EXPECT_EQ(host.stats().packets_received, 110u);
  EXPECT_EQ(host.stats().packets_duplicate, 55u);
  EXPECT_EQ(host.stats().frames_completed, 5u);
  EXPECT_EQ(host.stats().frames_dropped, 0u);
}

TEST(PeregrineCamera, ReorderSwapsNeighboursAndFramesStayExact) {
  PeregrineCamera camera(camera_config({.reorder_probability = 1.0}), fault_stream());
  // A bare socket as the host first, to see the order on the wire.
  std::string error;
  std::optional<UdpSocket> raw = UdpSocket::bind({"127.0.0.1", 0}, &error);
  ASSERT_TRUE(raw.has_value()) << error;
  for (const PeregrineCommand& c : peregrine_configuration_commands())
    ASSERT_TRUE(raw->send_to(encode_peregrine_command(c), camera.local(), &error)) << error;
  ASSERT_TRUE(
      raw->send_to(encode_peregrine_command(peregrine_run_at_rate()), camera.local(), &error));
  ASSERT_TRUE(pump_until(camera, [&] { return camera.running_at_rate(); }));
  ASSERT_TRUE(camera.offer_frame(test_frame(128, 32, 1)));
  std::vector<int> order;
  for (int p = 0; p < 11; ++p) {
    const std::optional<std::string> packet = raw->receive(1000);
    ASSERT_TRUE(packet.has_value());
    order.push_back(static_cast<unsigned char>((*packet)[5]));  // packet index, low byte
  }
  EXPECT_EQ(order, (std::vector<int>{1, 0, 3, 2, 5, 4, 7, 6, 9, 8, 10}));
  EXPECT_EQ(camera.stats().packets_reordered, 5u);

  PeregrineCamera camera2(camera_config({.reorder_probability = 1.0}), fault_stream());
  PeregrineHost host = open_host(camera2);
  configure_and_run(camera2, host);
  for (std::uint64_t k = 0; k < 5; ++k) {
    const FlashLidarFrame f = test_frame(128, 32, k);
    ASSERT_TRUE(camera2.offer_frame(f));
    const auto got = host.receive_frame(1000, [] { return 0.0; });
    ASSERT_TRUE(got.has_value());
    EXPECT_TRUE(same_pixels(got->frame, codec_round_trip(f, {})));
  }
  EXPECT_EQ(camera2.stats().packets_reordered, 25u);
  EXPECT_EQ(host.stats().frames_dropped, 0u);
}

TEST(PeregrineCamera, DelayedPacketsLeaveOnlyWhenDue) {
  using Clock = std::chrono::steady_clock;
  for (const PeregrineFaults faults : {PeregrineFaults{.delay_s = 0.05},
                                       PeregrineFaults{.delay_s = 0.01, .delay_jitter_s = 0.04}}) {
    PeregrineCamera camera(camera_config(faults), fault_stream());
    PeregrineHost host = open_host(camera);
    configure_and_run(camera, host);
    const FlashLidarFrame f = test_frame(128, 32, 9);
    const auto offered = Clock::now();
    ASSERT_TRUE(camera.offer_frame(f));
    EXPECT_EQ(camera.delayed_packets(), 11u);
    EXPECT_EQ(camera.stats().packets_sent, 0u);
    EXPECT_FALSE(host.receive_frame(0, [] { return 0.0; }).has_value());  // nothing flushed yet
    EXPECT_EQ(host.stats().packets_received, 0u);
    bool done = false;
    for (int i = 0; i < 2000 && !done; ++i) {
      done = camera.flush_delayed();
      if (!done) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    ASSERT_TRUE(done);
    const auto waited = Clock::now() - offered;
    EXPECT_GE(waited, std::chrono::duration_cast<Clock::duration>(
                          std::chrono::duration<double>(faults.delay_s)));  // none before delay_s
    EXPECT_EQ(camera.stats().packets_sent, 11u);
    const auto got = host.receive_frame(1000, [] { return 0.0; });
    ASSERT_TRUE(got.has_value());
    EXPECT_TRUE(same_pixels(got->frame, codec_round_trip(f, {})));
  }
}

TEST(PeregrineCamera, PollSendsDelayedPacketsToo) {
  PeregrineCamera camera(camera_config({.delay_s = 0.02}), fault_stream());
  PeregrineHost host = open_host(camera);
  configure_and_run(camera, host);
  ASSERT_TRUE(camera.offer_frame(test_frame(128, 32, 4)));
  for (int i = 0; i < 100 && camera.delayed_packets() > 0; ++i) camera.poll(10);
  EXPECT_EQ(camera.delayed_packets(), 0u);
  EXPECT_EQ(camera.stats().packets_sent, 11u);
  EXPECT_TRUE(host.receive_frame(1000, [] { return 0.0; }).has_value());
}

TEST(PeregrineCamera, HostileDatagramsAreCountedNeverFatal) {
  PeregrineCamera camera(camera_config({}, 128, 128), fault_stream());
  std::string error;
  std::optional<UdpSocket> attacker = UdpSocket::bind({"127.0.0.1", 0}, &error);
  ASSERT_TRUE(attacker.has_value()) << error;
  std::vector<std::string> hostile;
  RandomStream bytes(7, "hostile");
  for (int i = 0; i < 100; ++i) {
    std::string d(bytes.next_u64() % 300, '\0');
    for (char& c : d) c = static_cast<char>(bytes.next_u64() & 0xFF);
    if (d.size() == 12) d.push_back('x');  // keep every random datagram a non-command
    hostile.push_back(std::move(d));
  }
  hostile.emplace_back(kMaxUdpPayloadBytes, '\x10');
  hostile.emplace_back(12, '\0');  // 12 bytes, no 0x10000001 marker
  const auto command = [](std::uint32_t reg, std::uint32_t value) {
    return encode_peregrine_command({0x10000001, reg, value});
  };
  hostile.push_back(command(0x0C, 0));      // configure with 0 packets
  hostile.push_back(command(0x0C, 1025));   // too many packets
  hostile.push_back(command(0x0C, 1));      // 16 + 4 * 16384 bytes: over a datagram
  hostile.push_back(command(0x0A, 0));      // 0 pixels per packet
  hostile.push_back(command(0x0A, 16373));  // 16 + 4 * 16373 = 65508 bytes
  hostile.push_back(command(0x55, 1));      // no such register
  hostile.push_back(command(0x301, 0x42));  // no such frame request
  for (const std::string& d : hostile) ASSERT_TRUE(attacker->send_to(d, camera.local(), &error));
  ASSERT_TRUE(pump_until(camera, [&] {
    return camera.stats().datagrams_rejected == hostile.size();
  })) << camera.stats().datagrams_rejected;
  EXPECT_EQ(camera.stats().commands, 0u);
  EXPECT_FALSE(camera.configured());
  EXPECT_EQ(camera.stats().last_rejection, "frame request 0x00000042 is none of 0x99, 0xBF, 0x98");
  // Still a working camera.
  const PeregrineStreamConfig stream{128, 128, 11};
  PeregrineHost host = open_host(camera, stream);
  configure_and_run(camera, host);
  const FlashLidarFrame f = test_frame(128, 128, 1);
  ASSERT_TRUE(camera.offer_frame(f));
  const auto got = host.receive_frame(1000, [] { return 0.0; });
  ASSERT_TRUE(got.has_value());
  EXPECT_TRUE(same_pixels(got->frame, codec_round_trip(f, stream)));
  EXPECT_EQ(camera.stats().datagrams_rejected, hostile.size());
}

TEST(PeregrineCamera, BadConstructionAndFramesThrowClearly) {
  std::string error;
  std::optional<UdpSocket> busy = UdpSocket::bind({"127.0.0.1", 0}, &error);
  ASSERT_TRUE(busy.has_value()) << error;
  PeregrineCameraConfig config = camera_config();
  config.listen = busy->local();
  try {
    PeregrineCamera camera(config, fault_stream());
    ADD_FAILURE() << "bound a port in use";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "Peregrine camera: cannot bind " + busy->local().text() + ": Address already in use");
  }
  EXPECT_THROW(PeregrineCamera(camera_config({.loss_probability = 1.5}), fault_stream()),
               std::invalid_argument);
  EXPECT_THROW(PeregrineCamera(camera_config({.delay_s = -1}), fault_stream()),
               std::invalid_argument);
  EXPECT_THROW(PeregrineCamera(camera_config({}, 0, 32), fault_stream()), std::invalid_argument);
  PeregrineCamera camera(camera_config(), fault_stream());
  EXPECT_THROW(camera.offer_frame(test_frame(128, 128, 1)), std::invalid_argument);
}

}  // namespace peregrine_camera_test
}  // namespace vtr
