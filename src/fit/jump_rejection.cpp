#include "fit/jump_rejection.hpp"

#include <algorithm>
#include <limits>

namespace artseg::fit {

double jump_of(const Vec3* points, size_t n, size_t i) {
  if (n < 5) return 0.0;
  const size_t lo = i >= kJumpNeighbourhood ? i - kJumpNeighbourhood : 0;
  const size_t hi = std::min(n - 1, i + kJumpNeighbourhood);
  double best = std::numeric_limits<double>::infinity();
  for (size_t a = lo; a <= hi; ++a) {
    if (a == i) continue;
    for (size_t b = a + 1; b <= hi; ++b) {
      if (b == i) continue;
      const double fraction = (static_cast<double>(i) - static_cast<double>(a)) /
                              (static_cast<double>(b) - static_cast<double>(a));
      const Vec3 predicted = points[a] + fraction * (points[b] - points[a]);
      best = std::min(best, (points[i] - predicted).norm());
    }
  }
  return best;
}

size_t reject_jumps(const Vec3* points, size_t n, double min_jump_m, double* step_scratch,
                    uint8_t* kept) {
  double jump_m = min_jump_m;
  if (n >= 2) {
    for (size_t i = 0; i + 1 < n; ++i) step_scratch[i] = (points[i + 1] - points[i]).norm();
    double* middle = step_scratch + (n - 1) / 2;
    std::nth_element(step_scratch, middle, step_scratch + (n - 1));
    jump_m = std::max(min_jump_m, kJumpStepFraction * *middle);
  }
  size_t count = 0;
  for (size_t i = 0; i < n; ++i) {
    kept[i] = jump_of(points, n, i) <= jump_m ? 1 : 0;
    count += kept[i];
  }
  return count;
}

}  // namespace artseg::fit
