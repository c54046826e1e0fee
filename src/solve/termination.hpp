// The stopping rule of the Levenberg-Marquardt solver, in its own type.
#pragma once

namespace artseg::solve {

enum class StopReason {
  kNotStarted,
  kGradientSmall,     // |g|_inf <= gradient_tolerance: a stationary point
  kStepSmall,         // |delta| <= step_tolerance * (|x| + step_tolerance)
  kCostConverged,     // relative cost decrease <= relative_cost_tolerance
  kMaxIterations,     // the iteration budget ran out first
  kDampingExhausted,  // no step reduced the cost even with maximal damping
  kNonFiniteCost,     // the cost at the start was NaN or infinite
};

// True for the reasons that mean "at a minimum within tolerance".
inline bool is_converged(StopReason reason) {
  return reason == StopReason::kGradientSmall || reason == StopReason::kStepSmall ||
         reason == StopReason::kCostConverged;
}

const char* stop_reason_name(StopReason reason);

struct TerminationCriteria {
  int max_iterations = 50;
  double gradient_tolerance = 1e-10;
  double step_tolerance = 1e-10;
  double relative_cost_tolerance = 1e-12;
  // Damping beyond this means the model no longer predicts any decrease.
  double max_damping = 1e16;
};

}  // namespace artseg::solve
