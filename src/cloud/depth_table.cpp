#include "cloud/depth_table.hpp"

#include <cmath>
#include <limits>

namespace artseg::cloud {

float float_at_most(double bound) {
  const float largest = std::numeric_limits<float>::max();
  if (std::isnan(bound)) return std::numeric_limits<float>::quiet_NaN();  // no comparison holds
  if (bound >= static_cast<double>(largest)) return largest;
  if (bound <= -static_cast<double>(largest)) return -largest;
  float f = static_cast<float>(bound);
  if (static_cast<double>(f) > bound) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}

namespace {

// Whether every valid count c and c + margin (or the last valid count, if
// nearer) pass the centre test.
bool margin_holds(Span<const float> metres, int32_t low, int32_t high, int32_t margin, float bound_m) {
  for (int32_t c = low; c <= high; ++c) {
    const int32_t other = c + margin < high ? c + margin : high;
    const float z = metres[static_cast<size_t>(c)];
    const float z_other = metres[static_cast<size_t>(other)];
    if (!(std::abs(z - z_other) <= bound_m)) return false;
  }
  return true;
}

}  // namespace

void DepthTable::build(double unit_m, const LabelSettings& range, Span<float> storage) {
  metres_ = storage;
  valid_low_ = 1;
  valid_high_ = 0;
  centre_count_margin_ = -1;
  centre_threshold_m_ = range.static_min_threshold_m;
  int32_t first = -1, last = -1, valid = 0;
  for (size_t count = 0; count < kEntries; ++count) {
    const float z = depth_or_zero_m(static_cast<uint16_t>(count), unit_m, range);
    metres_[count] = z;
    if (z > 0.0f) {
      if (first < 0) first = static_cast<int32_t>(count);
      last = static_cast<int32_t>(count);
      ++valid;
    }
  }
  if (first < 0 || valid != last - first + 1) return;  // none valid, or not one interval: no shortcut
  // Depths must grow with the count for the margin's argument.
  for (int32_t c = first; c < last; ++c) {
    if (!(metres_[static_cast<size_t>(c)] <= metres_[static_cast<size_t>(c) + 1])) return;
  }
  valid_low_ = first;
  valid_high_ = last;
  const float bound_m = float_at_most(range.static_min_threshold_m);
  if (!(unit_m > 0.0) || !(bound_m >= 0.0f)) return;
  // From the threshold's count (an upper bound) down to the first that holds.
  const double counts = std::floor(range.static_min_threshold_m / unit_m);
  auto margin = static_cast<int32_t>(counts < 65535.0 ? counts : 65535.0);
  for (int tries = 0; margin >= 0 && tries < 8; --margin, ++tries) {
    if (margin_holds(metres_, first, last, margin, bound_m)) {
      centre_count_margin_ = margin;
      return;
    }
  }
}

}  // namespace artseg::cloud
