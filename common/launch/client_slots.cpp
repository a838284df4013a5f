#include "common/launch/client_slots.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <string_view>

#include "common/launch/stale_shm.hpp"

namespace mf::launch {
namespace {

constexpr std::string_view kClean = "clean\n";
constexpr std::string_view kBusy = "busy\n";

std::string read_all(int fd) {
  char buf[64];
  const ssize_t n = ::pread(fd, buf, sizeof buf, 0);
  return n > 0 ? std::string(buf, static_cast<size_t>(n)) : std::string();
}

bool write_all(int fd, std::string_view text) {
  return ::ftruncate(fd, 0) == 0 && ::pwrite(fd, text.data(), text.size(), 0) == static_cast<ssize_t>(text.size());
}

// A locked slot file's state: fresh (empty: never used), clean, or busy (its last holder did not end cleanly).
bool usable(int fd) {
  const std::string s = read_all(fd);
  return s.empty() || s == kClean;
}

}  // namespace

std::string ClientSlot::path(uint32_t domain, int slot, const std::string& dir) {
  return dir + "/magfloor-client-d" + std::to_string(domain) + "-" + std::to_string(slot) + ".lock";
}

std::optional<ClientSlot> ClientSlot::take(uint32_t domain, const std::string& dir) {
  for (int slot = 0; slot < kClientSlotsPerDomain; ++slot) {
    const int fd = ::open(path(domain, slot, dir).c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) return std::nullopt;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0 && usable(fd) && write_all(fd, kBusy)) return ClientSlot(fd, slot, domain);
    ::close(fd);
  }
  return std::nullopt;
}

ClientSlot& ClientSlot::operator=(ClientSlot&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    slot_ = other.slot_;
    domain_ = other.domain_;
    other.fd_ = -1;
  }
  return *this;
}

ClientSlot::~ClientSlot() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the flock
}

void ClientSlot::release_clean() {
  if (fd_ < 0) return;
  write_all(fd_, kClean);
  ::close(fd_);
  fd_ = -1;
}

int reset_abandoned_client_slots(uint32_t domain, const std::string& dir, const std::string& shm_dir) {
  int freed = 0;
  for (int slot = 0; slot < kClientSlotsPerDomain; ++slot) {
    const int fd = ::open(ClientSlot::path(domain, slot, dir).c_str(), O_RDWR | O_CLOEXEC);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0 && !usable(fd)) {
      ShmCleanReport removed;
      const uint32_t block = ClientSlot::port_block(domain, slot);
      for (uint32_t port = block; port < block + 4; ++port) remove_shared_memory_port(shm_dir, port, removed);
      if (write_all(fd, kClean)) ++freed;
    }
    ::close(fd);
  }
  return freed;
}

}  // namespace mf::launch
