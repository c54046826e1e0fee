// Shares written side by side, moved together into one run.
//
// A parallel stage lets each task write into its own share of one output
// array (share k starts at offsets[k] and holds counts[k] items), so tasks
// never touch each other's items. Afterwards the shares are moved down, in
// share order, to form one contiguous run: the same items, in the same order,
// as one task writing them one share after the other.
#pragma once

#include <algorithm>
#include <cassert>
#include <cstddef>

#include "util/span.hpp"

namespace artseg {

// Moves share k's items out[offsets[k], offsets[k] + counts[k]) to follow
// those of the shares before it; returns how many items there are in all
// (now out[0, total)). Shares must not overlap and must be in increasing
// order: offsets[k] + counts[k] <= offsets[k + 1] and the last share within
// out. Each move then goes left or stays in place, so overlapping source
// and destination are safe.
template <typename T>
size_t gather_shares(Span<T> out, Span<const size_t> offsets, Span<const size_t> counts) {
  assert(offsets.size() == counts.size());
  size_t total = 0;
  for (size_t k = 0; k < offsets.size(); ++k) {
    const size_t offset = offsets[k];
    const size_t count = counts[k];
    assert(total <= offset && offset + count <= out.size());
    if (total != offset) std::copy(out.data() + offset, out.data() + offset + count, out.data() + total);
    total += count;
  }
  return total;
}

}  // namespace artseg
