// Peregrine pixel / packet / command codec (seed 002 Table 1-3) round trips and bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "interfaces/peregrine_codec.h"

namespace vtr {
namespace peregrine_codec_test {

TEST(PeregrineCodec, PixelBitsFollowTable1) {
  // 1 ft, intensity 1: range field 1.0 * 64 = 0x40 at bits 27:12.
  EXPECT_EQ(encode_peregrine_pixel(0.3048, 1), 0x00040001u);
  // Maximum range reads 0x0FFFF.FFF = 1023.984375 ft; beyond it clamps.
  EXPECT_EQ(encode_peregrine_pixel(1e6, 4095), 0x0FFFFFFFu);
  EXPECT_NEAR(peregrine_pixel_range_m(0x0FFFFFFFu), 1023.984375 * 0.3048, 1e-9);
  // Lowest reading 2^-6 ft; "no return" is range 0.
  EXPECT_NEAR(peregrine_pixel_range_m(encode_peregrine_pixel(0.001, 0)), 0.3048 / 64, 1e-12);
  EXPECT_EQ(encode_peregrine_pixel(std::nan(""), 7), 7u);
  EXPECT_EQ(encode_peregrine_pixel(30.0, 9000) & 0xFFFu, 0xFFFu);  // intensity clamps at 12 bits
  EXPECT_EQ(encode_peregrine_pixel(30.0, 9000) >> 28, 0u);         // bits 31:28 stay zero
}

TEST(PeregrineCodec, PixelRangeRoundTripsWithinHalfAQuantum) {
  const double quantum_m = 0.3048 / 64;
  for (double r = 0.01; r < 312.0; r *= 1.37) {
    const std::uint32_t px = encode_peregrine_pixel(r, 1234);
    EXPECT_LE(std::abs(peregrine_pixel_range_m(px) - r), 0.5 * quantum_m + 1e-12) << r;
    EXPECT_EQ(peregrine_pixel_intensity(px), 1234);
  }
}

FlashLidarFrame test_frame() {
  FlashLidarFrame f;
  f.sequence = 42;
  f.width = 128;
  f.height = 32;
  const std::size_t n = f.size();
  f.range_m.resize(n);
  f.intensity_counts.resize(n);
  f.flags.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    f.range_m[i] = 5.0f + 0.01f * static_cast<float>(i % 997);
    f.intensity_counts[i] = static_cast<std::uint16_t>(i % 4096);
    f.flags[i] = (i % 13 == 0) ? kLidarNoReturn : kLidarValid;
  }
  return f;
}

TEST(PeregrineCodec, FrameRoundTripsThrough11Packets) {
  const FlashLidarFrame f = test_frame();
  const PeregrineStreamConfig config;
  const auto packets = packetize_peregrine_frame(f, config);
  ASSERT_EQ(packets.size(), 11u);
  EXPECT_EQ(config.pixels_per_packet(), 373);
  EXPECT_EQ(packets.front().size(), 16u + 4u * 373u);
  EXPECT_EQ(packets.back().size(), 16u + 4u * (4096u - 10u * 373u));
  PeregrineFrameAssembler assembler(config);
  for (std::size_t p = packets.size(); p-- > 0;) {  // any arrival order
    EXPECT_EQ(assembler.accept(packets[p]), "");
    EXPECT_EQ(assembler.complete(), p == 0);
  }
  const FlashLidarFrame g = assembler.frame();
  EXPECT_EQ(g.sequence, 42u);
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f.flags[i] == kLidarNoReturn) {
      ASSERT_TRUE(std::isnan(g.range_m[i])) << i;
      continue;
    }
    ASSERT_NEAR(g.range_m[i], f.range_m[i], 0.5 * 0.3048 / 64 + 1e-6) << i;
    ASSERT_EQ(g.intensity_counts[i], f.intensity_counts[i]);
    ASSERT_EQ(g.flags[i] & kLidarSaturated, f.intensity_counts[i] == 4095 ? kLidarSaturated : 0);
  }
}

TEST(PeregrineCodec, RoundingToTheWireIsWhatThePacketsCarry) {
  FlashLidarFrame f = test_frame();
  f.flags[7] = kLidarValid | kLidarDead;  // dead: no return on the wire
  f.intensity_counts[8] = 4095;           // saturated
  f.range_m[9] = 2000.0f;                 // beyond 1023.98 ft: clamped
  f.p_WS_m = {1, 2, 3};
  // The reference: the frame through its 11 packets and the host's assembler.
  const PeregrineStreamConfig config;
  PeregrineFrameAssembler assembler(config);
  for (const std::string& packet : packetize_peregrine_frame(f, config)) assembler.accept(packet);
  const FlashLidarFrame wire = assembler.frame();
  FlashLidarFrame rounded = f;
  round_to_peregrine_wire(rounded);
  for (std::size_t i = 0; i < f.size(); ++i) {
    ASSERT_EQ(std::isnan(rounded.range_m[i]), std::isnan(wire.range_m[i])) << i;
    if (!std::isnan(wire.range_m[i])) {
      ASSERT_EQ(rounded.range_m[i], wire.range_m[i]) << i;
    }
    ASSERT_EQ(rounded.intensity_counts[i], wire.intensity_counts[i]) << i;
    ASSERT_EQ(rounded.flags[i], wire.flags[i]) << i;
  }
  EXPECT_TRUE(std::isnan(rounded.range_m[7]));
  EXPECT_EQ(rounded.flags[8], kLidarValid | kLidarSaturated);
  EXPECT_FLOAT_EQ(rounded.range_m[9], static_cast<float>(kPeregrineMaxRange_ft * kMetresPerFoot));
  EXPECT_EQ(rounded.p_WS_m, f.p_WS_m);  // metadata kept
  // Rounding twice changes nothing: what the wire carries, it carries again.
  FlashLidarFrame twice = rounded;
  round_to_peregrine_wire(twice);
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!std::isnan(rounded.range_m[i])) {
      ASSERT_EQ(twice.range_m[i], rounded.range_m[i]) << i;
    }
  }
}

