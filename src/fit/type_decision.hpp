// The joint type decision from a track's line and circle fits (ALGORITHM.md
// stage 2), after the jump rejection of fit_track:
//   - a circle outside [revolute_min_radius_m, revolute_max_radius_m] is a line;
//   - otherwise the log-odds of revolute is
//       min(dBIC / 2, bow^2 / (2 revolute_bow_scale_m^2)) - revolute_min_log_odds
//     dBIC: the BIC difference of line and circle (2 extra parameters) with the
//     sample count deflated by the circle residuals' correlation length;
//     bow: the circle's sagitta over the swept angle. The min says: the circle
//     must explain the data better than the line (BIC; the slow wobble is
//     discounted through the correlation length) AND bend by more than a few
//     millimetres (revolute_bow_scale_m 1.5 mm: a bow under 4.7 mm is a line).
//     The swept angle (the paper's 30-degree rule) enters through the bow; a
//     separate 30-degree term added nothing on the tuning tracks (measured).
//     Tried on the tuning tracks and left out (no gain, see
//     tests/fit/test_type_decision.cpp): a bow scale of 6 mm (+0.5 % on the
//     hand-in-depth profile, -9 % on the tracked-handle one), a bow scale
//     growing with the track's wobble beyond its white noise (the circle
//     absorbs the wobble: nothing is left to measure), a Gaussian-process
//     wobble (low-order Fourier terms in time shared by both hypotheses) with
//     a bow term in the chord coordinate, and a logistic model of 12 features.
//     The cost of the small scale: a track whose error is a smooth,
//     systematic bend is typed revolute. The catalog's one such case is the
//     shallow desk drawer's hand track without person masks (the arm pulls
//     the hand centroid: a 1.2 cm bow over 14 points, 4 mm scatter), which
//     the hand baseline now types revolute (confidence 0.78; the estimator's
//     depth check still types it prismatic). A scale of 4 mm would keep it
//     prismatic at 93 % (instead of 98 %) on the tracked-handle tuning tracks.
//   - confidence = logistic(0.3 |log-odds|), in [0.5, 1] (the 0.3 calibrated on
//     the tuning tracks, see type_decision.cpp).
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
  double bow_m = 0.0;  // the circle's sagitta over its swept angle, r (1 - cos(min(swept, pi) / 2))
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
