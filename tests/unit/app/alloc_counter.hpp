#pragma once
#include <cstddef>

// Counts every heap allocation the process makes while counting is on: operator new in all its
// forms and, outside sanitizer builds (which own malloc), the C allocator too.
namespace alloc_counter {
void start();
size_t stop();  // allocations since start()
bool counts_malloc();
}  // namespace alloc_counter