TEST(PeregrineCodec, CorruptAndShortPacketsAreRejectedNotFatal) {
  const auto packets = packetize_peregrine_frame(test_frame(), {});
  PeregrineFrameAssembler assembler({});
  EXPECT_NE(assembler.accept(""), "");
  EXPECT_NE(assembler.accept(packets[0].substr(0, 10)).find("short payload"), std::string::npos);
  EXPECT_NE(assembler.accept(packets[0].substr(0, packets[0].size() - 3)).find("does not hold"),
            std::string::npos);
  std::string bad_index = packets[1];
  bad_index[5] = 20;  // index 20 of 11
  EXPECT_NE(assembler.accept(bad_index).find("out of range"), std::string::npos);
  std::string bad_offset = packets[2];
  bad_offset[11] ^= 0x01;
  EXPECT_NE(assembler.accept(bad_offset).find("does not fit"), std::string::npos);
  std::string bad_count = packets[3];
  bad_count[7] = 12;
  EXPECT_NE(assembler.accept(bad_count).find("packet count"), std::string::npos);
  EXPECT_EQ(assembler.accept(packets[4]), "");
  EXPECT_NE(assembler.accept(packets[4]).find("duplicate"), std::string::npos);
  EXPECT_FALSE(assembler.complete());  // a missing packet leaves the frame incomplete
  std::string garbage(16 + 4 * 373, '\xff');
  EXPECT_NE(assembler.accept(garbage), "");
}

TEST(PeregrineCodec, OlderSequencesAreStaleNewerOnesDropTheIncompleteFrame) {
  const PeregrineStreamConfig config;
  FlashLidarFrame f = test_frame();
  f.sequence = 7;
  const auto p7 = packetize_peregrine_frame(f, config);
  f.sequence = 8;
  const auto p8 = packetize_peregrine_frame(f, config);
  PeregrineFrameAssembler assembler(config);
  PeregrineFeedResult r = assembler.feed(p7[0]);
  EXPECT_EQ(r.rejection, "");
  EXPECT_TRUE(r.started_frame);
  EXPECT_FALSE(r.dropped_sequence.has_value());
  EXPECT_TRUE(assembler.incomplete());
  r = assembler.feed(p8[4]);  // newer: frame 7 is dropped
  EXPECT_EQ(r.rejection, "");
  EXPECT_TRUE(r.started_frame);
  EXPECT_EQ(r.dropped_sequence, 7u);
  EXPECT_EQ(assembler.sequence(), 8u);
  r = assembler.feed(p7[1]);  // older: stale, frame 8 is kept
  EXPECT_TRUE(r.stale);
  EXPECT_EQ(r.rejection, "stale packet 1 of frame 7 (current frame 8)");
  EXPECT_EQ(assembler.accept(p8[4]), "duplicate packet 4 of frame 8");
  for (std::size_t p = 0; p < p8.size(); ++p) {
    if (p != 4) {
      EXPECT_EQ(assembler.accept(p8[p]), "") << p;
    }
  }
  EXPECT_TRUE(assembler.complete());
  EXPECT_FALSE(assembler.abandon().has_value());  // a complete frame is not abandoned
  // A new frame after a complete one drops nothing.
  f.sequence = 9;
  const auto p9 = packetize_peregrine_frame(f, config);
  r = assembler.feed(p9[2]);
  EXPECT_FALSE(r.dropped_sequence.has_value());
  EXPECT_EQ(assembler.abandon(), 9u);
  EXPECT_FALSE(assembler.incomplete());
  EXPECT_FALSE(assembler.complete());
  EXPECT_EQ(assembler.accept(p9[3]), "stale packet 3 of frame 9 (current frame 9, abandoned)");
  assembler.reset();
  EXPECT_EQ(assembler.accept(p7[0]), "");  // a fresh stream accepts any sequence
  EXPECT_EQ(assembler.sequence(), 7u);
}

TEST(PeregrineCodec, CommandsOfTables2And3RoundTrip) {
  const auto config = peregrine_configuration_commands();
  EXPECT_EQ(encode_peregrine_command(config[4]),
            std::string("\x10\x00\x00\x01\x00\x00\x00\x0c\x00\x00\x00\x0b", 12));
  for (const PeregrineCommand& c :
       {config[0], config[1], config[2], config[3], config[4], peregrine_one_shot(),
        peregrine_run_at_rate(), peregrine_terminate_run_at_rate()}) {
    std::string error;
    const auto parsed = parse_peregrine_command(encode_peregrine_command(c), &error);
    ASSERT_TRUE(parsed.has_value()) << error;
    EXPECT_EQ(*parsed, c);
  }
  EXPECT_EQ(peregrine_one_shot().value, 0x99u);
  EXPECT_EQ(peregrine_run_at_rate().value, 0xBFu);
  std::string error;
  EXPECT_FALSE(parse_peregrine_command("abc", &error));
  EXPECT_NE(error.find("12 bytes"), std::string::npos);
  EXPECT_FALSE(parse_peregrine_command(std::string(12, '\0'), &error));
  EXPECT_NE(error.find("0x10000001"), std::string::npos);
}

}  // namespace peregrine_codec_test
}  // namespace vtr
