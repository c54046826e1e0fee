#include "support/counting_allocator.hpp"

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace {

std::atomic<long long> g_live_bytes{0};
std::atomic<long long> g_peak_bytes{0};
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};

// Each block carries, in front, its size and whether it was counted.
constexpr std::size_t kHeader = alignof(std::max_align_t);
static_assert(kHeader >= 2 * sizeof(std::size_t), "the header holds two words");

std::size_t* header_of(unsigned char* raw) { return static_cast<std::size_t*>(static_cast<void*>(raw)); }

void* counted_alloc(std::size_t size) noexcept {
  auto* raw = static_cast<unsigned char*>(std::malloc(kHeader + (size == 0 ? 1 : size)));
  if (raw == nullptr) return nullptr;
  const bool counting = g_counting.load();
  header_of(raw)[0] = size;
  header_of(raw)[1] = counting ? 1 : 0;
  if (counting) {
    ++g_allocations;
    const long long live = g_live_bytes += static_cast<long long>(size);
    long long peak = g_peak_bytes.load();
    while (live > peak && !g_peak_bytes.compare_exchange_weak(peak, live)) {
    }
  }
  return raw + kHeader;
}

void counted_free(void* p) noexcept {
  if (p == nullptr) return;
  unsigned char* raw = static_cast<unsigned char*>(p) - kHeader;
  if (header_of(raw)[1] != 0) g_live_bytes -= static_cast<long long>(header_of(raw)[0]);
  std::free(raw);
}

}  // namespace

namespace artseg::test {

void start_heap_counting() {
  g_live_bytes = 0;
  g_peak_bytes = 0;
  g_allocations = 0;
  g_counting = true;
}

void stop_heap_counting() { g_counting = false; }

HeapCounts heap_counts() {
  HeapCounts counts;
  counts.allocations = g_allocations.load();
  counts.live_bytes = g_live_bytes.load();
  counts.peak_bytes = g_peak_bytes.load();
  return counts;
}

}  // namespace artseg::test

void* operator new(std::size_t size) {
  if (void* p = counted_alloc(size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return counted_alloc(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return counted_alloc(size); }
void operator delete(void* p) noexcept { counted_free(p); }
void operator delete[](void* p) noexcept { counted_free(p); }
void operator delete(void* p, std::size_t) noexcept { counted_free(p); }
void operator delete[](void* p, std::size_t) noexcept { counted_free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { counted_free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { counted_free(p); }
