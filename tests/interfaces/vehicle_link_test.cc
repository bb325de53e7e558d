// Vehicle link framing (interfaces/vehicle_link.h): the CRC-16/CCITT-FALSE check value, frames
// written out by hand, every message type's round trip (NaN payload bits and -0.0 included), and
// a decoder fed byte at a time, through garbage, bit errors, malformed frames and 1 MB of junk.
#include "interfaces/vehicle_link.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>
#include <vector>

namespace vtr {
namespace vehicle_link_test {
namespace {

std::string bytes(std::initializer_list<int> values) {
  std::string out;
  for (int v : values) out.push_back(static_cast<char>(v));
  return out;
}

// Bitwise CRC-16/CCITT-FALSE, the textbook shift register: the reference for the table version.
std::uint16_t crc_bitwise(std::string_view data) {
  std::uint16_t crc = 0xFFFF;
  for (char c : data) {
    crc ^= static_cast<std::uint16_t>(static_cast<std::uint8_t>(c) << 8);
    for (int bit = 0; bit < 8; ++bit)
      crc = static_cast<std::uint16_t>((crc & 0x8000u) ? (crc << 1) ^ 0x1021u : crc << 1);
  }
  return crc;
}

// A frame of any length/type/payload with a correct CRC (for malformed-but-valid-CRC frames).
std::string raw_frame(std::uint8_t length, std::uint8_t type, const std::string& payload) {
  std::string body;
  body.push_back(static_cast<char>(length));
  body.push_back(static_cast<char>(type));
  body += payload;
  const std::uint16_t crc = crc_bitwise(body);
  return bytes({0xA5}) + body + bytes({crc >> 8, crc & 0xFF});
}

double from_bits(std::uint64_t bits) {
  return std::bit_cast<double>(bits);
}
std::uint64_t to_bits(double v) {
  return std::bit_cast<std::uint64_t>(v);
}

// A signalling-style NaN with a payload, and a quiet negative NaN: both must cross bit-exact.
const double kNanA = from_bits(0x7FF4000000000123ull);
const double kNanB = from_bits(0xFFF8000000ABCDEFull);

// One message of every type, all fields distinct, no NaN (so operator== applies).
std::vector<VehicleMessage> sample_messages() {
  RobotCommandMessage rc;
  rc.frame_sequence = 0x01020304;
  rc.command = {0.75, -0.125, 1.5, -0.0};
  RobotFeedbackMessage rf;
  rf.frame_sequence = 0xFFFFFFFE;
  rf.feedback.stamp_s = 12.04;
  rf.feedback.turret_angle_rad = -0.3;
  rf.feedback.lift_height_m = 0.508;
  rf.feedback.odometry_x_m = 3.25;
  rf.feedback.odometry_y_m = -1e-300;
  rf.feedback.odometry_yaw_rad = 3.141592653589793;
  rf.feedback.base_speed_mps = 0.457;
  rf.feedback.turret_limit_left = true;
  rf.feedback.lift_limit_high = true;
  ReceiverCommandMessage qc{77, {1.0 / 3.0, -2.5e-7, 4e6}};
  ReceiverFeedbackMessage qf;
  qf.frame_sequence = 0xA5A5A5A5;  // start bytes inside the payload
  qf.stamp_s = 100.02;
  qf.p_probe_tip_N_m = {10.5, -0.25, -3000.0};
  qf.v_N_mps = {150.0, 0.5, -0.0};
  qf.track_axis_N = {0.6, 0.8, 0.0};
  qf.reference_velocity_N_mps = {149.0, 1.25, -0.75};
  qf.p_NS_m = {11.0, -0.5, -2999.5};
  qf.R_NS = {0, 0, 1, -1, 0, 0, 0, -1, 0.5};
  FrameClockMessage fc{7, 0.5};
  FrameSkippedMessage fs{0x00C0FFEE, 2};
  HostStatusMessage hs{1000, 3, 0x0A0D1113, 997, 3};
  EndOfRunMessage er{1};
  return {rc, rf, qc, qf, fc, fs, hs, er};
}

std::string stream_of(const std::vector<VehicleMessage>& messages) {
  std::string out;
  for (const VehicleMessage& m : messages) out += encode_vehicle_message(m);
  return out;
}

std::vector<VehicleMessage> drain(VehicleLinkDecoder& decoder) {
  std::vector<VehicleMessage> out;
  while (auto m = decoder.next()) out.push_back(*m);
  return out;
}

}  // namespace

TEST(VehicleLinkCrc, CheckValueAndTableMatchTheShiftRegister) {
  EXPECT_EQ(crc16_ccitt_false("123456789"), 0x29B1);  // the catalogued check value
  EXPECT_EQ(crc16_ccitt_false(""), 0xFFFF);           // init, no xorout
  std::string data;
  for (int i = 0; i < 600; ++i) {
    data.push_back(static_cast<char>((i * 37 + 11) & 0xFF));
    ASSERT_EQ(crc16_ccitt_false(data), crc_bitwise(data)) << i;
  }
}

TEST(VehicleLinkEncode, FrameClockBytesByHand) {
  // 0.5 = 0x3FE0000000000000; CRC over 0C 05 .. payload = 0xC93C (Python binascii.crc_hqx with
  // init 0xFFFF, the same CRC, gives it independently).
  const std::string expected = bytes({0xA5, 0x0C, 0x05, 0x00, 0x00, 0x00, 0x07, 0x3F, 0xE0, 0x00,
                                      0x00, 0x00, 0x00, 0x00, 0x00, 0xC9, 0x3C});
  EXPECT_EQ(encode_vehicle_message(FrameClockMessage{7, 0.5}), expected);
  // end_of_run(1): A5 01 08 01, CRC(01 08 01) = 0x6224; frame_skipped(0x01020304, 2): CRC 0xF767.
  EXPECT_EQ(encode_vehicle_message(EndOfRunMessage{1}),
            bytes({0xA5, 0x01, 0x08, 0x01, 0x62, 0x24}));
  EXPECT_EQ(encode_vehicle_message(FrameSkippedMessage{0x01020304, 2}),
            bytes({0xA5, 0x05, 0x06, 0x01, 0x02, 0x03, 0x04, 0x02, 0xF7, 0x67}));
  VehicleLinkDecoder decoder;
  decoder.feed(expected);
  const auto m = decoder.next();
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(std::get<FrameClockMessage>(*m), (FrameClockMessage{7, 0.5}));
}

TEST(VehicleLinkEncode, LengthsTypesAndNamesFollowTheTable) {
  // Payload bytes from the field lists: u32 + 4 f64 = 36; u32 + 7 f64 + u8 = 61; u32 + 3 f64 =
  // 28; u32 + f64 + 5 x 3 f64 + 9 f64 = 204; u32 + f64 = 12; u32 + u8 = 5; 4 u32 + u8 = 17; u8 = 1.
  const std::size_t payload[] = {36, 61, 28, 204, 12, 5, 17, 1};
  const char* names[] = {"robot_command", "robot_feedback", "receiver_command", "receiver_feedback",
                         "frame_clock",   "frame_skipped",  "host_status",      "end_of_run"};
  const auto messages = sample_messages();
  ASSERT_EQ(messages.size(), 8u);
  for (std::size_t i = 0; i < messages.size(); ++i) {
    const std::string f = encode_vehicle_message(messages[i]);
    ASSERT_EQ(f.size(), payload[i] + 5) << i;
    EXPECT_EQ(static_cast<std::uint8_t>(f[0]), 0xA5);
    EXPECT_EQ(static_cast<std::uint8_t>(f[1]), payload[i]);
    EXPECT_EQ(static_cast<std::uint8_t>(f[2]), i + 1);
    EXPECT_EQ(static_cast<std::uint8_t>(vehicle_message_type(messages[i])), i + 1);
    EXPECT_STREQ(vehicle_message_name(messages[i]), names[i]);
    EXPECT_EQ(kVehicleMessagePayloadBytes[i], payload[i]);
  }
  // robot_feedback's last payload byte: turret_limit_left (bit 0) + lift_limit_high (bit 3).
  const std::string rf = encode_vehicle_message(messages[1]);
  EXPECT_EQ(static_cast<std::uint8_t>(rf[3 + 60]), 0x09);
  // Big-endian sequence and doubles: robot_command seq 0x01020304, speed 0.75 = 0x3FE8000000000000.
  const std::string rc = encode_vehicle_message(messages[0]);
  EXPECT_EQ(rc.substr(3, 6), bytes({0x01, 0x02, 0x03, 0x04, 0x3F, 0xE8}));
}

TEST(VehicleLinkDecode, EveryTypeRoundTrips) {
  const auto messages = sample_messages();
  VehicleLinkDecoder decoder;
  decoder.feed(stream_of(messages));
  const auto got = drain(decoder);
  ASSERT_EQ(got.size(), messages.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i], messages[i]) << vehicle_message_name(messages[i]);
    EXPECT_EQ(encode_vehicle_message(got[i]), encode_vehicle_message(messages[i]));
  }
  // -0.0 keeps its sign (operator== alone would not tell).
  EXPECT_TRUE(std::signbit(std::get<RobotCommandMessage>(got[0]).command.lift_height_m));
  EXPECT_TRUE(std::signbit(std::get<ReceiverFeedbackMessage>(got[3]).v_N_mps[2]));
  EXPECT_EQ(std::get<RobotFeedbackMessage>(got[1]).feedback.odometry_y_m, -1e-300);
  EXPECT_EQ(decoder.messages(), 8u);
  EXPECT_EQ(decoder.crc_errors(), 0u);
  EXPECT_EQ(decoder.malformed(), 0u);
  EXPECT_EQ(decoder.bytes_skipped(), 0u);
  EXPECT_EQ(decoder.buffered_bytes(), 0u);
}

