// The metres of every 16-bit depth count (0 where the count is no measurement
// or out of range), so the per-pixel stages read one float instead of
// converting and range-checking each count. Built once per camera; each entry
// is exactly depth_or_zero_m(count, unit_m, range).
//
// The build also finds what lets label_pixels decide most pixels on their
// counts alone, eight at a time: the interval of valid counts and the
// largest count difference the labels' centre test always passes.
#pragma once

#include <cstdint>

#include "cloud/labels.hpp"
#include "util/span.hpp"

namespace artseg::cloud {

// The largest float f with double(f) <= bound: for a float d, double(d) <=
// bound exactly when d <= f (a float above f is above bound too), so a float
// comparison gives the double one's answer.
float float_at_most(double bound);

class DepthTable {
 public:
  static constexpr size_t kEntries = size_t{1} << 16;  // every uint16_t count

  // storage: kEntries floats (the table keeps it).
  void build(double unit_m, const LabelSettings& range, Span<float> storage);

  float metres(uint16_t count) const { return metres_[count]; }
  bool built() const { return metres_.size() == kEntries; }

  // The valid counts (metres > 0) are exactly [valid_low, valid_high] when
  // has_valid_interval(): whenever any count is valid, for a positive unit
  // (depth grows with the count and the range is an interval; checked at
  // build). No valid count (an empty range): false, and no shortcut.
  bool has_valid_interval() const { return valid_high_ >= valid_low_; }
  uint16_t valid_low() const { return static_cast<uint16_t>(valid_low_); }
  uint16_t valid_high() const { return static_cast<uint16_t>(valid_high_); }

  // The largest K <= threshold / unit_m (tried from there down, 8 values at
  // most) such that any two valid counts at most K apart pass the
  // labels' centre test, |metres(a) - metres(b)| <= float_at_most(threshold)
  // in float, for threshold = centre_threshold_m(): checked at build against
  // every valid count (with K: a smaller difference gives a difference of
  // metres no larger, as depth grows with the count and float subtraction is
  // monotone). -1 when there is none.
  int centre_count_margin() const { return centre_count_margin_; }
  double centre_threshold_m() const { return centre_threshold_m_; }

 private:
  Span<float> metres_;
  int32_t valid_low_ = 1, valid_high_ = 0;
  int centre_count_margin_ = -1;
  double centre_threshold_m_ = 0.0;
};

}  // namespace artseg::cloud
