// PeregrineHost (interfaces/peregrine_host.h) against a fake camera: a bare UdpSocket that reads
// the host's commands and sends codec packets in whatever order and state a test needs.
#include "interfaces/peregrine_host.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace vtr {
namespace peregrine_host_test {

FlashLidarFrame test_frame(int width, int height, std::uint64_t sequence) {
  FlashLidarFrame f;
  f.sequence = sequence;
  f.width = width;
  f.height = height;
  const std::size_t n = f.size();
  f.range_m.resize(n);
  f.intensity_counts.resize(n);
  f.flags.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    f.range_m[i] = 3.0f + 0.013f * static_cast<float>((i * 31 + sequence) % 1009);
    f.intensity_counts[i] = static_cast<std::uint16_t>((i * 37 + sequence) % 4096);
    f.flags[i] = (i % 11 == 0) ? kLidarNoReturn : kLidarValid;
  }
  return f;
}

/// The frame the codec itself reassembles from packetize (the bit-exact reference).
FlashLidarFrame codec_round_trip(const FlashLidarFrame& f, const PeregrineStreamConfig& stream) {
  PeregrineFrameAssembler assembler(stream);
  for (const std::string& p : packetize_peregrine_frame(f, stream))
    EXPECT_EQ(assembler.accept(p), "");
  EXPECT_TRUE(assembler.complete());
  return assembler.frame();
}

void expect_same_pixels(const FlashLidarFrame& got, const FlashLidarFrame& want) {
  EXPECT_EQ(got.sequence, want.sequence);
  EXPECT_EQ(got.width, want.width);
  EXPECT_EQ(got.height, want.height);
  ASSERT_EQ(got.range_m.size(), want.range_m.size());
  EXPECT_EQ(std::memcmp(got.range_m.data(), want.range_m.data(), got.range_m.size() * 4), 0);
  EXPECT_EQ(got.intensity_counts, want.intensity_counts);
  EXPECT_EQ(got.flags, want.flags);
}

struct Pair {
  UdpSocket camera;
  PeregrineHost host;
};

Pair open_pair(PeregrineStreamConfig stream = {}) {
  std::string error;
  std::optional<UdpSocket> camera = UdpSocket::bind({"127.0.0.1", 0}, &error);
  EXPECT_TRUE(camera.has_value()) << error;
  PeregrineHostConfig config;
  config.camera = camera->local();
  config.stream = stream;
  std::optional<PeregrineHost> host = PeregrineHost::open(config, &error);
  EXPECT_TRUE(host.has_value()) << error;
  return {std::move(*camera), std::move(*host)};
}

void send_all(UdpSocket& from, const std::vector<std::string>& packets, const UdpEndpoint& to) {
  std::string error;
  for (const std::string& p : packets) ASSERT_TRUE(from.send_to(p, to, &error)) << error;
}

/// A clock that returns 1, 2, 3, ... and counts its reads.
struct CountingClock {
  int reads = 0;
  double operator()() { return ++reads; }
};

TEST(PeregrineHost, ConfigureSendsTable2WithTheStreamsPacketSizes) {
  for (const auto& [w, h, packets, pixels] :
       {std::tuple{128, 32, 11, 373u}, std::tuple{128, 128, 11, 1490u},
        std::tuple{16, 8, 5, 26u}}) {
    Pair pair = open_pair({w, h, packets});
    std::string error;
    ASSERT_TRUE(pair.host.configure(&error)) << error;
    const std::vector<PeregrineCommand> want = {{0x10000001, 0x11, 0xFEEDBEEF},
                                                {0x10000001, 0x04, 0x0FFFFFFF},
                                                {0x10000001, 0x0A, pixels},
                                                {0x10000001, 0x0B, 0x00010000},
                                                {0x10000001, 0x0C, std::uint32_t(packets)}};
    for (const PeregrineCommand& c : want) {
      UdpEndpoint from;
      const std::optional<std::string> got = pair.camera.receive(1000, &from);
      ASSERT_TRUE(got.has_value());
      EXPECT_EQ(from, pair.host.local());
      EXPECT_EQ(*got, encode_peregrine_command(c)) << std::hex << c.reg;
    }
    EXPECT_FALSE(pair.camera.receive(0).has_value());
  }
}

