// RANSAC line fit in 3D followed by a robust non-linear refinement
// (ALGORITHM.md stage 2). No heap allocation: the caller gives the points and
// an n-byte inlier mask.
#pragma once

#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "fit/fit_types.hpp"
#include "solve/levenberg_marquardt.hpp"

namespace artseg::fit {

// Tangent step of a line: [0, 2) the direction on S^2 (geometry::unit_plus),
// [2, 4) the point moved in the plane orthogonal to the direction (a shift
// along the line does not change it), both in tangent_basis(direction).
using LineDelta = Eigen::Matrix<double, 4, 1>;
Line3 line_plus(const Line3& line, const LineDelta& delta);

// Distance of p from the line, m.
double line_distance(const Line3& line, const Vec3& p);

// The residual r = (I - d d^T)(p - x0) (|r| is the distance) and its analytic
// Jacobian with respect to a LineDelta at zero.
struct LineResidual {
  Vec3 residual = Vec3::Zero();
  Eigen::Matrix<double, 3, 4> jacobian = Eigen::Matrix<double, 3, 4>::Zero();
};
LineResidual line_residual(const Line3& line, const Vec3& p);

struct LineFit {
  FitStatus status = FitStatus::kTooFewPoints;
  Line3 line;
  size_t inlier_count = 0;
  double rms_inlier_m = 0.0;  // RMS distance of the inliers
  int refine_iterations = 0;
  double refine_cost = 0.0;  // 0.5 * sum of Cauchy rho over all points at the solution
  // The RANSAC hypothesis of lowest Cauchy cost over all points (see CircleFit).
  Line3 robust_hypothesis;
};

// RANSAC alone: 2-point hypotheses drawn with util::Xoshiro256ss(seed, kLineRansacStream).
// Keeps the BEST hypothesis (most inliers, ties by lower sum of squared inlier
// distances), not the last, and the one of lowest Cauchy cost (scale
// loss_scale_m). Writes the inliers of the returned line into inlier_mask
// (n bytes, 1 = inlier). Needs n >= 2.
LineFit ransac_line(const Vec3* points, size_t n, const RansacSettings& settings,
                    double loss_scale_m, uint8_t* inlier_mask);

// Refines *line on the points with mask[i] != 0 (NULL: all): least squares under the
// Cauchy loss of scale loss_scale_m, by our LM. Starts from *line.
solve::LmResult refine_line(const Vec3* points, const uint8_t* mask, size_t n, double loss_scale_m,
                            Line3* line);

// The whole line fit: RANSAC; the Cauchy refinement over all points started
// from the most-inliers hypothesis, the lowest-cost hypothesis and the
// total-least-squares line of the inliers, keeping the lowest final cost;
// then the inliers of the refined line (written to inlier_mask). The returned point is the line's point nearest
// the first inlier.
LineFit fit_line(const Vec3* points, size_t n, const RansacSettings& settings, double loss_scale_m,
                 uint8_t* inlier_mask);

// Marks the points within distance_m of the line; returns their count and
// (optionally) the RMS of their distances.
size_t mark_line_inliers(const Vec3* points, size_t n, const Line3& line, double distance_m,
                         uint8_t* inlier_mask, double* rms_m);

}  // namespace artseg::fit
