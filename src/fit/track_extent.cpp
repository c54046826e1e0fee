#include "fit/track_extent.hpp"

#include <algorithm>

namespace artseg::fit {

namespace {

// Insertion sort of at most kMaxExtentWindow values (std::sort trips a false
// -Warray-bounds of GCC 12 on a 5-element array under the sanitizers).
void sort_small(double* values, size_t count) {
  for (size_t i = 1; i < count; ++i) {
    const double v = values[i];
    size_t j = i;
    for (; j > 0 && values[j - 1] > v; --j) values[j] = values[j - 1];
    values[j] = v;
  }
}

Vec3 window_median(const Vec3* points, size_t w) {
  Vec3 median;
  for (int axis = 0; axis < 3; ++axis) {
    double values[kMaxExtentWindow];
    for (size_t i = 0; i < w; ++i) values[i] = points[i](axis);
    sort_small(values, w);
    median(axis) = (w % 2 == 1) ? values[w / 2] : 0.5 * (values[w / 2 - 1] + values[w / 2]);
  }
  return median;
}

}  // namespace

double track_extent(const Vec3* points, size_t n) {
  if (n == 0) return 0.0;
  const size_t w = std::clamp<size_t>(n / 5, 1, kMaxExtentWindow);
  const Vec3 start = window_median(points, w);
  double extent = 0.0;
  for (size_t j = 1; j + w <= n; ++j) {
    extent = std::max(extent, (window_median(points + j, w) - start).norm());
  }
  return extent;
}

}  // namespace artseg::fit
