#include "fit/type_decision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace artseg::fit {

namespace {

constexpr double kPi = 3.14159265358979323846;
// The residual floor per point (m): below the noise of any depth sensor, it
// only keeps the log-ratio finite for synthetic noise-free input.
constexpr double kResidualFloor_m = 1e-4;
// Residual dimensions per point: both models leave a 2-D residual (the line's
// perpendicular offset, the circle's out-of-plane and radial offsets).
constexpr double kResidualDims = 2.0;
// The circle's extra parameters over the line's (6 vs 4).
constexpr double kExtraCircleParams = 2.0;

// The log-odds above are overconfident (the wobble prior is crude): the
// confidence is logistic(kConfidenceScale * |log-odds|), the scale fitted by
// log-loss on the tuning tracks (seeds 3..1502 of tests/support/track_sim's
// first version, before its draws were made portable;
// confidence bins 0.5-0.6 ... 0.9-1.0 then held 69, 83, 88, 90, 95 % right).
// Re-checked with the 1.5 mm bow scale (session 5): still the log-loss
// optimum on the first profile's tuning tracks (bins 68, 76, 85, 87, 94 %
// right); on the tracked-handle profile the optimum is 1.0 (0.3 is cautious).
constexpr double kConfidenceScale = 0.3;

double logistic_confidence(double score) {
  return 1.0 / (1.0 + std::exp(-kConfidenceScale * std::abs(score)));
}

}  // namespace

double correlation_length(const double* values, size_t count, int dim) {
  if (count < 4) return 1.0;
  const size_t d = static_cast<size_t>(dim);
  double zero_lag = 0.0;
  for (size_t i = 0; i < count * d; ++i) zero_lag += values[i] * values[i];
  if (!(zero_lag > 0.0)) return 1.0;
  double tau = 1.0;
  for (size_t lag = 1; lag < count / 2; ++lag) {
    double sum = 0.0;
    for (size_t i = 0; i + lag < count; ++i) {
      for (size_t k = 0; k < d; ++k) sum += values[i * d + k] * values[(i + lag) * d + k];
    }
    const double rho = sum / zero_lag;
    if (!(rho > 0.0)) break;
    tau += 2.0 * rho;
  }
  return std::clamp(tau, 1.0, std::max(1.0, 0.5 * static_cast<double>(count)));
}

TypeEvidence gather_type_evidence(const Vec3* points, size_t n, const Line3& line,
                                  const uint8_t* line_inliers, const CircleFit& circle,
                                  const uint8_t* circle_inliers, const SweptAngle& swept,
                                  const artseg_config_t& config, uint8_t* kept_mask,
                                  double* residual_scratch) {
  (void)config;
  TypeEvidence ev;
  ev.circle_ok = circle.status == FitStatus::kOk;
  ev.radius_m = ev.circle_ok ? circle.circle.radius_m : 0.0;
  ev.swept_angle_rad = ev.circle_ok ? swept.max_abs_rad : 0.0;
  size_t kept = 0;
  double line_rss = 0.0;
  double circle_rss = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const bool keep = line_inliers[i] != 0 || (ev.circle_ok && circle_inliers[i] != 0);
    kept_mask[i] = keep ? 1 : 0;
    if (!keep) continue;
    const double dl = line_distance(line, points[i]);
    line_rss += dl * dl;
    if (ev.circle_ok) {
      const CircleResidual r = circle_residual(circle.circle, points[i]);
      circle_rss += r.residual.squaredNorm();
      residual_scratch[2 * kept] = r.residual(0);
      residual_scratch[2 * kept + 1] = r.residual(1);
    }
    ++kept;
  }
  ev.kept_count = kept;
  ev.line_rss_m2 = line_rss;
  ev.circle_rss_m2 = circle_rss;
  if (!ev.circle_ok || kept < 3) return ev;
  ev.correlation_length = correlation_length(residual_scratch, kept, 2);
  ev.effective_count = static_cast<double>(kept) / ev.correlation_length;
  const double floor_rss = static_cast<double>(kept) * kResidualFloor_m * kResidualFloor_m;
  const double log_ratio =
      std::log(std::max(line_rss, floor_rss)) - std::log(std::max(circle_rss, floor_rss));
  // -2 log L = D n log(RSS / (D n)) for D-dimensional Gaussian residuals; the
  // BIC penalty k log(D n), both with the effective count.
  const double observations = kResidualDims * ev.effective_count;
  ev.delta_bic = observations * log_ratio - kExtraCircleParams * std::log(observations);
  ev.bow_m = ev.radius_m * (1.0 - std::cos(0.5 * std::min(ev.swept_angle_rad, kPi)));
  return ev;
}

TypeDecision decide_type(const TypeEvidence& ev, const artseg_config_t& config) {
  TypeDecision out;
  if (!ev.circle_ok) {
    out.reason = DecisionReason::kCircleFailed;
    out.confidence = 1.0;
    out.score = -std::numeric_limits<double>::infinity();
    return out;
  }
  if (ev.radius_m > config.revolute_max_radius_m) {
    out.reason = DecisionReason::kRadiusTooLarge;
  } else if (ev.radius_m < config.revolute_min_radius_m) {
    out.reason = DecisionReason::kRadiusTooSmall;
  }
  if (out.reason != DecisionReason::kEvidence) {
    out.type = geometry::JointType::kPrismatic;
    out.score = -std::abs(0.5 * ev.delta_bic) - 1.0;
    out.confidence = logistic_confidence(out.score);
    return out;
  }
  // Log-odds of revolute: half the BIC difference approximates the log Bayes
  // factor; the wobble explains a bow b at a cost of b^2 / (2 scale^2).
  const double bow_units = ev.bow_m / config.revolute_bow_scale_m;
  out.score = std::min(0.5 * ev.delta_bic, 0.5 * bow_units * bow_units) -
              config.revolute_min_log_odds;
  out.type = out.score > 0.0 ? geometry::JointType::kRevolute : geometry::JointType::kPrismatic;
  out.confidence = logistic_confidence(out.score);
  return out;
}

}  // namespace artseg::fit
