// Outlier rejection before the fits (ALGORITHM.md stage 2: "outlier
// rejection first"): a hand track is smooth in time, a detector that jumps to
// the wrong blob for a frame is not.
#pragma once

#include <cstddef>
#include <cstdint>

#include "geometry/types.hpp"

namespace artseg::fit {

// Neighbours within this many samples predict a point.
inline constexpr size_t kJumpNeighbourhood = 2;

// The jump of point i: the smallest distance between p_i and its linear
// prediction (interpolation or extrapolation in the sample index) from any
// two other points within kJumpNeighbourhood samples. One gross outlier
// cannot spoil every prediction of its neighbours, so good points keep a
// small jump even next to an outlier, while an outlier's jump is about its
// displacement. n < 5: 0 for every point.
double jump_of(const Vec3* points, size_t n, size_t i);

// The jump threshold grows with the track's pace: a coarse, fast track (a
// door swung by 90 degrees in 10 samples moves 15 cm per sample) has
// second-order prediction errors of a good fraction of a step.
inline constexpr double kJumpStepFraction = 0.75;

// kept[i] = 1 where jump_of(i) <= max(min_jump_m, kJumpStepFraction * the
// median step |p_{i+1} - p_i|); returns the number kept. step_scratch: n
// doubles.
size_t reject_jumps(const Vec3* points, size_t n, double min_jump_m, double* step_scratch,
                    uint8_t* kept);

}  // namespace artseg::fit
