#include "fit/circle_fit.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "fit/random.hpp"
#include "geometry/unit_vector.hpp"

namespace artseg::fit {

namespace {

// Three points whose sine of the angle between the two chords is below this
// are collinear for the circumcircle.
constexpr double kCollinearSine = 1e-6;

struct CircleProblem {
  using Params = Circle3;
  const Vec3* points;
  const uint8_t* mask;
  size_t n;
  solve::RobustLoss loss;

  int dim() const { return 6; }
  void evaluate(const Params& circle, solve::Linearization& lin) const {
    for (size_t i = 0; i < n; ++i) {
      if (mask != nullptr && mask[i] == 0) continue;
      const CircleResidual r = circle_residual(circle, points[i]);
      if (lin.with_jacobian()) {
        lin.add_dense<2, 6>(r.residual, r.jacobian, loss);
      } else {
        lin.add_cost<2>(r.residual, loss);
      }
    }
  }
  Params plus(const Params& circle, const solve::ParamVector& delta) const {
    return circle_plus(circle, delta.head<6>());
  }
};

bool finite_circle(const Circle3& c) {
  return c.centre.allFinite() && c.normal.allFinite() && std::isfinite(c.radius_m);
}

double masked_cost(const Vec3* points, const uint8_t* mask, size_t n, const Circle3& circle,
                   const solve::RobustLoss& loss) {
  double cost = 0.0;
  for (size_t i = 0; i < n; ++i) {
    if (mask != nullptr && mask[i] == 0) continue;
    const double d = circle_distance(circle, points[i]);
    cost += 0.5 * loss.evaluate(d * d).rho;
  }
  return cost;
}

}  // namespace

Circle3 circle_plus(const Circle3& circle, const CircleDelta& delta) {
  Circle3 out;
  out.normal = geometry::unit_plus(circle.normal, delta.head<2>());
  out.centre = circle.centre + delta.segment<3>(2);
  out.radius_m = circle.radius_m + delta(5);
  return out;
}

double circle_distance(const Circle3& circle, const Vec3& p) {
  const Vec3 v = p - circle.centre;
  const double h = circle.normal.dot(v);
  const double in_plane = (v - h * circle.normal).norm();
  return std::hypot(h, in_plane - circle.radius_m);
}

CircleResidual circle_residual(const Circle3& circle, const Vec3& p) {
  const Vec3& n = circle.normal;
  const Vec3 v = p - circle.centre;
  const double h = n.dot(v);
  const Vec3 w = v - h * n;
  const double w_norm = w.norm();
  const Mat32 basis = geometry::tangent_basis(n);
  CircleResidual out;
  out.residual = Eigen::Vector2d(h, w_norm - circle.radius_m);
  // Row 0, h = n.v: dh/dn = v^T B, dh/dc = -n^T.
  out.jacobian.block<1, 2>(0, 0) = v.transpose() * basis;
  out.jacobian.block<1, 3>(0, 2) = -n.transpose();
  // Row 1, |w| - r with w = v - (n.v) n and w_hat orthogonal to n:
  // d|w|/dn = -h w_hat^T B, d|w|/dc = -w_hat^T, d/dr = -1.
  if (w_norm > 0.0) {
    const Vec3 w_hat = w / w_norm;
    out.jacobian.block<1, 2>(1, 0) = -h * (w_hat.transpose() * basis);
    out.jacobian.block<1, 3>(1, 2) = -w_hat.transpose();
  }
  out.jacobian(1, 5) = -1.0;
  return out;
}

FitStatus circle_through(const Vec3& a, const Vec3& b, const Vec3& c, Circle3* circle) {
  const Vec3 u = b - a;
  const Vec3 v = c - a;
  const Vec3 w = u.cross(v);
  const double w2 = w.squaredNorm();
  const double uv = u.norm() * v.norm();
  if (!(uv > 0.0) || !(w2 > kCollinearSine * kCollinearSine * uv * uv)) {
    return FitStatus::kDegenerate;
  }
  // Circumcentre: a + (|u|^2 (v x w) + |v|^2 (w x u)) / (2 |w|^2).
  const Vec3 offset = (u.squaredNorm() * v.cross(w) + v.squaredNorm() * w.cross(u)) / (2.0 * w2);
  circle->centre = a + offset;
  circle->normal = w / std::sqrt(w2);
  circle->radius_m = offset.norm();
  return FitStatus::kOk;
}

size_t mark_circle_inliers(const Vec3* points, size_t n, const Circle3& circle,
                           double distance_m, uint8_t* inlier_mask, double* rms_m) {
  size_t count = 0;
  double sum_sq = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double dist = circle_distance(circle, points[i]);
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

CircleFit ransac_circle(const Vec3* points, size_t n, const RansacSettings& settings,
                        double loss_scale_m, uint8_t* inlier_mask) {
  CircleFit fit;
  if (n < 3) {
    fit.status = FitStatus::kTooFewPoints;
    return fit;
  }
  Rng rng(settings.seed, kCircleRansacStream);
  const double stop_count = settings.stop_inlier_fraction * static_cast<double>(n);
  const solve::RobustLoss loss = solve::RobustLoss::cauchy(loss_scale_m);
  size_t best_count = 0;
  double best_sum_sq = 0.0;
  double best_robust_cost = 0.0;
  bool found = false;
  for (uint32_t iter = 0; iter < settings.iterations; ++iter) {
    // Three distinct indices, uniformly.
    const size_t i = rng.below(n);
    size_t j = rng.below(n - 1);
    if (j >= i) ++j;
    size_t k = rng.below(n - 2);
    const size_t lo = i < j ? i : j;
    const size_t hi = i < j ? j : i;
    if (k >= lo) ++k;
    if (k >= hi) ++k;
    Circle3 hypothesis;
    if (circle_through(points[i], points[j], points[k], &hypothesis) != FitStatus::kOk) continue;
    size_t count = 0;
    double sum_sq = 0.0;
    double robust_cost = 0.0;
    for (size_t m = 0; m < n; ++m) {
      const double d = circle_distance(hypothesis, points[m]);
      robust_cost += 0.5 * loss.evaluate(d * d).rho;
      if (d <= settings.inlier_distance_m) {
        ++count;
        sum_sq += d * d;
      }
    }
    if (!found || count > best_count || (count == best_count && sum_sq < best_sum_sq)) {
      best_count = count;
      best_sum_sq = sum_sq;
      fit.circle = hypothesis;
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
    for (size_t m = 0; m < n; ++m) inlier_mask[m] = 0;
    return fit;
  }
  fit.status = FitStatus::kOk;
  fit.inlier_count = mark_circle_inliers(points, n, fit.circle, settings.inlier_distance_m,
                                         inlier_mask, &fit.rms_inlier_m);
  return fit;
}

solve::LmResult refine_circle(const Vec3* points, const uint8_t* mask, size_t n,
                              double loss_scale_m, Circle3* circle) {
  const CircleProblem problem{points, mask, n, solve::RobustLoss::cauchy(loss_scale_m)};
  solve::LmOptions options;
  options.termination.max_iterations = 50;
  return solve::solve_levenberg_marquardt(problem, *circle, options);
}

bool algebraic_circle(const Vec3* points, const uint8_t* mask, size_t n, Circle3* circle) {
  Vec3 centroid = Vec3::Zero();
  size_t count = 0;
  for (size_t i = 0; i < n; ++i) {
    if (mask[i] != 0) {
      centroid += points[i];
      ++count;
    }
  }
  if (count < 3) return false;
  centroid /= static_cast<double>(count);
  Mat3 scatter = Mat3::Zero();
  for (size_t i = 0; i < n; ++i) {
    if (mask[i] != 0) scatter += (points[i] - centroid) * (points[i] - centroid).transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(scatter);
  if (eigen.info() != Eigen::Success) return false;
  const Vec3 e1 = eigen.eigenvectors().col(2);
  const Vec3 e2 = eigen.eigenvectors().col(1);
  const Vec3 normal = eigen.eigenvectors().col(0);
  // Kasa: x^2 + y^2 + D x + E y + F = 0 in least squares, over (D, E, F).
  Mat3 ata = Mat3::Zero();
  Vec3 atb = Vec3::Zero();
  for (size_t i = 0; i < n; ++i) {
    if (mask[i] == 0) continue;
    const Vec3 d = points[i] - centroid;
    const double x = d.dot(e1);
    const double y = d.dot(e2);
    const Vec3 row(x, y, 1.0);
    ata += row * row.transpose();
    atb += row * (-(x * x + y * y));
  }
  const Eigen::FullPivLU<Mat3> lu(ata);
  if (!lu.isInvertible()) return false;
  const Vec3 def = lu.solve(atb);
  const double cx = -0.5 * def(0);
  const double cy = -0.5 * def(1);
  const double r2 = cx * cx + cy * cy - def(2);
  if (!(r2 > 0.0) || !std::isfinite(r2)) return false;
  circle->centre = centroid + cx * e1 + cy * e2;
  circle->normal = normal.normalized();
  circle->radius_m = std::sqrt(r2);
  return finite_circle(*circle);
}

CircleFit fit_circle(const Vec3* points, size_t n, const RansacSettings& settings,
                     double loss_scale_m, uint8_t* inlier_mask) {
  CircleFit fit = ransac_circle(points, n, settings, loss_scale_m, inlier_mask);
  if (fit.status != FitStatus::kOk) return fit;
  const solve::RobustLoss loss = solve::RobustLoss::cauchy(loss_scale_m);

  Circle3 starts[3] = {fit.circle, fit.robust_hypothesis, fit.circle};
  int start_count = 2;
  if (algebraic_circle(points, inlier_mask, n, &starts[2])) start_count = 3;
  Circle3 best = fit.circle;
  double best_cost = masked_cost(points, nullptr, n, fit.circle, loss);
  int iterations = 0;
  for (int k = 0; k < start_count; ++k) {
    Circle3 candidate = starts[k];
    const solve::LmResult lm = refine_circle(points, nullptr, n, loss_scale_m, &candidate);
    iterations += lm.iterations;
    if (finite_circle(candidate) && lm.final_cost < best_cost) {
      best = candidate;
      best_cost = lm.final_cost;
    }
  }
  best.radius_m = std::abs(best.radius_m);
  fit.circle = best;
  fit.refine_cost = best_cost;
  fit.refine_iterations = iterations;
  fit.inlier_count = mark_circle_inliers(points, n, fit.circle, settings.inlier_distance_m,
                                         inlier_mask, &fit.rms_inlier_m);
  return fit;
}

}  // namespace artseg::fit
