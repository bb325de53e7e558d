#include "sensors/peregrine_camera.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "interfaces/peregrine_host.h"

namespace vtr {
namespace {

// Registers of seed 002 Tables 2 and 3.
constexpr std::uint32_t kRegisterHostPorts = 0x11;
constexpr std::uint32_t kRegisterCameraRegisters = 0x04;
constexpr std::uint32_t kRegisterPixelsPerPacket = 0x0A;
constexpr std::uint32_t kRegisterFrameBuffer = 0x0B;
constexpr std::uint32_t kRegisterPacketsPerFrame = 0x0C;
constexpr std::uint32_t kRegisterFrameRequest = 0x301;
/// Most pixels one packet can hold: (65507 - 16) / 4.
constexpr std::uint32_t kMaxPixelsPerPacket = (kMaxUdpPayloadBytes - kPeregrineHeaderBytes) / 4;
/// Most datagrams one poll() handles, so a flood cannot hold the caller forever.
constexpr int kMaxDatagramsPerPoll = 100000;

UdpSocket bind_or_throw(const UdpEndpoint& listen) {
  std::string error;
  std::optional<UdpSocket> socket = UdpSocket::bind(listen, &error);
  if (!socket) throw std::runtime_error("Peregrine camera: " + error);
  return std::move(*socket);
}

const PeregrineCameraConfig& validated(const PeregrineCameraConfig& config) {
  const auto bad = [](const std::string& what) {
    throw std::invalid_argument("Peregrine camera: " + what);
  };
  if (config.width < 1 || config.height < 1 || config.width > 65535 || config.height > 65535)
    bad("frame size " + std::to_string(config.width) + "x" + std::to_string(config.height) +
        " is not 1..65535 on each side");
  const PeregrineFaults& f = config.faults;
  for (const auto& [name, p] : {std::pair{"loss_probability", f.loss_probability},
                                {"duplicate_probability", f.duplicate_probability},
                                {"reorder_probability", f.reorder_probability}})
    if (!(p >= 0.0 && p <= 1.0)) bad(std::string(name) + " " + std::to_string(p) + " is not 0..1");
  for (const auto& [name, s] :
       {std::pair{"delay_s", f.delay_s}, {"delay_jitter_s", f.delay_jitter_s}})
    if (!(std::isfinite(s) && s >= 0.0)) bad(std::string(name) + " must be finite and >= 0");
  return config;
}

std::string hex(std::uint32_t v) {
  static const char* digits = "0123456789ABCDEF";
  std::string out = "0x";
  for (int shift = 28; shift >= 0; shift -= 4) out.push_back(digits[(v >> shift) & 0xF]);
  return out;
}

}  // namespace

PeregrineCamera::PeregrineCamera(const PeregrineCameraConfig& config, RandomStream fault_stream)
    : config_(validated(config)),
      faults_stream_(std::move(fault_stream)),
      socket_(bind_or_throw(config.listen)) {}

std::optional<UdpEndpoint> PeregrineCamera::host() const {
  if (config_.host) return config_.host;
  return message1_sender_;
}

std::optional<PeregrineStreamConfig> PeregrineCamera::stream() const {
  if (!packets_per_frame_) return std::nullopt;
  PeregrineStreamConfig stream;
  stream.width = config_.width;
  stream.height = config_.height;
  stream.packets_per_frame = *packets_per_frame_;
  return stream;
}

void PeregrineCamera::reject(std::string why) {
  ++stats_.datagrams_rejected;
  stats_.last_rejection = std::move(why);
}

void PeregrineCamera::handle(const std::string& datagram, const UdpEndpoint& from) {
  std::string error;
  const std::optional<PeregrineCommand> command = parse_peregrine_command(datagram, &error);
  if (!command) {
    reject("datagram from " + from.text() + ": " + error);
    return;
  }
  // One host holds the camera: once message 1 has named it, commands from anyone else are
  // refused (a stray terminate or a second "host ports" would take the stream away).
  if (message1_sender_ && !(from == *message1_sender_)) {
    reject("command from " + from.text() + ": the camera is held by the host at " +
           message1_sender_->text());
    return;
  }
  const std::uint32_t value = command->value;
  switch (command->reg) {
    case kRegisterHostPorts:
      message1_sender_ = from;
      host_seen_ = true;
      break;
    case kRegisterCameraRegisters:
    case kRegisterFrameBuffer:
      break;  // accepted; the simulated camera has no registers or frame buffer to set
    case kRegisterPixelsPerPacket:
      if (value < 1 || value > kMaxPixelsPerPacket) {
        reject("pixels per packet " + std::to_string(value) + " is not 1.." +
               std::to_string(kMaxPixelsPerPacket));
        return;
      }
      requested_pixels_ = value;
      break;
    case kRegisterPacketsPerFrame: {
      PeregrineStreamConfig candidate;
      candidate.width = config_.width;
      candidate.height = config_.height;
      candidate.packets_per_frame = value > 1024 ? 1025 : static_cast<int>(value);
      const std::string problem = peregrine_stream_problem(candidate);
      if (!problem.empty()) {
        reject("packets per frame " + std::to_string(value) + ": " + problem);
        return;
      }
      packets_per_frame_ = static_cast<int>(value);
      break;
    }
    case kRegisterFrameRequest:
      if (value != peregrine_one_shot().value && value != peregrine_run_at_rate().value &&
          value != peregrine_terminate_run_at_rate().value) {
        reject("frame request " + hex(value) + " is none of 0x99, 0xBF, 0x98");
        return;
      }
      if (!configured()) {
        reject("frame request " + hex(value) + " before configuration messages 1 and 5");
        return;
      }
      if (value == peregrine_one_shot().value) one_shot_pending_ = true;
      if (value == peregrine_run_at_rate().value) running_ = true;
      if (value == peregrine_terminate_run_at_rate().value) {
        terminated_ = running_;
        running_ = false;
      }
      break;
    default:
      reject("unknown register " + hex(command->reg));
      return;
  }
  ++stats_.commands;
}

void PeregrineCamera::poll(int timeout_ms) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::milliseconds(std::max(timeout_ms, 0));
  for (;;) {
    flush_delayed();
    const auto now = Clock::now();
    auto until = deadline;
    if (!delayed_.empty()) until = std::min(until, delayed_.front().due);
    const auto wait = std::chrono::ceil<std::chrono::milliseconds>(until - now).count();
    UdpEndpoint from;
    std::optional<std::string> datagram =
        socket_.receive(wait > 0 ? static_cast<int>(wait) : 0, &from);
    if (datagram) {
      int handled = 0;
      do {
        handle(*datagram, from);
      } while (++handled < kMaxDatagramsPerPoll && (datagram = socket_.receive(0, &from)));
      flush_delayed();
      return;
    }
    if (Clock::now() >= deadline) {
      flush_delayed();
      return;
    }
  }
}

