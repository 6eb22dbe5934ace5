#pragma once

// Test helper for the allocation tests: counts every heap allocation of the whole test
// executable, through operator new and through malloc/calloc/realloc (Eigen allocates
// dynamic-size matrices with malloc directly), forwarding to glibc's allocator, so every
// other test in the executable is unaffected.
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

// Under AddressSanitizer the heap is ASan's: free() is its interceptor, which rejects a
// block that glibc allocated ("attempting free on address which was not malloc()-ed"), so
// the counters forward to ASan's own malloc (its interceptors, __interceptor_malloc etc.).
#if defined(__SANITIZE_ADDRESS__)
#define IAC_COUNTED_ALLOCATOR(name) __interceptor_##name
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define IAC_COUNTED_ALLOCATOR(name) __interceptor_##name
#endif
#endif
#ifndef IAC_COUNTED_ALLOCATOR
#define IAC_COUNTED_ALLOCATOR(name) __libc_##name
#endif

extern "C" {
void* IAC_COUNTED_ALLOCATOR(malloc)(std::size_t size);
void* IAC_COUNTED_ALLOCATOR(calloc)(std::size_t count, std::size_t size);
void* IAC_COUNTED_ALLOCATOR(realloc)(void* p, std::size_t size);

void* malloc(std::size_t size) {
  ++iac::testing::allocation_count();
  return IAC_COUNTED_ALLOCATOR(malloc)(size);
}
void* calloc(std::size_t count, std::size_t size) {
  ++iac::testing::allocation_count();
  return IAC_COUNTED_ALLOCATOR(calloc)(count, size);
}
void* realloc(void* p, std::size_t size) {
  ++iac::testing::allocation_count();
  return IAC_COUNTED_ALLOCATOR(realloc)(p, size);
}
}

// noinline: inlined into the same file's container code, GCC's -Wmismatched-new-delete
// would pair this free() with the library's operator new.
[[gnu::noinline]] void* operator new(std::size_t size) {
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
