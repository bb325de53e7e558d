#include "interfaces/vehicle_link.h"

#include <bit>
#include <type_traits>
#include <utility>

namespace vtr {
namespace {

// CRC-16/CCITT-FALSE, one table entry per leading byte (MSB first, poly 0x1021).
constexpr std::array<std::uint16_t, 256> make_crc_table() {
  std::array<std::uint16_t, 256> table{};
  for (unsigned byte = 0; byte < 256; ++byte) {
    std::uint16_t crc = static_cast<std::uint16_t>(byte << 8);
    for (int bit = 0; bit < 8; ++bit)
      crc = static_cast<std::uint16_t>((crc & 0x8000u) ? (crc << 1) ^ 0x1021u : crc << 1);
    table[byte] = crc;
  }
  return table;
}
constexpr std::array<std::uint16_t, 256> kCrcTable = make_crc_table();

// Big-endian writer of one payload.
class Writer {
 public:
  void u8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) u8(static_cast<std::uint8_t>(v >> shift));
  }
  void f64(double v) {
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(v);
    for (int shift = 56; shift >= 0; shift -= 8) u8(static_cast<std::uint8_t>(bits >> shift));
  }
  template <std::size_t N>
  void f64s(const std::array<double, N>& values) {
    for (double v : values) f64(v);
  }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

// Big-endian reader of one payload whose length was checked against the type's.
class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(bytes_[at_++]); }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | u8();
    return v;
  }
  double f64() {
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits = (bits << 8) | u8();
    return std::bit_cast<double>(bits);
  }
  template <std::size_t N>
  void f64s(std::array<double, N>& values) {
    for (double& v : values) v = f64();
  }

 private:
  std::string_view bytes_;
  std::size_t at_ = 0;
};

constexpr std::uint8_t kLimitTurretLeft = 1u << 0;
constexpr std::uint8_t kLimitTurretRight = 1u << 1;
constexpr std::uint8_t kLimitLiftLow = 1u << 2;
constexpr std::uint8_t kLimitLiftHigh = 1u << 3;

void write_payload(Writer& w, const RobotCommandMessage& m) {
  w.u32(m.frame_sequence);
  w.f64(m.command.base_speed_mps);
  w.f64(m.command.base_yaw_rate_radps);
  w.f64(m.command.turret_angle_rad);
  w.f64(m.command.lift_height_m);
}
void write_payload(Writer& w, const RobotFeedbackMessage& m) {
  const GroundRobotFeedback& f = m.feedback;
  w.u32(m.frame_sequence);
  for (double v : {f.stamp_s, f.turret_angle_rad, f.lift_height_m, f.odometry_x_m, f.odometry_y_m,
                   f.odometry_yaw_rad, f.base_speed_mps})
    w.f64(v);
  w.u8(static_cast<std::uint8_t>((f.turret_limit_left ? kLimitTurretLeft : 0) |
                                 (f.turret_limit_right ? kLimitTurretRight : 0) |
                                 (f.lift_limit_low ? kLimitLiftLow : 0) |
                                 (f.lift_limit_high ? kLimitLiftHigh : 0)));
}
void write_payload(Writer& w, const ReceiverCommandMessage& m) {
  w.u32(m.frame_sequence);
  w.f64s(m.velocity_N_mps);
}
void write_payload(Writer& w, const ReceiverFeedbackMessage& m) {
  w.u32(m.frame_sequence);
  w.f64(m.stamp_s);
  w.f64s(m.p_probe_tip_N_m);
  w.f64s(m.v_N_mps);
  w.f64s(m.track_axis_N);
  w.f64s(m.reference_velocity_N_mps);
  w.f64s(m.p_NS_m);
  w.f64s(m.R_NS);
}
void write_payload(Writer& w, const FrameClockMessage& m) {
  w.u32(m.frame_sequence);
  w.f64(m.stamp_s);
}
void write_payload(Writer& w, const FrameSkippedMessage& m) {
  w.u32(m.frame_sequence);
  w.u8(m.reason);
}
void write_payload(Writer& w, const HostStatusMessage& m) {
  w.u32(m.frames_completed);
  w.u32(m.frames_dropped);
  w.u32(m.packets_rejected);
  w.u32(m.commands_sent);
  w.u8(m.flight_state);
}
void write_payload(Writer& w, const EndOfRunMessage& m) {
  w.u8(m.reason);
}

