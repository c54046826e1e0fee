// The RANSAC loop and the multi-start refinement shared by the line and the
// circle fit (ALGORITHM.md stage 2), one template on the model. No heap
// allocation.
//
// A Model provides:
//   using Shape = Line3 / Circle3;
//   static constexpr size_t kSampleSize;     // points per hypothesis
//   static constexpr uint64_t kStream;       // the seed's stream (fit_types.hpp)
//   bool through(const Vec3* sample, Shape* out) const;   // false: degenerate sample
//   double squared_distance(const Shape&, const Vec3& p) const;
//   solve::LmResult refine(const Vec3* points, size_t n, double loss_scale_m, Shape*) const;
//   bool finite(const Shape&) const;
// (The same struct also serves as the traits of fit/robust_problem.hpp.)
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fit/fit_types.hpp"
#include "solve/robust_loss.hpp"
#include "util/random.hpp"

namespace artseg::fit {

template <class Shape>
struct RansacHypotheses {
  bool found = false;    // false: every sample was degenerate
  Shape most_inliers;    // most inliers, ties by lower sum of squared inlier distances
  Shape lowest_cost;     // lowest Cauchy cost over all points (an M-estimator score)
};

// Draws `count` distinct indices in [0, n) uniformly (count <= n, count <= 3):
// index k is drawn in [0, n - k) and stepped past the earlier ones in
// ascending order.
template <class Engine>
void draw_distinct(Engine& rng, size_t n, size_t count, size_t* out) {
  size_t sorted[3] = {0, 0, 0};
  for (size_t k = 0; k < count; ++k) {
    size_t index = util::below(rng, n - k);
    for (size_t m = 0; m < k; ++m) {
      if (index >= sorted[m]) ++index;
    }
    out[k] = index;
    size_t m = k;  // insert into the sorted prefix
    while (m > 0 && sorted[m - 1] > index) {
      sorted[m] = sorted[m - 1];
      --m;
    }
    sorted[m] = index;
  }
}

// The RANSAC loop: settings.iterations hypotheses from kSampleSize-point
// samples drawn with util::Xoshiro256ss(settings.seed, Model::kStream); stops
// early once settings.stop_inlier_fraction of the points are inliers of the
// best one. Keeps the best hypotheses, not the last. Needs n >= kSampleSize.
template <class Model>
RansacHypotheses<typename Model::Shape> ransac_hypotheses(const Model& model, const Vec3* points,
                                                           size_t n, const RansacSettings& settings,
                                                           double loss_scale_m) {
  static_assert(Model::kSampleSize <= 3, "draw_distinct draws at most 3 indices");
  using Shape = typename Model::Shape;
  RansacHypotheses<Shape> out;
  util::Xoshiro256ss rng(settings.seed, Model::kStream);
  const double stop_count = settings.stop_inlier_fraction * static_cast<double>(n);
  const double d2_max = settings.inlier_distance_m * settings.inlier_distance_m;
  const solve::RobustLoss loss = solve::RobustLoss::cauchy(loss_scale_m);
  size_t best_count = 0;
  double best_sum_sq = 0.0;
  double best_robust_cost = 0.0;
  for (uint32_t iter = 0; iter < settings.iterations; ++iter) {
    size_t index[Model::kSampleSize];
    draw_distinct(rng, n, Model::kSampleSize, index);
    Vec3 sample[Model::kSampleSize];
    for (size_t k = 0; k < Model::kSampleSize; ++k) sample[k] = points[index[k]];
    Shape hypothesis;
    if (!model.through(sample, &hypothesis)) continue;
    size_t count = 0;
    double sum_sq = 0.0;
    double robust_cost = 0.0;
    for (size_t m = 0; m < n; ++m) {
      const double d2 = model.squared_distance(hypothesis, points[m]);
      robust_cost += 0.5 * loss.evaluate(d2).rho;
      if (d2 <= d2_max) {
        ++count;
        sum_sq += d2;
      }
    }
    if (!out.found || count > best_count || (count == best_count && sum_sq < best_sum_sq)) {
      best_count = count;
      best_sum_sq = sum_sq;
      out.most_inliers = hypothesis;
    }
    if (!out.found || robust_cost < best_robust_cost) {
      best_robust_cost = robust_cost;
      out.lowest_cost = hypothesis;
    }
    out.found = true;
    if (static_cast<double>(best_count) >= stop_count) break;
  }
  return out;
}

// Marks the points within distance_m of the shape (inlier_mask, n bytes);
// returns their count and (optionally) the RMS of their distances.
template <class Model>
size_t mark_inliers(const Model& model, const Vec3* points, size_t n,
                    const typename Model::Shape& shape, double distance_m, uint8_t* inlier_mask,
                    double* rms_m) {
  const double d2_max = distance_m * distance_m;
  size_t count = 0;
  double sum_sq = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double d2 = model.squared_distance(shape, points[i]);
    const bool inlier = d2 <= d2_max;
    inlier_mask[i] = inlier ? 1 : 0;
    if (inlier) {
      ++count;
      sum_sq += d2;
    }
  }
  if (rms_m != nullptr) *rms_m = count > 0 ? std::sqrt(sum_sq / static_cast<double>(count)) : 0.0;
  return count;
}