void PeregrineCamera::transmit(const std::string& payload, const UdpEndpoint& to) {
  std::string error;
  if (socket_.send_to(payload, to, &error)) {
    ++stats_.packets_sent;
  } else {
    ++stats_.send_errors;
    stats_.last_send_error = error;
  }
}

bool PeregrineCamera::offer_frame(const FlashLidarFrame& frame) {
  ++stats_.frames_offered;
  const std::size_t n = static_cast<std::size_t>(config_.width) * config_.height;
  if (frame.width != config_.width || frame.height != config_.height || frame.range_m.size() != n ||
      frame.intensity_counts.size() != n || frame.flags.size() != n)
    throw std::invalid_argument("Peregrine camera: offered a " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + " frame, camera is " +
                                std::to_string(config_.width) + "x" +
                                std::to_string(config_.height));
  const std::optional<UdpEndpoint> to = host();
  if (!configured() || !to || !(running_ || one_shot_pending_)) return false;
  one_shot_pending_ = false;
  const std::vector<std::string> packets = packetize_peregrine_frame(frame, *stream());
  ++stats_.frames_sent;

  // Four draws per packet, always, so one packet's fate never shifts another's draws.
  const PeregrineFaults& f = config_.faults;
  const std::size_t count = packets.size();
  std::vector<double> lose(count), duplicate(count), reorder(count), jitter(count);
  for (std::size_t i = 0; i < count; ++i) {
    lose[i] = faults_stream_.uniform();
    duplicate[i] = faults_stream_.uniform();
    reorder[i] = faults_stream_.uniform();
    jitter[i] = faults_stream_.uniform();
  }
  std::vector<std::size_t> order(count);
  for (std::size_t i = 0; i < count; ++i) order[i] = i;
  for (std::size_t i = 0; i + 1 < count;) {
    if (reorder[i] < f.reorder_probability) {
      std::swap(order[i], order[i + 1]);
      ++stats_.packets_reordered;
      i += 2;
    } else {
      i += 1;
    }
  }
  const auto now = std::chrono::steady_clock::now();
  for (const std::size_t p : order) {
    if (lose[p] < f.loss_probability) {
      ++stats_.packets_lost;
      continue;
    }
    const int copies = duplicate[p] < f.duplicate_probability ? 2 : 1;
    stats_.packets_duplicated += static_cast<std::uint64_t>(copies - 1);
    const double delay_s = f.delay_s + f.delay_jitter_s * jitter[p];
    for (int c = 0; c < copies; ++c) {
      if (delay_s <= 0.0) {
        transmit(packets[p], *to);
        continue;
      }
      Delayed d{now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                          std::chrono::duration<double>(delay_s)),
                packets[p], *to};
      const auto at = std::upper_bound(delayed_.begin(), delayed_.end(), d.due,
                                       [](auto due, const Delayed& x) { return due < x.due; });
      delayed_.insert(at, std::move(d));
    }
  }
  return true;
}

bool PeregrineCamera::flush_delayed() {
  const auto now = std::chrono::steady_clock::now();
  while (!delayed_.empty() && delayed_.front().due <= now) {
    transmit(delayed_.front().payload, delayed_.front().to);
    delayed_.pop_front();
  }
  return delayed_.empty();
}

}  // namespace vtr
