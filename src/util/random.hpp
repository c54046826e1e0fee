// Seeded random numbers that give the same sequence on every platform,
// compiler and standard library: the engines are fully specified (xoshiro256**
// here, or std::mt19937_64, whose output the standard fixes) and the
// distributions are written out (std::normal_distribution and friends leave
// their algorithm to the library). Used by RANSAC (fit/), the fixture renderer
// and the tests' data generators. Never seeded from the clock.
//
// Portability note for callers: C++ leaves the evaluation order of function
// arguments unspecified (GCC evaluates them right to left on x86-64, left to
// right on aarch64), so never draw twice in one expression such as
// Vec3(normal(rng), normal(rng), normal(rng)); draw into named values first.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace artseg::util {

inline constexpr uint64_t kSplitMixIncrement = 0x9e3779b97f4a7c15ULL;

// SplitMix64 (Steele, Lea & Flood 2014): x + increment, then mixed; a
// well-mixed 64-bit value from any seed. A stream of them: x, x + increment, ...
inline uint64_t splitmix64(uint64_t x) {
  uint64_t z = x + kSplitMixIncrement;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// xoshiro256** (Blackman & Vigna 2018), seeded through splitmix64. A
// UniformRandomBitGenerator. stream separates independent sequences drawn
// from one seed (e.g. RANSAC's line and circle).
class Xoshiro256ss {
 public:
  using result_type = uint64_t;
  explicit Xoshiro256ss(uint64_t seed, uint64_t stream = 0) {
    uint64_t x = seed ^ (stream * 0xd1b54a32d192ed03ULL);
    for (uint64_t& word : state_) {
      word = splitmix64(x);
      x += kSplitMixIncrement;
    }
  }
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }

  result_type operator()() {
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

 private:
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t state_[4] = {0, 0, 0, 0};
};

// The distributions, for any engine with 64 random bits per call
// (Xoshiro256ss, std::mt19937_64).

// Uniform in [0, 1) from the top 53 bits.
template <class Engine>
double uniform01(Engine& engine) {
  return static_cast<double>(static_cast<uint64_t>(engine()) >> 11) * 0x1.0p-53;
}

// Uniform in [lo, hi).
template <class Engine>
double uniform(Engine& engine, double lo, double hi) {
  return lo + (hi - lo) * uniform01(engine);
}

// Uniform integer in [0, n) for n >= 1 (Lemire's multiply-shift on the top 32
// bits; the bias is below n / 2^32, negligible for the n used here).
template <class Engine>
size_t below(Engine& engine, size_t n) {
  const uint64_t high = static_cast<uint64_t>(engine()) >> 32;
  return static_cast<size_t>((high * static_cast<uint64_t>(n)) >> 32);
}

// Uniform integer in [lo, hi] (by the floor of a uniform double).
template <class Engine>
int uniform_int(Engine& engine, int lo, int hi) {
  const double span = static_cast<double>(hi - lo + 1);
  const int k = lo + static_cast<int>(std::floor(uniform01(engine) * span));
  return k > hi ? hi : k;
}

template <class Engine>
bool bernoulli(Engine& engine, double p) {
  return uniform01(engine) < p;
}

// Standard normal by the Box-Muller transform; each pair of uniforms gives
// two values (the second one is kept for the next call). std::log, std::sin
// and std::cos of glibc give the same bits on x86-64 and aarch64 (checked on
// 10^6 arguments); the transform has no other library dependence.
class StandardNormal {
 public:
  template <class Engine>
  double operator()(Engine& engine) {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = uniform01(engine);
    while (u1 <= 0.0) u1 = uniform01(engine);
    const double u2 = uniform01(engine);
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * 3.14159265358979323846 * u2;
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace artseg::util
