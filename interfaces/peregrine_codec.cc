#include "interfaces/peregrine_codec.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vtr {
namespace {

void put_u32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8)
    out.push_back(static_cast<char>((v >> shift) & 0xff));
}
void put_u16(std::string& out, std::uint16_t v) {
  out.push_back(static_cast<char>(v >> 8));
  out.push_back(static_cast<char>(v & 0xff));
}
std::uint32_t get_u32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(s[at + i]);
  return v;
}
std::uint16_t get_u16(const std::string& s, std::size_t at) {
  return static_cast<std::uint16_t>((static_cast<unsigned char>(s[at]) << 8) |
                                    static_cast<unsigned char>(s[at + 1]));
}

}  // namespace

std::uint32_t encode_peregrine_pixel(double range_m, std::uint16_t intensity_counts) {
  std::uint32_t raw = 0;
  if (std::isfinite(range_m) && range_m > 0.0) {
    const double feet = std::min(range_m / kMetresPerFoot, kPeregrineMaxRange_ft);
    raw = static_cast<std::uint32_t>(std::lround(feet / kPeregrineRangeQuantum_ft));
    raw = std::clamp<std::uint32_t>(raw, 1u, 0xFFFFu);  // a return never encodes as "no return"
  }
  return (raw << 12) | std::min<std::uint32_t>(intensity_counts, 0xFFFu);
}

double peregrine_pixel_range_m(std::uint32_t pixel) {
  return ((pixel >> 12) & 0xFFFFu) * kPeregrineRangeQuantum_ft * kMetresPerFoot;
}

std::uint16_t peregrine_pixel_intensity(std::uint32_t pixel) {
  return static_cast<std::uint16_t>(pixel & 0xFFFu);
}

std::vector<std::string> packetize_peregrine_frame(const FlashLidarFrame& frame,
                                                   const PeregrineStreamConfig& config) {
  const int total = config.width * config.height;
  const int per_packet = config.pixels_per_packet();
  std::vector<std::string> packets;
  for (int p = 0; p < config.packets_per_frame; ++p) {
    const int first = p * per_packet;
    const int count = std::max(0, std::min(per_packet, total - first));
    std::string out;
    out.reserve(kPeregrineHeaderBytes + 4 * static_cast<std::size_t>(count));
    put_u32(out, static_cast<std::uint32_t>(frame.sequence));
    put_u16(out, static_cast<std::uint16_t>(p));
    put_u16(out, static_cast<std::uint16_t>(config.packets_per_frame));
    put_u32(out, static_cast<std::uint32_t>(first));
    put_u16(out, static_cast<std::uint16_t>(count));
    put_u16(out, 0);
    for (int i = first; i < first + count; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const double range = frame.is_valid(k) ? frame.range_m[k] : 0.0;
      put_u32(out, encode_peregrine_pixel(range, frame.intensity_counts[k]));
    }
    packets.push_back(std::move(out));
  }
  return packets;
}

PeregrineFrameAssembler::PeregrineFrameAssembler(PeregrineStreamConfig config) : config_(config) {}

std::string PeregrineFrameAssembler::accept(const std::string& payload) {
  return feed(payload).rejection;
}

PeregrineFeedResult PeregrineFrameAssembler::feed(const std::string& payload) {
  PeregrineFeedResult result;
  if (payload.size() < kPeregrineHeaderBytes) {
    result.rejection =
        "short payload: " + std::to_string(payload.size()) + " bytes, header needs 16";
    return result;
  }
  const std::uint32_t sequence = get_u32(payload, 0);
  const std::uint16_t index = get_u16(payload, 4);
  const std::uint16_t count = get_u16(payload, 6);
  const std::uint32_t first = get_u32(payload, 8);
  const std::uint16_t pixels = get_u16(payload, 12);
  const std::size_t total =
      static_cast<std::size_t>(config_.width) * static_cast<std::size_t>(config_.height);
  if (count != config_.packets_per_frame) {
    result.rejection = "packet count " + std::to_string(count) + " != configured " +
                       std::to_string(config_.packets_per_frame);
    return result;
  }
  if (index >= count) {
    result.rejection = "packet index " + std::to_string(index) + " out of range";
    return result;
  }
  if (payload.size() != kPeregrineHeaderBytes + 4u * pixels) {
    result.rejection = "payload of " + std::to_string(payload.size()) + " bytes does not hold " +
                       std::to_string(pixels) + " pixels";
    return result;
  }
  if (first != static_cast<std::uint32_t>(index) *
                   static_cast<std::uint32_t>(config_.pixels_per_packet()) ||
      first + pixels > total) {
    result.rejection = "pixel span [" + std::to_string(first) + ", +" + std::to_string(pixels) +
                       ") does not fit packet " + std::to_string(index);
    return result;
  }
  // Serial-number order: the wrapped difference, as a signed 32-bit value.
  const auto ahead = sequence_ ? static_cast<std::int32_t>(sequence - *sequence_) : 1;
  if (ahead < 0 || (ahead == 0 && abandoned_)) {
    result.stale = true;
    result.rejection = "stale packet " + std::to_string(index) + " of frame " +
                       std::to_string(sequence) + " (current frame " + std::to_string(*sequence_) +
                       (abandoned_ ? ", abandoned)" : ")");
    return result;
  }
  if (ahead > 0) {
    if (incomplete()) result.dropped_sequence = *sequence_;
    sequence_ = sequence;
    abandoned_ = false;
    result.started_frame = true;
    pixels_.assign(total, 0u);
    received_.assign(static_cast<std::size_t>(config_.packets_per_frame), false);
  }
  if (received_[index]) {
    result.duplicate = true;
    result.rejection =
        "duplicate packet " + std::to_string(index) + " of frame " + std::to_string(sequence);
    return result;
  }
  for (std::size_t i = 0; i < pixels; ++i)
    pixels_[first + i] = get_u32(payload, kPeregrineHeaderBytes + 4 * i);
  received_[index] = true;
  return result;
}

