#include "tests/support/allocation_counter.hpp"

#include <cstdlib>
#include <new>

namespace {
thread_local bool g_armed = false;
thread_local size_t g_count = 0;

void* counted(size_t n) {
  if (g_armed) ++g_count;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(size_t n) { return counted(n); }
void* operator new[](size_t n) { return counted(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t) noexcept { std::free(p); }
void operator delete[](void* p, size_t) noexcept { std::free(p); }

namespace mf::testing {

CountAllocations::CountAllocations() : start_(g_count) { g_armed = true; }
CountAllocations::~CountAllocations() { g_armed = false; }
size_t CountAllocations::count() const { return g_count - start_; }

}  // namespace mf::testing
