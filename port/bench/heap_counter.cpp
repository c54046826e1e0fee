#include "bench/heap_counter.hpp"

#include <malloc.h>

#include <atomic>
#include <cerrno>

extern "C" {
void* __libc_malloc(size_t bytes);
void __libc_free(void* p);
void* __libc_calloc(size_t count, size_t bytes);
void* __libc_realloc(void* p, size_t bytes);
void* __libc_memalign(size_t alignment, size_t bytes);
}

namespace {

std::atomic<uint64_t> g_allocations{0};
std::atomic<size_t> g_live{0};
std::atomic<size_t> g_peak{0};

void note_allocation(void* p) {
  if (p == nullptr) return;
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const size_t live = g_live.fetch_add(malloc_usable_size(p), std::memory_order_relaxed) + malloc_usable_size(p);
  size_t peak = g_peak.load(std::memory_order_relaxed);
  while (live > peak && !g_peak.compare_exchange_weak(peak, live, std::memory_order_relaxed)) {
  }
}

void note_free(void* p) {
  if (p != nullptr) g_live.fetch_sub(malloc_usable_size(p), std::memory_order_relaxed);
}

}  // namespace

extern "C" {

void* malloc(size_t bytes) noexcept {
  void* p = __libc_malloc(bytes);
  note_allocation(p);
  return p;
}

void free(void* p) noexcept {
  note_free(p);
  __libc_free(p);
}

void* calloc(size_t count, size_t bytes) noexcept {
  void* p = __libc_calloc(count, bytes);
  note_allocation(p);
  return p;
}

void* realloc(void* p, size_t bytes) noexcept {
  const size_t old_bytes = p != nullptr ? malloc_usable_size(p) : 0;
  void* q = __libc_realloc(p, bytes);
  if (q == nullptr && bytes != 0) return nullptr;  // p is untouched
  g_live.fetch_sub(old_bytes, std::memory_order_relaxed);
  note_allocation(q);
  return q;
}

void* memalign(size_t alignment, size_t bytes) noexcept {
  void* p = __libc_memalign(alignment, bytes);
  note_allocation(p);
  return p;
}

void* aligned_alloc(size_t alignment, size_t bytes) noexcept { return memalign(alignment, bytes); }

int posix_memalign(void** out, size_t alignment, size_t bytes) noexcept {
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = memalign(alignment, bytes);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}

}  // extern "C"

namespace artseg::bench {

HeapCounts heap_counts() {
  HeapCounts c;
  c.allocations = g_allocations.load(std::memory_order_relaxed);
  c.live_bytes = g_live.load(std::memory_order_relaxed);
  c.peak_bytes = g_peak.load(std::memory_order_relaxed);
  return c;
}

void reset_heap_peak() { g_peak.store(g_live.load(std::memory_order_relaxed), std::memory_order_relaxed); }

}  // namespace artseg::bench
