#include "tests/support/allocation_counter.hpp"

#include <cerrno>
#include <cstdlib>

// glibc's own allocator, which the replacements below hand every request to.
extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);
void __libc_free(void*);
}

namespace {
// Constant-initialised thread-local storage: reading it never allocates (it is in the static TLS block).
thread_local bool g_armed = false;
thread_local size_t g_count = 0;

inline void note() {
  if (g_armed) ++g_count;
}
}  // namespace

extern "C" {
void* malloc(size_t n) {
  note();
  return __libc_malloc(n);
}
void* calloc(size_t n, size_t size) {
  note();
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t n) {
  note();
  return __libc_realloc(p, n);
}
void* memalign(size_t alignment, size_t n) {
  note();
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(size_t alignment, size_t n) {
  note();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, size_t alignment, size_t n) {
  note();
  void* p = __libc_memalign(alignment, n);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
void free(void* p) { __libc_free(p); }
}

namespace mf::testing {

CountAllocations::CountAllocations() : start_(g_count) { g_armed = true; }
CountAllocations::~CountAllocations() { g_armed = false; }
size_t CountAllocations::count() const { return g_count - start_; }

}  // namespace mf::testing