TEST(VehicleLinkDecode, NanPayloadBitsCrossUnchanged) {
  RobotFeedbackMessage rf;
  rf.feedback.stamp_s = kNanA;
  rf.feedback.base_speed_mps = kNanB;
  rf.feedback.turret_limit_right = true;
  rf.feedback.lift_limit_low = true;
  ReceiverFeedbackMessage qf;
  qf.R_NS = {kNanB, 0.0, -0.0, kNanA, 1, 0, 0, 0, 1};
  qf.p_probe_tip_N_m = {kNanA, 1.0, 2.0};
  VehicleLinkDecoder decoder;
  decoder.feed(stream_of({rf, qf}));
  const auto a = decoder.next();
  const auto b = decoder.next();
  ASSERT_TRUE(a && b);
  const GroundRobotFeedback& f = std::get<RobotFeedbackMessage>(*a).feedback;
  EXPECT_EQ(to_bits(f.stamp_s), 0x7FF4000000000123ull);
  EXPECT_EQ(to_bits(f.base_speed_mps), 0xFFF8000000ABCDEFull);
  EXPECT_FALSE(f.turret_limit_left);
  EXPECT_TRUE(f.turret_limit_right);
  EXPECT_TRUE(f.lift_limit_low);
  EXPECT_FALSE(f.lift_limit_high);
  const ReceiverFeedbackMessage& q = std::get<ReceiverFeedbackMessage>(*b);
  EXPECT_EQ(to_bits(q.R_NS[0]), 0xFFF8000000ABCDEFull);
  EXPECT_EQ(to_bits(q.R_NS[2]), 0x8000000000000000ull);
  EXPECT_EQ(to_bits(q.R_NS[3]), 0x7FF4000000000123ull);
  EXPECT_EQ(to_bits(q.p_probe_tip_N_m[0]), 0x7FF4000000000123ull);
  EXPECT_EQ(encode_vehicle_message(*b), encode_vehicle_message(qf));
}

