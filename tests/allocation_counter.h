#pragma once

// Test helper for the allocation tests: counts every heap allocation of the whole test
// executable, through operator new and through malloc/calloc/realloc (Eigen allocates
// dynamic-size matrices with malloc directly), forwarding to glibc's allocator, so every
// other test in the executable is unaffected. Under AddressSanitizer or ThreadSanitizer the
// same allocations are counted through the sanitizer's allocator hook (below).
//
// Include this header from exactly ONE .cc file per test executable: a replacement
// operator new/delete must be defined once in the program and must not be inline, so it
// cannot live in an ordinary header-only helper.
//
// malloc and friends are interposed by defining them in the executable (glibc exports its
// own as __libc_malloc etc.); operator new forwards to malloc, so it is counted once.

#include <atomic>
#include <cstdlib>
#include <new>

#include "tests/allocation_count.h"

namespace iac::testing {

// Not inline: defined once, here, and declared for the other test files by allocation_count.h.
std::atomic<long>& allocation_count() {
  static std::atomic<long> count{0};
  return count;
}

}  // namespace iac::testing

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define IAC_ALLOCATION_COUNTER_SANITIZER_HEAP 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define IAC_ALLOCATION_COUNTER_SANITIZER_HEAP 1
#endif
#endif

#ifdef IAC_ALLOCATION_COUNTER_SANITIZER_HEAP
// Under AddressSanitizer (scripts/sanitize.sh) or ThreadSanitizer (scripts/tsan.sh) the heap
// is the sanitizer's, and nothing is interposed (the dynamic loader calls malloc while ASan
// sets up its interceptors, before its shadow memory exists, so a malloc of ours crashes
// there; TSan defines operator new itself): the sanitizer's allocator calls a hook for every
// allocation it makes (malloc, calloc, realloc, operator new), installed here before main.
#include <sanitizer/allocator_interface.h>

namespace iac::testing {
namespace {
void CountAllocation(const volatile void*, std::size_t) { ++allocation_count(); }
void IgnoreFree(const volatile void*) {}
[[maybe_unused]] const int kAllocationHookInstalled =
    __sanitizer_install_malloc_and_free_hooks(&CountAllocation, &IgnoreFree);
}  // namespace
}  // namespace iac::testing
#else
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);

void* malloc(std::size_t size) {
  ++iac::testing::allocation_count();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  ++iac::testing::allocation_count();
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  ++iac::testing::allocation_count();
  return __libc_realloc(p, size);
}
}

// noinline: inlined into the same file's container code, GCC's -Wmismatched-new-delete
// would pair this free() with the library's operator new. Counted by malloc.
[[gnu::noinline]] void* operator new(std::size_t size) {
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif
