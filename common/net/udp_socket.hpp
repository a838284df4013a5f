#pragma once
// A UDP socket for the sensor links (Vicon object stream, laser frames): bound to a local address for the
// gateways, or connected to a destination for the simulator. Throws std::runtime_error at start-up (a port in
// use, a bad address); afterwards send and receive return codes and never throw.
#include <cstddef>
#include <cstdint>
#include <string>

namespace mf::net {

class UdpSocket {
 public:
  // Receiver: bound to address:port (port 0: any free port, see local_port()).
  static UdpSocket bind(const std::string& address, uint16_t port);
  // Sender: to address:port.
  static UdpSocket connect(const std::string& address, uint16_t port);
  UdpSocket(UdpSocket&& o) noexcept;
  UdpSocket& operator=(UdpSocket&& o) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  ~UdpSocket();

  // Waits up to timeout_ms for one datagram; its length, 0 on timeout, -1 on error. A datagram longer than
  // `capacity` is reported with its true length (> capacity) and its bytes cut: the caller refuses it.
  long receive(uint8_t* buffer, size_t capacity, int timeout_ms);
  bool send(const uint8_t* data, size_t size);
  uint16_t local_port() const;

 private:
  explicit UdpSocket(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace mf::net
