// A small seeded pseudo-random generator for RANSAC: xoshiro256** (Blackman &
// Vigna, 2018) seeded through splitmix64. Deterministic on every platform:
// same seed, same sequence. Never seeded from the clock or std::random_device.
#pragma once

#include <cstddef>
#include <cstdint>

namespace artseg::fit {

// One step of splitmix64: advances *state and returns a well-mixed 64-bit value.
inline uint64_t splitmix64(uint64_t* state) {
  uint64_t z = (*state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class Rng {
 public:
  // stream separates independent sequences drawn from one seed (line, circle).
  explicit Rng(uint64_t seed, uint64_t stream = 0) {
    uint64_t sm = seed ^ (stream * 0xd1b54a32d192ed03ULL);
    for (uint64_t& word : state_) word = splitmix64(&sm);
  }

  uint64_t next() {
    const uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, n) for n >= 1 (Lemire's multiply-shift; the bias is below
  // 2^-32 for the n RANSAC uses, a few thousand at most).
  size_t below(size_t n) {
    const uint64_t high = next() >> 32;
    return static_cast<size_t>((high * static_cast<uint64_t>(n)) >> 32);
  }

  // Uniform in [0, 1).
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t state_[4] = {0, 0, 0, 0};
};

}  // namespace artseg::fit
