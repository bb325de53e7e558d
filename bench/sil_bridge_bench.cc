// The SIL bridge's own cost (issue 21): vtr's PeregrineCamera (sensors/peregrine_camera.h) sends a
// frame's packets on loopback, a PeregrineHost (interfaces/peregrine_host.h) on a thread of its own
// (as vtr-onboard is a process of its own) reassembles it and answers with a robot_command datagram
// on the vehicle link (interfaces/vehicle_link.h), which a vtr-side socket receives. No rendering,
// no flight code: what the bridge adds between a frame existing and its command arriving.
//
//   BM_SilBridgeFlatOut/<rows>x<cols>: frames offered back to back (no waiting for commands); fps =
//     commands received per second of wall time from the first offer to the last command; latency
//     = command arrival - offer_frame call, per frame that completed (us, mean and p95);
//     frames_dropped = offered frames that never got a command (the host dropped them incomplete,
//     e.g. when its socket buffer overflowed).
//   BM_SilBridgePaced25Hz/<rows>x<cols>: 50 frames at 25 Hz (40 ms apart on the steady clock):
//     latency mean / p95 / max and jitter = mean |latency_k - latency_(k-1)| (RFC 3550's
//     interarrival difference, unsmoothed), us.
// Sizes: the Peregrine's 32 x 128 (11 packets, seed 002 Sec. 3.2) and a 128 x 128 ASC frame (11
// packets). Loopback only, OS-chosen ports.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "interfaces/peregrine_host.h"
#include "interfaces/udp_socket.h"
#include "interfaces/vehicle_link.h"
#include "sensors/peregrine_camera.h"

namespace vtr {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kPacketsPerFrame = 11;

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
      .count();
}

UdpSocket bind_loopback() {
  std::string error;
  std::optional<UdpSocket> s = UdpSocket::bind({"127.0.0.1", 0}, &error);
  if (!s) throw std::runtime_error(error);
  return std::move(*s);
}

// A frame of the given size with plausible returns (ranges 2-22 m, 12-bit intensities).
FlashLidarFrame bench_frame(int width, int height) {
  FlashLidarFrame f;
  f.width = width;
  f.height = height;
  f.range_m.resize(f.size());
  f.intensity_counts.resize(f.size());
  f.flags.assign(f.size(), kLidarValid);
  for (std::size_t i = 0; i < f.size(); ++i) {
    f.range_m[i] = 2.0f + 0.02f * static_cast<float>(i % 1000);
    f.intensity_counts[i] = static_cast<std::uint16_t>((i * 37) % 4096);
  }
  return f;
}

// Camera, host thread and the vehicle link's two ends on loopback.
class Bridge {
 public:
  Bridge(int width, int height, std::size_t max_frames)
      : camera_(camera_config(width, height), RandomStream(21, "bench.sil_bridge")),
        host_vehicle_(bind_loopback()),
        vtr_vehicle_(bind_loopback()),
        offered_ns_(max_frames, -1),
        answered_ns_(max_frames, -1),
        frame_(bench_frame(width, height)) {
    PeregrineHostConfig config;
    config.camera = camera_.local();
    config.stream = {width, height, kPacketsPerFrame};
    std::string error;
    std::optional<PeregrineHost> host = PeregrineHost::open(config, &error);
    if (!host || !host->configure(&error) || !host->start_run_at_rate(&error))
      throw std::runtime_error("sil_bridge_bench: " + error);
    for (int i = 0; i < 400 && !(camera_.configured() && camera_.running_at_rate()); ++i)
      camera_.poll(5);
    if (!camera_.running_at_rate())
      throw std::runtime_error("sil_bridge_bench: the camera did not start");
    host_thread_ = std::thread([this, h = std::move(*host)]() mutable { run_host(h); });
    receiver_thread_ = std::thread([this] { run_receiver(); });
  }
  ~Bridge() { stop(); }
  Bridge(const Bridge&) = delete;
  Bridge& operator=(const Bridge&) = delete;

  // Sends frame `sequence` (< max_frames) now and notes the time.
  void offer(std::size_t sequence) {
    frame_.sequence = sequence;
    offered_ns_[sequence] = now_ns();
    camera_.offer_frame(frame_);
  }
  // Waits until frame `last`'s command came or `timeout_s` passed since the last command.
  void drain(std::size_t last, double timeout_s) {
    std::int64_t seen = answers_.load();
    auto quiet_since = Clock::now();
    while (last_answered_.load() < static_cast<std::int64_t>(last) &&
           std::chrono::duration<double>(Clock::now() - quiet_since).count() < timeout_s) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      if (answers_.load() != seen) {
        seen = answers_.load();
        quiet_since = Clock::now();
      }
    }
  }
  // Stops both threads; the recorded times can be read afterwards.
  void stop() {
    stop_.store(true);
    if (host_thread_.joinable()) host_thread_.join();
    if (receiver_thread_.joinable()) receiver_thread_.join();
  }
  const std::vector<std::int64_t>& offered_ns() const { return offered_ns_; }
  const std::vector<std::int64_t>& answered_ns() const { return answered_ns_; }

 private:
  static PeregrineCameraConfig camera_config(int width, int height) {
    PeregrineCameraConfig c;
    c.listen = {"127.0.0.1", 0};
    c.width = width;
    c.height = height;
    return c;
  }

  // vtr-onboard's part: each complete frame is answered with a robot_command on the vehicle link.
  void run_host(PeregrineHost& host) {
    const UdpEndpoint vtr = vtr_vehicle_.local();
    std::string error;
    while (!stop_.load()) {
      const std::optional<PeregrineHostFrame> f = host.receive_frame(2, [] { return 0.0; });
      if (!f) continue;
      RobotCommandMessage command;
      command.frame_sequence = static_cast<std::uint32_t>(f->frame.sequence);
      host_vehicle_.send_to(encode_vehicle_message(command), vtr, &error);
    }
  }

  // vtr's vehicle end: notes when each frame's command arrived.
  void run_receiver() {
    VehicleLinkDecoder decoder;
    while (!stop_.load()) {
      const std::optional<std::string> d = vtr_vehicle_.receive(2);
      if (!d) continue;
      const std::int64_t t = now_ns();
      decoder.feed(*d);
      while (std::optional<VehicleMessage> m = decoder.next()) {
        const auto* c = std::get_if<RobotCommandMessage>(&*m);
        if (c == nullptr || c->frame_sequence >= answered_ns_.size()) continue;
        answered_ns_[c->frame_sequence] = t;
        last_answered_.store(c->frame_sequence);
        answers_.fetch_add(1);
      }
    }
  }

  PeregrineCamera camera_;
  UdpSocket host_vehicle_;  // vtr-onboard's end of the vehicle link
  UdpSocket vtr_vehicle_;   // vtr's end
  std::vector<std::int64_t> offered_ns_, answered_ns_;
  FlashLidarFrame frame_;
  std::atomic<bool> stop_{false};
  std::atomic<std::int64_t> last_answered_{-1};
  std::atomic<std::int64_t> answers_{0};
  std::thread host_thread_, receiver_thread_;
};

