#include "fit/line_fit.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "fit/random.hpp"
#include "geometry/unit_vector.hpp"

namespace artseg::fit {

namespace {

// Two points closer than this give no direction.
constexpr double kMinSampleSeparation_m = 1e-9;

// The least-squares problem of refine_line, in the shape solve_levenberg_marquardt wants.
struct LineProblem {
  using Params = Line3;
  const Vec3* points;
  const uint8_t* mask;
  size_t n;
  solve::RobustLoss loss;

  int dim() const { return 4; }
  void evaluate(const Params& line, solve::Linearization& lin) const {
    for (size_t i = 0; i < n; ++i) {
      if (mask != nullptr && mask[i] == 0) continue;
      const LineResidual r = line_residual(line, points[i]);
      if (lin.with_jacobian()) {
        lin.add_dense<3, 4>(r.residual, r.jacobian, loss);
      } else {
        lin.add_cost<3>(r.residual, loss);
      }
    }
  }
  Params plus(const Params& line, const solve::ParamVector& delta) const {
    return line_plus(line, delta.head<4>());
  }
};

// The total-least-squares line of the masked points (centroid + principal axis).
bool principal_line(const Vec3* points, const uint8_t* mask, size_t n, Line3* line) {
  Vec3 centroid = Vec3::Zero();
  size_t count = 0;
  for (size_t i = 0; i < n; ++i) {
    if (mask[i] != 0) {
      centroid += points[i];
      ++count;
    }
  }
  if (count < 2) return false;
  centroid /= static_cast<double>(count);
  Mat3 scatter = Mat3::Zero();
  for (size_t i = 0; i < n; ++i) {
    if (mask[i] != 0) {
      const Vec3 d = points[i] - centroid;
      scatter += d * d.transpose();
    }
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(scatter);
  if (eigen.info() != Eigen::Success || !(eigen.eigenvalues()(2) > 0.0)) return false;
  line->point = centroid;
  line->direction = eigen.eigenvectors().col(2).normalized();
  return true;
}

double robust_line_cost(const Vec3* points, size_t n, const Line3& line,
                        const solve::RobustLoss& loss) {
  double cost = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double d = line_distance(line, points[i]);
    cost += 0.5 * loss.evaluate(d * d).rho;
  }
  return cost;
}

size_t first_inlier(const uint8_t* mask, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    if (mask[i] != 0) return i;
  }
  return 0;
}

}  // namespace

Line3 line_plus(const Line3& line, const LineDelta& delta) {
  Line3 out;
  out.direction = geometry::unit_plus(line.direction, delta.head<2>());
  out.point = line.point + geometry::tangent_basis(line.direction) * delta.tail<2>();
  return out;
}

double line_distance(const Line3& line, const Vec3& p) {
  const Vec3 v = p - line.point;
  return (v - v.dot(line.direction) * line.direction).norm();
}

LineResidual line_residual(const Line3& line, const Vec3& p) {
  const Vec3& d = line.direction;
  const Vec3 v = p - line.point;
  const double along = d.dot(v);
  const Mat32 basis = geometry::tangent_basis(d);
  LineResidual out;
  out.residual = v - along * d;
  // d -> d + B e: dr = -(B e (d.v) + d (v^T B e)).
  out.jacobian.leftCols<2>() = -(along * basis + d * (v.transpose() * basis));
  // x0 -> x0 + B f: dr = -(I - d d^T) B f = -B f.
  out.jacobian.rightCols<2>() = -basis;
  return out;
}

size_t mark_line_inliers(const Vec3* points, size_t n, const Line3& line, double distance_m,
                         uint8_t* inlier_mask, double* rms_m) {
  size_t count = 0;
  double sum_sq = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double dist = line_distance(line, points[i]);
    const bool inlier = dist <= distance_m;
    inlier_mask[i] = inlier ? 1 : 0;
    if (inlier) {
      ++count;
      sum_sq += dist * dist;
    }
  }
  if (rms_m != nullptr) *rms_m = count > 0 ? std::sqrt(sum_sq / static_cast<double>(count)) : 0.0;
  return count;
}

