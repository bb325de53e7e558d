// A byte stream over a tty for the vehicle link (interfaces/vehicle_link.h): a USB serial
// adapter, an Arduino-class motion controller (seed 000 Sec. 3.2) or a pseudo-terminal that
// stands in for one. POSIX only (termios, poll).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace vtr {

/// A byte stream over a tty (a USB serial adapter, an Arduino, or a pseudo-terminal): raw mode
/// (cfmakeraw), 8N1, no flow control, the given baud rate. Owns and closes its descriptor.
class SerialPort {
 public:
  /// Most bytes one read_some() returns.
  static constexpr std::size_t kReadChunkBytes = 4096;

  /// Opens `path` (O_RDWR | O_NOCTTY | O_CLOEXEC; O_NONBLOCK only while opening, so that a line
  /// without carrier does not block the open) and sets raw mode, 8N1, no flow control, CLOCAL at
  /// `baud` (one of the standard termios rates 9600, 19200, 38400, 57600, 115200, 230400, 460800,
  /// 500000, 576000, 921600 bit/s). nullopt with *error (if not null) naming the path and the
  /// errno text, or the unsupported rate, on failure.
  static std::optional<SerialPort> open(const std::string& path, int baud, std::string* error);

  /// Takes ownership of an open descriptor (e.g. a pty master) and sets raw mode (8N1, no flow
  /// control, its current rate kept) on it if it is a tty; a descriptor that refuses the setting
  /// is kept as it is. fd < 0 makes a closed port.
  explicit SerialPort(int fd);
  SerialPort(SerialPort&& other) noexcept;
  SerialPort& operator=(SerialPort&& other) noexcept;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;
  ~SerialPort();

  /// Writes every byte (blocking; retrying short writes and EINTR); false with *error (if not
  /// null) naming the errno text on failure.
  bool write_all(std::string_view bytes, std::string* error);

  /// Waits up to timeout_ms (>= 0; negative counts as 0) milliseconds for input; returns what is
  /// available (up to kReadChunkBytes bytes), "" on timeout. Sets *closed (if not null) to true
  /// when the other end hung up or the descriptor failed, else to false.
  std::string read_some(int timeout_ms, bool* closed = nullptr);

  /// The descriptor (-1 once moved from).
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

/// A pseudo-terminal pair (posix_openpt, grantpt, unlockpt, ptsname_r): the master as a
/// SerialPort and the slave's /dev/pts path, for tests and for a simulated serial line.
struct PseudoTerminal {
  SerialPort master;       ///< the master side, raw mode
  std::string slave_path;  ///< e.g. /dev/pts/3: open it with SerialPort::open
};

/// Opens a pseudo-terminal pair; nullopt with *error (if not null) naming the failing call and
/// its errno text.
std::optional<PseudoTerminal> open_pseudo_terminal(std::string* error);

}  // namespace vtr
