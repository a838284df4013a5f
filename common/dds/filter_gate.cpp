#include "common/dds/filter_gate.hpp"

#include <map>
#include <memory>
#include <mutex>

#include "common/dds/clock.hpp"

namespace mf::dds {

// Sequentially consistent on both sides (Dekker): a change that closes and then sees no write in flight, and a write
// that enters and then sees the gate open, cannot both go ahead.
void FilterGate::close() {
  closed_at_ns_.store(monotonic_ns());
  const int64_t until = monotonic_ns() + kGateDrainNs;
  while (writing_.load() > 0 && monotonic_ns() < until) {
  }
}

void FilterGate::open() { closed_at_ns_.store(0); }

bool FilterGate::enter() {
  writing_.fetch_add(1);
  const int64_t closed_at = closed_at_ns_.load();
  if (closed_at == 0 || monotonic_ns() - closed_at > kGateStaleNs) return true;
  writing_.fetch_sub(1);
  skipped_.fetch_add(1, std::memory_order_relaxed);
  return false;
}

void FilterGate::leave() { writing_.fetch_sub(1); }

FilterGate& filter_gate(const std::string& type_name) {
  static std::mutex mutex;
  // Never freed, not even at exit: Fast DDS may delete a filter (which holds its gate) after static destructors ran.
  static auto* gates = new std::map<std::string, std::unique_ptr<FilterGate>>();
  std::lock_guard lock(mutex);
  auto& gate = (*gates)[type_name];
  if (!gate) gate = std::make_unique<FilterGate>();
  return *gate;
}

}  // namespace mf::dds
