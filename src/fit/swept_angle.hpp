// The swept angle of a track about a circle (ALGORITHM.md stage 2; the
// quantity the paper's 30-degree rule reads) and signed angles about an axis.
#pragma once

#include <cstddef>
#include <cstdint>

#include "fit/fit_types.hpp"

namespace artseg::fit {

// The signed angle (rad, in (-pi, pi]) from `from` to `to` about the axis
// through axis_point with unit direction axis_unit (right-hand rule), both
// projected onto the plane orthogonal to the axis. 0 when either projection
// is on the axis.
double signed_angle_about(const Vec3& axis_point, const Vec3& axis_unit, const Vec3& from,
                          const Vec3& to);

struct SweptAngle {
  // The largest |angle| between the first inlier and any later inlier, rad.
  double max_abs_rad = 0.0;
  // That angle with its sign about the circle's normal (> 0: counter-clockwise
  // seen from the tip of the normal), rad.
  double signed_rad = 0.0;
  size_t first_inlier = 0;
  size_t inlier_count = 0;
};

// What we do about wrap-around: the angle of each inlier relative to the first
// one is UNWRAPPED along the time order (each step between consecutive inliers
// taken in (-pi, pi] and summed), so a door opened by 200 degrees sweeps 200
// degrees, not 160, and a single noisy sample near the centre cannot turn a
// small arc into a near-pi one (its jump and the jump back cancel). The swept
// angle is the largest |unwrapped angle|. Inliers are the points with
// mask[i] != 0 (NULL mask: every point).
SweptAngle swept_angle(const Vec3* points, const uint8_t* mask, size_t n, const Circle3& circle);

}  // namespace artseg::fit