LineFit ransac_line(const Vec3* points, size_t n, const RansacSettings& settings,
                    double loss_scale_m, uint8_t* inlier_mask) {
  LineFit fit;
  if (n < 2) {
    fit.status = FitStatus::kTooFewPoints;
    return fit;
  }
  Rng rng(settings.seed, kLineRansacStream);
  const double stop_count = settings.stop_inlier_fraction * static_cast<double>(n);
  const double d2_max = settings.inlier_distance_m * settings.inlier_distance_m;
  const solve::RobustLoss loss = solve::RobustLoss::cauchy(loss_scale_m);
  size_t best_count = 0;
  double best_sum_sq = 0.0;
  double best_robust_cost = 0.0;
  bool found = false;
  for (uint32_t iter = 0; iter < settings.iterations; ++iter) {
    const size_t i = rng.below(n);
    size_t j = rng.below(n - 1);
    if (j >= i) ++j;
    const Vec3 chord = points[j] - points[i];
    const double length = chord.norm();
    if (!(length > kMinSampleSeparation_m)) continue;
    const Line3 hypothesis{points[i], chord / length};
    size_t count = 0;
    double sum_sq = 0.0;
    double robust_cost = 0.0;
    for (size_t k = 0; k < n; ++k) {
      const Vec3 v = points[k] - hypothesis.point;
      const double d2 = (v - v.dot(hypothesis.direction) * hypothesis.direction).squaredNorm();
      robust_cost += 0.5 * loss.evaluate(d2).rho;
      if (d2 <= d2_max) {
        ++count;
        sum_sq += d2;
      }
    }
    if (!found || count > best_count || (count == best_count && sum_sq < best_sum_sq)) {
      best_count = count;
      best_sum_sq = sum_sq;
      fit.line = hypothesis;
    }
    if (!found || robust_cost < best_robust_cost) {
      best_robust_cost = robust_cost;
      fit.robust_hypothesis = hypothesis;
    }
    found = true;
    if (static_cast<double>(best_count) >= stop_count) break;
  }
  if (!found) {
    fit.status = FitStatus::kDegenerate;
    for (size_t k = 0; k < n; ++k) inlier_mask[k] = 0;
    return fit;
  }
  fit.status = FitStatus::kOk;
  fit.inlier_count = mark_line_inliers(points, n, fit.line, settings.inlier_distance_m,
                                       inlier_mask, &fit.rms_inlier_m);
  return fit;
}

solve::LmResult refine_line(const Vec3* points, const uint8_t* mask, size_t n, double loss_scale_m,
                            Line3* line) {
  const LineProblem problem{points, mask, n, solve::RobustLoss::cauchy(loss_scale_m)};
  solve::LmOptions options;
  options.termination.max_iterations = 30;
  return solve::solve_levenberg_marquardt(problem, *line, options);
}

LineFit fit_line(const Vec3* points, size_t n, const RansacSettings& settings, double loss_scale_m,
                 uint8_t* inlier_mask) {
  LineFit fit = ransac_line(points, n, settings, loss_scale_m, inlier_mask);
  if (fit.status != FitStatus::kOk) return fit;
  const solve::RobustLoss loss = solve::RobustLoss::cauchy(loss_scale_m);
  Line3 starts[3] = {fit.line, fit.robust_hypothesis, fit.line};
  int start_count = 2;
  if (fit.inlier_count >= 2 && principal_line(points, inlier_mask, n, &starts[2])) start_count = 3;
  Line3 best = fit.line;
  double best_cost = robust_line_cost(points, n, fit.line, loss);
  int iterations = 0;
  for (int k = 0; k < start_count; ++k) {
    Line3 candidate = starts[k];
    const solve::LmResult lm = refine_line(points, nullptr, n, loss_scale_m, &candidate);
    iterations += lm.iterations;
    if (candidate.point.allFinite() && candidate.direction.allFinite() && lm.final_cost < best_cost) {
      best = candidate;
      best_cost = lm.final_cost;
    }
  }
  fit.line = best;
  fit.refine_cost = best_cost;
  fit.refine_iterations = iterations;
  fit.inlier_count = mark_line_inliers(points, n, fit.line, settings.inlier_distance_m,
                                       inlier_mask, &fit.rms_inlier_m);
  // The point nearest the first inlier (ALGORITHM.md: prismatic axis_point).
  const Vec3 first = points[first_inlier(inlier_mask, n)];
  fit.line.point += (first - fit.line.point).dot(fit.line.direction) * fit.line.direction;
  return fit;
}

}  // namespace artseg::fit
