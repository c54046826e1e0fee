// Our own dense Levenberg-Marquardt solver with a fixed maximum dimension
// (kMaxParams), manifold updates through the problem's plus(), robust losses
// through Linearization, and a result that says how it went.
//
// A Problem provides:
//   using Params = ...;                                  // copyable
//   int dim() const;                                     // tangent dimension <= kMaxParams
//   void evaluate(const Params&, Linearization&) const;  // add every residual block
//   Params plus(const Params&, const ParamVector& delta) const;
//
// The damping follows Madsen, Nielsen & Tingleff, "Methods for non-linear least
// squares problems" (2004), SS3.2, with Marquardt's diagonal scaling.
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "solve/linearization.hpp"
#include "solve/termination.hpp"

namespace artseg::solve {

struct LmOptions {
  TerminationCriteria termination;
  // Initial damping relative to the largest diagonal entry of J^T W J.
  double initial_damping = 1e-4;
  // Floor of the diagonal scaling, relative to the largest diagonal entry, so
  // that parameters the data do not constrain are still damped.
  double min_relative_diagonal = 1e-9;
  // false: the caller does not want the normal equations at the solution
  // (an ICP iteration whose pairs are made anew next), so the step that ends
  // the run (the iteration budget spent, or the cost converged) skips the
  // linearization at its new parameters: normal_matrix, gradient and
  // residual_count are then those of the last linearization (the previous
  // parameters), and final_linearized says so. The parameters, costs and
  // iteration counts are the same as with true; so is the stop reason, except
  // that a run which spends its budget reports kMaxIterations where the full
  // run might find the gradient small at its last parameters.
  bool final_linearization = true;
};

struct LmResult {
  StopReason reason = StopReason::kNotStarted;
  int iterations = 0;        // loop passes (accepted or rejected steps)
  int accepted_steps = 0;
  double initial_cost = 0.0;  // 0.5 * sum rho at the start
  double final_cost = 0.0;    // 0.5 * sum rho at the solution
  int residual_count = 0;
  ParamMatrix normal_matrix;  // undamped J^T W J at the solution (for uncertainty)
  ParamVector gradient;       // J^T W r at the solution
  // normal_matrix and gradient are at the solution (always, unless
  // LmOptions::final_linearization was false and the last step was accepted).
  bool final_linearized = true;

  bool converged() const { return is_converged(reason); }
};

template <typename Problem>
LmResult solve_levenberg_marquardt(const Problem& problem, typename Problem::Params& params,
                                   const LmOptions& options = LmOptions{}) {
  using Params = typename Problem::Params;
  const TerminationCriteria& stop = options.termination;
  const int dim = problem.dim();
  LmResult result;

  Linearization lin(dim, true);
  problem.evaluate(params, lin);
  result.initial_cost = lin.cost();
  double cost = lin.cost();
  if (!std::isfinite(cost)) {
    result.reason = StopReason::kNonFiniteCost;
    result.final_cost = cost;
    return result;
  }

  const double max_diagonal = std::max(lin.hessian().diagonal().maxCoeff(), 1e-300);
  double damping = options.initial_damping;
  double growth = 2.0;
  Eigen::LDLT<ParamMatrix> ldlt(dim);
  ParamMatrix damped(dim, dim);
  ParamVector step(dim);

  while (true) {
    if (lin.gradient().template lpNorm<Eigen::Infinity>() <= stop.gradient_tolerance) {
      result.reason = StopReason::kGradientSmall;
      break;
    }
    if (result.iterations >= stop.max_iterations) {
      result.reason = StopReason::kMaxIterations;
      break;
    }
    ++result.iterations;

    damped = lin.hessian();
    const double floor = options.min_relative_diagonal * max_diagonal;
    for (int k = 0; k < dim; ++k) {
      damped(k, k) += damping * std::max(lin.hessian()(k, k), floor);
    }
    ldlt.compute(damped);
    step = ldlt.solve(-lin.gradient());
    const bool step_ok = ldlt.info() == Eigen::Success && step.allFinite();

    if (step_ok && step.norm() <= stop.step_tolerance) {
      result.reason = StopReason::kStepSmall;
      break;
    }

    bool accepted = false;
    if (step_ok) {
      const Params candidate = problem.plus(params, step);
      Linearization trial(dim, false);
      problem.evaluate(candidate, trial);
      const double new_cost = trial.cost();
      // Decrease predicted by the undamped quadratic model.
      const double predicted =
          -(step.dot(lin.gradient()) + 0.5 * step.dot(lin.hessian() * step));
      if (std::isfinite(new_cost) && new_cost < cost && predicted > 0.0) {
        const double gain = (cost - new_cost) / predicted;
        const double relative_decrease = (cost - new_cost) / std::max(cost, 1e-300);
        params = candidate;
        cost = new_cost;
        ++result.accepted_steps;
        const bool converged = relative_decrease <= stop.relative_cost_tolerance;
        if (!options.final_linearization && (converged || result.iterations >= stop.max_iterations)) {
          // The run ends here (the loop's next pass would stop on the budget
          // before using the normal equations) and nobody wants them.
          result.reason = converged ? StopReason::kCostConverged : StopReason::kMaxIterations;
          result.final_linearized = false;
          break;
        }
        // The cost at the new parameters is the trial's: only the normal equations.
        lin = Linearization(dim, true, false);
        problem.evaluate(params, lin);
        damping *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * gain - 1.0, 3));
        growth = 2.0;
        accepted = true;
        if (converged) {
          result.reason = StopReason::kCostConverged;
          break;
        }
      }
    }
    if (!accepted) {
      damping *= growth;
      growth *= 2.0;
      if (damping > stop.max_damping) {
        result.reason = StopReason::kDampingExhausted;
        break;
      }
    }
  }

  result.final_cost = cost;
  result.residual_count = lin.residual_count();
  result.normal_matrix = lin.hessian();
  result.gradient = lin.gradient();
  return result;
}

}  // namespace artseg::solve