TEST(PeregrineHost, FrameRequestsAreTable3Bytes) {
  Pair pair = open_pair();
  std::string error;
  ASSERT_TRUE(pair.host.request_one_shot(&error)) << error;
  ASSERT_TRUE(pair.host.start_run_at_rate(&error)) << error;
  ASSERT_TRUE(pair.host.terminate_run_at_rate(&error)) << error;
  EXPECT_EQ(pair.camera.receive(1000), std::string("\x10\0\0\x01\0\0\x03\x01\0\0\0\x99", 12));
  EXPECT_EQ(pair.camera.receive(1000), std::string("\x10\0\0\x01\0\0\x03\x01\0\0\0\xBF", 12));
  EXPECT_EQ(pair.camera.receive(1000), std::string("\x10\0\0\x01\0\0\x03\x01\0\0\0\x98", 12));
}

TEST(PeregrineHost, FramesArriveBitEqualStampedAtTheirFirstPacket) {
  const PeregrineStreamConfig stream;
  Pair pair = open_pair(stream);
  CountingClock clock;
  for (std::uint64_t k = 0; k < 3; ++k) {
    const FlashLidarFrame f = test_frame(128, 32, 100 + k);
    std::vector<std::string> packets = packetize_peregrine_frame(f, stream);
    if (k == 1) std::reverse(packets.begin(), packets.end());  // any arrival order
    send_all(pair.camera, packets, pair.host.local());
    const auto got = pair.host.receive_frame(1000, std::ref(clock));
    ASSERT_TRUE(got.has_value());
    expect_same_pixels(got->frame, codec_round_trip(f, stream));
    // One clock read per frame, at its first packet: 1, 2, 3.
    EXPECT_EQ(got->first_packet_stamp_s, static_cast<double>(k + 1));
    EXPECT_EQ(got->frame.stamp_s, got->first_packet_stamp_s);
    EXPECT_EQ(clock.reads, static_cast<int>(k + 1));
    EXPECT_EQ(got->frame.K, (std::array<double, 9>{}));  // left for the caller
  }
  EXPECT_EQ(pair.host.stats().frames_completed, 3u);
  EXPECT_EQ(pair.host.stats().packets_received, 33u);
  EXPECT_EQ(pair.host.stats().frames_dropped, 0u);
  EXPECT_EQ(pair.host.stats().packets_rejected, 0u);
  EXPECT_FALSE(pair.host.receive_frame(10, std::ref(clock)).has_value());
}

TEST(PeregrineHost, A128x128FrameIn11PacketsArrives) {
  const PeregrineStreamConfig stream{128, 128, 11};
  Pair pair = open_pair(stream);
  const FlashLidarFrame f = test_frame(128, 128, 7);
  send_all(pair.camera, packetize_peregrine_frame(f, stream), pair.host.local());
  const auto got = pair.host.receive_frame(1000, [] { return 0.5; });
  ASSERT_TRUE(got.has_value());
  expect_same_pixels(got->frame, codec_round_trip(f, stream));
  EXPECT_EQ(got->first_packet_stamp_s, 0.5);
}

TEST(PeregrineHost, TheStampIsReadAtTheFirstPacketNotTheLast) {
  const PeregrineStreamConfig stream;
  Pair pair = open_pair(stream);
  // A clock that reads how many datagrams the host has taken in: 1 at the first packet of frame
  // 1, 12 at the first of frame 2 (11 at a last packet).
  const auto packets_so_far = [&] {
    return static_cast<double>(pair.host.stats().packets_received);
  };
  for (const double want : {1.0, 12.0}) {
    send_all(pair.camera,
             packetize_peregrine_frame(test_frame(128, 32, 30 + std::uint64_t(want)), stream),
             pair.host.local());
    const auto got = pair.host.receive_frame(1000, packets_so_far);
    ASSERT_TRUE(got.has_value());
    EXPECT_EQ(got->first_packet_stamp_s, want);
  }
}

