#include "solve/termination.hpp"

namespace artseg::solve {

const char* stop_reason_name(StopReason reason) {
  switch (reason) {
    case StopReason::kNotStarted: return "not_started";
    case StopReason::kGradientSmall: return "gradient_small";
    case StopReason::kStepSmall: return "step_small";
    case StopReason::kCostConverged: return "cost_converged";
    case StopReason::kMaxIterations: return "max_iterations";
    case StopReason::kDampingExhausted: return "damping_exhausted";
    case StopReason::kNonFiniteCost: return "non_finite_cost";
  }
  return "unknown";
}

}  // namespace artseg::solve
