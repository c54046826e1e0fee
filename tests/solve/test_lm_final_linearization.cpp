// LmOptions::final_linearization = false skips only the linearization at the
// parameters a run ends on: the oracle is the same run with it on.
#include <catch2/catch.hpp>

#include "lm_test_problems.hpp"

namespace {

using artseg::solve::LmOptions;
using artseg::solve::LmResult;
using artseg::solve::StopReason;

// Counts the problem's evaluations with and without the Jacobian.
template <typename Problem>
struct Counting {
  using Params = typename Problem::Params;
  Problem problem;
  mutable int jacobian_evaluations = 0;
  mutable int cost_evaluations = 0;
  int dim() const { return problem.dim(); }
  void evaluate(const Params& p, artseg::solve::Linearization& lin) const {
    (lin.with_jacobian() ? jacobian_evaluations : cost_evaluations) += 1;
    problem.evaluate(p, lin);
  }
  Params plus(const Params& p, const artseg::solve::ParamVector& d) const { return problem.plus(p, d); }
};

using CountingRosenbrock = Counting<artseg::test::Rosenbrock>;

struct Pair {
  LmResult full, skipped;
  Eigen::Vector2d x_full, x_skipped;
  int jacobians_full = 0, jacobians_skipped = 0;
};

Pair run_both(LmOptions options) {
  Pair out;
  CountingRosenbrock a, b;
  out.x_full = Eigen::Vector2d(-1.2, 1.0);
  out.x_skipped = out.x_full;
  options.final_linearization = true;
  out.full = artseg::solve::solve_levenberg_marquardt(a, out.x_full, options);
  options.final_linearization = false;
  out.skipped = artseg::solve::solve_levenberg_marquardt(b, out.x_skipped, options);
  out.jacobians_full = a.jacobian_evaluations;
  out.jacobians_skipped = b.jacobian_evaluations;
  CHECK(a.cost_evaluations == b.cost_evaluations);
  return out;
}

}  // namespace

TEST_CASE("LM without the final linearization ends on the same parameters, one Jacobian sooner") {
  SECTION("the iteration budget") {
    int accepted_last = 0;
    int previous_accepted = 0;
    for (int budget = 1; budget <= 12; ++budget) {
      LmOptions options;
      options.termination.max_iterations = budget;
      const Pair r = run_both(options);
      INFO("budget " << budget);
      CHECK(r.x_skipped == r.x_full);  // bit for bit
      CHECK(r.skipped.final_cost == r.full.final_cost);
      CHECK(r.skipped.initial_cost == r.full.initial_cost);
      CHECK(r.skipped.iterations == r.full.iterations);
      CHECK(r.skipped.accepted_steps == r.full.accepted_steps);
      CHECK(r.skipped.residual_count == r.full.residual_count);
      REQUIRE(r.full.reason == StopReason::kMaxIterations);
      CHECK(r.skipped.reason == StopReason::kMaxIterations);
      CHECK(r.full.final_linearized);
      // The runs are deterministic, so budget n repeats budget n - 1 and adds
      // one pass: it accepted its step when the accepted count grew. Only
      // then is the linearization at the end point skipped.
      const bool last_accepted = r.full.accepted_steps > previous_accepted;
      previous_accepted = r.full.accepted_steps;
      accepted_last += last_accepted ? 1 : 0;
      CHECK(r.skipped.final_linearized == !last_accepted);
      CHECK(r.jacobians_skipped == r.jacobians_full - (last_accepted ? 1 : 0));
      if (!last_accepted) {
        CHECK(r.skipped.normal_matrix == r.full.normal_matrix);
        CHECK(r.skipped.gradient == r.full.gradient);
      }
    }
    CHECK(accepted_last >= 4);  // both kinds of ending were met
    CHECK(accepted_last <= 11);
  }
  SECTION("the cost converged") {
    LmOptions options;
    options.termination.relative_cost_tolerance = 0.5;
    options.termination.max_iterations = 500;
    const Pair r = run_both(options);
    CHECK(r.x_skipped == r.x_full);
    CHECK(r.skipped.final_cost == r.full.final_cost);
    CHECK(r.skipped.iterations == r.full.iterations);
    CHECK(r.full.reason == StopReason::kCostConverged);
    CHECK(r.skipped.reason == StopReason::kCostConverged);
    CHECK_FALSE(r.skipped.final_linearized);
    CHECK(r.jacobians_skipped == r.jacobians_full - 1);
  }
  SECTION("a run that ends on its gradient linearizes as before") {
    LmOptions options;
    options.termination.max_iterations = 200;
    const Pair r = run_both(options);
    CHECK(r.full.reason == StopReason::kGradientSmall);
    CHECK(r.skipped.reason == StopReason::kGradientSmall);
    CHECK(r.skipped.final_linearized);
    CHECK(r.x_skipped == r.x_full);
    CHECK(r.skipped.normal_matrix == r.full.normal_matrix);
    CHECK(r.skipped.gradient == r.full.gradient);
    CHECK(r.jacobians_skipped == r.jacobians_full);
  }
}
