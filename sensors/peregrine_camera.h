// vtr playing the Peregrine flash LiDAR on the network (seed 002 Sec. 3.2, Tables 2-3): a UDP
// socket that accepts the configuration messages and frame requests a host sends, and sends each
// offered frame as the codec's packets (interfaces/peregrine_codec.h), with injected network
// faults (loss, duplication, reordering, delay) drawn from the sensor's own random stream.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

#include "engine/random_stream.h"
#include "interfaces/frames.h"
#include "interfaces/peregrine_codec.h"
#include "interfaces/udp_socket.h"

namespace vtr {

/// Faults the bridge injects on the camera's packets (each packet drawn independently from the
/// sensor's own RandomStream, so a run is reproducible). Every packet takes exactly four draws,
/// in this order: loss, duplicate, reorder, jitter.
struct PeregrineFaults {
  double loss_probability = 0;       ///< chance a packet is never sent, 0..1
  double duplicate_probability = 0;  ///< chance a sent packet is sent twice in a row, 0..1
  double reorder_probability = 0;    ///< chance a packet swaps places with the next of its frame
  double delay_s = 0;                ///< wall-clock delay of every packet, seconds (>= 0)
  double delay_jitter_s = 0;         ///< extra delay U(0, jitter) per packet, seconds (>= 0)
};

/// Where the camera listens, where its frames go, its frame size and faults.
struct PeregrineCameraConfig {
  UdpEndpoint listen{"127.0.0.1", 4950};  ///< camera socket (port 0 = OS picks)
  std::optional<UdpEndpoint> host;        ///< frames go here; nullopt = the sender of message 1
  int width = 128, height = 32;           ///< frame size, pixels (seed 002: 128 x 32)
  PeregrineFaults faults;                 ///< injected on every packet sent
};

/// What the camera has done since it was built.
struct PeregrineCameraStats {
  std::uint64_t frames_offered = 0;      ///< offer_frame calls
  std::uint64_t frames_sent = 0;         ///< frames packetized and sent (or queued for delay)
  std::uint64_t packets_sent = 0;        ///< datagrams handed to the socket, duplicates included
  std::uint64_t packets_lost = 0;        ///< packets dropped by the loss fault
  std::uint64_t packets_duplicated = 0;  ///< extra copies sent by the duplicate fault
  std::uint64_t packets_reordered = 0;   ///< swaps made by the reorder fault (a swap moves two)
  std::uint64_t commands = 0;            ///< valid commands accepted
  std::uint64_t datagrams_rejected = 0;  ///< datagrams that are not a valid command
  std::uint64_t send_errors = 0;         ///< packets the socket refused to send
  std::string last_rejection;            ///< why the latest rejected datagram was rejected
  std::string last_send_error;           ///< the latest send error
};

/// The camera side of seed 002 Sec. 3.2: accepts the Table 2 configuration messages and the
/// Table 3 frame requests on its socket, and sends frames as the codec's payloads.
///
/// Configuration: message 1 (register 0x11, any value; seed 002 prints 0xFEEDBEEF) names the host
/// (its sender, unless config.host is given); messages 2 (0x04) and 4 (0x0B) are accepted with any
/// value; message 3 (0x0A, pixels per
/// packet) must be 1..16372 (a packet within a datagram) but does not size the packets: the codec
/// keeps the packet count fixed and sizes packets ceil(w h / packets) (seed 002 prints 0x168 = 360,
/// which cannot carry 4096 pixels in 11 packets; PeregrineStreamConfig::pixels_per_packet);
/// message 5 (0x0C) sets packets per frame, 1..1024, every packet holding >= 1 pixel and fitting
/// a datagram (16 + 4 * pixels <= 65507 bytes). Frame requests before configured() are rejected.
/// Once message 1 has named the host, commands from any other sender are rejected: one host
/// holds the camera (a restarted host on a new port cannot take it over).
class PeregrineCamera {
 public:
  /// Binds; throws std::runtime_error with a clear message if it cannot (the lead maps it), or
  /// std::invalid_argument for a bad size or fault parameter.
  PeregrineCamera(const PeregrineCameraConfig& config, RandomStream fault_stream);
  /// The camera socket's address.
  UdpEndpoint local() const { return socket_.local(); }
  /// Handles every datagram waiting; waits up to timeout_ms for the first one. Also sends any
  /// delayed packets whose time has come. Never throws on bad input: counts and remembers it.
  void poll(int timeout_ms);
  /// Message 1 (host ports) and message 5 (packets per frame) seen.
  bool configured() const { return host_seen_ && packets_per_frame_.has_value(); }
  /// Run-at-rate on, not terminated.
  bool running_at_rate() const { return running_; }
  /// The host terminated a run-at-rate it had started (and has not restarted it).
  bool terminated() const { return terminated_ && !running_; }
  /// A one-shot request waits for the next offered frame.
  bool one_shot_pending() const { return one_shot_pending_; }
  /// A new frame exists: sends it (faults applied) if run-at-rate is on or a one-shot is pending
  /// (consumed), using the host's packets per frame. Returns true when it was sent. Throws
  /// std::invalid_argument if the frame is not width x height with matching pixel arrays.
  bool offer_frame(const FlashLidarFrame& frame);
  /// Sends delayed packets that are due (wall clock); true when none are left waiting.
  bool flush_delayed();
  /// Counters since construction.
  const PeregrineCameraStats& stats() const { return stats_; }
  /// Where frames go: config.host, else the sender of message 1; nullopt before either.
  std::optional<UdpEndpoint> host() const;
  /// The stream the host configured (packets per frame from message 5); nullopt before it.
  std::optional<PeregrineStreamConfig> stream() const;
  /// Message 3's value as the host sent it (pixels per packet requested); nullopt before it.
  std::optional<std::uint32_t> requested_pixels_per_packet() const { return requested_pixels_; }
  /// Packets waiting for their delay to pass.
  std::size_t delayed_packets() const { return delayed_.size(); }

 private:
  struct Delayed {
    std::chrono::steady_clock::time_point due;
    std::string payload;
    UdpEndpoint to;
  };
  void handle(const std::string& datagram, const UdpEndpoint& from);
  void reject(std::string why);
  void transmit(const std::string& payload, const UdpEndpoint& to);

  PeregrineCameraConfig config_;
  RandomStream faults_stream_;
  UdpSocket socket_;
  PeregrineCameraStats stats_;
  std::optional<UdpEndpoint> message1_sender_;
  bool host_seen_ = false;
  std::optional<int> packets_per_frame_;
  std::optional<std::uint32_t> requested_pixels_;
  bool running_ = false;
  bool one_shot_pending_ = false;
  bool terminated_ = false;
  std::deque<Delayed> delayed_;  ///< sorted by due time (stable for equal times)
};

}  // namespace vtr