TEST(PeregrineHost, NewerFrameDropsTheIncompleteOneAndOlderPacketsAreStale) {
  const PeregrineStreamConfig stream;
  Pair pair = open_pair(stream);
  CountingClock clock;
  const auto p10 = packetize_peregrine_frame(test_frame(128, 32, 10), stream);
  const auto p11 = packetize_peregrine_frame(test_frame(128, 32, 11), stream);
  send_all(pair.camera, {p10.begin(), p10.begin() + 5}, pair.host.local());
  EXPECT_FALSE(pair.host.receive_frame(30, std::ref(clock)).has_value());
  EXPECT_EQ(pair.host.assembling_sequence(), 10u);
  send_all(pair.camera, p11, pair.host.local());
  send_all(pair.camera, {p10[5], p11[3]}, pair.host.local());  // late, duplicate
  const auto got = pair.host.receive_frame(1000, std::ref(clock));
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->frame.sequence, 11u);
  EXPECT_EQ(got->first_packet_stamp_s, 2.0);  // frame 10 read the clock first
  EXPECT_FALSE(pair.host.assembling_sequence().has_value());
  EXPECT_FALSE(pair.host.receive_frame(30, std::ref(clock)).has_value());
  const PeregrineHostStats& s = pair.host.stats();
  EXPECT_EQ(s.frames_dropped, 1u);
  EXPECT_EQ(s.frames_completed, 1u);
  EXPECT_EQ(s.packets_received, 18u);
  EXPECT_EQ(s.packets_stale, 1u);
  EXPECT_EQ(s.packets_duplicate, 1u);
  EXPECT_EQ(s.packets_rejected, 0u);
  EXPECT_EQ(s.last_rejection, "duplicate packet 3 of frame 11");
}

TEST(PeregrineHost, DropIncompleteFrameMakesItsLatePacketsStale) {
  const PeregrineStreamConfig stream;
  Pair pair = open_pair(stream);
  const auto p20 = packetize_peregrine_frame(test_frame(128, 32, 20), stream);
  EXPECT_FALSE(pair.host.drop_incomplete_frame().has_value());  // nothing to drop yet
  send_all(pair.camera, {p20.begin(), p20.begin() + 3}, pair.host.local());
  EXPECT_FALSE(pair.host.receive_frame(30, [] { return 0.0; }).has_value());
  EXPECT_EQ(pair.host.assembling_sequence(), 20u);
  EXPECT_EQ(pair.host.drop_incomplete_frame(), 20u);
  EXPECT_FALSE(pair.host.assembling_sequence().has_value());
  EXPECT_FALSE(pair.host.drop_incomplete_frame().has_value());
  send_all(pair.camera, {p20.begin() + 3, p20.end()}, pair.host.local());
  EXPECT_FALSE(pair.host.receive_frame(30, [] { return 0.0; }).has_value());
  EXPECT_EQ(pair.host.stats().packets_stale, 8u);
  EXPECT_EQ(pair.host.stats().frames_dropped, 1u);
  const FlashLidarFrame f21 = test_frame(128, 32, 21);
  send_all(pair.camera, packetize_peregrine_frame(f21, stream), pair.host.local());
  const auto got = pair.host.receive_frame(1000, [] { return 0.0; });
  ASSERT_TRUE(got.has_value());
  expect_same_pixels(got->frame, codec_round_trip(f21, stream));
  EXPECT_EQ(pair.host.stats().frames_dropped, 1u);  // no double count
}

TEST(PeregrineHost, SequencesWrapAround) {
  const PeregrineStreamConfig stream{4, 2, 3};
  Pair pair = open_pair(stream);
  for (const std::uint64_t sequence : {0xFFFFFFFEull, 0xFFFFFFFFull, 0x100000000ull}) {
    send_all(pair.camera, packetize_peregrine_frame(test_frame(4, 2, sequence), stream),
             pair.host.local());
    const auto got = pair.host.receive_frame(1000, [] { return 0.0; });
    ASSERT_TRUE(got.has_value());
    EXPECT_EQ(got->frame.sequence, sequence & 0xFFFFFFFFu);
  }
  EXPECT_EQ(pair.host.stats().packets_stale, 0u);
  EXPECT_EQ(pair.host.stats().frames_completed, 3u);
}

TEST(PeregrineHost, ConfigureStartsTheStreamAfresh) {
  const PeregrineStreamConfig stream{4, 2, 3};
  Pair pair = open_pair(stream);
  send_all(pair.camera, packetize_peregrine_frame(test_frame(4, 2, 50), stream), pair.host.local());
  ASSERT_TRUE(pair.host.receive_frame(1000, [] { return 0.0; }).has_value());
  std::string error;
  ASSERT_TRUE(pair.host.configure(&error)) << error;
  // A restarted camera counts from 0 again: not stale after configure().
  send_all(pair.camera, packetize_peregrine_frame(test_frame(4, 2, 0), stream), pair.host.local());
  const auto got = pair.host.receive_frame(1000, [] { return 0.0; });
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->frame.sequence, 0u);
  EXPECT_EQ(pair.host.stats().packets_stale, 0u);
}

