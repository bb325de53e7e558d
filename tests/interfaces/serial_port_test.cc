// SerialPort over a pseudo-terminal (interfaces/serial_port.h): raw 8N1 settings, every vehicle
// link message type master -> slave and slave -> master byte-exact (line-discipline bytes such
// as CR, LF, XON/XOFF, ^C and ^D included), hang-up, and the errors of open().
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <string>
#include <vector>

#include "interfaces/serial_port.h"
#include "interfaces/vehicle_link.h"

namespace vtr {
namespace serial_port_test {
namespace {

// Every message type; host_status and frame_skipped carry the bytes a cooked tty would eat or
// translate: CR 0x0D, LF 0x0A, XON 0x11, XOFF 0x13, ^C 0x03, ^D 0x04, ^Z 0x1A, DEL 0x7F.
std::vector<VehicleMessage> link_messages() {
  RobotCommandMessage rc{11, {0.5, -0.25, 1.0, 0.2}};
  RobotFeedbackMessage rf;
  rf.frame_sequence = 12;
  rf.feedback = {1.5, -0.1, 0.3, 2.0, -1.0, 0.7, 0.45, false, true, true, false};
  ReceiverCommandMessage qc{13, {1.25, -0.5, 0.0625}};
  ReceiverFeedbackMessage qf;
  qf.frame_sequence = 14;
  qf.stamp_s = 3.5;
  qf.p_probe_tip_N_m = {1, 2, 3};
  qf.v_N_mps = {4, 5, 6};
  qf.track_axis_N = {0, 0.6, 0.8};
  qf.reference_velocity_N_mps = {7, 8, 9};
  qf.p_NS_m = {10, 11, 12};
  qf.R_NS = {0, -1, 0, 1, 0, 0, 0, 0, 1};
  FrameClockMessage fc{15, 0.6};
  FrameSkippedMessage fs{0x0D0A1113, 1};
  HostStatusMessage hs{0x03041A7F, 0x0A0A0D0D, 0x13131111, 0xA50D0A03, 0x0D};
  EndOfRunMessage er{0};
  return {rc, rf, qc, qf, fc, fs, hs, er};
}

// Reads from `port` into a decoder until `count` messages or about 2 s (read_some <= 200 ms).
std::vector<VehicleMessage> receive(SerialPort& port, std::size_t count, std::string* raw) {
  VehicleLinkDecoder decoder;
  std::vector<VehicleMessage> got;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (got.size() < count && std::chrono::steady_clock::now() < deadline) {
    bool closed = false;
    const std::string chunk = port.read_some(100, &closed);
    EXPECT_FALSE(closed);
    if (closed) break;
    *raw += chunk;
    decoder.feed(chunk);
    while (auto m = decoder.next()) got.push_back(*m);
  }
  EXPECT_EQ(decoder.crc_errors(), 0u);
  EXPECT_EQ(decoder.bytes_skipped(), 0u);
  return got;
}

}  // namespace

TEST(SerialPort, PseudoTerminalCarriesEveryMessageBothWays) {
  std::string error;
  auto pty = open_pseudo_terminal(&error);
  ASSERT_TRUE(pty.has_value()) << error;
  EXPECT_EQ(pty->slave_path.rfind("/dev/pts/", 0), 0u) << pty->slave_path;
  auto slave = SerialPort::open(pty->slave_path, 115200, &error);
  ASSERT_TRUE(slave.has_value()) << error;

  // The slave's settings: raw, 8N1, no flow control, 115200 bit/s.
  termios tio{};
  ASSERT_EQ(::tcgetattr(slave->fd(), &tio), 0);
  EXPECT_EQ(tio.c_cflag & CSIZE, static_cast<tcflag_t>(CS8));
  EXPECT_EQ(tio.c_cflag & (PARENB | CSTOPB | CRTSCTS), 0u);
  EXPECT_NE(tio.c_cflag & CLOCAL, 0u);
  EXPECT_EQ(tio.c_lflag & (ICANON | ECHO | ISIG | IEXTEN), 0u);
  EXPECT_EQ(tio.c_iflag & (IXON | IXOFF | ICRNL | INLCR | IGNCR | ISTRIP), 0u);
  EXPECT_EQ(tio.c_oflag & OPOST, 0u);
  EXPECT_EQ(::cfgetospeed(&tio), static_cast<speed_t>(B115200));
  EXPECT_EQ(::cfgetispeed(&tio), static_cast<speed_t>(B115200));

  const auto messages = link_messages();
  std::string stream;
  for (const VehicleMessage& m : messages) stream += encode_vehicle_message(m);

  struct Direction {
    SerialPort* from;
    SerialPort* to;
    const char* name;
  };
  for (const Direction& d : {Direction{&pty->master, &*slave, "master -> slave"},
                             Direction{&*slave, &pty->master, "slave -> master"}}) {
    ASSERT_TRUE(d.from->write_all(stream, &error)) << d.name << ": " << error;
    std::string raw;
    const auto got = receive(*d.to, messages.size(), &raw);
    EXPECT_EQ(raw, stream) << d.name;  // byte-exact: no echo, no CR/LF translation
    ASSERT_EQ(got.size(), messages.size()) << d.name;
    for (std::size_t i = 0; i < got.size(); ++i)
      EXPECT_EQ(got[i], messages[i]) << d.name << ": " << vehicle_message_name(messages[i]);
    // Nothing more arrives (no echo of what the other side wrote).
    bool closed = false;
    EXPECT_EQ(d.from->read_some(50, &closed), "") << d.name;
    EXPECT_FALSE(closed);
  }

  // The slave hangs up: the master sees it within the bounded wait.
  *slave = SerialPort(-1);
  bool closed = false;
  for (int i = 0; i < 10 && !closed; ++i) EXPECT_EQ(pty->master.read_some(200, &closed), "");
  EXPECT_TRUE(closed);
}

TEST(SerialPort, OpenErrorsNameThePath) {
  std::string error;
  const std::string missing = "/nonexistent/vtr-serial-port-test";
  EXPECT_FALSE(SerialPort::open(missing, 115200, &error).has_value());
  EXPECT_NE(error.find(missing), std::string::npos) << error;
  EXPECT_NE(error.find(std::strerror(ENOENT)), std::string::npos) << error;

  error.clear();
  EXPECT_FALSE(SerialPort::open("/dev/null", 115200, &error).has_value());  // not a tty
  EXPECT_NE(error.find("/dev/null"), std::string::npos) << error;
  EXPECT_NE(error.find(std::strerror(ENOTTY)), std::string::npos) << error;

  error.clear();
  EXPECT_FALSE(SerialPort::open("/dev/ptmx", 12345, &error).has_value());
  EXPECT_NE(error.find("12345"), std::string::npos) << error;
  EXPECT_NE(error.find("/dev/ptmx"), std::string::npos) << error;
}

TEST(SerialPort, MovedFromPortIsClosedAndTimeoutReturnsNothing) {
  std::string error;
  auto pty = open_pseudo_terminal(&error);
  ASSERT_TRUE(pty.has_value()) << error;
  auto slave = SerialPort::open(pty->slave_path, 9600, &error);
  ASSERT_TRUE(slave.has_value()) << error;
  const int fd = slave->fd();
  ASSERT_GE(fd, 0);
  SerialPort moved(std::move(*slave));
  EXPECT_EQ(moved.fd(), fd);
  EXPECT_EQ(slave->fd(), -1);
  bool closed = false;
  EXPECT_EQ(slave->read_some(0, &closed), "");
  EXPECT_TRUE(closed);
  EXPECT_FALSE(slave->write_all("x", &error));
  // Nothing written: a timeout, not a hang-up.
  EXPECT_EQ(moved.read_some(20, &closed), "");
  EXPECT_FALSE(closed);
  termios tio{};
  ASSERT_EQ(::tcgetattr(moved.fd(), &tio), 0);
  EXPECT_EQ(::cfgetospeed(&tio), static_cast<speed_t>(B9600));
}

}  // namespace serial_port_test
}  // namespace vtr
