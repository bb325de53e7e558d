// The vehicle command link between the flight code (vtr-onboard) and the vehicle (vtr playing
// it, or an Arduino-class motion controller, seed 000 Sec. 3.2): a small fixed message set in a
// serial-style framing that works the same over a serial line, a pseudo-terminal or UDP.
//
// Frame: 0xA5 start byte, u8 payload length (0..255), u8 type, payload, u16 CRC. The CRC is
// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, xorout 0) over length, type and
// payload, sent big-endian. Every multi-byte field is big-endian; reals are IEEE-754 binary64 bit
// patterns, so doubles (NaN payloads and -0.0 included) cross the link exactly. Each type has a
// fixed payload length (kVehicleMessagePayloadBytes). Standard library only.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "interfaces/frames.h"

namespace vtr {

/// First byte of every frame.
inline constexpr std::uint8_t kVehicleLinkStartByte = 0xA5;
/// Bytes of a frame around its payload: start, length, type, CRC (2).
inline constexpr std::size_t kVehicleLinkOverheadBytes = 5;
/// Largest frame: 255 payload bytes plus the overhead, bytes.
inline constexpr std::size_t kVehicleLinkMaxFrameBytes = 255 + kVehicleLinkOverheadBytes;

/// Message type codes (the `type` byte).
enum class VehicleMessageType : std::uint8_t {
  kRobotCommand = 0x01,      ///< flight code -> ground robot: motion targets
  kRobotFeedback = 0x02,     ///< ground robot -> flight code: encoders and limit switches
  kReceiverCommand = 0x03,   ///< flight code -> receiver aircraft: velocity command
  kReceiverFeedback = 0x04,  ///< receiver aircraft -> flight code: its INS solution
  kFrameClock = 0x05,        ///< host -> flight code: lockstep clock of a LiDAR frame
  kFrameSkipped = 0x06,      ///< flight code -> host: no command for a frame
  kHostStatus = 0x07,        ///< flight code -> host: link counters
  kEndOfRun = 0x08,          ///< either side: the run is over
};

/// A ground-robot command computed from LiDAR frame `frame_sequence`.
/// Payload (36 bytes): u32 seq, f64 base_speed_mps, f64 base_yaw_rate_radps,
/// f64 turret_angle_rad, f64 lift_height_m.
struct RobotCommandMessage {
  std::uint32_t frame_sequence = 0;  ///< the LiDAR frame the command answers
  GroundRobotCommand command;        ///< targets, SI units (interfaces/frames.h)
  bool operator==(const RobotCommandMessage&) const = default;
};

/// The ground robot's encoders and limit switches at the time of frame `frame_sequence`.
/// Payload (61 bytes): u32 seq, f64 stamp_s, turret_angle_rad, lift_height_m, odometry_x_m,
/// odometry_y_m, odometry_yaw_rad, base_speed_mps, u8 limit bits (bit0 turret_limit_left, bit1
/// turret_limit_right, bit2 lift_limit_low, bit3 lift_limit_high; bits 4-7 must be 0).
struct RobotFeedbackMessage {
  std::uint32_t frame_sequence = 0;  ///< the LiDAR frame this reading goes with
  GroundRobotFeedback feedback;      ///< readings, SI units (interfaces/frames.h)
  bool operator==(const RobotFeedbackMessage&) const = default;
};

/// A receiver-aircraft velocity command. Payload (28 bytes): u32 seq, 3 x f64 velocity.
struct ReceiverCommandMessage {
  std::uint32_t frame_sequence = 0;        ///< the LiDAR frame the command answers
  std::array<double, 3> velocity_N_mps{};  ///< commanded velocity in the navigation frame N, m/s
  bool operator==(const ReceiverCommandMessage&) const = default;
};

/// What the receiver's INS tells the flight code, in the navigation frame N.
/// Payload (204 bytes): u32 seq, f64 stamp_s, then p_probe_tip_N_m, v_N_mps, track_axis_N,
/// reference_velocity_N_mps, p_NS_m (3 x f64 each), R_NS (9 x f64, row-major). The rotation goes
/// as a matrix, not a quaternion, so that the host transforms with the very numbers the
/// navigation holds (a lockstep SIL run is then the in-process run bit for bit).
struct ReceiverFeedbackMessage {
  std::uint32_t frame_sequence = 0;         ///< the LiDAR frame this reading goes with
  double stamp_s = 0;                       ///< time of the reading, seconds
  std::array<double, 3> p_probe_tip_N_m{};  ///< probe tip position in N, metres
  std::array<double, 3> v_N_mps{};          ///< receiver velocity in N, m/s
  std::array<double, 3> track_axis_N{};     ///< unit direction of the refuelling track in N
  std::array<double, 3> reference_velocity_N_mps{};  ///< feed-forward velocity in N, m/s
  std::array<double, 3> p_NS_m{};                    ///< LiDAR optical frame origin in N, metres
  std::array<double, 9> R_NS{1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< its orientation in N, row-major
  bool operator==(const ReceiverFeedbackMessage&) const = default;
};

/// Lockstep SIL: the host clock reading for the first packet of frame `frame_sequence`.
/// Payload (12 bytes): u32 seq, f64 stamp_s.
struct FrameClockMessage {
  std::uint32_t frame_sequence = 0;  ///< the LiDAR frame
  double stamp_s = 0;                ///< host (simulation) time, seconds
  bool operator==(const FrameClockMessage&) const = default;
};

/// The flight code sends no command for frame `frame_sequence`. Payload (5 bytes): u32 seq, u8
/// reason: 1 = frame incomplete (dropped), 2 = frame not received. Other values are carried
/// unchanged; the receiving side decides what they mean.
struct FrameSkippedMessage {
  std::uint32_t frame_sequence = 0;  ///< the LiDAR frame
  std::uint8_t reason = 0;           ///< 1 incomplete, 2 not received
  bool operator==(const FrameSkippedMessage&) const = default;
};

/// Counters and state of the flight-side host. Payload (17 bytes): four u32 in this order, then
/// u8 flight_state.
struct HostStatusMessage {
  std::uint32_t frames_completed = 0;  ///< LiDAR frames fully reassembled
  std::uint32_t frames_dropped = 0;    ///< LiDAR frames given up incomplete
  std::uint32_t packets_rejected = 0;  ///< LiDAR payloads the assembler refused
  std::uint32_t commands_sent = 0;     ///< command messages written to the link
  /// The flight code's guidance state as a number (for the ground test, ApproachPhase of
  /// controllers/ground_test_guidance.h: 0 trail .. 4 done); carried unchanged.
  std::uint8_t flight_state = 0;
  bool operator==(const HostStatusMessage&) const = default;
};

/// The run is over. Payload (1 byte): u8 reason, 0 = run finished, 1 = run failed (other values
/// are carried unchanged).
struct EndOfRunMessage {
  std::uint8_t reason = 0;  ///< 0 finished, 1 failed
  bool operator==(const EndOfRunMessage&) const = default;
};

/// Any message of the link; the alternative's index + 1 is its VehicleMessageType code.
using VehicleMessage =
    std::variant<RobotCommandMessage, RobotFeedbackMessage, ReceiverCommandMessage,
                 ReceiverFeedbackMessage, FrameClockMessage, FrameSkippedMessage, HostStatusMessage,
                 EndOfRunMessage>;

/// Payload bytes of each type, indexed by type code - 1 (robot_command .. end_of_run).
inline constexpr std::array<std::size_t, 8> kVehicleMessagePayloadBytes = {36, 61, 28, 204,
                                                                           12, 5,  17, 1};

/// CRC-16/CCITT-FALSE of `bytes` (poly 0x1021, init 0xFFFF, no reflection, xorout 0); the check
/// value of "123456789" is 0x29B1.
std::uint16_t crc16_ccitt_false(std::string_view bytes);

/// The type code of a message.
VehicleMessageType vehicle_message_type(const VehicleMessage& message);

/// One framed message (start byte .. CRC): kVehicleLinkOverheadBytes + its payload length bytes.
std::string encode_vehicle_message(const VehicleMessage& message);

/// The message's type name as the README table writes it ("robot_command", "robot_feedback",
/// "receiver_command", "receiver_feedback", "frame_clock", "frame_skipped", "host_status",
/// "end_of_run").
const char* vehicle_message_name(const VehicleMessage& message);

/// Reassembles messages from a byte stream (a serial line, a pty, or UDP datagrams fed in
/// order). Resynchronises after garbage or a bad CRC by searching for the next start byte: a
/// frame whose CRC fails is abandoned one byte past its start byte, so a real frame hidden in
/// it is still found. A header claiming a long payload is only rejected once its CRC can be
/// checked, so after corruption a valid frame can wait for up to kVehicleLinkMaxFrameBytes - 1
/// further bytes. Bounded memory: once next() has returned nullopt, fewer than
/// kVehicleLinkMaxFrameBytes bytes stay buffered (bytes that cannot start a frame are dropped).
class VehicleLinkDecoder {
 public:
  /// Appends received bytes (any split: byte at a time, whole datagrams, several frames).
  void feed(std::string_view bytes);
  /// The next valid message, if a complete one is buffered; nullopt when more bytes are needed.
  std::optional<VehicleMessage> next();
  /// Valid messages returned by next().
  std::uint64_t messages() const { return messages_; }
  /// Complete frames whose CRC did not match.
  std::uint64_t crc_errors() const { return crc_errors_; }
  /// Frames with a valid CRC but an unknown type, the wrong length for their type, or limit
  /// bits 4-7 set in robot_feedback.
  std::uint64_t malformed() const { return malformed_; }
  /// Bytes discarded while hunting for a start byte, the start byte of each frame whose CRC
  /// failed included (a malformed frame is consumed whole and not counted here).
  std::uint64_t bytes_skipped() const { return bytes_skipped_; }
  /// Bytes fed but not yet consumed (a partial frame, or input next() has not reached), bytes.
  std::size_t buffered_bytes() const { return buffer_.size() - start_; }

 private:
  void skip_to_start_byte();
  void compact();

  std::string buffer_;     // received bytes; [start_, size) not yet consumed
  std::size_t start_ = 0;  // first unconsumed byte
  std::uint64_t messages_ = 0;
  std::uint64_t crc_errors_ = 0;
  std::uint64_t malformed_ = 0;
  std::uint64_t bytes_skipped_ = 0;
};

}  // namespace vtr
