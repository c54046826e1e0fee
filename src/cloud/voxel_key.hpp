// Integer voxel keys and their hash, shared by the voxelisers.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include <Eigen/Core>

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
