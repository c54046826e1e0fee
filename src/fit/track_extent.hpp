// How far a track moves, measured robustly (the test for
// ARTSEG_ERR_DEGENERATE_MOTION).
#pragma once

#include <cstddef>

#include "geometry/types.hpp"

namespace artseg::fit {

// The median window of track_extent: clamp(n / 5, 1, kMaxExtentWindow) samples.
inline constexpr size_t kMaxExtentWindow = 5;

// The largest distance between the coordinate-wise median of the first w
// points and the median of any w consecutive points (w as above), m. A
// median of a few samples damps white noise and ignores a single gross
// outlier, so a still hand does not "move" by its noise, while a track that
// opens and closes again still shows its largest excursion. For n < 10 (w = 1)
// it is the largest distance from the first point. Requires n >= 1.
double track_extent(const Vec3* points, size_t n);

}  // namespace artseg::fit
