#include "interfaces/udp_socket.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <utility>

namespace vtr {
namespace {

std::string errno_text(int err) {
  return std::strerror(err);
}

}  // namespace

bool is_ipv4_address(const std::string& address) {
  in_addr parsed{};
  return inet_pton(AF_INET, address.c_str(), &parsed) == 1;
}

bool is_loopback_address(const std::string& address) {
  return address.rfind("127.", 0) == 0;
}

namespace {

/// Parses a dotted quad + port into a sockaddr_in; false if the address is not a dotted quad.
bool to_sockaddr(const UdpEndpoint& endpoint, sockaddr_in* out) {
  std::memset(out, 0, sizeof(*out));
  out->sin_family = AF_INET;
  out->sin_port = htons(endpoint.port);
  return inet_pton(AF_INET, endpoint.address.c_str(), &out->sin_addr) == 1;
}

UdpEndpoint from_sockaddr(const sockaddr_in& in) {
  char text[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &in.sin_addr, text, sizeof(text));
  return {text, ntohs(in.sin_port)};
}

/// Milliseconds left until deadline (rounded up), at least 0.
int remaining_ms(std::chrono::steady_clock::time_point deadline) {
  const auto left =
      std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
  return left.count() > 0 ? static_cast<int>(left.count()) : 0;
}

/// poll() for events on fd up to timeout_ms, retrying EINTR with the time left. True when ready.
bool wait_for(int fd, short events, int timeout_ms) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  int wait_ms = timeout_ms;
  for (;;) {
    pollfd p{fd, events, 0};
    const int n = ::poll(&p, 1, wait_ms);
    if (n > 0) return true;
    if (n == 0) return false;
    if (errno != EINTR) return false;
    wait_ms = remaining_ms(deadline);
  }
}

}  // namespace

std::string UdpEndpoint::text() const {
  return address + ":" + std::to_string(port);
}

std::optional<UdpSocket> UdpSocket::bind(const UdpEndpoint& local, std::string* error) {
  const auto fail = [&](const std::string& why) -> std::optional<UdpSocket> {
    if (error) *error = "cannot bind " + local.text() + ": " + why;
    return std::nullopt;
  };
  sockaddr_in addr{};
  if (!to_sockaddr(local, &addr)) return fail("\"" + local.address + "\" is not a dotted quad");
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) return fail(errno_text(errno));
  const int request = kReceiveBufferRequestBytes;
  // Best effort: the kernel clamps the request to net.core.rmem_max.
  (void)::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &request, sizeof(request));
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) != 0) {
    const int err = errno;
    ::close(fd);
    return fail(errno_text(err));
  }
  sockaddr_in bound{};
  socklen_t length = sizeof(bound);
  if (::getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &length) != 0) {
    const int err = errno;
    ::close(fd);
    return fail(errno_text(err));
  }
  return UdpSocket(fd, from_sockaddr(bound));
}

UdpSocket::UdpSocket(UdpSocket&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      local_(std::move(other.local_)),
      buffer_(std::move(other.buffer_)) {}

UdpSocket& UdpSocket::operator=(UdpSocket&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
    local_ = std::move(other.local_);
    buffer_ = std::move(other.buffer_);
  }
  return *this;
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

UdpEndpoint UdpSocket::local() const {
  return local_;
}

int UdpSocket::receive_buffer_bytes() const {
  int value = 0;
  socklen_t length = sizeof(value);
  if (fd_ < 0 || ::getsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &value, &length) != 0) return 0;
  return value;
}

bool UdpSocket::send_to(std::string_view payload, const UdpEndpoint& to, std::string* error) {
  const auto fail = [&](const std::string& why) {
    if (error)
      *error =
          "cannot send " + std::to_string(payload.size()) + " bytes to " + to.text() + ": " + why;
    return false;
  };
  if (fd_ < 0) return fail("socket is closed");
  if (payload.size() > kMaxUdpPayloadBytes) return fail("a UDP datagram holds at most 65507 bytes");
  sockaddr_in addr{};
  if (!to_sockaddr(to, &addr)) return fail("\"" + to.address + "\" is not a dotted quad");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
  for (;;) {
    const ssize_t n = ::sendto(fd_, payload.data(), payload.size(), 0,
                               reinterpret_cast<const sockaddr*>(&addr), sizeof(addr));
    if (n >= 0) return true;
    const int err = errno;
    if (err == EINTR) continue;
    if ((err == EAGAIN || err == EWOULDBLOCK || err == ENOBUFS) &&
        wait_for(fd_, POLLOUT, remaining_ms(deadline)) && remaining_ms(deadline) > 0)
      continue;
    return fail(errno_text(err));
  }
}

std::optional<std::string> UdpSocket::receive(int timeout_ms, UdpEndpoint* from) {
  if (fd_ < 0) return std::nullopt;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms > 0 ? timeout_ms : 0);
  if (buffer_.size() < kMaxUdpPayloadBytes + 1) buffer_.resize(kMaxUdpPayloadBytes + 1);
  for (;;) {
    sockaddr_in sender{};
    socklen_t length = sizeof(sender);
    const ssize_t n = ::recvfrom(fd_, buffer_.data(), buffer_.size(), 0,
                                 reinterpret_cast<sockaddr*>(&sender), &length);
    if (n >= 0) {
      if (from) *from = from_sockaddr(sender);
      return std::string(buffer_.data(), static_cast<std::size_t>(n));
    }
    const int err = errno;
    // EINTR: retry. ECONNREFUSED (an ICMP error queued by an earlier send): not a datagram; read
    // on. EAGAIN: nothing queued yet, wait for the time left.
    if (err == EINTR || err == ECONNREFUSED) continue;
    if (err != EAGAIN && err != EWOULDBLOCK) return std::nullopt;
    const int left = remaining_ms(deadline);
    if (left <= 0 || !wait_for(fd_, POLLIN, left)) return std::nullopt;
  }
}

}  // namespace vtr
