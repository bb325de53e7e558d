// IPv4 UDP sockets for the flight side's sensor links (the Peregrine's UDP protocol, seed 002
// Sec. 3.2): bound, non-blocking descriptors with poll() timeouts. POSIX only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vtr {

/// Largest UDP payload over IPv4: 65535 - 8 (UDP header) - 20 (IP header) bytes.
inline constexpr std::size_t kMaxUdpPayloadBytes = 65507;

/// True when `address` is an IPv4 dotted quad ("127.0.0.1"; inet_pton).
bool is_ipv4_address(const std::string& address);

/// True when `address` is in 127.0.0.0/8 (this machine).
bool is_loopback_address(const std::string& address);

/// An IPv4 UDP address, dotted quad + port.
struct UdpEndpoint {
  std::string address = "127.0.0.1";  ///< dotted quad, e.g. "127.0.0.1" or "0.0.0.0" (any)
  std::uint16_t port = 0;             ///< UDP port (0 when binding: the OS chooses)
  /// "127.0.0.1:4950".
  std::string text() const;
  bool operator==(const UdpEndpoint&) const = default;
};

/// A bound UDP socket (non-blocking I/O with poll timeouts). Owns its descriptor; movable.
class UdpSocket {
 public:
  /// Receive buffer requested at bind, bytes (the kernel may clamp it to net.core.rmem_max).
  static constexpr int kReceiveBufferRequestBytes = 4 << 20;

  /// Binds to local (port 0 = the OS chooses). nullopt with *error ("cannot bind 127.0.0.1:4950:
  /// Address already in use") on failure; an address that is not a dotted quad is an error too.
  static std::optional<UdpSocket> bind(const UdpEndpoint& local, std::string* error);

  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  ~UdpSocket();

  /// The bound address and port.
  UdpEndpoint local() const;
  /// Sends one datagram (<= 65507 bytes). false with *error on failure (ECONNREFUSED from a
  /// previous send to a closed port is not an error worth failing on: report it, caller decides).
  /// A full send buffer is waited on for up to 100 ms.
  bool send_to(std::string_view payload, const UdpEndpoint& to, std::string* error);
  /// Waits up to timeout_ms (0 = don't wait) for one datagram; nullopt on timeout. from = sender.
  std::optional<std::string> receive(int timeout_ms, UdpEndpoint* from = nullptr);
  /// The descriptor (-1 once moved from).
  int fd() const { return fd_; }
  /// The receive buffer the kernel granted, bytes (Linux reports twice the usable size).
  int receive_buffer_bytes() const;

 private:
  UdpSocket(int fd, UdpEndpoint local) : fd_(fd), local_(std::move(local)) {}
  int fd_ = -1;
  UdpEndpoint local_;
  std::vector<char> buffer_;  ///< receive buffer, one datagram + 1 byte, reused
};

}  // namespace vtr
