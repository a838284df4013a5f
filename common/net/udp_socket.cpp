#include "common/net/udp_socket.hpp"

#include "common/net/port_reservation.hpp"

#include <chrono>
#include <thread>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace mf::net {
namespace {

sockaddr_in address_of(const std::string& address, uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  if (inet_pton(AF_INET, address.c_str(), &a.sin_addr) != 1)
    throw std::runtime_error("'" + address + "' is not an IPv4 address");
  return a;
}

int make_socket() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  return fd;
}

// " by pid 1234 (magfloor-sim)", and why a port may be taken by a process that never asked for it.
std::string held_by(uint16_t port) {
  std::string text;
  for (const std::string& h : udp_port_holders(port)) text += (text.empty() ? " by " : ", ") + h;
  if (const std::string risk = port_risk_warning(port); !risk.empty()) text += "; " + risk;
  return text;
}

}  // namespace

UdpSocket UdpSocket::bind(const std::string& address, uint16_t port) {
  UdpSocket s(make_socket());
  const sockaddr_in a = address_of(address, port);
  const int big = 1 << 20;  // room for bursts at 1 kHz
  ::setsockopt(s.fd_, SOL_SOCKET, SO_RCVBUF, &big, sizeof big);
  // A port still held is waited for up to 2 s: the same gateway restarted at once, its predecessor not yet gone.
  for (int attempt = 0; ::bind(s.fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0; ++attempt) {
    const int error = errno;
    if (error != EADDRINUSE || attempt == 20)
      throw std::runtime_error("cannot bind UDP " + address + ":" + std::to_string(port) + ": " + std::strerror(error) +
                               (error == EADDRINUSE ? " (for 2 s)" + held_by(port) : ""));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return s;
}

UdpSocket UdpSocket::connect(const std::string& address, uint16_t port) {
  UdpSocket s(make_socket());
  const sockaddr_in a = address_of(address, port);
  if (::connect(s.fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0)
    throw std::runtime_error("cannot address UDP " + address + ":" + std::to_string(port) + ": " + std::strerror(errno));
  return s;
}

UdpSocket::UdpSocket(UdpSocket&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
UdpSocket& UdpSocket::operator=(UdpSocket&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    o.fd_ = -1;
  }
  return *this;
}
UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

long UdpSocket::receive(uint8_t* buffer, size_t capacity, int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, timeout_ms);
  if (r == 0) return 0;
  if (r < 0) return errno == EINTR ? 0 : -1;
  // MSG_TRUNC: the datagram's real length even when it did not fit.
  const ssize_t n = ::recv(fd_, buffer, capacity, MSG_TRUNC);
  return n < 0 ? (errno == EAGAIN || errno == EINTR ? 0 : -1) : static_cast<long>(n);
}

bool UdpSocket::send(const uint8_t* data, size_t size) { return ::send(fd_, data, size, MSG_DONTWAIT) == static_cast<ssize_t>(size); }

uint16_t UdpSocket::local_port() const {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  return ntohs(a.sin_port);
}

}  // namespace mf::net
