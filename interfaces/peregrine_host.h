// The host side of the Peregrine flash LiDAR's UDP protocol (seed 002 Sec. 3.2, Tables 2-3, and
// Sec. 3.8): configure the camera, request frames, reassemble each frame from its packets and
// stamp it with the arrival time of its first packet. Written as a hardware host would write it;
// vtr-onboard uses it against vtr's PeregrineCamera or a real camera alike.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "interfaces/frames.h"
#include "interfaces/peregrine_codec.h"
#include "interfaces/udp_socket.h"

namespace vtr {

/// Where the camera and the host are, and how the camera is asked to split a frame.
struct PeregrineHostConfig {
  UdpEndpoint camera{"127.0.0.1", 4950};  ///< where the camera listens
  UdpEndpoint local{"127.0.0.1", 0};      ///< host socket (frames arrive here); port 0 = OS picks
  PeregrineStreamConfig stream;           ///< width, height, packets per frame
};

/// A frame as the host received it.
struct PeregrineHostFrame {
  /// Pixels, sequence, width, height; stamp_s = first_packet_stamp_s. K, fov, distortion and
  /// poses are left default (the host cannot know them; the caller fills them).
  FlashLidarFrame frame;
  double first_packet_stamp_s = 0;  ///< clock() when the frame's first packet arrived, seconds
};

/// What the host has seen since open(). Every datagram received counts once in
/// packets_received and at most once in rejected / duplicate / stale.
struct PeregrineHostStats {
  std::uint64_t frames_completed = 0;   ///< frames returned by receive_frame
  std::uint64_t frames_dropped = 0;     ///< frames given up incomplete
  std::uint64_t packets_received = 0;   ///< datagrams read from the socket, any sender
  std::uint64_t packets_rejected = 0;   ///< malformed, hostile or not from the camera
  std::uint64_t packets_duplicate = 0;  ///< a packet of the current frame seen again
  std::uint64_t packets_stale = 0;      ///< a packet of a frame older than the current one
  std::string last_rejection;           ///< why the latest datagram was not used
};

/// The host of seed 002 Sec. 3.2 / 3.8 on one UDP socket.
class PeregrineHost {
 public:
  /// Binds config.local. nullopt with *error if the socket cannot be bound or the stream is
  /// impossible (packets per frame 1..1024, every packet carrying >= 1 pixel, a packet within one
  /// datagram: 16 + 4 * pixels per packet <= 65507 bytes).
  static std::optional<PeregrineHost> open(const PeregrineHostConfig& config, std::string* error);

  /// The host socket's address (frames arrive here).
  UdpEndpoint local() const;
  /// Sends the five configuration messages of Table 2 in order. Message 3 carries the stream's
  /// pixels per packet (ceil(w h / packets)), message 5 the packets per frame; 1, 2, 4 as printed.
  /// Also forgets every frame sequence seen (the camera's stream starts afresh).
  bool configure(std::string* error);
  bool request_one_shot(std::string* error);       ///< Table 3: one frame
  bool start_run_at_rate(std::string* error);      ///< Table 3: frames at the camera's rate
  bool terminate_run_at_rate(std::string* error);  ///< Table 3: stop run-at-rate
  /// Waits up to timeout_ms for the next complete frame. Each packet is fed to the assembler;
  /// the frame is stamped with clock() read when its FIRST packet arrived (seed 002 Sec. 3.8).
  /// A frame left incomplete when a packet of a newer frame arrives is dropped and counted; a
  /// packet of an older frame than the current one is stale (counted, ignored). Rejected or
  /// hostile datagrams (and any datagram not from config.camera) are counted with their reason,
  /// never thrown.
  std::optional<PeregrineHostFrame> receive_frame(int timeout_ms,
                                                  const std::function<double()>& clock);
  /// Declares the frame being assembled (if any) incomplete: dropped, counted; returns its
  /// sequence if there was one. (Lockstep: the host knows frame N was sent and waited long enough.)
  /// Later packets of that frame are stale.
  std::optional<std::uint32_t> drop_incomplete_frame();
  /// The sequence of the frame being assembled, if any packet of it arrived (and it is neither
  /// complete nor dropped).
  std::optional<std::uint32_t> assembling_sequence() const;
  /// Counters since open().
  const PeregrineHostStats& stats() const { return stats_; }
  /// The configuration open() was given.
  const PeregrineHostConfig& config() const { return config_; }

 private:
  PeregrineHost(const PeregrineHostConfig& config, UdpSocket socket);
  bool send(const PeregrineCommand& command, std::string* error);
  void reject(std::string why);

  PeregrineHostConfig config_;
  UdpSocket socket_;
  PeregrineFrameAssembler assembler_;
  PeregrineHostStats stats_;
  double first_packet_stamp_s_ = 0;  ///< clock() at the current frame's first packet
};

/// Why a stream configuration is impossible ("" when it is fine): packets per frame outside
/// 1..1024, a packet without pixels, a packet larger than one datagram, or a size <= 0.
std::string peregrine_stream_problem(const PeregrineStreamConfig& stream);

}  // namespace vtr