TEST(PeregrineHost, HostileDatagramsAreCountedNeverFatal) {
  const PeregrineStreamConfig stream;
  Pair pair = open_pair(stream);
  std::vector<std::string> hostile;
  std::mt19937 bytes(21);
  for (int i = 0; i < 200; ++i) {
    std::string d(bytes() % 1600, '\0');
    for (char& c : d) c = static_cast<char>(bytes() & 0xFF);
    hostile.push_back(std::move(d));
  }
  hostile.emplace_back(kMaxUdpPayloadBytes, '\xA5');
  hostile.push_back(encode_peregrine_command(peregrine_one_shot()));  // 12 bytes, not a packet
  hostile.emplace_back(12, '\0');
  hostile.emplace_back();
  // A packet that claims 373 pixels but is cut short; one of a 12-packet frame.
  const auto good = packetize_peregrine_frame(test_frame(128, 32, 5), stream);
  hostile.push_back(good[0].substr(0, 100));
  std::string wrong_count = good[1];
  wrong_count[7] = 12;
  hostile.push_back(wrong_count);
  send_all(pair.camera, hostile, pair.host.local());
  // The same from a stranger: rejected for where it came from.
  std::string error;
  std::optional<UdpSocket> stranger = UdpSocket::bind({"127.0.0.1", 0}, &error);
  ASSERT_TRUE(stranger.has_value()) << error;
  send_all(*stranger, good, pair.host.local());
  EXPECT_FALSE(pair.host.receive_frame(50, [] { return 0.0; }).has_value());
  const PeregrineHostStats& s = pair.host.stats();
  EXPECT_EQ(s.packets_received, hostile.size() + 11);
  // Random bytes might, in principle, parse as a packet; with this seed none does.
  EXPECT_EQ(s.packets_rejected, hostile.size() + 11);
  EXPECT_EQ(s.last_rejection, "datagram from " + stranger->local().text() + ", not the camera at " +
                                  pair.camera.local().text());
  EXPECT_EQ(s.frames_completed + s.frames_dropped, 0u);
  send_all(pair.camera, good, pair.host.local());
  const auto got = pair.host.receive_frame(1000, [] { return 0.0; });
  ASSERT_TRUE(got.has_value());
  expect_same_pixels(got->frame, codec_round_trip(test_frame(128, 32, 5), stream));
}

TEST(PeregrineHost, OpenRejectsImpossibleStreamsAndBusyPorts) {
  std::string error;
  const auto open_with = [&](PeregrineStreamConfig stream) {
    PeregrineHostConfig config;
    config.stream = stream;
    return PeregrineHost::open(config, &error).has_value();
  };
  EXPECT_FALSE(open_with({128, 32, 0}));
  EXPECT_EQ(error, "Peregrine host: packets per frame 0 is not 1..1024");
  EXPECT_FALSE(open_with({128, 32, 1025}));
  EXPECT_FALSE(open_with({128, 128, 1}));  // 16 + 4 * 16384 = 65552 bytes
  EXPECT_EQ(error,
            "Peregrine host: 16384 pixels per packet make a 65552-byte packet, over the 65507 "
            "bytes of a datagram");
  EXPECT_TRUE(open_with({128, 32, 1}));  // 16 + 4 * 4096 = 16400 bytes
  EXPECT_FALSE(open_with({4, 1, 3}));    // 2 + 2 + 0 pixels
  EXPECT_NE(error.find("last packet"), std::string::npos);
  EXPECT_FALSE(open_with({0, 32, 11}));
  std::optional<UdpSocket> busy = UdpSocket::bind({"127.0.0.1", 0}, &error);
  ASSERT_TRUE(busy.has_value());
  PeregrineHostConfig config;
  config.local = busy->local();
  EXPECT_FALSE(PeregrineHost::open(config, &error).has_value());
  EXPECT_EQ(error,
            "Peregrine host: cannot bind " + busy->local().text() + ": Address already in use");
}

}  // namespace peregrine_host_test
}  // namespace vtr
