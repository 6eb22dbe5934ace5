#pragma once

// Test helper for the allocation tests: replaces the global operator new of the whole test
// executable with one that counts its calls and forwards to malloc (nothing else changes,
// so every other test in the executable is unaffected).
//
// Include this header from exactly ONE .cc file per test executable: a replacement
// operator new/delete must be defined once in the program and must not be inline, so it
// cannot live in an ordinary header-only helper.
//
// It counts operator new only. Eigen allocates dynamic-size matrices with malloc directly
// (Eigen/src/Core/util/Memory.h), which this counter does not see.

#include <atomic>
#include <cstdlib>
#include <new>

namespace iac::testing {

/// Calls of the global operator new so far in this process.
inline std::atomic<long>& allocation_count() {
  static std::atomic<long> count{0};
  return count;
}

}  // namespace iac::testing

// noinline: inlined into the same file's container code, GCC's -Wmismatched-new-delete
// would pair this free() with the library's operator new.
[[gnu::noinline]] void* operator new(std::size_t size) {
  ++iac::testing::allocation_count();
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
