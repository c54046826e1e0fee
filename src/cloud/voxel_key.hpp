// Integer voxel keys and their hash, shared by the voxelisers.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include <Eigen/Core>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace artseg::cloud {

inline constexpr int64_t kEmptyKey = std::numeric_limits<int64_t>::min();

inline size_t next_power_of_two(size_t n) {
  size_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

// 20 bits per axis with an offset (+-5 km at 1 cm, far beyond any depth
// camera) and a tag in bit 60 (so two point classes never share a voxel).
// Callers keep points finite and voxels >= 1 mm (the camera's rays and the
// config are checked at create); a coordinate beyond +-2^40 cells anyway (or
// NaN) goes to cell 0 rather than into an undefined float-to-integer cast.
//
// The cell is floor(x * inverse_voxel), computed as a truncation stepped down
// for negative fractions (std::floor is a long sequence without SSE4.1). It
// is the same integer: a float of magnitude >= 2^23 is whole (floor(y) = y, so
// |floor(y)| < 2^40 exactly when |y| < 2^40), and the truncation of a float
// is a float again, so comparing it with y is exact.
inline int64_t voxel_key(const Eigen::Vector3f& p, float inverse_voxel, uint64_t tag = 0) {
#if defined(__SSE2__)
  // The three axes at once, when every scaled coordinate is below 2^31 (a
  // NaN compares false): the 32-bit truncation is then the 64-bit one, its
  // conversion back rounds the same value the same way, and the low 20 bits
  // of cell + 2^19 do not depend on the width of the addition. The same
  // integers as the scalar form below (tests/cloud checks both against std::floor).
  const __m128 scaled4 = _mm_mul_ps(_mm_setr_ps(p.x(), p.y(), p.z(), 0.0f), _mm_set1_ps(inverse_voxel));
  const __m128 magnitude = _mm_andnot_ps(_mm_set1_ps(-0.0f), scaled4);
  if (_mm_movemask_ps(_mm_cmplt_ps(magnitude, _mm_set1_ps(2147483648.0f))) == 0xF) {
    __m128i cells = _mm_cvttps_epi32(scaled4);
    // floor: minus one (an all-ones lane) where the truncation is above the value.
    cells = _mm_add_epi32(cells, _mm_castps_si128(_mm_cmpgt_ps(_mm_cvtepi32_ps(cells), scaled4)));
    cells = _mm_and_si128(_mm_add_epi32(cells, _mm_set1_epi32(1 << 19)), _mm_set1_epi32((1 << 20) - 1));
    const auto lane = [](__m128i v) { return static_cast<int64_t>(static_cast<uint32_t>(_mm_cvtsi128_si32(v))); };
    return (static_cast<int64_t>(tag & 1u) << 60) | (lane(cells) << 40) | (lane(_mm_srli_si128(cells, 4)) << 20) |
           lane(_mm_srli_si128(cells, 8));
  }
#endif
  const auto cell = [inverse_voxel](float x) {
    const float scaled = x * inverse_voxel;
    if (!(std::abs(scaled) < 1099511627776.0f)) return int64_t{0};  // 2^40
    auto floor_i = static_cast<int64_t>(scaled);
    if (static_cast<float>(floor_i) > scaled) --floor_i;
    const int64_t i = floor_i + (int64_t{1} << 19);
    return i & ((int64_t{1} << 20) - 1);
  };
  return (static_cast<int64_t>(tag & 1u) << 60) | (cell(p.x()) << 40) | (cell(p.y()) << 20) | cell(p.z());
}

inline uint64_t hash_key(int64_t key) {
  auto x = static_cast<uint64_t>(key);
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdULL;
  x ^= x >> 33;
  return x;
}

}  // namespace artseg::cloud
