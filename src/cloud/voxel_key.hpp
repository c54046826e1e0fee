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

// 21 bits per axis with an offset: +-10 km at 1 cm, far beyond any depth camera.
inline int64_t voxel_key(const Eigen::Vector3f& p, float inverse_voxel) {
  const auto cell = [inverse_voxel](float x) {
    const auto i = static_cast<int64_t>(std::floor(x * inverse_voxel)) + (int64_t{1} << 20);
    return i & ((int64_t{1} << 21) - 1);
  };
  return (cell(p.x()) << 42) | (cell(p.y()) << 21) | cell(p.z());
}

inline uint64_t hash_key(int64_t key) {
  auto x = static_cast<uint64_t>(key);
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdULL;
  x ^= x >> 33;
  return x;
}

}  // namespace artseg::cloud
