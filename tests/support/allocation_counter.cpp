// Counts every heap allocation of the calling thread: operator new, std::vector and Eigen's
// dynamic matrices all end in malloc.
// - Normally by interposing the C allocation functions; glibc exports __libc_* versions of
//   each, which do the real work.
// - Under AddressSanitizer, which owns malloc (its allocator must see every block it is later
//   asked to free), by the allocation hook the sanitizer runtime calls on each allocation.
#include "support/allocation_counter.hpp"

#include <cstddef>

#if defined(__SANITIZE_ADDRESS__)
#define LEGIK_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LEGIK_UNDER_ASAN 1
#endif
#endif

namespace {
thread_local std::size_t g_allocations = 0;
}

namespace legik::testing {
std::size_t allocationCount() { return g_allocations; }
}  // namespace legik::testing

#ifdef LEGIK_UNDER_ASAN
#include <sanitizer/allocator_interface.h>

namespace {
void countAllocation(const volatile void*, std::size_t) { ++g_allocations; }
void ignoreFree(const volatile void*) {}
// Installed before main(), so before any test's scope opens.
const int g_hooks_installed = __sanitizer_install_malloc_and_free_hooks(countAllocation, ignoreFree);
}  // namespace

#else
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
}

extern "C" {
void* malloc(std::size_t size) {
  ++g_allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  ++g_allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  ++g_allocations;
  return __libc_realloc(p, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  ++g_allocations;
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  ++g_allocations;
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  ++g_allocations;
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : 12;  // ENOMEM
}
}
#endif