TEST(VehicleLinkDecode, ByteAtATimeYieldsEachMessageOnItsLastByte) {
  const auto messages = sample_messages();
  const std::string stream = stream_of(messages);
  std::vector<std::size_t> ends;  // offset one past each frame
  std::size_t at = 0;
  for (const VehicleMessage& m : messages) ends.push_back(at += encode_vehicle_message(m).size());
  VehicleLinkDecoder decoder;
  std::vector<VehicleMessage> got;
  for (std::size_t i = 0; i < stream.size(); ++i) {
    decoder.feed(std::string_view(stream).substr(i, 1));
    const auto m = decoder.next();
    if (m) {
      ASSERT_LT(got.size(), ends.size());
      EXPECT_EQ(i + 1, ends[got.size()]);
      got.push_back(*m);
      EXPECT_FALSE(decoder.next().has_value());
    }
  }
  ASSERT_EQ(got.size(), messages.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], messages[i]);
  EXPECT_EQ(decoder.bytes_skipped(), 0u);
}

TEST(VehicleLinkDecode, GarbageBeforeAndBetweenFramesIsSkipped) {
  const std::string a = encode_vehicle_message(FrameClockMessage{7, 0.5});
  const std::string b = encode_vehicle_message(EndOfRunMessage{0});
  // 5 + 3 bytes that hold no start byte.
  VehicleLinkDecoder decoder;
  decoder.feed("hello" + a + bytes({0x00, 0x0A, 0xFF}) + b);
  const auto got = drain(decoder);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(std::get<FrameClockMessage>(got[0]), (FrameClockMessage{7, 0.5}));
  EXPECT_EQ(std::get<EndOfRunMessage>(got[1]), EndOfRunMessage{0});
  EXPECT_EQ(decoder.bytes_skipped(), 8u);
  EXPECT_EQ(decoder.crc_errors(), 0u);
  // A false start: A5 03 claims a 3-byte payload that runs into the real frame. Its CRC (over
  // 03 01 02 A5 0C, against 05 00) fails; the search resumes one byte on, skipping 03 01 02.
  VehicleLinkDecoder false_start;
  false_start.feed(bytes({0xA5, 0x03, 0x01, 0x02}) + a);
  const auto m = false_start.next();
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(std::get<FrameClockMessage>(*m), (FrameClockMessage{7, 0.5}));
  EXPECT_EQ(false_start.crc_errors(), 1u);
  EXPECT_EQ(false_start.bytes_skipped(), 4u);
}

