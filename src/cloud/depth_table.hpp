// The metres of every 16-bit depth count (0 where the count is no measurement
// or out of range), so the per-pixel stages read one float instead of
// converting and range-checking each count. Built once per camera; each entry
// is exactly depth_or_zero_m(count, unit_m, range).
#pragma once

#include <cstdint>

#include "cloud/labels.hpp"
#include "util/span.hpp"

namespace artseg::cloud {

class DepthTable {
 public:
  static constexpr size_t kEntries = size_t{1} << 16;  // every uint16_t count

  // storage: kEntries floats (the table keeps it).
  void build(double unit_m, const LabelSettings& range, Span<float> storage);

  float metres(uint16_t count) const { return metres_[count]; }
  bool built() const { return metres_.size() == kEntries; }

 private:
  Span<float> metres_;
};

}  // namespace artseg::cloud
