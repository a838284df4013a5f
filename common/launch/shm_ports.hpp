#pragma once
// How MagFloor numbers the shared-memory ports of its participants on one host (common/dds/participant.cpp): a
// block of four per participant, kPortBlockBase + participant-in-process * kPortBlockStride + pid * 4 + role.
// Above every port Fast DDS numbers itself (those follow the UDP ports, below 65536), unique among live processes,
// and not used again by the next process. The stale-memory cleaner reads the owner's pid back from a port number.
#include <sys/types.h>

#include <cstdint>
#include <optional>

namespace mf::launch {

inline constexpr uint32_t kPortBlockBase = 0x40000000u;
inline constexpr uint32_t kPortBlockStride = 0x01000000u;  // four ports per pid, pid_max <= 2^22
// Participants 0..3 of a process, each with four stream-port attempts a block apart (participant.cpp).
inline constexpr uint64_t kProcessPortsEnd = kPortBlockBase + 16ull * kPortBlockStride;
enum ShmPortRole : uint32_t { kMetatrafficPort = 0, kUserPort = 1, kStreamPort = 2 };

inline uint32_t shm_port_block(pid_t pid, int participant_in_process) {
  return kPortBlockBase + static_cast<uint32_t>(participant_in_process) * kPortBlockStride + static_cast<uint32_t>(pid) * 4u;
}

// The process a port of this numbering belongs to; nullopt for a port Fast DDS numbered itself.
inline std::optional<pid_t> shm_port_owner(uint64_t port) {
  if (port < kPortBlockBase || port >= kProcessPortsEnd) return std::nullopt;
  return static_cast<pid_t>(((port - kPortBlockBase) % kPortBlockStride) / 4u);
}

}  // namespace mf::launch