TEST(VehicleLinkDecode, FlippedPayloadBitIsACrcErrorAndTheNextFrameDecodes) {
  std::string a = encode_vehicle_message(FrameClockMessage{7, 0.5});
  a[9] = static_cast<char>(a[9] ^ 0x10);  // inside stamp_s
  const std::string b = encode_vehicle_message(HostStatusMessage{1, 2, 3, 4, 2});
  VehicleLinkDecoder decoder;
  decoder.feed(a + b);
  const auto got = drain(decoder);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(std::get<HostStatusMessage>(got[0]), (HostStatusMessage{1, 2, 3, 4, 2}));
  EXPECT_EQ(decoder.crc_errors(), 1u);
  EXPECT_EQ(decoder.bytes_skipped(), a.size());  // none of its bytes is a start byte
  EXPECT_EQ(decoder.malformed(), 0u);
}

TEST(VehicleLinkDecode, EverySingleBitErrorIsCaught) {
  // CRC-16 detects every 1-bit error. Whatever bit of a frame flips, nothing wrong comes out and
  // the next frame decodes (after up to 259 bytes when the flip lengthens the claimed payload).
  const FrameClockMessage good{0x0BADCAFE, -42.125};
  const std::string frame = encode_vehicle_message(good);
  const std::string next = encode_vehicle_message(EndOfRunMessage{1});
  const std::string pad(kVehicleLinkMaxFrameBytes, '\0');
  for (std::size_t bit = 0; bit < 8 * frame.size(); ++bit) {
    std::string bad = frame;
    bad[bit / 8] = static_cast<char>(bad[bit / 8] ^ (1 << (bit % 8)));
    VehicleLinkDecoder decoder;
    decoder.feed(bad + next + pad + next);
    const auto got = drain(decoder);
    ASSERT_EQ(got.size(), 2u) << "bit " << bit;
    EXPECT_EQ(std::get<EndOfRunMessage>(got[0]), EndOfRunMessage{1}) << "bit " << bit;
    EXPECT_EQ(std::get<EndOfRunMessage>(got[1]), EndOfRunMessage{1}) << "bit " << bit;
    EXPECT_EQ(decoder.malformed(), 0u) << "bit " << bit;
    // A flip in the start byte leaves no frame to check; a flip can also make a new false start
    // (bit 35 turns sequence byte 0xAD into 0xA5), whose CRC then fails too.
    EXPECT_GE(decoder.crc_errors(), bit < 8 ? 0u : 1u) << "bit " << bit;
  }
}