bool PeregrineFrameAssembler::incomplete() const {
  return sequence_ && !abandoned_ && !complete();
}

std::optional<std::uint32_t> PeregrineFrameAssembler::abandon() {
  if (!incomplete()) return std::nullopt;
  abandoned_ = true;
  std::fill(pixels_.begin(), pixels_.end(), 0u);
  std::fill(received_.begin(), received_.end(), false);
  return sequence_;
}

void PeregrineFrameAssembler::reset() {
  sequence_.reset();
  abandoned_ = false;
  pixels_.clear();
  received_.clear();
}

bool PeregrineFrameAssembler::complete() const {
  return sequence_ && !abandoned_ &&
         std::all_of(received_.begin(), received_.end(), [](bool r) { return r; });
}

namespace {

// Pixel i of `f` as the host reads it from its 32-bit word: range (NaN for no return), intensity
// and the valid/saturated flags.
void decode_pixel(std::uint32_t pixel, std::size_t i, FlashLidarFrame& f) {
  const double range = peregrine_pixel_range_m(pixel);
  f.intensity_counts[i] = peregrine_pixel_intensity(pixel);
  if (range <= 0.0) {
    f.range_m[i] = std::numeric_limits<float>::quiet_NaN();
    f.flags[i] = kLidarNoReturn;
    return;
  }
  f.range_m[i] = static_cast<float>(range);
  f.flags[i] = f.intensity_counts[i] >= 0xFFF ? (kLidarValid | kLidarSaturated) : kLidarValid;
}

}  // namespace

void round_to_peregrine_wire(FlashLidarFrame& frame) {
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const double range = frame.is_valid(i) ? frame.range_m[i] : 0.0;  // as packetize encodes it
    decode_pixel(encode_peregrine_pixel(range, frame.intensity_counts[i]), i, frame);
  }
}

FlashLidarFrame PeregrineFrameAssembler::frame() const {
  FlashLidarFrame f;
  f.sequence = sequence_.value_or(0);
  f.width = config_.width;
  f.height = config_.height;
  const std::size_t n = f.size();
  f.range_m.resize(n);
  f.intensity_counts.resize(n);
  f.flags.resize(n);
  for (std::size_t i = 0; i < n; ++i) decode_pixel(pixels_[i], i, f);
  return f;
}

std::array<PeregrineCommand, 5> peregrine_configuration_commands() {
  return {{{0x10000001, 0x00000011, 0xFEEDBEEF},    // initialise host port addresses
           {0x10000001, 0x00000004, 0x0FFFFFFF},    // configure camera registers (as printed)
           {0x10000001, 0x0000000A, 0x00000168},    // pixels per packet (as printed: 360)
           {0x10000001, 0x0000000B, 0x00010000},    // frame buffer starting address
           {0x10000001, 0x0000000C, 0x0000000B}}};  // packets per frame: 11
}

PeregrineCommand peregrine_one_shot() {
  return {0x10000001, 0x00000301, 0x00000099};
}
PeregrineCommand peregrine_run_at_rate() {
  return {0x10000001, 0x00000301, 0x000000BF};
}
PeregrineCommand peregrine_terminate_run_at_rate() {
  return {0x10000001, 0x00000301, 0x00000098};
}

std::string encode_peregrine_command(const PeregrineCommand& c) {
  std::string out;
  put_u32(out, c.header);
  put_u32(out, c.reg);
  put_u32(out, c.value);
  return out;
}

std::optional<PeregrineCommand> parse_peregrine_command(const std::string& bytes,
                                                        std::string* error) {
  if (bytes.size() != 12) {
    if (error) *error = "command must be 12 bytes, got " + std::to_string(bytes.size());
    return std::nullopt;
  }
  PeregrineCommand c{get_u32(bytes, 0), get_u32(bytes, 4), get_u32(bytes, 8)};
  if (c.header != 0x10000001) {
    if (error) *error = "command does not start with 0x10000001";
    return std::nullopt;
  }
  return c;
}

}  // namespace vtr
