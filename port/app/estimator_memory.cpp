#include "app/estimator_memory.hpp"

#include <algorithm>
#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace artseg::app {

EstimatorMemory::EstimatorMemory(size_t bytes) {
  if (bytes == 0 || bytes > static_cast<size_t>(-1) - kHugePageBytes) return;
  const size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
  data_ = std::aligned_alloc(kHugePageBytes, rounded);
  if (data_ == nullptr) return;
  size_ = rounded;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  // Advice only: refused (no THP in this kernel), the memory is the same.
  (void)madvise(data_, size_, MADV_HUGEPAGE);
#endif
}

EstimatorMemory::~EstimatorMemory() { std::free(data_); }

void EstimatorMemory::discard(size_t offset, size_t length) {
  if (data_ == nullptr || offset >= size_) return;
  const size_t end = offset + std::min(length, size_ - offset);  // at most size_
  const size_t first = (offset + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
  const size_t last = end / kHugePageBytes * kHugePageBytes;
  if (first >= last) return;
#if defined(__linux__) && defined(MADV_DONTNEED)
  (void)madvise(static_cast<char*>(data_) + first, last - first, MADV_DONTNEED);
#endif
}

}  // namespace artseg::app