TEST(VehicleLinkDecode, ValidCrcButWrongLengthTypeOrBitsIsMalformed) {
  const std::string good = encode_vehicle_message(FrameClockMessage{7, 0.5});
  const std::string payload12 = good.substr(3, 12);
  std::string limit_payload = encode_vehicle_message(RobotFeedbackMessage{}).substr(3, 61);
  limit_payload[60] = 0x10;  // bit 4: not a limit switch
  const std::string frames[] = {
      raw_frame(11, 0x05, payload12.substr(0, 11)),  // frame_clock one byte short
      raw_frame(13, 0x05, payload12 + "x"),          // one byte long
      raw_frame(0, 0x08, ""),                        // end_of_run without its reason
      raw_frame(12, 0x00, payload12),                // type 0 is unknown
      raw_frame(12, 0x09, payload12),                // type 9 is unknown
      raw_frame(61, 0x02, limit_payload),            // limit bits 4-7 set
  };
  VehicleLinkDecoder decoder;
  std::string stream;
  for (const std::string& f : frames) stream += f;
  decoder.feed(stream + good);
  const auto got = drain(decoder);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(std::get<FrameClockMessage>(got[0]), (FrameClockMessage{7, 0.5}));
  EXPECT_EQ(decoder.malformed(), 6u);
  EXPECT_EQ(decoder.crc_errors(), 0u);
  EXPECT_EQ(decoder.bytes_skipped(), 0u);  // a malformed frame is consumed whole
  EXPECT_EQ(decoder.messages(), 1u);
}

TEST(VehicleLinkDecode, OneMegabyteOfFalseStartsStaysBoundedThenFramesDecode) {
  // A5 FF A5 FF ...: every other byte is a start byte claiming the longest payload, the worst
  // case for resynchronisation. Fed in 4 KiB chunks, then a quarter of it all at once.
  constexpr std::size_t kJunk = 1 << 20;
  std::string junk(kJunk, '\0');
  for (std::size_t i = 0; i < kJunk; ++i) junk[i] = static_cast<char>(i % 2 == 0 ? 0xA5 : 0xFF);
  std::vector<VehicleMessage> tail;
  for (std::uint32_t i = 0; i < 20; ++i) tail.push_back(FrameClockMessage{i, 0.04 * i});
  const std::string good = stream_of(tail);  // 340 bytes: enough to resolve every false start

  VehicleLinkDecoder chunked;
  std::size_t most_buffered = 0;
  for (std::size_t at = 0; at < kJunk; at += 4096) {
    chunked.feed(std::string_view(junk).substr(at, 4096));
    ASSERT_FALSE(chunked.next().has_value()) << at;
    most_buffered = std::max(most_buffered, chunked.buffered_bytes());
  }
  EXPECT_LT(most_buffered, kVehicleLinkMaxFrameBytes);
  chunked.feed(good);
  const auto got = drain(chunked);
  ASSERT_EQ(got.size(), tail.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], tail[i]);
  EXPECT_EQ(chunked.crc_errors(), kJunk / 2);  // every false start, checked once
  EXPECT_EQ(chunked.bytes_skipped(), kJunk);
  EXPECT_EQ(chunked.malformed(), 0u);
  EXPECT_EQ(chunked.buffered_bytes(), 0u);

  VehicleLinkDecoder whole;  // one large feed: the buffer shrinks back once drained
  whole.feed(std::string_view(junk).substr(0, kJunk / 4));
  EXPECT_FALSE(whole.next().has_value());
  EXPECT_LT(whole.buffered_bytes(), kVehicleLinkMaxFrameBytes);
  whole.feed(good);
  EXPECT_EQ(drain(whole).size(), tail.size());
  EXPECT_EQ(whole.crc_errors(), kJunk / 8);
}

}  // namespace vehicle_link_test
}  // namespace vtr
