#include "fit/swept_angle.hpp"

#include <cmath>

namespace artseg::fit {

double signed_angle_about(const Vec3& axis_point, const Vec3& axis_unit, const Vec3& from,
                          const Vec3& to) {
  Vec3 a = from - axis_point;
  Vec3 b = to - axis_point;
  a -= a.dot(axis_unit) * axis_unit;
  b -= b.dot(axis_unit) * axis_unit;
  if (!(a.squaredNorm() > 0.0) || !(b.squaredNorm() > 0.0)) return 0.0;
  return std::atan2(axis_unit.dot(a.cross(b)), a.dot(b));
}

SweptAngle swept_angle(const Vec3* points, const uint8_t* mask, size_t n, const Circle3& circle) {
  SweptAngle out;
  bool have_first = false;
  size_t previous = 0;
  double unwrapped = 0.0;
  for (size_t i = 0; i < n; ++i) {
    if (mask != nullptr && mask[i] == 0) continue;
    ++out.inlier_count;
    if (!have_first) {
      have_first = true;
      out.first_inlier = i;
      previous = i;
      continue;
    }
    unwrapped += signed_angle_about(circle.centre, circle.normal, points[previous], points[i]);
    previous = i;
    if (std::abs(unwrapped) > out.max_abs_rad) {
      out.max_abs_rad = std::abs(unwrapped);
      out.signed_rad = unwrapped;
    }
  }
  return out;
}

}  // namespace artseg::fit
