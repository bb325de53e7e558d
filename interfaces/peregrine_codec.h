// The Peregrine 32x128 flash LiDAR wire format (seed 002 Sec. 3.1-3.2, 3.8, Tables 1-3):
// 32-bit pixels (range in feet as unsigned 10.6 fixed point in bits 27:12, 12-bit intensity in
// bits 11:0), frames split over 11 UDP payloads, and the 12-byte configuration / frame-request
// commands. Big-endian (network order) on the wire.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "interfaces/frames.h"

namespace vtr {

/// Largest encodable range: 0x0FFFF.FFF -> (2^10 - 1) + sum 2^-i = 1023.984375 ft (seed 002).
inline constexpr double kPeregrineMaxRange_ft = 1023.984375;
/// Range quantum 2^-6 ft, in feet.
inline constexpr double kPeregrineRangeQuantum_ft = 1.0 / 64.0;
/// Metres per foot.
inline constexpr double kMetresPerFoot = 0.3048;

/// Packs one pixel. range_m <= 0 or NaN encodes "no return" (range field 0); ranges are rounded to
/// the 2^-6 ft quantum and clamped to 1023.984375 ft; intensity is clamped to 4095.
std::uint32_t encode_peregrine_pixel(double range_m, std::uint16_t intensity_counts);
/// Range of a pixel in metres (0 = no return).
double peregrine_pixel_range_m(std::uint32_t pixel);
/// Intensity of a pixel, counts.
std::uint16_t peregrine_pixel_intensity(std::uint32_t pixel);

/// How a frame is split into UDP payloads.
struct PeregrineStreamConfig {
  int width = 128;             ///< columns
  int height = 32;             ///< rows
  int packets_per_frame = 11;  ///< seed 002 Table 2 message 5 and Sec. 3.8
  /// Pixels per packet: ceil(4096 / 11) = 373. Seed 002 Table 2 message 3 writes 0x168 = 360,
  /// which cannot carry 4096 pixels in 11 packets; we keep the 11 packets and size them to fit.
  int pixels_per_packet() const {
    return (width * height + packets_per_frame - 1) / packets_per_frame;
  }
};

/// Bytes of the payload header: frame sequence (u32), packet index (u16), packet count (u16),
/// first pixel (u32), pixel count (u16), reserved (u16).
inline constexpr std::size_t kPeregrineHeaderBytes = 16;

/// Rounds a frame in place to what a host reads off the wire: each pixel encoded and decoded (range
/// in 2^-6 ft, NaN and no-return flags for pixels that are not valid returns, 12-bit intensity,
/// saturated at 4095), exactly as packetize_peregrine_frame + PeregrineFrameAssembler give it,
/// without the packets. Metadata is kept.
void round_to_peregrine_wire(FlashLidarFrame& frame);

/// Splits a frame into packets_per_frame UDP payloads (row-major pixel order).
std::vector<std::string> packetize_peregrine_frame(const FlashLidarFrame& frame,
                                                   const PeregrineStreamConfig& config);

/// What PeregrineFrameAssembler::feed made of one payload.
struct PeregrineFeedResult {
  std::string rejection;   ///< "" if the payload was accepted, otherwise why it was rejected
  bool duplicate = false;  ///< rejected: that packet of the current frame had already arrived
  bool stale = false;      ///< rejected: the packet belongs to a frame older than the current one
  bool started_frame = false;  ///< accepted as the first packet of a new frame sequence
  /// Set when this payload started a newer frame while the previous one was still incomplete:
  /// the sequence of the frame that was dropped.
  std::optional<std::uint32_t> dropped_sequence;
};

/// Reassembles frames from payloads. Malformed payloads are rejected with a reason, never a crash.
/// Sequences compare as 32-bit serial numbers (RFC 1982): a packet whose sequence is behind the
/// current frame's is stale and ignored; one ahead of it starts a new frame, dropping an
/// unfinished current one.
class PeregrineFrameAssembler {
 public:
  explicit PeregrineFrameAssembler(PeregrineStreamConfig config);

  /// Feeds one payload. Returns "" if accepted, otherwise why it was rejected. A payload of a
  /// newer frame sequence drops an unfinished older frame; one of an older sequence is stale.
  std::string accept(const std::string& payload);
  /// Feeds one payload and says what happened to it (see PeregrineFeedResult).
  PeregrineFeedResult feed(const std::string& payload);
  /// True when every packet of the current frame has arrived.
  bool complete() const;
  /// The finished frame (range in metres, NaN for no return; intensity; valid/saturated flags).
  /// Precondition: complete().
  FlashLidarFrame frame() const;
  /// The sequence of the newest frame a packet was accepted for (nullopt before any, or after
  /// reset()).
  std::optional<std::uint32_t> sequence() const { return sequence_; }
  /// True when the current frame has packets but not all of them (and was not abandoned).
  bool incomplete() const;
  /// Gives up on the current frame if it is incomplete: its sequence is returned, its pixels are
  /// forgotten, and later packets of it are stale. nullopt (and no change) when there is no
  /// incomplete frame.
  std::optional<std::uint32_t> abandon();
  /// Forgets every sequence seen (a new stream, e.g. after the camera is configured again).
  void reset();

 private:
  PeregrineStreamConfig config_;
  std::optional<std::uint32_t> sequence_;
  bool abandoned_ = false;
  std::vector<std::uint32_t> pixels_;
  std::vector<bool> received_;
};

/// A 12-byte command: 0x10000001, register, value (seed 002 Tables 2-3).
struct PeregrineCommand {
  std::uint32_t header = 0x10000001;  ///< command marker
  std::uint32_t reg = 0;              ///< register / function
  std::uint32_t value = 0;            ///< argument
  bool operator==(const PeregrineCommand&) const = default;
};

/// The five configuration commands of seed 002 Table 2, in order.
std::array<PeregrineCommand, 5> peregrine_configuration_commands();
/// Frame requests of seed 002 Table 3.
PeregrineCommand peregrine_one_shot();
PeregrineCommand peregrine_run_at_rate();
PeregrineCommand peregrine_terminate_run_at_rate();

/// Big-endian bytes of a command.
std::string encode_peregrine_command(const PeregrineCommand& command);
/// Parses a command; nullopt (and *error set) for a short, long or unmarked message.
std::optional<PeregrineCommand> parse_peregrine_command(const std::string& bytes,
                                                        std::string* error);

}  // namespace vtr
