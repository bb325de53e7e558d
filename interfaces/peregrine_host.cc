#include "interfaces/peregrine_host.h"

#include <chrono>
#include <utility>

namespace vtr {

std::string peregrine_stream_problem(const PeregrineStreamConfig& stream) {
  if (stream.width <= 0 || stream.height <= 0 || stream.width > 65535 || stream.height > 65535)
    return "frame size " + std::to_string(stream.width) + "x" + std::to_string(stream.height) +
           " is not 1..65535 on each side";
  if (stream.packets_per_frame < 1 || stream.packets_per_frame > 1024)
    return "packets per frame " + std::to_string(stream.packets_per_frame) + " is not 1..1024";
  const long long total = static_cast<long long>(stream.width) * stream.height;
  const long long per_packet = (total + stream.packets_per_frame - 1) / stream.packets_per_frame;
  if (kPeregrineHeaderBytes + 4 * per_packet > static_cast<long long>(kMaxUdpPayloadBytes))
    return std::to_string(per_packet) + " pixels per packet make a " +
           std::to_string(kPeregrineHeaderBytes + 4 * per_packet) +
           "-byte packet, over the 65507 bytes of a datagram";
  if (per_packet * (stream.packets_per_frame - 1) >= total)
    return std::to_string(stream.packets_per_frame) + " packets of " + std::to_string(per_packet) +
           " pixels leave the last packet of a " + std::to_string(total) + "-pixel frame empty";
  return "";
}

std::optional<PeregrineHost> PeregrineHost::open(const PeregrineHostConfig& config,
                                                 std::string* error) {
  const std::string problem = peregrine_stream_problem(config.stream);
  if (!problem.empty()) {
    if (error) *error = "Peregrine host: " + problem;
    return std::nullopt;
  }
  std::string why;
  std::optional<UdpSocket> socket = UdpSocket::bind(config.local, &why);
  if (!socket) {
    if (error) *error = "Peregrine host: " + why;
    return std::nullopt;
  }
  return PeregrineHost(config, std::move(*socket));
}

PeregrineHost::PeregrineHost(const PeregrineHostConfig& config, UdpSocket socket)
    : config_(config), socket_(std::move(socket)), assembler_(config.stream) {}

UdpEndpoint PeregrineHost::local() const {
  return socket_.local();
}

bool PeregrineHost::send(const PeregrineCommand& command, std::string* error) {
  return socket_.send_to(encode_peregrine_command(command), config_.camera, error);
}

bool PeregrineHost::configure(std::string* error) {
  std::array<PeregrineCommand, 5> messages = peregrine_configuration_commands();
  // Message 3: the pixels per packet this stream really uses (the printed 0x168 = 360 cannot
  // carry 4096 pixels in 11 packets; see PeregrineStreamConfig::pixels_per_packet).
  messages[2].value = static_cast<std::uint32_t>(config_.stream.pixels_per_packet());
  messages[4].value = static_cast<std::uint32_t>(config_.stream.packets_per_frame);
  for (const PeregrineCommand& message : messages)
    if (!send(message, error)) return false;
  assembler_.reset();
  return true;
}

bool PeregrineHost::request_one_shot(std::string* error) {
  return send(peregrine_one_shot(), error);
}

bool PeregrineHost::start_run_at_rate(std::string* error) {
  return send(peregrine_run_at_rate(), error);
}

bool PeregrineHost::terminate_run_at_rate(std::string* error) {
  return send(peregrine_terminate_run_at_rate(), error);
}

void PeregrineHost::reject(std::string why) {
  ++stats_.packets_rejected;
  stats_.last_rejection = std::move(why);
}

std::optional<PeregrineHostFrame> PeregrineHost::receive_frame(
    int timeout_ms, const std::function<double()>& clock) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms > 0 ? timeout_ms : 0);
  for (;;) {
    const auto left =
        std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    UdpEndpoint from;
    std::optional<std::string> datagram =
        socket_.receive(left.count() > 0 ? static_cast<int>(left.count()) : 0, &from);
    if (!datagram) return std::nullopt;
    ++stats_.packets_received;
    const bool from_camera =
        from.port == config_.camera.port &&
        (from.address == config_.camera.address || config_.camera.address == "0.0.0.0");
    if (!from_camera) {
      reject("datagram from " + from.text() + ", not the camera at " + config_.camera.text());
      continue;
    }
    const PeregrineFeedResult fed = assembler_.feed(*datagram);
    if (fed.dropped_sequence) ++stats_.frames_dropped;
    if (fed.stale) {
      ++stats_.packets_stale;
      stats_.last_rejection = fed.rejection;
      continue;
    }
    if (fed.duplicate) {
      ++stats_.packets_duplicate;
      stats_.last_rejection = fed.rejection;
      continue;
    }
    if (!fed.rejection.empty()) {
      reject(fed.rejection);
      continue;
    }
    if (fed.started_frame) first_packet_stamp_s_ = clock ? clock() : 0.0;
    if (!assembler_.complete()) continue;
    PeregrineHostFrame out;
    out.frame = assembler_.frame();
    out.frame.stamp_s = first_packet_stamp_s_;
    out.first_packet_stamp_s = first_packet_stamp_s_;
    ++stats_.frames_completed;
    return out;
  }
}

std::optional<std::uint32_t> PeregrineHost::drop_incomplete_frame() {
  const std::optional<std::uint32_t> dropped = assembler_.abandon();
  if (dropped) ++stats_.frames_dropped;
  return dropped;
}

std::optional<std::uint32_t> PeregrineHost::assembling_sequence() const {
  if (!assembler_.incomplete()) return std::nullopt;
  return assembler_.sequence();
}

}  // namespace vtr
