#pragma once
// Shared-memory port numbers for the tools that join a domain and leave it again (the spy, the recorder, ctl): a
// small pool of slots per DDS domain, instead of ports numbered by the process (shm_ports.hpp). Fast DDS 2.9 keeps
// every port it once wrote to mapped, so each tool run with ports of its own left ~100 kB in every service for
// good (measured: +1.3 MB per service in two minutes of the soak's diagnostics rounds). A tool that takes a slot
// uses the same two ports as the tool before it, and a service's map stops growing once it has seen the pool.
//
// A slot is held by a flock on /tmp/magfloor-client-d<domain>-<slot>.lock for the tool's life. A tool that ends
// cleanly marks its slot clean. A slot left busy by a killed tool is not taken again: the services still map its
// dead ports, which Fast DDS 2.9 marks "not ok" and never sends to again, so a tool on those numbers would hear
// nothing. The launcher, starting a stack of that domain (no service maps anything yet), frees such slots and
// removes their ports (reset_abandoned_client_slots).
#include <cstdint>
#include <optional>
#include <string>

namespace mf::launch {

inline constexpr uint32_t kClientPortBase = 0x60000000u;  // above every port numbered by a process
inline constexpr int kClientSlotsPerDomain = 16;

class ClientSlot {
 public:
  // The lowest slot of `domain` that is neither held nor abandoned; empty when there is none (the caller then
  // numbers its ports by its process, as a service does).
  static std::optional<ClientSlot> take(uint32_t domain, const std::string& dir = "/tmp");
  // The first of the slot's four ports (metatraffic, user, stream: shm_ports.hpp's roles).
  static uint32_t port_block(uint32_t domain, int slot) {
    return kClientPortBase + (domain * static_cast<uint32_t>(kClientSlotsPerDomain) + static_cast<uint32_t>(slot)) * 4u;
  }
  static std::string path(uint32_t domain, int slot, const std::string& dir);

  ClientSlot(ClientSlot&& other) noexcept : fd_(other.fd_), slot_(other.slot_), domain_(other.domain_) { other.fd_ = -1; }
  ClientSlot& operator=(ClientSlot&& other) noexcept;
  ClientSlot(const ClientSlot&) = delete;
  ~ClientSlot();  // unlocks; the slot stays busy (abandoned) unless release_clean() ran

  int slot() const { return slot_; }
  uint32_t port_block() const { return port_block(domain_, slot_); }
  // After the participant on these ports is deleted: the next tool may take them.
  void release_clean();

 private:
  ClientSlot(int fd, int slot, uint32_t domain) : fd_(fd), slot_(slot), domain_(domain) {}
  int fd_ = -1;
  int slot_ = 0;
  uint32_t domain_ = 0;
};

// Frees `domain`'s abandoned slots that no live tool holds, and removes their shared-memory ports from `shm_dir`.
// Only while no service of the domain runs (the launcher, under its DomainLock). Returns how many it freed.
int reset_abandoned_client_slots(uint32_t domain, const std::string& dir = "/tmp",
                                 const std::string& shm_dir = "/dev/shm");

}  // namespace mf::launch