// RANSAC into a fit result (LineFit, CircleFit: status, the shape in the
// member `shape`, robust_hypothesis, inlier_count, rms_inlier_m) and the
// inliers of the most-inliers hypothesis in inlier_mask (n bytes).
// kTooFewPoints below kSampleSize points, kDegenerate when every sample was.
template <class Model, class Fit>
Fit ransac_fit(const Model& model, typename Model::Shape Fit::*shape, const Vec3* points, size_t n,
               const RansacSettings& settings, double loss_scale_m, uint8_t* inlier_mask) {
  Fit fit;
  if (n < Model::kSampleSize) {
    fit.status = FitStatus::kTooFewPoints;
    return fit;
  }
  const RansacHypotheses<typename Model::Shape> hypotheses =
      ransac_hypotheses(model, points, n, settings, loss_scale_m);
  fit.*shape = hypotheses.most_inliers;
  fit.robust_hypothesis = hypotheses.lowest_cost;
  if (!hypotheses.found) {
    fit.status = FitStatus::kDegenerate;
    for (size_t i = 0; i < n; ++i) inlier_mask[i] = 0;
    return fit;
  }
  fit.status = FitStatus::kOk;
  fit.inlier_count = mark_inliers(model, points, n, fit.*shape, settings.inlier_distance_m,
                                  inlier_mask, &fit.rms_inlier_m);
  return fit;
}

// 0.5 * sum of Cauchy rho over all points.
template <class Model>
double robust_cost(const Model& model, const Vec3* points, size_t n,
                   const typename Model::Shape& shape, const solve::RobustLoss& loss) {
  double cost = 0.0;
  for (size_t i = 0; i < n; ++i) cost += 0.5 * loss.evaluate(model.squared_distance(shape, points[i])).rho;
  return cost;
}

struct Refinement {
  double cost = 0.0;  // of the kept shape
  int iterations = 0;  // summed over the starts
};

// The Cauchy refinement over all points from each of the starts; *best
// receives the lowest final cost's shape, or starts[0] unrefined when no
// refinement lowers its cost.
template <class Model>
Refinement refine_from_starts(const Model& model, const Vec3* points, size_t n, double loss_scale_m,
                              const typename Model::Shape* starts, int start_count,
                              typename Model::Shape* best) {
  const solve::RobustLoss loss = solve::RobustLoss::cauchy(loss_scale_m);
  Refinement out;
  *best = starts[0];
  out.cost = robust_cost(model, points, n, starts[0], loss);
  for (int k = 0; k < start_count; ++k) {
    typename Model::Shape candidate = starts[k];
    const solve::LmResult lm = model.refine(points, n, loss_scale_m, &candidate);
    out.iterations += lm.iterations;
    if (model.finite(candidate) && lm.final_cost < out.cost) {
      *best = candidate;
      out.cost = lm.final_cost;
    }
  }
  return out;
}

}  // namespace artseg::fit
