#include "interfaces/serial_port.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <utility>

namespace vtr {
namespace {

std::optional<speed_t> termios_speed(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 500000:
      return B500000;
    case 576000:
      return B576000;
    case 921600:
      return B921600;
    default:
      return std::nullopt;
  }
}

std::string errno_text(int err) {
  return std::strerror(err);
}

void set_error(std::string* error, std::string text) {
  if (error) *error = std::move(text);
}

// Raw mode (cfmakeraw: no echo, no line editing, no character translation, 8 bits), one stop
// bit, no parity, no hardware or software flow control, modem lines ignored. `speed` nullopt
// keeps the current rate. Returns the failing call's name, or nullptr.
const char* make_raw(int fd, std::optional<speed_t> speed) {
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) return "tcgetattr";
  ::cfmakeraw(&tio);
  tio.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | CSTOPB | CRTSCTS);
  tio.c_cflag |= CS8 | CLOCAL | CREAD;
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 1;  // read() after poll() returns what is there, at least one byte
  tio.c_cc[VTIME] = 0;
  if (speed && (::cfsetispeed(&tio, *speed) != 0 || ::cfsetospeed(&tio, *speed) != 0))
    return "cfsetspeed";
  if (::tcsetattr(fd, TCSANOW, &tio) != 0) return "tcsetattr";
  // tcsetattr succeeds when any of the changes was made: check the ones that matter.
  termios got{};
  if (::tcgetattr(fd, &got) != 0) return "tcgetattr";
  if ((got.c_cflag & (CSIZE | PARENB | CSTOPB | CRTSCTS)) != CS8 ||
      (got.c_lflag & (ICANON | ECHO | ISIG)) != 0 || (got.c_oflag & OPOST) != 0 ||
      (speed && (::cfgetospeed(&got) != *speed || ::cfgetispeed(&got) != *speed))) {
    errno = EINVAL;
    return "tcsetattr (the settings did not take)";
  }
  return nullptr;
}

}  // namespace

std::optional<SerialPort> SerialPort::open(const std::string& path, int baud, std::string* error) {
  const std::optional<speed_t> speed = termios_speed(baud);
  if (!speed) {
    set_error(error, "serial port " + path + ": unsupported baud rate " + std::to_string(baud) +
                         " (9600, 19200, 38400, 57600, 115200, 230400, 460800, 500000, 576000 "
                         "or 921600)");
    return std::nullopt;
  }
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    set_error(error, "cannot open serial port " + path + ": " + errno_text(errno));
    return std::nullopt;
  }
  SerialPort port(-1);
  port.fd_ = fd;  // closes it on every return below
  if (const char* failed = make_raw(fd, speed)) {
    set_error(error, "serial port " + path + ": " + failed + ": " + errno_text(errno));
    return std::nullopt;
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0) {
    set_error(error, "serial port " + path + ": fcntl: " + errno_text(errno));
    return std::nullopt;
  }
  return port;
}

SerialPort::SerialPort(int fd) : fd_(fd) {
  if (fd_ >= 0 && ::isatty(fd_)) (void)make_raw(fd_, std::nullopt);
}

SerialPort::SerialPort(SerialPort&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

SerialPort& SerialPort::operator=(SerialPort&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

bool SerialPort::write_all(std::string_view bytes, std::string* error) {
  if (fd_ < 0) {
    set_error(error, "serial port write: the port is closed");
    return false;
  }
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {  // a non-blocking descriptor
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, -1) < 0 && errno != EINTR) {
        set_error(error, "serial port poll: " + errno_text(errno));
        return false;
      }
      continue;
    }
    set_error(error, "serial port write: " + (n < 0 ? errno_text(errno) : "wrote nothing"));
    return false;
  }
  return true;
}

std::string SerialPort::read_some(int timeout_ms, bool* closed) {
  if (closed) *closed = false;
  if (fd_ < 0) {
    if (closed) *closed = true;
    return "";
  }
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms < 0 ? 0 : timeout_ms);
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::max<long long>(0, left.count())));
    if (ready < 0) {
      if (errno == EINTR) continue;
      if (closed) *closed = true;
      return "";
    }
    if (ready == 0) return "";
    if ((p.revents & POLLIN) == 0) {  // POLLHUP / POLLERR / POLLNVAL and nothing to read
      if (closed) *closed = true;
      return "";
    }
    std::string out(kReadChunkBytes, '\0');
    const ssize_t n = ::read(fd_, out.data(), out.size());
    if (n > 0) {
      out.resize(static_cast<std::size_t>(n));
      return out;
    }
    if (n < 0 && (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK)) continue;
    // 0: end of file; EIO: a pty whose other side was closed.
    if (closed) *closed = true;
    return "";
  }
}

std::optional<PseudoTerminal> open_pseudo_terminal(std::string* error) {
  const int fd = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    set_error(error, "pseudo-terminal: posix_openpt: " + errno_text(errno));
    return std::nullopt;
  }
  SerialPort master(fd);
  if (::grantpt(fd) != 0) {
    set_error(error, "pseudo-terminal: grantpt: " + errno_text(errno));
    return std::nullopt;
  }
  if (::unlockpt(fd) != 0) {
    set_error(error, "pseudo-terminal: unlockpt: " + errno_text(errno));
    return std::nullopt;
  }
  char name[128] = {};
  if (const int err = ::ptsname_r(fd, name, sizeof name); err != 0) {
    set_error(error, "pseudo-terminal: ptsname_r: " + errno_text(err));
    return std::nullopt;
  }
  return PseudoTerminal{std::move(master), name};
}

}  // namespace vtr
