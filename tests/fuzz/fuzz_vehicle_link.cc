// Vehicle link byte streams -> VehicleLinkDecoder (interfaces/vehicle_link.h), as a serial line,
// a pty or UDP datagrams would deliver them.
//
// Input: chunks, each a u8 size and that many bytes (the last one may be short); each chunk is
// one feed(), after which every message is drained. Every decoded message is encoded again: the
// frame must be the bytes it was decoded from (the next occurrence of it in the stream, in
// order), and a fresh decoder must turn it back into one message with the same frame (memcmp,
// so NaN payloads and -0.0 count), with no error counted. Once next() has nothing, fewer than
// kVehicleLinkMaxFrameBytes bytes may stay buffered. Any exception or mismatch is a finding.
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "interfaces/vehicle_link.h"
#include "tests/fuzz/fuzz_support.h"

namespace vtr::fuzz {
namespace {

[[noreturn]] void finding(const std::string& what) {
  std::cerr << "fuzz: " << what << '\n';
  std::abort();
}

// Checks one decoded message; `stream` is everything fed so far, `from` where its frame may
// start at the earliest (advanced past it).
void check_message(const VehicleMessage& message, const std::string& stream, std::size_t* from) {
  const std::string frame = encode_vehicle_message(message);
  const std::size_t at = stream.find(frame, *from);
  if (at == std::string::npos)
    finding(std::string("a decoded ") + vehicle_message_name(message) +
            " does not encode back to bytes of the stream");
  *from = at + frame.size();
  VehicleLinkDecoder again;
  again.feed(frame);
  const std::optional<VehicleMessage> back = again.next();
  if (!back) finding(std::string("a re-encoded ") + vehicle_message_name(message) + " is refused");
  const std::string frame_back = encode_vehicle_message(*back);
  if (back->index() != message.index() || frame_back.size() != frame.size() ||
      std::memcmp(frame_back.data(), frame.data(), frame.size()) != 0)
    finding(std::string("a ") + vehicle_message_name(message) + " does not survive re-encoding");
  if (again.next() || again.messages() != 1 || again.crc_errors() != 0 || again.malformed() != 0 ||
      again.bytes_skipped() != 0 || again.buffered_bytes() != 0)
    finding("one re-encoded frame did not decode as exactly one message");
}

// Chunks as the input format frames them.
std::string chunked(const std::string& bytes, std::size_t chunk) {
  std::string out;
  for (std::size_t at = 0; at < bytes.size(); at += chunk) {
    const std::size_t n = std::min(chunk, bytes.size() - at);
    out.push_back(static_cast<char>(n));
    out.append(bytes, at, n);
  }
  return out;
}

std::vector<VehicleMessage> sample_messages() {
  RobotFeedbackMessage rf;
  rf.frame_sequence = 41;
  rf.feedback = {2.5, -0.2, 0.25, 1.0, -0.5, 0.1, 0.45, true, false, false, true};
  ReceiverFeedbackMessage qf;
  qf.frame_sequence = 42;
  qf.stamp_s = 1.68;
  qf.p_probe_tip_N_m = {-15.2, 0.3, -0.1};
  qf.v_N_mps = {0.457, 0.0, -0.0};
  qf.track_axis_N = {1, 0, 0};
  qf.reference_velocity_N_mps = {0.457, 0, 0};
  qf.p_NS_m = {-15.0, 0.3, 0.2};
  qf.R_NS = {0, 0, 1, -1, 0, 0, 0, -1, 0};
  return {RobotCommandMessage{40, {0.457, -0.01, 0.02, 0.3}},
          rf,
          ReceiverCommandMessage{42, {0.1, -0.2, 0.3}},
          qf,
          FrameClockMessage{43, 1.72},
          FrameSkippedMessage{44, 1},
          HostStatusMessage{44, 1, 3, 43, 2},
          EndOfRunMessage{0}};
}

}  // namespace

void write_seeds(const std::string& dir) {
  const std::vector<VehicleMessage> messages = sample_messages();
  std::string all;
  for (const VehicleMessage& m : messages) {
    const std::string frame = encode_vehicle_message(m);
    write_seed(dir, vehicle_message_name(m), chunked(frame, 255));
    all += frame;
  }
  write_seed(dir, "all_types", chunked(all, 255));
  write_seed(dir, "all_types_byte_at_a_time", chunked(all, 1));
  write_seed(dir, "all_types_chunks_of_7", chunked(all, 7));
  // Garbage around frames, a false start, a flipped bit, a frame with a valid CRC but the wrong
  // length for its type.
  std::string noisy("\x00\x01garbage", 9);
  noisy += std::string("\xA5\x03\x01\x02", 4) + encode_vehicle_message(messages[4]);
  std::string flipped = encode_vehicle_message(messages[0]);
  flipped[8] = static_cast<char>(flipped[8] ^ 0x04);
  noisy += flipped + encode_vehicle_message(messages[7]);
  std::string short_clock = encode_vehicle_message(messages[4]).substr(0, 14);
  short_clock[1] = 11;
  const std::uint16_t crc = crc16_ccitt_false(std::string_view(short_clock).substr(1));
  short_clock.push_back(static_cast<char>(crc >> 8));
  short_clock.push_back(static_cast<char>(crc & 0xFF));
  noisy += short_clock + encode_vehicle_message(messages[6]);
  write_seed(dir, "noisy", chunked(noisy, 13));
}

}  // namespace vtr::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vtr::VehicleLinkDecoder decoder;
  std::string stream;  // everything fed, in order
  std::size_t from = 0;
  std::uint64_t returned = 0;
  try {
    std::size_t at = 0;
    while (at < size) {
      const std::size_t take = std::min<std::size_t>(data[at], size - at - 1);
      ++at;
      const std::string_view chunk(reinterpret_cast<const char*>(data + at), take);
      at += take;
      stream.append(chunk);
      decoder.feed(chunk);
      while (const std::optional<vtr::VehicleMessage> message = decoder.next()) {
        ++returned;
        vtr::fuzz::check_message(*message, stream, &from);
      }
      if (decoder.buffered_bytes() >= vtr::kVehicleLinkMaxFrameBytes)
        vtr::fuzz::finding("more than a partial frame stays buffered after next() ran dry");
    }
    if (decoder.messages() != returned) vtr::fuzz::finding("messages() miscounts");
  } catch (const std::exception& e) {
    vtr::fuzz::unexpected("the vehicle link decoder", e);
  }
  return 0;
}
