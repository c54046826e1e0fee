// A counting allocator for the benchmark: malloc and friends are interposed in
// the benchmark executable (glibc's __libc_* do the work), so every heap
// allocation of the process is counted, operator new included (libstdc++'s
// operator new calls malloc). Bytes are malloc_usable_size, so slightly more
// than requested.
#pragma once

#include <cstddef>
#include <cstdint>

namespace artseg::bench {

struct HeapCounts {
  uint64_t allocations = 0;  // successful malloc/calloc/realloc/memalign calls
  size_t live_bytes = 0;
  size_t peak_bytes = 0;     // highest live_bytes since the last reset_heap_peak()
};

HeapCounts heap_counts();
// Starts a new peak window (peak = what is live now).
void reset_heap_peak();

}  // namespace artseg::bench
