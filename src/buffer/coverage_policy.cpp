#include "buffer/coverage_policy.hpp"

#include <algorithm>

namespace artseg::buffer {

CoveragePolicy::CoveragePolicy(int slot_count) : slot_count_(std::clamp(slot_count, 2, kMaxSlots)) {
  slots_.fill(-1);
}

int CoveragePolicy::free_slot() const {
  for (int s = 0; s < slot_count_; ++s) {
    if (slots_[static_cast<size_t>(s)] < 0) return s;
  }
  return -1;
}

int CoveragePolicy::kept_count() const {
  int count = 0;
  for (int s = 0; s < slot_count_; ++s) count += slots_[static_cast<size_t>(s)] >= 0 ? 1 : 0;
  return count;
}

int CoveragePolicy::place(int64_t ordinal) {
  // The off-grid frame (at most one, the previous newest) gives way to a newer one.
  for (int s = 0; s < slot_count_; ++s) {
    int64_t& held = slots_[static_cast<size_t>(s)];
    if (held >= 0 && held % stride_ != 0) held = -1;
  }
  if (kept_count() == slot_count_) {
    // Every slot holds a grid frame: coarsen the grid.
    stride_ *= 2;
    for (int s = 0; s < slot_count_; ++s) {
      int64_t& held = slots_[static_cast<size_t>(s)];
      if (held % stride_ != 0) held = -1;
    }
  }
  // With consecutive ordinals the doubling always frees a slot; for other
  // sequences the last slot is reused rather than writing out of bounds.
  int slot = free_slot();
  if (slot < 0) slot = slot_count_ - 1;
  slots_[static_cast<size_t>(slot)] = ordinal;
  return slot;
}

}  // namespace artseg::buffer
