#include "fit/line_fit.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "fit/masked_moments.hpp"
#include "fit/ransac.hpp"
#include "fit/robust_problem.hpp"
#include "geometry/unit_vector.hpp"

namespace artseg::fit {

namespace {

// Two points closer than this give no direction.
constexpr double kMinSampleSeparation_m = 1e-9;

// The total-least-squares line of the masked points (centroid + principal axis).
bool principal_line(const Vec3* points, const uint8_t* mask, size_t n, Line3* line) {
  Vec3 centroid;
  Mat3 scatter;
  if (masked_centroid_scatter(points, mask, n, centroid, scatter) < 2) return false;
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(scatter);
  if (eigen.info() != Eigen::Success || !(eigen.eigenvalues()(2) > 0.0)) return false;
  line->point = centroid;
  line->direction = eigen.eigenvectors().col(2).normalized();
  return true;
}

size_t first_inlier(const uint8_t* mask, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    if (mask[i] != 0) return i;
  }
  return 0;
}

// The line for the shared RANSAC driver (fit/ransac.hpp).
struct LineModel {
  using Shape = Line3;
  static constexpr size_t kSampleSize = 2;
  static constexpr uint64_t kStream = kLineRansacStream;
  static constexpr int kDim = 4;
  static constexpr int kResidualDim = 3;
  static LineResidual residual(const Line3& line, const Vec3& p) { return line_residual(line, p); }
  static Line3 plus(const Line3& line, const LineDelta& delta) { return line_plus(line, delta); }
  bool through(const Vec3* sample, Line3* line) const {
    const Vec3 chord = sample[1] - sample[0];
    const double length = chord.norm();
    if (!(length > kMinSampleSeparation_m)) return false;
    *line = Line3{sample[0], chord / length};
    return true;
  }
  double squared_distance(const Line3& line, const Vec3& p) const {
    const Vec3 v = p - line.point;
    return (v - v.dot(line.direction) * line.direction).squaredNorm();
  }
  solve::LmResult refine(const Vec3* points, size_t n, double loss_scale_m, Line3* line) const {
    return refine_line(points, nullptr, n, loss_scale_m, line);
  }
  bool finite(const Line3& line) const { return line.point.allFinite() && line.direction.allFinite(); }
};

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
  return mark_inliers(LineModel{}, points, n, line, distance_m, inlier_mask, rms_m);
}

LineFit ransac_line(const Vec3* points, size_t n, const RansacSettings& settings,
                    double loss_scale_m, uint8_t* inlier_mask) {
  return ransac_fit(LineModel{}, &LineFit::line, points, n, settings, loss_scale_m, inlier_mask);
}

solve::LmResult refine_line(const Vec3* points, const uint8_t* mask, size_t n, double loss_scale_m,
                            Line3* line) {
  const RobustProblem<LineModel> problem{points, mask, n, solve::RobustLoss::cauchy(loss_scale_m)};
  solve::LmOptions options;
  options.termination.max_iterations = 30;
  return solve::solve_levenberg_marquardt(problem, *line, options);
}

LineFit fit_line(const Vec3* points, size_t n, const RansacSettings& settings, double loss_scale_m,
                 uint8_t* inlier_mask) {
  LineFit fit = ransac_line(points, n, settings, loss_scale_m, inlier_mask);
  if (fit.status != FitStatus::kOk) return fit;
  Line3 starts[3] = {fit.line, fit.robust_hypothesis, fit.line};
  int start_count = 2;
  if (fit.inlier_count >= 2 && principal_line(points, inlier_mask, n, &starts[2])) start_count = 3;
  const Refinement refinement =
      refine_from_starts(LineModel{}, points, n, loss_scale_m, starts, start_count, &fit.line);
  fit.refine_cost = refinement.cost;
  fit.refine_iterations = refinement.iterations;
  fit.inlier_count = mark_line_inliers(points, n, fit.line, settings.inlier_distance_m,
                                       inlier_mask, &fit.rms_inlier_m);
  // The point nearest the first inlier (ALGORITHM.md: prismatic axis_point).
  const Vec3 first = points[first_inlier(inlier_mask, n)];
  fit.line.point += (first - fit.line.point).dot(fit.line.direction) * fit.line.direction;
  return fit;
}

}  // namespace artseg::fit