// Decodes a payload of the right length for `type`; nullopt for bad limit bits.
std::optional<VehicleMessage> read_payload(VehicleMessageType type, std::string_view payload) {
  Reader r(payload);
  switch (type) {
    case VehicleMessageType::kRobotCommand: {
      RobotCommandMessage m;
      m.frame_sequence = r.u32();
      m.command.base_speed_mps = r.f64();
      m.command.base_yaw_rate_radps = r.f64();
      m.command.turret_angle_rad = r.f64();
      m.command.lift_height_m = r.f64();
      return m;
    }
    case VehicleMessageType::kRobotFeedback: {
      RobotFeedbackMessage m;
      GroundRobotFeedback& f = m.feedback;
      m.frame_sequence = r.u32();
      for (double* v : {&f.stamp_s, &f.turret_angle_rad, &f.lift_height_m, &f.odometry_x_m,
                        &f.odometry_y_m, &f.odometry_yaw_rad, &f.base_speed_mps})
        *v = r.f64();
      const std::uint8_t bits = r.u8();
      if ((bits & 0xF0u) != 0) return std::nullopt;
      f.turret_limit_left = (bits & kLimitTurretLeft) != 0;
      f.turret_limit_right = (bits & kLimitTurretRight) != 0;
      f.lift_limit_low = (bits & kLimitLiftLow) != 0;
      f.lift_limit_high = (bits & kLimitLiftHigh) != 0;
      return m;
    }
    case VehicleMessageType::kReceiverCommand: {
      ReceiverCommandMessage m;
      m.frame_sequence = r.u32();
      r.f64s(m.velocity_N_mps);
      return m;
    }
    case VehicleMessageType::kReceiverFeedback: {
      ReceiverFeedbackMessage m;
      m.frame_sequence = r.u32();
      m.stamp_s = r.f64();
      r.f64s(m.p_probe_tip_N_m);
      r.f64s(m.v_N_mps);
      r.f64s(m.track_axis_N);
      r.f64s(m.reference_velocity_N_mps);
      r.f64s(m.p_NS_m);
      r.f64s(m.R_NS);
      return m;
    }
    case VehicleMessageType::kFrameClock: {
      FrameClockMessage m;
      m.frame_sequence = r.u32();
      m.stamp_s = r.f64();
      return m;
    }
    case VehicleMessageType::kFrameSkipped: {
      FrameSkippedMessage m;
      m.frame_sequence = r.u32();
      m.reason = r.u8();
      return m;
    }
    case VehicleMessageType::kHostStatus: {
      HostStatusMessage m;
      m.frames_completed = r.u32();
      m.frames_dropped = r.u32();
      m.packets_rejected = r.u32();
      m.commands_sent = r.u32();
      m.flight_state = r.u8();
      return m;
    }
    case VehicleMessageType::kEndOfRun: {
      EndOfRunMessage m;
      m.reason = r.u8();
      return m;
    }
  }
  return std::nullopt;
}

}  // namespace

std::uint16_t crc16_ccitt_false(std::string_view bytes) {
  std::uint16_t crc = 0xFFFF;
  for (char c : bytes) {
    const auto byte = static_cast<std::uint8_t>(c);
    crc = static_cast<std::uint16_t>((crc << 8) ^ kCrcTable[((crc >> 8) ^ byte) & 0xFFu]);
  }
  return crc;
}

