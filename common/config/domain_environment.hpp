#pragma once
// $MAGFLOOR_DOMAIN: the DDS domain a tool or `./magfloor up` uses when no --domain is given, over the
// installation's own (a test bed's or a second stack's domain for every command of a shell).
#include <cstdint>
#include <cstdlib>
#include <optional>

namespace mf::config {

inline std::optional<uint32_t> domain_from_environment() {
  const char* d = std::getenv("MAGFLOOR_DOMAIN");
  if (!d || !*d) return std::nullopt;
  return static_cast<uint32_t>(std::atoi(d));
}

}  // namespace mf::config
