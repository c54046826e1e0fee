// The first two moments of the masked points of a track, which the line fit
// (its principal axis) and the circle fit (its plane) start from.
#pragma once

#include <cstddef>
#include <cstdint>

#include "geometry/types.hpp"

namespace artseg::fit {

// The centroid c of the points with mask[i] != 0 and their scatter
// sum (p - c)(p - c)^T. Returns how many there are; with none, centroid and
// scatter are left as they were.
inline size_t masked_centroid_scatter(const Vec3* points, const uint8_t* mask, size_t n, Vec3& centroid,
                                      Mat3& scatter) {
  Vec3 sum = Vec3::Zero();
  size_t count = 0;
  for (size_t i = 0; i < n; ++i) {
    if (mask[i] != 0) {
      sum += points[i];
      ++count;
    }
  }
  if (count == 0) return 0;
  centroid = sum / static_cast<double>(count);
  scatter = Mat3::Zero();
  for (size_t i = 0; i < n; ++i) {
    if (mask[i] != 0) {
      const Vec3 d = points[i] - centroid;
      scatter += d * d.transpose();
    }
  }
  return count;
}

}  // namespace artseg::fit
