// A bump allocator over one caller-provided buffer: the estimator's only
// memory. The same layout code runs twice: once on a measuring arena (no
// buffer) to learn the bytes needed, once on the real buffer. Nothing is ever
// freed individually; reset() or a Mark rewinds scratch space.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>

#include "util/span.hpp"

namespace artseg {

class Arena {
 public:
  // A measuring arena: allocations succeed with null data and only count bytes.
  Arena() = default;
  Arena(void* buffer, size_t capacity_bytes)
      : base_(static_cast<unsigned char*>(buffer)), capacity_(capacity_bytes) {}

  bool measuring() const { return base_ == nullptr; }
  size_t used() const { return used_; }
  size_t high_water() const { return high_water_; }
  size_t capacity() const { return capacity_; }
  // True once an allocation did not fit (the arena then hands out empty spans).
  bool exhausted() const { return exhausted_; }

  // Room for count default-initialised T (trivial types stay uninitialised),
  // aligned for T. Nothing is ever destroyed, so T must be trivially destructible.
  template <typename T>
  Span<T> allocate(size_t count) {
    static_assert(std::is_trivially_destructible<T>::value, "arena memory is never destroyed");
    const size_t align = alignof(T) < kMinAlign ? kMinAlign : alignof(T);
    const size_t start = (used_ + align - 1) / align * align;
    if (count > (SIZE_MAX - start) / sizeof(T)) {
      exhausted_ = true;
      return {};
    }
    const size_t end = start + count * sizeof(T);
    if (!measuring() && end > capacity_) {
      exhausted_ = true;
      return {};
    }
    used_ = end;
    if (used_ > high_water_) high_water_ = used_;
    if (measuring()) return Span<T>(nullptr, count);
    // start is a multiple of alignof(T): the cast through void* is exact.
    T* data = static_cast<T*>(static_cast<void*>(base_ + start));
    for (size_t i = 0; i < count; ++i) new (data + i) T;
    return Span<T>(data, count);
  }

  struct Mark {
    size_t used;
  };
  Mark mark() const { return {used_}; }
  void rewind(Mark mark) { used_ = mark.used; }

 private:
  static constexpr size_t kMinAlign = 16;
  unsigned char* base_ = nullptr;
  size_t capacity_ = 0;
  size_t used_ = 0;
  size_t high_water_ = 0;
  bool exhausted_ = false;
};

}  // namespace artseg
