// Peregrine UDP payloads -> PeregrineFrameAssembler and parse_peregrine_command
// (interfaces/peregrine_codec.h), as a host reading the sensor's socket would feed them.
//
// Input: one byte choosing the stream configuration (128x32 in 11 packets, as shipped, or a
// smaller one), then payloads, each a big-endian u16 length and that many bytes. Every payload
// goes to the assembler and to the command parser; a rejection is a reason string, never an
// exception, and the feed result agrees with itself (stale / duplicate are rejections, a dropped
// frame is the incomplete previous one). When a frame completes, it is packetized again and
// reassembled, and must come back the same. Any exception, sanitizer report or mismatch is a
// finding.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "interfaces/peregrine_codec.h"
#include "tests/fuzz/fuzz_support.h"

namespace vtr::fuzz {
namespace {

PeregrineStreamConfig config_for(std::uint8_t selector) {
  PeregrineStreamConfig config;  // 128 x 32, 11 packets
  switch (selector % 4) {
    case 1:
      config.width = 4, config.height = 2, config.packets_per_frame = 3;
      break;
    case 2:
      config.width = 16, config.height = 8, config.packets_per_frame = 5;
      break;
    case 3:
      config.width = 1, config.height = 1, config.packets_per_frame = 1;
      break;
    default:
      break;
  }
  return config;
}

std::string framed(const std::vector<std::string>& payloads, std::uint8_t selector) {
  std::string out(1, static_cast<char>(selector));
  for (const std::string& p : payloads) {
    out.push_back(static_cast<char>((p.size() >> 8) & 0xFF));
    out.push_back(static_cast<char>(p.size() & 0xFF));
    out += p;
  }
  return out;
}

FlashLidarFrame test_frame(const PeregrineStreamConfig& config, std::uint64_t sequence) {
  FlashLidarFrame f;
  f.sequence = sequence;
  f.width = config.width;
  f.height = config.height;
  const std::size_t n = f.size();
  f.range_m.assign(n, 0.0f);
  f.intensity_counts.assign(n, 0);
  f.flags.assign(n, kLidarValid);
  for (std::size_t i = 0; i < n; ++i) {
    f.range_m[i] = static_cast<float>(0.5 + 0.37 * static_cast<double>(i % 97));
    f.intensity_counts[i] = static_cast<std::uint16_t>((i * 131) % 4200);
    if (i % 13 == 0) {
      f.range_m[i] = std::nanf("");
      f.flags[i] = kLidarNoReturn;
    }
  }
  return f;
}

bool same_frame(const FlashLidarFrame& a, const FlashLidarFrame& b) {
  if (a.sequence != b.sequence || a.width != b.width || a.height != b.height ||
      a.intensity_counts != b.intensity_counts || a.flags != b.flags ||
      a.range_m.size() != b.range_m.size())
    return false;
  return std::memcmp(a.range_m.data(), b.range_m.data(), a.range_m.size() * sizeof(float)) == 0;
}

}  // namespace

void write_seeds(const std::string& dir) {
  for (std::uint8_t selector = 0; selector < 4; ++selector) {
    const PeregrineStreamConfig config = config_for(selector);
    std::vector<std::string> packets = packetize_peregrine_frame(test_frame(config, 7), config);
    const std::string name = "frame_config" + std::to_string(selector);
    write_seed(dir, name, framed(packets, selector));
    // Out of order, one duplicate, then the start of the next frame.
    std::vector<std::string> shuffled(packets.rbegin(), packets.rend());
    shuffled.push_back(packets.front());
    shuffled.push_back(packetize_peregrine_frame(test_frame(config, 8), config).back());
    write_seed(dir, name + "_reordered", framed(shuffled, selector));
    // Part of frame 9, then all of frame 8 (stale), then frame 10 (drops the incomplete 9).
    std::vector<std::string> stale(1,
                                   packetize_peregrine_frame(test_frame(config, 9), config).back());
    for (const std::string& p : packets) stale.push_back(p);
    for (const std::string& p : packetize_peregrine_frame(test_frame(config, 10), config))
      stale.push_back(p);
    write_seed(dir, name + "_stale", framed(stale, selector));
  }
  std::vector<std::string> commands;
  for (const PeregrineCommand& c : peregrine_configuration_commands())
    commands.push_back(encode_peregrine_command(c));
  commands.push_back(encode_peregrine_command(peregrine_one_shot()));
  commands.push_back(encode_peregrine_command(peregrine_run_at_rate()));
  commands.push_back(encode_peregrine_command(peregrine_terminate_run_at_rate()));
  write_seed(dir, "commands", framed(commands, 0));
}

}  // namespace vtr::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const vtr::PeregrineStreamConfig config = vtr::fuzz::config_for(data[0]);
  vtr::PeregrineFrameAssembler assembler(config);
  std::size_t at = 1;
  try {
    while (at + 2 <= size) {
      const std::size_t length = (static_cast<std::size_t>(data[at]) << 8) | data[at + 1];
      at += 2;
      const std::size_t take = std::min(length, size - at);
      const std::string payload(reinterpret_cast<const char*>(data + at), take);
      at += take;
      std::string error;
      const auto command = vtr::parse_peregrine_command(payload, &error);
      if (command && vtr::encode_peregrine_command(*command) != payload) {
        std::cerr << "fuzz: a parsed command does not encode back to its bytes\n";
        std::abort();
      }
      const bool was_incomplete = assembler.incomplete();
      const std::optional<std::uint32_t> was_sequence = assembler.sequence();
      const vtr::PeregrineFeedResult fed = assembler.feed(payload);
      const bool consistent =
          ((!fed.stale && !fed.duplicate) || !fed.rejection.empty()) &&
          (!fed.started_frame || (fed.rejection.empty() && assembler.sequence() != was_sequence)) &&
          (!fed.dropped_sequence ||
           (fed.started_frame && was_incomplete && fed.dropped_sequence == was_sequence)) &&
          (fed.started_frame || assembler.sequence() == was_sequence);
      if (!consistent) {
        std::cerr << "fuzz: inconsistent feed result (" << fed.rejection << ")\n";
        std::abort();
      }
      if (!assembler.complete()) continue;
      const vtr::FlashLidarFrame frame = assembler.frame();
      vtr::PeregrineFrameAssembler again(config);
      for (const std::string& p : vtr::packetize_peregrine_frame(frame, config)) {
        const std::string why = again.accept(p);
        if (!why.empty()) {
          std::cerr << "fuzz: a packetized frame is rejected: " << why << '\n';
          std::abort();
        }
      }
      if (!again.complete() || !vtr::fuzz::same_frame(again.frame(), frame)) {
        std::cerr << "fuzz: a frame does not survive packetize + reassemble\n";
        std::abort();
      }
    }
  } catch (const std::exception& e) {
    vtr::fuzz::unexpected("the Peregrine codec", e);
  }
  return 0;
}
