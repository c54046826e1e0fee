// Squared distances from a query to the points of a k-d leaf, four at a time
// where SSE2 is there: each lane computes what Eigen computes for one point,
// (p - q).squaredNorm() on a 3-float vector, dx*dx + (dy*dy + dz*dz) (Eigen
// 3.4's unrolled reduction adds the last two terms first), with the same IEEE
// operations (the build has -ffp-contract=off), so the same bits. This assumes
// the scalar float arithmetic is itself SSE (x86-64's; a 32-bit x86 build
// with x87 maths would round its scalar form differently), and so does
// point_box.hpp.
// tests/cloud/test_kd_tree.cpp compares the lanes with the expression bit for
// bit; the k-d tree's answers are then those of its scalar loop.
#pragma once

#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace artseg::cloud {

// The scalar form: one point's squared distance to the query.
inline float point_distance2(const Eigen::Vector3f& p, const Eigen::Vector3f& query) {
  return (p - query).squaredNorm();
}

#if defined(__SSE2__)
inline constexpr bool kLeafLanes = true;

// The query broadcast to lanes.
struct LaneQuery {
  __m128 x, y, z;
  explicit LaneQuery(const Eigen::Vector3f& q)
      : x(_mm_set1_ps(q.x())), y(_mm_set1_ps(q.y())), z(_mm_set1_ps(q.z())) {}
};

// The squared distances of positions[index[0..3]] to the query, lane l for index[l].
inline __m128 lane_distance2(const Eigen::Vector3f* positions, const uint32_t* index, const LaneQuery& q) {
  const float* p0 = positions[index[0]].data();
  const float* p1 = positions[index[1]].data();
  const float* p2 = positions[index[2]].data();
  const float* p3 = positions[index[3]].data();
  const __m128 dx = _mm_sub_ps(_mm_setr_ps(p0[0], p1[0], p2[0], p3[0]), q.x);
  const __m128 dy = _mm_sub_ps(_mm_setr_ps(p0[1], p1[1], p2[1], p3[1]), q.y);
  const __m128 dz = _mm_sub_ps(_mm_setr_ps(p0[2], p1[2], p2[2], p3[2]), q.z);
  return _mm_add_ps(_mm_mul_ps(dx, dx), _mm_add_ps(_mm_mul_ps(dy, dy), _mm_mul_ps(dz, dz)));
}

// Lanes whose distance is at most bound2, as bits 0..3.
inline int lanes_at_most(__m128 distance2, float bound2) {
  return _mm_movemask_ps(_mm_cmple_ps(distance2, _mm_set1_ps(bound2)));
}
#else
inline constexpr bool kLeafLanes = false;
#endif

}  // namespace artseg::cloud
