// Simple synthetic point sets for the RANSAC and API tests (the realistic
// hand tracks are in tests/support/track_sim.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "fit/fit_types.hpp"
#include "support/random.hpp"

namespace artseg::test {

// n points evenly along a segment of the line, N(0, sigma) per axis.
inline std::vector<Vec3> noisy_line(const fit::Line3& line, double length_m, size_t n,
                                    double sigma_m, std::mt19937_64& rng) {
  test::Normal noise(0.0, sigma_m);
  std::vector<Vec3> points;
  for (size_t i = 0; i < n; ++i) {
    const double s = length_m * static_cast<double>(i) / static_cast<double>(n - 1);
    points.push_back(line.point + s * line.direction + test::draw_vec3(noise, rng));
  }
  return points;
}

// n points evenly on the arc [0, sweep_rad] of the circle, starting at the
// circle's tangent_basis first column, counter-clockwise about the normal.
inline std::vector<Vec3> noisy_arc(const fit::Circle3& circle, double sweep_rad, size_t n,
                                   double sigma_m, std::mt19937_64& rng) {
  test::Normal noise(0.0, sigma_m);
  const Vec3 e1 = circle.normal.unitOrthogonal();
  const Vec3 e2 = circle.normal.cross(e1);
  std::vector<Vec3> points;
  for (size_t i = 0; i < n; ++i) {
    const double a = sweep_rad * static_cast<double>(i) / static_cast<double>(n - 1);
    points.push_back(circle.centre + circle.radius_m * (std::cos(a) * e1 + std::sin(a) * e2) +
                     test::draw_vec3(noise, rng));
  }
  return points;
}

// round(fraction * n) distinct positions in [0, n), in a random order (the
// first ones of a shuffle); is_outlier is reset to n times false.
inline std::vector<size_t> outlier_positions(size_t n, double fraction, std::mt19937_64& rng,
                                             std::vector<bool>* is_outlier) {
  const size_t count = static_cast<size_t>(std::lround(fraction * static_cast<double>(n)));
  is_outlier->assign(n, false);
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  test::shuffle(order, rng);
  order.resize(count);
  return order;
}

// Replaces the given fraction of the points (every k-th, deterministic
// positions) by uniform points in a box of half-size box_m about centre_m.
inline void add_outliers(std::vector<Vec3>& points, double fraction, const Vec3& centre,
                         double box_m, std::mt19937_64& rng, std::vector<bool>* is_outlier) {
  const std::vector<size_t> order = outlier_positions(points.size(), fraction, rng, is_outlier);
  for (size_t k = 0; k < order.size(); ++k) {
    points[order[k]] = centre + random_vec(rng, box_m);
    (*is_outlier)[order[k]] = true;
  }
}

// Moves the given fraction of the points (random positions) by a gross jump
// of jump_lo..jump_hi m in a uniform direction (a detector on the wrong blob).
inline void add_jumps(std::vector<Vec3>& points, double fraction, double jump_lo, double jump_hi,
                      std::mt19937_64& rng, std::vector<bool>* is_outlier) {
  const std::vector<size_t> order = outlier_positions(points.size(), fraction, rng, is_outlier);
  for (size_t k = 0; k < order.size(); ++k) {
    const double jump_m = random_uniform(rng, jump_lo, jump_hi);  // then the direction
    points[order[k]] += jump_m * random_unit(rng);
    (*is_outlier)[order[k]] = true;
  }
}

inline double angle_between_lines_rad(const Vec3& a, const Vec3& b) {
  return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized()))));
}

}  // namespace artseg::test
