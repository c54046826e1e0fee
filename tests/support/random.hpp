// Seeded random helpers for tests (never seeded from the clock). The engine
// std::mt19937_64 is fixed by the standard; the distributions are ours
// (util/random.hpp), not std::*_distribution, whose algorithms each standard
// library chooses: a seed gives the same test data on every platform.
// Draw one value per expression (see util/random.hpp): the helpers below
// that return vectors draw their components in x, y, z order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "geometry/types.hpp"
#include "util/random.hpp"

namespace artseg::test {

// Drop-in replacements of the std distributions used by the tests.
class Normal {
 public:
  Normal(double mean, double sigma) : mean_(mean), sigma_(sigma) {}
  template <class Engine>
  double operator()(Engine& engine) {
    return mean_ + sigma_ * standard_(engine);
  }

 private:
  double mean_;
  double sigma_;
  util::StandardNormal standard_;
};

// Uniform in [lo, hi) (computed in double, then converted to T).
template <class T>
class Uniform {
 public:
  Uniform(T lo, T hi) : lo_(lo), hi_(hi) {}
  template <class Engine>
  T operator()(Engine& engine) const {
    return static_cast<T>(util::uniform(engine, static_cast<double>(lo_), static_cast<double>(hi_)));
  }

 private:
  T lo_;
  T hi_;
};

// Uniform integer in [lo, hi] (hi - lo < 2^32).
template <class T>
class UniformInt {
 public:
  UniformInt(T lo, T hi) : lo_(lo), hi_(hi) {}
  template <class Engine>
  T operator()(Engine& engine) const {
    const auto span = static_cast<size_t>(hi_ - lo_) + 1;
    return static_cast<T>(lo_ + static_cast<T>(util::below(engine, span)));
  }

 private:
  T lo_;
  T hi_;
};

// Three draws of a distribution, in x, y, z order.
template <class Distribution, class Engine>
Vec3 draw_vec3(Distribution& distribution, Engine& engine) {
  const double x = distribution(engine);
  const double y = distribution(engine);
  const double z = distribution(engine);
  return Vec3(x, y, z);
}

// Fisher-Yates shuffle (std::shuffle's algorithm is the library's choice).
template <class T, class Engine>
void shuffle(std::vector<T>& values, Engine& engine) {
  for (size_t i = values.size(); i > 1; --i) {
    const size_t j = util::below(engine, i);
    std::swap(values[i - 1], values[j]);
  }
}

inline Vec3 random_unit(std::mt19937_64& rng) {
  Normal normal(0.0, 1.0);
  Vec3 v;
  do {
    v = draw_vec3(normal, rng);
  } while (v.norm() < 1e-6);
  return v.normalized();
}

inline Vec3 random_vec(std::mt19937_64& rng, double scale) {
  Uniform<double> uniform(-scale, scale);
  return draw_vec3(uniform, rng);
}

inline double random_uniform(std::mt19937_64& rng, double lo, double hi) {
  return util::uniform(rng, lo, hi);
}

}  // namespace artseg::test
