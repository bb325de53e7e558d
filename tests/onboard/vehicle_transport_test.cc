// onboard/vehicle_transport.h: the vehicle link's bytes over UDP (a test socket plays the vehicle;
// a third socket's datagrams are not the vehicle's) and over a serial line (a pseudo-terminal's
// slave as the device, its master as the vehicle), and the errors of open_vehicle_transport.
// Loopback only, OS-chosen ports, every wait bounded.
#include "onboard/vehicle_transport.h"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

#include "interfaces/serial_port.h"
#include "interfaces/udp_socket.h"
#include "interfaces/vehicle_link.h"

namespace vtr {
namespace vehicle_transport_test {

UdpSocket bind_loopback() {
  std::string error;
  std::optional<UdpSocket> s = UdpSocket::bind({"127.0.0.1", 0}, &error);
  if (!s) throw std::runtime_error(error);
  return std::move(*s);
}

// Receives from the transport until `want` bytes arrived or about 2 s passed.
std::string receive_bytes(VehicleTransport& transport, std::size_t want) {
  std::string got;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (got.size() < want && std::chrono::steady_clock::now() < deadline) {
    bool closed = true;
    got += transport.receive(50, &closed);
    EXPECT_FALSE(closed);
  }
  return got;
}

// Reads the pty master until `count` messages decoded or about 2 s passed.
std::vector<VehicleMessage> read_messages(SerialPort& port, std::size_t count) {
  VehicleLinkDecoder decoder;
  std::vector<VehicleMessage> got;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (got.size() < count && std::chrono::steady_clock::now() < deadline) {
    decoder.feed(port.read_some(50));
    while (std::optional<VehicleMessage> m = decoder.next()) got.push_back(*m);
  }
  EXPECT_EQ(decoder.crc_errors() + decoder.malformed() + decoder.bytes_skipped(), 0u);
  return got;
}

TEST(VehicleTransport, UdpCarriesBytesBothWaysAndIgnoresOtherSenders) {
  UdpSocket vehicle = bind_loopback();
  OnboardVehicleConfig config;
  config.link = "udp";
  config.address = vehicle.local();
  std::unique_ptr<VehicleTransport> transport = open_vehicle_transport(config);
  EXPECT_EQ(transport->describe(), "udp 127.0.0.1:" + std::to_string(vehicle.local().port));

  // Onboard -> vehicle: one datagram each, bytes unchanged (a 0 byte and 0xA5 included).
  const std::string first("\xA5\x00\x07hello\xFF", 9);
  const std::string second = encode_vehicle_message(EndOfRunMessage{1});
  std::string error;
  ASSERT_TRUE(transport->send(first, &error)) << error;
  ASSERT_TRUE(transport->send(second, &error)) << error;
  UdpEndpoint onboard;
  EXPECT_EQ(vehicle.receive(2000, &onboard), first);
  EXPECT_EQ(vehicle.receive(2000), second);
  EXPECT_EQ(onboard.address, "127.0.0.1");  // a loopback vehicle: the transport binds loopback
  EXPECT_NE(onboard.port, 0);

  // Vehicle -> onboard.
  const std::string reply = encode_vehicle_message(FrameClockMessage{42, 4.25});
  ASSERT_TRUE(vehicle.send_to(reply, onboard, &error)) << error;
  EXPECT_EQ(receive_bytes(*transport, reply.size()), reply);

  // A third socket's datagrams are dropped: alone they give a timeout, and before a vehicle
  // datagram they are skipped.
  UdpSocket stranger = bind_loopback();
  ASSERT_TRUE(stranger.send_to("not the vehicle", onboard, &error)) << error;
  bool closed = true;
  EXPECT_EQ(transport->receive(100, &closed), "");
  EXPECT_FALSE(closed);
  ASSERT_TRUE(stranger.send_to("still not", onboard, &error)) << error;
  ASSERT_TRUE(vehicle.send_to("from the vehicle", onboard, &error)) << error;
  EXPECT_EQ(receive_bytes(*transport, 16), "from the vehicle");
  EXPECT_EQ(transport->receive(20, nullptr), "");  // nothing else is waiting
}

TEST(VehicleTransport, SerialOverAPseudoTerminalCarriesFramedMessagesBothWays) {
  std::string error;
  std::optional<PseudoTerminal> pty = open_pseudo_terminal(&error);
  ASSERT_TRUE(pty.has_value()) << error;
  OnboardVehicleConfig config;
  config.link = "serial";
  config.device = pty->slave_path;
  config.baud = 57600;
  std::unique_ptr<VehicleTransport> transport = open_vehicle_transport(config);
  EXPECT_EQ(transport->describe(), "serial " + pty->slave_path + " at 57600");

  // Onboard -> vehicle: a status and a command in one write (as the host sends them), decoded on
  // the master side bit for bit (CR, LF, XON and ^C bytes in the fields survive raw mode).
  const HostStatusMessage status{0x0D0A1103, 7, 0, 3, 2};
  const RobotCommandMessage command{0x0A0D, {0.5, -0.125, -0.0, 1.0 / 3.0}};
  ASSERT_TRUE(
      transport->send(encode_vehicle_message(status) + encode_vehicle_message(command), &error))
      << error;
  const std::vector<VehicleMessage> at_vehicle = read_messages(pty->master, 2);
  ASSERT_EQ(at_vehicle.size(), 2u);
  EXPECT_EQ(std::get<HostStatusMessage>(at_vehicle[0]), status);
  const auto& got_command = std::get<RobotCommandMessage>(at_vehicle[1]);
  EXPECT_EQ(got_command, command);
  EXPECT_TRUE(std::signbit(got_command.command.turret_angle_rad));  // -0.0 crossed exactly

  // Vehicle -> onboard: frame clock and feedback, written byte by byte.
  RobotFeedbackMessage feedback;
  feedback.frame_sequence = 9;
  feedback.feedback = {0.9, 0.1, 0.2, 3.0, -0.5, 0.05, 0.3, true, false, false, true};
  const std::string bytes =
      encode_vehicle_message(FrameClockMessage{9, 0.9}) + encode_vehicle_message(feedback);
  for (char c : bytes) ASSERT_TRUE(pty->master.write_all(std::string(1, c), &error)) << error;
  const std::string got = receive_bytes(*transport, bytes.size());
  EXPECT_EQ(got, bytes);
  VehicleLinkDecoder decoder;
  decoder.feed(got);
  const std::optional<VehicleMessage> clock = decoder.next();
  const std::optional<VehicleMessage> fb = decoder.next();
  ASSERT_TRUE(clock.has_value() && fb.has_value());
  EXPECT_EQ(std::get<FrameClockMessage>(*clock), (FrameClockMessage{9, 0.9}));
  EXPECT_EQ(std::get<RobotFeedbackMessage>(*fb), feedback);
}

TEST(VehicleTransport, SerialHangUpIsReportedAsClosed) {
  std::string error;
  std::optional<PseudoTerminal> pty = open_pseudo_terminal(&error);
  ASSERT_TRUE(pty.has_value()) << error;
  OnboardVehicleConfig config;
  config.link = "serial";
  config.device = pty->slave_path;
  std::unique_ptr<VehicleTransport> transport = open_vehicle_transport(config);
  pty->master = SerialPort(-1);  // the vehicle end goes away
  bool closed = false;
  for (int i = 0; i < 20 && !closed; ++i) transport->receive(50, &closed);
  EXPECT_TRUE(closed);
}

TEST(VehicleTransport, AMissingDeviceThrowsNamingThePath) {
  OnboardVehicleConfig config;
  config.link = "serial";
  config.device = "/dev/vtr-no-such-tty-h21";
  try {
    open_vehicle_transport(config);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/vtr-no-such-tty-h21"), std::string::npos)
        << e.what();
  }
  // An unsupported baud rate on a device that exists fails too, naming the rate.
  std::string error;
  std::optional<PseudoTerminal> pty = open_pseudo_terminal(&error);
  ASSERT_TRUE(pty.has_value()) << error;
  config.device = pty->slave_path;
  config.baud = 12345;
  try {
    open_vehicle_transport(config);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("12345"), std::string::npos) << e.what();
  }
}

TEST(VehicleTransport, AnAddressThatIsNotADottedQuadStillOpensButCannotSend) {
  // The local socket binds 0.0.0.0 for a non-loopback vehicle; a malformed address is refused
  // when sending, with an error, not a crash.
  OnboardVehicleConfig config;
  config.address = {"not-an-address", 4952};
  std::unique_ptr<VehicleTransport> transport = open_vehicle_transport(config);
  std::string error;
  EXPECT_FALSE(transport->send("x", &error));
  EXPECT_NE(error.find("\"not-an-address\" is not a dotted quad"), std::string::npos) << error;
}

}  // namespace vehicle_transport_test
}  // namespace vtr
