#include "common/launch/domain_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

namespace mf::launch {

std::string DomainLock::path(uint32_t domain_id, const std::string& dir) {
  return dir + "/magfloor-domain-" + std::to_string(domain_id) + ".lock";
}

std::optional<DomainLock> DomainLock::acquire(uint32_t domain_id, const DomainOwner& me, const std::string& dir) {
  const std::string file = path(domain_id, dir);
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return std::nullopt;
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    return std::nullopt;
  }
  const std::string text = std::to_string(me.pid) + "\n" + me.installation + "\n" + me.config_file + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
    ::close(fd);
    return std::nullopt;
  }
  return DomainLock(fd);
}

std::optional<DomainOwner> DomainLock::owner(uint32_t domain_id, const std::string& dir) {
  std::ifstream in(path(domain_id, dir));
  DomainOwner o;
  std::string pid;
  if (!std::getline(in, pid) || !std::getline(in, o.installation)) return std::nullopt;
  std::getline(in, o.config_file);
  o.pid = std::atoi(pid.c_str());
  return o;
}

DomainLock::~DomainLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the flock
}

}  // namespace mf::launch
