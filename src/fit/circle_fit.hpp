// RANSAC circle fit in 3D (3-point circumcircle hypotheses) followed by a
// non-linear refinement under the Cauchy loss (ALGORITHM.md stage 2; authors:
// Cauchy scale 1 cm). No heap allocation: the caller gives the points and an
// n-byte inlier mask.
#pragma once

#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "fit/fit_types.hpp"
#include "solve/levenberg_marquardt.hpp"

namespace artseg::fit {

// Tangent step of a circle: [0, 2) the normal on S^2 (geometry::unit_plus in
// tangent_basis(normal)), [2, 5) the centre, [5] the radius (m).
using CircleDelta = Eigen::Matrix<double, 6, 1>;
Circle3 circle_plus(const Circle3& circle, const CircleDelta& delta);

// Distance of p from the circle (the curve, not the disc), m.
double circle_distance(const Circle3& circle, const Vec3& p);

// The residual r = (n.(p - c), |w| - radius), w = the in-plane part of p - c,
// so |r| is the distance to the circle, and its analytic Jacobian with
// respect to a CircleDelta at zero. On the axis (w = 0) the radial row's
// derivatives with respect to the normal and centre are set to zero.
struct CircleResidual {
  Eigen::Vector2d residual = Eigen::Vector2d::Zero();
  Eigen::Matrix<double, 2, 6> jacobian = Eigen::Matrix<double, 2, 6>::Zero();
};
CircleResidual circle_residual(const Circle3& circle, const Vec3& p);

// The circle through three points; kDegenerate when they are (nearly)
// collinear or coincident (sin of the angle at a below 1e-6).
FitStatus circle_through(const Vec3& a, const Vec3& b, const Vec3& c, Circle3* circle);

struct CircleFit {
  FitStatus status = FitStatus::kTooFewPoints;
  Circle3 circle;
  size_t inlier_count = 0;
  double rms_inlier_m = 0.0;
  int refine_iterations = 0;
  double refine_cost = 0.0;  // 0.5 * sum of Cauchy rho over all points at the solution
  // RANSAC also remembers the hypothesis of lowest robust cost (0.5 * sum of
  // Cauchy rho over all points, an M-estimator score): with a wide inlier
  // distance the most-inliers hypothesis can be a wrong circle that grabs
  // outliers, and the refinement starts from both.
  Circle3 robust_hypothesis;
};

// RANSAC alone: 3-point hypotheses drawn with util::Xoshiro256ss(seed, kCircleRansacStream).
// Keeps the BEST hypothesis (most inliers, ties by lower sum of squared
// inlier distances), and the one of lowest Cauchy cost with scale
// loss_scale_m. kDegenerate when every sample was collinear. Needs n >= 3.
CircleFit ransac_circle(const Vec3* points, size_t n, const RansacSettings& settings,
                        double loss_scale_m, uint8_t* inlier_mask);

// Refines *circle on the points with mask[i] != 0 (NULL: all) under the Cauchy loss.
solve::LmResult refine_circle(const Vec3* points, const uint8_t* mask, size_t n,
                              double loss_scale_m, Circle3* circle);

// The algebraic (Kasa) circle of the masked points in their principal plane:
// a closed-form start independent of the RANSAC sample. False when the points
// are collinear or too few.
bool algebraic_circle(const Vec3* points, const uint8_t* mask, size_t n, Circle3* circle);

// The whole circle fit: RANSAC; the Cauchy refinement over all points
// started from the most-inliers hypothesis, the lowest-cost hypothesis and
// the algebraic circle of the inliers, keeping the lowest final cost; then
// the inliers of the refined circle (written to inlier_mask).
CircleFit fit_circle(const Vec3* points, size_t n, const RansacSettings& settings,
                     double loss_scale_m, uint8_t* inlier_mask);

size_t mark_circle_inliers(const Vec3* points, size_t n, const Circle3& circle,
                           double distance_m, uint8_t* inlier_mask, double* rms_m);

}  // namespace artseg::fit
