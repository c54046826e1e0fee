#include <catch2/catch.hpp>

#include <random>

#include "solve/lm_test_problems.hpp"
#include "support/random.hpp"

using namespace artseg::solve;
using namespace artseg::test;

TEST_CASE("LM finds the Rosenbrock minimum from the classic start") {
  Rosenbrock problem;
  Eigen::Vector2d x(-1.2, 1.0);
  LmOptions options;
  options.termination.max_iterations = 200;
  const LmResult result = solve_levenberg_marquardt(problem, x, options);
  CHECK(result.converged());
  CHECK(x.x() == Approx(1.0).margin(1e-6));
  CHECK(x.y() == Approx(1.0).margin(1e-6));
  // r = (10 (1 - 1.44), 1 + 1.2) = (-4.4, 2.2): cost 0.5 (19.36 + 4.84).
  CHECK(result.initial_cost == Approx(12.1));
  CHECK(result.final_cost < 1e-12);
  CHECK(result.accepted_steps > 0);
  CHECK(result.iterations >= result.accepted_steps);
}

TEST_CASE("LM solves linear least squares exactly in one accepted step's neighbourhood") {
  LineRegression problem;
  std::mt19937_64 rng(9);
  artseg::test::Normal noise(0.0, 0.01);
  for (int i = 0; i < 50; ++i) {
    const double x = -1.0 + 0.04 * i;
    problem.xs.push_back(x);
    problem.ys.push_back(2.0 * x - 0.5 + noise(rng));
  }
  // Closed-form oracle: normal equations of the 2-parameter fit.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(problem.xs.size());
  for (size_t i = 0; i < problem.xs.size(); ++i) {
    sx += problem.xs[i];
    sy += problem.ys[i];
    sxx += problem.xs[i] * problem.xs[i];
    sxy += problem.xs[i] * problem.ys[i];
  }
  const double a = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double b = (sy - a * sx) / n;
  Eigen::Vector2d x(0.0, 0.0);
  const LmResult result = solve_levenberg_marquardt(problem, x);
  CHECK(result.converged());
  CHECK(x.x() == Approx(a).epsilon(1e-9));
  CHECK(x.y() == Approx(b).epsilon(1e-9));
  // The normal matrix at the solution is J^T J of the data.
  CHECK(result.normal_matrix(0, 0) == Approx(sxx).epsilon(1e-12));
  CHECK(result.normal_matrix(0, 1) == Approx(sx).epsilon(1e-12));
  CHECK(result.normal_matrix(1, 1) == Approx(n).epsilon(1e-12));
  CHECK(result.residual_count == 50);
}

TEST_CASE("Cauchy loss shrugs off gross outliers that ruin the plain fit") {
  LineRegression problem;
  for (int i = 0; i < 40; ++i) {
    const double x = 0.05 * i;
    problem.xs.push_back(x);
    problem.ys.push_back(i % 5 == 0 && i >= 20 ? 3.0 : 1.0 - 0.5 * x);  // 10 % outliers, one side
  }
  Eigen::Vector2d plain(0.0, 0.0);
  solve_levenberg_marquardt(problem, plain);
  problem.loss = RobustLoss::cauchy(0.05);
  Eigen::Vector2d robust = plain;  // start from the plain fit, as a refinement would
  const LmResult result = solve_levenberg_marquardt(problem, robust);
  CHECK(result.converged());
  CHECK(std::abs(plain.x() + 0.5) > 0.1);  // the plain fit is pulled off
  CHECK(robust.x() == Approx(-0.5).margin(5e-3));
  CHECK(robust.y() == Approx(1.0).margin(5e-3));
}

TEST_CASE("LM termination paths") {
  SECTION("gradient small at the minimum") {
    Rosenbrock problem;
    Eigen::Vector2d x(1.0, 1.0);
    const LmResult result = solve_levenberg_marquardt(problem, x);
    CHECK(result.reason == StopReason::kGradientSmall);
    CHECK(result.iterations == 0);
  }
  SECTION("iteration budget") {
    Rosenbrock problem;
    Eigen::Vector2d x(-1.2, 1.0);
    LmOptions options;
    options.termination.max_iterations = 2;
    const LmResult result = solve_levenberg_marquardt(problem, x, options);
    CHECK(result.reason == StopReason::kMaxIterations);
    CHECK(result.iterations == 2);
    CHECK_FALSE(result.converged());
    CHECK(result.final_cost <= result.initial_cost);
  }
  SECTION("relative cost decrease") {
    Rosenbrock problem;
    Eigen::Vector2d x(-1.2, 1.0);
    LmOptions options;
    options.termination.relative_cost_tolerance = 0.5;
    options.termination.max_iterations = 500;
    const LmResult result = solve_levenberg_marquardt(problem, x, options);
    CHECK(result.reason == StopReason::kCostConverged);
  }
  SECTION("step small") {
    Rosenbrock problem;
    Eigen::Vector2d x(-1.2, 1.0);
    LmOptions options;
    options.termination.step_tolerance = 10.0;
    const LmResult result = solve_levenberg_marquardt(problem, x, options);
    CHECK(result.reason == StopReason::kStepSmall);
    CHECK(x.x() == -1.2);
  }
  SECTION("non-finite cost") {
    NanProblem problem;
    Eigen::Matrix<double, 1, 1> x(0.0);
    const LmResult result = solve_levenberg_marquardt(problem, x);
    CHECK(result.reason == StopReason::kNonFiniteCost);
    CHECK_FALSE(result.converged());
  }
  SECTION("damping exhausted when no step decreases the cost") {
    LyingJacobian problem;
    Eigen::Matrix<double, 1, 1> x(0.0);
    LmOptions options;
    options.termination.max_iterations = 1000;
    options.termination.step_tolerance = 0.0;
    const LmResult result = solve_levenberg_marquardt(problem, x, options);
    CHECK(result.reason == StopReason::kDampingExhausted);
    CHECK(x(0) == 0.0);
    CHECK(std::string(stop_reason_name(result.reason)) == "damping_exhausted");
  }
}
