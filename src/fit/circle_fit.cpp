#include "fit/circle_fit.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "fit/masked_moments.hpp"
#include "fit/ransac.hpp"
#include "fit/robust_problem.hpp"
#include "geometry/unit_vector.hpp"

namespace artseg::fit {

namespace {

// Three points whose sine of the angle between the two chords is below this
// are collinear for the circumcircle.
constexpr double kCollinearSine = 1e-6;

bool finite_circle(const Circle3& c) {
  return c.centre.allFinite() && c.normal.allFinite() && std::isfinite(c.radius_m);
}

// The circle for the shared RANSAC driver (fit/ransac.hpp).
struct CircleModel {
  using Shape = Circle3;
  static constexpr size_t kSampleSize = 3;
  static constexpr uint64_t kStream = kCircleRansacStream;
  static constexpr int kDim = 6;
  static constexpr int kResidualDim = 2;
  static CircleResidual residual(const Circle3& circle, const Vec3& p) { return circle_residual(circle, p); }
  static Circle3 plus(const Circle3& circle, const CircleDelta& delta) { return circle_plus(circle, delta); }
  bool through(const Vec3* sample, Circle3* circle) const {
    return circle_through(sample[0], sample[1], sample[2], circle) == FitStatus::kOk;
  }
  double squared_distance(const Circle3& circle, const Vec3& p) const {
    const double d = circle_distance(circle, p);
    return d * d;
  }
  solve::LmResult refine(const Vec3* points, size_t n, double loss_scale_m, Circle3* circle) const {
    return refine_circle(points, nullptr, n, loss_scale_m, circle);
  }
  bool finite(const Circle3& circle) const { return finite_circle(circle); }
};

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
  return mark_inliers(CircleModel{}, points, n, circle, distance_m, inlier_mask, rms_m);
}

CircleFit ransac_circle(const Vec3* points, size_t n, const RansacSettings& settings,
                        double loss_scale_m, uint8_t* inlier_mask) {
  return ransac_fit(CircleModel{}, &CircleFit::circle, points, n, settings, loss_scale_m, inlier_mask);
}

solve::LmResult refine_circle(const Vec3* points, const uint8_t* mask, size_t n,
                              double loss_scale_m, Circle3* circle) {
  const RobustProblem<CircleModel> problem{points, mask, n, solve::RobustLoss::cauchy(loss_scale_m)};
  solve::LmOptions options;
  options.termination.max_iterations = 50;
  return solve::solve_levenberg_marquardt(problem, *circle, options);
}

bool algebraic_circle(const Vec3* points, const uint8_t* mask, size_t n, Circle3* circle) {
  Vec3 centroid;
  Mat3 scatter;
  if (masked_centroid_scatter(points, mask, n, centroid, scatter) < 3) return false;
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
  Circle3 starts[3] = {fit.circle, fit.robust_hypothesis, fit.circle};
  int start_count = 2;
  if (algebraic_circle(points, inlier_mask, n, &starts[2])) start_count = 3;
  Circle3 best;
  const Refinement refinement =
      refine_from_starts(CircleModel{}, points, n, loss_scale_m, starts, start_count, &best);
  best.radius_m = std::abs(best.radius_m);
  fit.circle = best;
  fit.refine_cost = refinement.cost;
  fit.refine_iterations = refinement.iterations;
  fit.inlier_count = mark_circle_inliers(points, n, fit.circle, settings.inlier_distance_m,
                                         inlier_mask, &fit.rms_inlier_m);
  return fit;
}

}  // namespace artseg::fit
