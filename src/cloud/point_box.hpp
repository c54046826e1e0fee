// The bounding box of some points, the first point then each other one in
// turn: low = low.cwiseMin(p), high = high.cwiseMax(p) (Eigen 3.4 on a
// 3-float vector: std::min(low, p) = p < low ? p : low per coordinate, and
// std::max(high, p) = high < p ? p : high). Where SSE2 is there the three
// coordinates go through one register: _mm_min_ps(p, low) is p < low ? p : low
// and _mm_max_ps(p, high) is p > high ? p : high, the same choices, so the
// same bits, signed zeros and NaNs included (the order of the operands is what
// makes it so). tests/cloud/test_kd_tree.cpp compares both forms bit for bit.
#pragma once

#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace artseg::cloud {

struct PointBox {
  Eigen::Vector3f low;
  Eigen::Vector3f high;
};

// The scalar form: positions[index_at(k)], k in [0, count), count > 0.
// index_at is called once per k, in order (it may copy the index on the way).
template <class IndexAt>
PointBox point_box_scalar(const Eigen::Vector3f* positions, size_t count, IndexAt&& index_at) {
  Eigen::Vector3f low = positions[index_at(0)];
  Eigen::Vector3f high = low;
  for (size_t k = 1; k < count; ++k) {
    const Eigen::Vector3f& p = positions[index_at(k)];
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  return PointBox{low, high};
}

#if defined(__SSE2__)
// x, y, z of p in lanes 0..2 and 0 in lane 3, reading only p's 12 bytes (the
// last point of an array has nothing after it).
inline __m128 load_point(const Eigen::Vector3f& p) {
  const float* f = p.data();
  const __m128 xy = _mm_loadl_pi(_mm_setzero_ps(), reinterpret_cast<const __m64*>(f));
  return _mm_movelh_ps(xy, _mm_load_ss(f + 2));
}

inline Eigen::Vector3f store_point(__m128 v) {
  alignas(16) float f[4];
  _mm_store_ps(f, v);
  return Eigen::Vector3f(f[0], f[1], f[2]);
}

// The lane form, the same sequence of choices as point_box_scalar.
template <class IndexAt>
PointBox point_box_lanes(const Eigen::Vector3f* positions, size_t count, IndexAt&& index_at) {
  __m128 low = load_point(positions[index_at(0)]);
  __m128 high = low;
  for (size_t k = 1; k < count; ++k) {
    const __m128 p = load_point(positions[index_at(k)]);
    low = _mm_min_ps(p, low);
    high = _mm_max_ps(p, high);
  }
  return PointBox{store_point(low), store_point(high)};
}
#endif

template <class IndexAt>
PointBox point_box(const Eigen::Vector3f* positions, size_t count, IndexAt&& index_at) {
#if defined(__SSE2__)
  return point_box_lanes(positions, count, index_at);
#else
  return point_box_scalar(positions, count, index_at);
#endif
}

}  // namespace artseg::cloud
