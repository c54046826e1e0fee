// Which frames of a stream of unknown length the estimator keeps in its fixed
// slots (ALGORITHM.md stage 3): even temporal coverage plus the latest frame.
//
// Frames are numbered 0, 1, 2, ... as they arrive (only frames worth keeping,
// e.g. with a detected hand, are offered). The kept frames are the multiples
// of a stride (the grid) plus at most one newer frame off the grid: the newest
// frame is always kept, since the largest motion is usually last. When a frame
// arrives and every slot holds a grid frame, the stride doubles and the frames
// off the new grid are evicted (about half). After any prefix of the stream the
// kept frames are spread evenly over it, gaps of exactly one stride.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace artseg::buffer {

inline constexpr int kMaxSlots = 15;

class CoveragePolicy {
 public:
  // slot_count in [2, kMaxSlots] (clamped).
  explicit CoveragePolicy(int slot_count = kMaxSlots);

  // The storage slot the frame with this ordinal (consecutive: 0, 1, 2, ...)
  // goes into; the frames it evicts are no longer listed by ordinal_in().
  int place(int64_t ordinal);

  int slot_count() const { return slot_count_; }
  int64_t stride() const { return stride_; }
  // The ordinal held by a slot, or -1 when the slot is empty.
  int64_t ordinal_in(int slot) const { return slots_[static_cast<size_t>(slot)]; }

 private:
  int free_slot() const;
  int kept_count() const;

  int slot_count_;
  int64_t stride_ = 1;
  std::array<int64_t, kMaxSlots> slots_{};
};

}  // namespace artseg::buffer
