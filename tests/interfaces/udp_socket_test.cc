// UdpSocket (interfaces/udp_socket.h) on loopback with OS-chosen ports: round trips, the 65507
// byte limit, timeouts, bind errors naming the address, the receive buffer a frame needs.
#include "interfaces/udp_socket.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace vtr {
namespace udp_socket_test {

UdpSocket bound() {
  std::string error;
  std::optional<UdpSocket> s = UdpSocket::bind({"127.0.0.1", 0}, &error);
  if (!s) ADD_FAILURE() << error;
  return std::move(*s);
}

TEST(UdpSocket, OsChosenPortsRoundTripDatagramsWithTheSender) {
  UdpSocket a = bound();
  UdpSocket b = bound();
  EXPECT_EQ(a.local().address, "127.0.0.1");
  EXPECT_NE(a.local().port, 0);
  EXPECT_NE(a.local().port, b.local().port);
  EXPECT_GE(a.fd(), 0);
  std::string error;
  ASSERT_TRUE(a.send_to("hello", b.local(), &error)) << error;
  UdpEndpoint from;
  const std::optional<std::string> got = b.receive(1000, &from);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(*got, "hello");
  EXPECT_EQ(from, a.local());
  EXPECT_EQ(from.text(), "127.0.0.1:" + std::to_string(a.local().port));
  // Empty datagrams and embedded NULs are datagrams like any other.
  ASSERT_TRUE(a.send_to("", b.local(), &error)) << error;
  ASSERT_TRUE(a.send_to(std::string("a\0b", 3), b.local(), &error)) << error;
  EXPECT_EQ(b.receive(1000), std::string());
  EXPECT_EQ(b.receive(1000), std::string("a\0b", 3));
}

TEST(UdpSocket, LargestDatagramIs65507Bytes) {
  UdpSocket a = bound();
  UdpSocket b = bound();
  std::string big(kMaxUdpPayloadBytes, '\0');
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>((i * 7919) & 0xFF);
  std::string error;
  ASSERT_TRUE(a.send_to(big, b.local(), &error)) << error;
  EXPECT_EQ(b.receive(1000), big);
  EXPECT_FALSE(a.send_to(big + "x", b.local(), &error));
  EXPECT_NE(error.find("65507"), std::string::npos) << error;
  EXPECT_NE(error.find("65508 bytes"), std::string::npos) << error;
}

TEST(UdpSocket, ReceiveTimesOutWithNothing) {
  UdpSocket a = bound();
  EXPECT_FALSE(a.receive(0).has_value());
  EXPECT_FALSE(a.receive(15).has_value());
}

TEST(UdpSocket, BindingAPortInUseNamesIt) {
  UdpSocket a = bound();
  std::string error;
  EXPECT_FALSE(UdpSocket::bind(a.local(), &error).has_value());
  EXPECT_EQ(error, "cannot bind " + a.local().text() + ": Address already in use");
}

TEST(UdpSocket, AddressesMustBeDottedQuads) {
  std::string error;
  EXPECT_FALSE(UdpSocket::bind({"localhost", 0}, &error).has_value());
  EXPECT_EQ(error, "cannot bind localhost:0: \"localhost\" is not a dotted quad");
  EXPECT_FALSE(UdpSocket::bind({"256.0.0.1", 0}, &error).has_value());
  EXPECT_NE(error.find("not a dotted quad"), std::string::npos);
  UdpSocket a = bound();
  EXPECT_FALSE(a.send_to("x", {"127.0.0", 9}, &error));
  EXPECT_EQ(error, "cannot send 1 bytes to 127.0.0:9: \"127.0.0\" is not a dotted quad");
}

TEST(UdpSocket, ReceiveBufferHoldsA128x128FrameOf11Packets) {
  UdpSocket a = bound();
  UdpSocket b = bound();
  // Linux grants min(request, net.core.rmem_max) and reports twice that (socket(7)).
  long rmem_max = 0;
  std::ifstream("/proc/sys/net/core/rmem_max") >> rmem_max;
  if (rmem_max > 0) {
    EXPECT_EQ(b.receive_buffer_bytes(),
              2 * std::min<long>(UdpSocket::kReceiveBufferRequestBytes, rmem_max));
  }
  // 128 x 128 pixels in 11 packets: 1490 pixels, 16 + 4 * 1490 = 5976 bytes each. All 11 sent
  // before any is read arrive, in order.
  std::vector<std::string> packets;
  for (int p = 0; p < 11; ++p) packets.emplace_back(5976, static_cast<char>('A' + p));
  std::string error;
  for (const std::string& p : packets) ASSERT_TRUE(a.send_to(p, b.local(), &error)) << error;
  for (const std::string& p : packets) EXPECT_EQ(b.receive(1000), p);
  EXPECT_FALSE(b.receive(0).has_value());
}

TEST(UdpSocket, MovingKeepsTheDescriptor) {
  UdpSocket a = bound();
  UdpSocket b = bound();
  const int fd = a.fd();
  const UdpEndpoint where = a.local();
  UdpSocket c(std::move(a));
  EXPECT_EQ(a.fd(), -1);  // NOLINT(bugprone-use-after-move): moved-from state is specified
  EXPECT_EQ(c.fd(), fd);
  EXPECT_EQ(c.local(), where);
  std::string error;
  EXPECT_FALSE(a.send_to("x", b.local(), &error));  // NOLINT(bugprone-use-after-move)
  EXPECT_FALSE(a.receive(0).has_value());           // NOLINT(bugprone-use-after-move)
  b = std::move(c);
  EXPECT_EQ(b.fd(), fd);
  UdpSocket d = bound();
  ASSERT_TRUE(d.send_to("moved", where, &error)) << error;
  EXPECT_EQ(b.receive(1000), "moved");
}

}  // namespace udp_socket_test
}  // namespace vtr
