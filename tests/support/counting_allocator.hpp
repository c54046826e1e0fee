// A counting global allocator for the tests that prove what the library
// allocates (test_memory, test_soak, test_fit_no_alloc). Linking
// counting_allocator.cpp into a test executable (artseg_use_counting_allocator
// in tests/CMakeLists.txt) replaces every throwing and nothrow form of the
// global operator new and delete there; each block carries its size, so the
// live heap and its peak are known.
#pragma once

namespace artseg::test {

struct HeapCounts {
  long allocations = 0;       // blocks allocated while counting
  long long live_bytes = 0;   // of those blocks, the bytes not yet freed
  long long peak_bytes = 0;   // the largest live_bytes seen
};

// Zeroes the counts and counts every block allocated from now on. A block
// allocated before counting started is never counted, not even its free.
void start_heap_counting();
// Stops counting new blocks (frees of counted blocks still count).
void stop_heap_counting();
HeapCounts heap_counts();

}  // namespace artseg::test
