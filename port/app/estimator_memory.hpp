// The estimator's memory, allocated by the CLI instead of by artseg_create:
// aligned to and rounded up to kHugePageBytes and, where the kernel offers
// transparent huge pages on request (Linux madvise(MADV_HUGEPAGE)), asked to
// be backed by them. The estimator first touches most of its ~23 MB while
// pushing frames; in 4 KiB pages that is ~6,000 page faults, each of which
// costs microseconds on a virtual machine. Without the madvise (another
// kernel, or THP off) it is plain memory: the estimator's output does not
// depend on it. The CLI's held frames use the same kind of block for their
// slots (held_frames.hpp).
#pragma once

#include <cstddef>

namespace artseg::app {

inline constexpr size_t kHugePageBytes = size_t{2} << 20;

class EstimatorMemory {
 public:
  // bytes: artseg_memory_required() (or the held frames' slots); data() is null when the allocation failed.
  explicit EstimatorMemory(size_t bytes);
  ~EstimatorMemory();
  EstimatorMemory(const EstimatorMemory&) = delete;
  EstimatorMemory& operator=(const EstimatorMemory&) = delete;

  void* data() const { return data_; }
  size_t size() const { return size_; }
  // Gives the whole huge pages of [offset, offset + length) back to the kernel
  // (Linux madvise(MADV_DONTNEED)): they read as zeros when touched again, and
  // stop counting in the resident set until then. Elsewhere a no-op.
  void discard(size_t offset, size_t length);

 private:
  void* data_ = nullptr;
  size_t size_ = 0;
};

}  // namespace artseg::app
