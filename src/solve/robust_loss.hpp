// Robust losses rho(s) of a squared residual norm s = |r|^2, as in the
// iteratively reweighted least squares view: the cost of a residual is
// 0.5 * rho(s) and its normal-equation weight is rho'(s).
#pragma once

#include <cmath>

namespace artseg::solve {

enum class LossKind { kTrivial, kHuber, kCauchy };

struct LossValue {
  double rho = 0.0;     // rho(s)
  double weight = 1.0;  // rho'(s), the IRLS weight
};

struct RobustLoss {
  LossKind kind = LossKind::kTrivial;
  double scale = 1.0;  // the residual magnitude (same unit as r) where the loss bends

  static RobustLoss trivial() { return {LossKind::kTrivial, 1.0}; }
  static RobustLoss huber(double scale) { return {LossKind::kHuber, scale}; }
  static RobustLoss cauchy(double scale) { return {LossKind::kCauchy, scale}; }

  // The Cauchy loss's rho(s) = c^2 log(1 + s / c^2), given c2 = c^2 (evaluate's
  // expression; Linearization::add_costs calls it with c2 computed once).
  static double cauchy_rho(double squared_norm, double c2) { return c2 * std::log1p(squared_norm / c2); }

  // rho'(s) alone (the IRLS weight of evaluate(), without the logarithm).
  double weight(double squared_norm) const {
    const double s = squared_norm;
    const double c2 = scale * scale;
    switch (kind) {
      case LossKind::kHuber:
        return s <= c2 ? 1.0 : scale / std::sqrt(s);
      case LossKind::kCauchy:
        return 1.0 / (1.0 + s / c2);
      case LossKind::kTrivial:
      default:
        return 1.0;
    }
  }

  LossValue evaluate(double squared_norm) const {
    const double s = squared_norm;
    const double c2 = scale * scale;
    switch (kind) {
      case LossKind::kHuber:
        // rho = s for s <= c^2, else 2 c sqrt(s) - c^2.
        if (s <= c2) return {s, 1.0};
        {
          const double root = std::sqrt(s);
          return {2.0 * scale * root - c2, scale / root};
        }
      case LossKind::kCauchy:
        // rho = c^2 log(1 + s / c^2), rho' = 1 / (1 + s / c^2).
        return {cauchy_rho(s, c2), 1.0 / (1.0 + s / c2)};
      case LossKind::kTrivial:
      default:
        return {s, 1.0};
    }
  }
};

}  // namespace artseg::solve
