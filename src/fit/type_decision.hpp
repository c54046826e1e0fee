// The joint type decision from a track's line and circle fits (ALGORITHM.md
// stage 2): outlier rejection, a penalised line-vs-circle comparison whose
// sample count is deflated by the residuals' correlation length, the radius
// prior of real furniture and the swept angle (the paper's 30-degree rule)
// as evidence, and a confidence in [0.5, 1].
#pragma once

#include <cstddef>
#include <cstdint>

#include "fit/circle_fit.hpp"
#include "fit/line_fit.hpp"
#include "fit/fit_types.hpp"
#include "fit/swept_angle.hpp"
#include "geometry/joint.hpp"

namespace artseg::fit {

// What the decision reads (kept for logging and tests).
struct TypeEvidence {
  bool circle_ok = false;      // the circle fit succeeded (not collinear)
  double radius_m = 0.0;       // the refined circle's radius
  double swept_angle_rad = 0.0;
  size_t kept_count = 0;       // points kept after outlier rejection
  double line_rss_m2 = 0.0;    // sum of squared distances of the kept points to the line
  double circle_rss_m2 = 0.0;  // ... to the circle
  double correlation_length = 1.0;  // of the circle residuals along the track, samples
  double effective_count = 0.0;     // kept_count / correlation_length
  double delta_bic = 0.0;           // BIC(line) - BIC(circle) with the deflated count: > 0 favours the circle
};

enum class DecisionReason {
  kCircleFailed,      // no circle (collinear points)
  kRadiusTooLarge,    // beyond config.revolute_max_radius_m
  kRadiusTooSmall,    // below config.revolute_min_radius_m
  kEvidence,          // the combined evidence decided
};

struct TypeDecision {
  geometry::JointType type = geometry::JointType::kPrismatic;
  double confidence = 0.5;  // in [0.5, 1]
  double score = 0.0;       // log-odds of revolute (> 0: revolute)
  DecisionReason reason = DecisionReason::kEvidence;
};

// Gathers the evidence. kept_mask (n bytes) receives the kept points: those
// within the RANSAC inlier distance of the refined line or of the refined
// circle (a gross outlier is far from both). residual_scratch: 2 n doubles.
TypeEvidence gather_type_evidence(const Vec3* points, size_t n, const Line3& line,
                                  const uint8_t* line_inliers, const CircleFit& circle,
                                  const uint8_t* circle_inliers, const SweptAngle& swept,
                                  const artseg_config_t& config, uint8_t* kept_mask,
                                  double* residual_scratch);

TypeDecision decide_type(const TypeEvidence& evidence, const artseg_config_t& config);

// The integrated autocorrelation time 1 + 2 sum_k rho_k of a sequence of
// dim-vectors (count of them, interleaved), summed until the first
// non-positive rho_k; clamped to [1, count / 2] (1 when count < 4).
double correlation_length(const double* values, size_t count, int dim);

}  // namespace artseg::fit
