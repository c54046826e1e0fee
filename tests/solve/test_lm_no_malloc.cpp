// Built with EIGEN_RUNTIME_NO_MALLOC: Eigen asserts if the solver allocates.
#include <catch2/catch.hpp>

#include "solve/lm_test_problems.hpp"

using namespace artseg::solve;

TEST_CASE("LM allocates no heap memory") {
  artseg::test::Rosenbrock problem;
  Eigen::Vector2d x(-1.2, 1.0);
  LmOptions options;
  options.termination.max_iterations = 200;
  Eigen::internal::set_is_malloc_allowed(false);
  const LmResult result = solve_levenberg_marquardt(problem, x, options);
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(result.converged());
  CHECK(x.x() == Approx(1.0).margin(1e-6));
}