struct LatencyStats {
  std::size_t completed = 0;
  double mean_us = 0, p95_us = 0, max_us = 0, jitter_us = 0;
  std::int64_t first_offer_ns = 0, last_answer_ns = 0;
};

LatencyStats latency_stats(const Bridge& bridge, std::size_t frames) {
  LatencyStats s;
  std::vector<double> latencies;
  double jitter_sum = 0;
  std::size_t jitter_terms = 0;
  double previous = -1;
  s.first_offer_ns = bridge.offered_ns()[0];
  for (std::size_t k = 0; k < frames; ++k) {
    const std::int64_t offered = bridge.offered_ns()[k], answered = bridge.answered_ns()[k];
    if (offered < 0 || answered < 0) {
      previous = -1;
      continue;
    }
    const double us = 1e-3 * static_cast<double>(answered - offered);
    if (previous >= 0) {
      jitter_sum += std::abs(us - previous);
      ++jitter_terms;
    }
    previous = us;
    latencies.push_back(us);
    s.last_answer_ns = std::max(s.last_answer_ns, answered);
  }
  s.completed = latencies.size();
  if (latencies.empty()) return s;
  s.mean_us = std::accumulate(latencies.begin(), latencies.end(), 0.0) /
              static_cast<double>(latencies.size());
  std::sort(latencies.begin(), latencies.end());
  s.p95_us = latencies[std::min(latencies.size() - 1,
                                static_cast<std::size_t>(std::ceil(0.95 * latencies.size())) - 1)];
  s.max_us = latencies.back();
  s.jitter_us = jitter_terms > 0 ? jitter_sum / static_cast<double>(jitter_terms) : 0.0;
  return s;
}

void BM_SilBridgeFlatOut(benchmark::State& state) {
  const int height = static_cast<int>(state.range(0)), width = static_cast<int>(state.range(1));
  const std::size_t frames = static_cast<std::size_t>(state.max_iterations);
  Bridge bridge(width, height, frames);
  std::size_t k = 0;
  for (auto _ : state) bridge.offer(k++);
  bridge.drain(k - 1, 0.5);
  bridge.stop();
  const LatencyStats s = latency_stats(bridge, k);
  const double wall_s = 1e-9 * static_cast<double>(s.last_answer_ns - s.first_offer_ns);
  state.counters["fps"] = wall_s > 0 ? static_cast<double>(s.completed) / wall_s : 0.0;
  state.counters["latency_us_mean"] = s.mean_us;
  state.counters["latency_us_p95"] = s.p95_us;
  state.counters["frames_completed"] = static_cast<double>(s.completed);
  state.counters["frames_dropped"] = static_cast<double>(k - s.completed);
}

void BM_SilBridgePaced25Hz(benchmark::State& state) {
  const int height = static_cast<int>(state.range(0)), width = static_cast<int>(state.range(1));
  constexpr std::size_t kFrames = 50;
  LatencyStats s;
  for (auto _ : state) {
    Bridge bridge(width, height, kFrames);
    const auto start = Clock::now();
    for (std::size_t k = 0; k < kFrames; ++k) {
      std::this_thread::sleep_until(start + std::chrono::milliseconds(40) * k);
      bridge.offer(k);
    }
    bridge.drain(kFrames - 1, 0.5);
    bridge.stop();
    s = latency_stats(bridge, kFrames);
  }
  state.counters["latency_us_mean"] = s.mean_us;
  state.counters["latency_us_p95"] = s.p95_us;
  state.counters["latency_us_max"] = s.max_us;
  state.counters["jitter_us"] = s.jitter_us;
  state.counters["frames_completed"] = static_cast<double>(s.completed);
}

BENCHMARK(BM_SilBridgeFlatOut)
    ->ArgNames({"rows", "cols"})
    ->Args({32, 128})
    ->Args({128, 128})
    ->Iterations(2000)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SilBridgePaced25Hz)
    ->ArgNames({"rows", "cols"})
    ->Args({32, 128})
    ->Args({128, 128})
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace vtr

BENCHMARK_MAIN();
