#pragma once
// One stack per DDS domain on a host: `./magfloor up` holds an flock()ed file for its domain while it runs, so that
// a second launcher on the same domain refuses at once and names the one running. The lock goes with the process,
// SIGKILL included; the file stays, and names its last owner.
#include <cstdint>
#include <optional>
#include <string>

namespace mf::launch {

struct DomainOwner {
  int pid = 0;
  std::string installation;
  std::string config_file;
};

class DomainLock {
 public:
  // Takes the lock of `domain_id` in `dir`. Empty (check owner()) when another live process holds it.
  static std::optional<DomainLock> acquire(uint32_t domain_id, const DomainOwner& me, const std::string& dir = "/tmp");
  // Who holds (or last held) the lock of `domain_id`.
  static std::optional<DomainOwner> owner(uint32_t domain_id, const std::string& dir = "/tmp");

  DomainLock(DomainLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  DomainLock& operator=(DomainLock&&) = delete;
  DomainLock(const DomainLock&) = delete;
  ~DomainLock();

  static std::string path(uint32_t domain_id, const std::string& dir);

 private:
  explicit DomainLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace mf::launch
