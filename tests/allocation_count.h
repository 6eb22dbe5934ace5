#pragma once

#include <atomic>

namespace iac::testing {

/// Heap allocations (operator new, malloc, calloc, realloc) so far in this process. Defined
/// by tests/allocation_counter.h, which ONE .cc file of the test executable includes; every
/// other test file that counts allocations includes this header only.
std::atomic<long>& allocation_count();

}  // namespace iac::testing