VehicleMessageType vehicle_message_type(const VehicleMessage& message) {
  return static_cast<VehicleMessageType>(message.index() + 1);
}

std::string encode_vehicle_message(const VehicleMessage& message) {
  Writer w;
  w.u8(kVehicleLinkStartByte);
  w.u8(static_cast<std::uint8_t>(kVehicleMessagePayloadBytes[message.index()]));
  w.u8(static_cast<std::uint8_t>(vehicle_message_type(message)));
  std::visit([&w](const auto& m) { write_payload(w, m); }, message);
  std::string& out = w.bytes();
  const std::uint16_t crc = crc16_ccitt_false(std::string_view(out).substr(1));
  out.push_back(static_cast<char>(crc >> 8));
  out.push_back(static_cast<char>(crc & 0xFFu));
  return std::move(out);
}

const char* vehicle_message_name(const VehicleMessage& message) {
  static constexpr const char* kNames[] = {
      "robot_command", "robot_feedback", "receiver_command", "receiver_feedback",
      "frame_clock",   "frame_skipped",  "host_status",      "end_of_run"};
  static_assert(std::size(kNames) == std::variant_size_v<VehicleMessage>);
  return kNames[message.index()];
}

void VehicleLinkDecoder::feed(std::string_view bytes) {
  compact();
  buffer_.append(bytes);
  skip_to_start_byte();
}

void VehicleLinkDecoder::skip_to_start_byte() {
  const std::size_t found = buffer_.find(static_cast<char>(kVehicleLinkStartByte), start_);
  const std::size_t to = found == std::string::npos ? buffer_.size() : found;
  bytes_skipped_ += to - start_;
  start_ = to;
}

void VehicleLinkDecoder::compact() {
  if (start_ == 0) return;
  const std::size_t left = buffer_.size() - start_;
  if (left == 0) {
    buffer_.clear();
    start_ = 0;
  } else if (start_ >= left) {  // moving the rest costs no more than what was consumed
    buffer_.erase(0, start_);
    start_ = 0;
  }
  // A large feed (over 64 KiB) leaves a large allocation behind; give it back once drained.
  if (buffer_.capacity() > 64 * 1024 && buffer_.size() - start_ <= kVehicleLinkMaxFrameBytes) {
    buffer_.erase(0, start_);
    start_ = 0;
    buffer_.shrink_to_fit();
  }
}

std::optional<VehicleMessage> VehicleLinkDecoder::next() {
  for (;;) {
    skip_to_start_byte();
    const std::size_t left = buffer_.size() - start_;
    if (left < kVehicleLinkOverheadBytes) break;
    const std::string_view frame = std::string_view(buffer_).substr(start_);
    const std::size_t length = static_cast<std::uint8_t>(frame[1]);
    const std::size_t total = length + kVehicleLinkOverheadBytes;
    if (left < total) break;
    const std::uint16_t crc =
        static_cast<std::uint16_t>((static_cast<std::uint8_t>(frame[total - 2]) << 8) |
                                   static_cast<std::uint8_t>(frame[total - 1]));
    if (crc != crc16_ccitt_false(frame.substr(1, length + 2))) {
      ++crc_errors_;
      ++bytes_skipped_;  // the false start byte; the search resumes inside the frame
      ++start_;
      continue;
    }
    const std::uint8_t type = static_cast<std::uint8_t>(frame[2]);
    std::optional<VehicleMessage> message;
    if (type >= 1 && std::size_t{type} <= kVehicleMessagePayloadBytes.size() &&
        length == kVehicleMessagePayloadBytes[type - 1])
      message = read_payload(static_cast<VehicleMessageType>(type), frame.substr(3, length));
    if (!message) {
      ++malformed_;
      start_ += total;  // a whole frame with a valid CRC: not a false start
      continue;
    }
    ++messages_;
    start_ += total;
    compact();
    return message;
  }
  compact();
  return std::nullopt;
}

}  // namespace vtr
