#pragma once
// Counts heap allocations made by this thread while a scope is armed (after Drake's LimitMalloc): a test wraps N
// cycles of a real-time path in it and asserts the count is zero. Link tests/support/allocation_counter.cpp into
// the test binary: it replaces malloc, calloc, realloc and the aligned allocators (operator new and Eigen's
// aligned_malloc both come down to them), so nothing that reaches the C heap goes unseen.
#include <cstddef>

namespace mf::testing {

class CountAllocations {
 public:
  CountAllocations();
  ~CountAllocations();
  size_t count() const;

 private:
  size_t start_;
};

}  // namespace mf::testing
