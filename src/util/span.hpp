// A minimal non-owning view of a contiguous array (C++17 has no std::span).
#pragma once

#include <cassert>
#include <cstddef>
#include <type_traits>

namespace artseg {

template <typename T>
class Span {
 public:
  Span() = default;
  Span(T* data, size_t size) : data_(data), size_(size) {}
  // A Span<T> is a Span<const T> too.
  template <typename U, typename = std::enable_if_t<std::is_same<const U, T>::value>>
  Span(const Span<U>& other) : data_(other.data()), size_(other.size()) {}

  T* data() const { return data_; }
  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T& operator[](size_t i) const {
    assert(i < size_);
    return data_[i];
  }
  T* begin() const { return data_; }
  T* end() const { return data_ + size_; }
  Span first(size_t count) const {
    assert(count <= size_);
    return Span(data_, count);
  }

 private:
  T* data_ = nullptr;
  size_t size_ = 0;
};

}  // namespace artseg
