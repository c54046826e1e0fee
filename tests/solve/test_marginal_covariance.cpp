#include <catch2/catch.hpp>

#include <random>

#include <Eigen/Dense>

#include "solve/marginal_covariance.hpp"

using namespace artseg::solve;

namespace {

// A linear least-squares problem r = A x - b: N = A^T A, cost 0.5 |r|^2 at its solution.
struct LinearProblem {
  Eigen::MatrixXd design;
  double final_cost = 0.0;
};

LinearProblem random_problem(int residuals, int params, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  LinearProblem p;
  p.design.resize(residuals, params);
  Eigen::VectorXd b(residuals);
  for (int r = 0; r < residuals; ++r) {
    b(r) = normal(rng);
    for (int c = 0; c < params; ++c) p.design(r, c) = normal(rng);
  }
  const Eigen::VectorXd x = p.design.colPivHouseholderQr().solve(b);
  p.final_cost = 0.5 * (p.design * x - b).squaredNorm();
  return p;
}

ParamMatrix normal_of(const Eigen::MatrixXd& design) { return design.transpose() * design; }

// The textbook covariance: sigma^2 (A^T A)^-1, sigma^2 = |r|^2 / (m - n).
Eigen::MatrixXd oracle(const LinearProblem& p) {
  const auto m = static_cast<double>(p.design.rows());
  const auto n = static_cast<double>(p.design.cols());
  const Eigen::MatrixXd n_inverse = (p.design.transpose() * p.design).inverse();
  return (2.0 * p.final_cost / (m - n)) * n_inverse;
}

}  // namespace

TEST_CASE("marginal covariance: the leading block of sigma^2 N^-1") {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const LinearProblem p = random_problem(60, 9, seed);
    ParamMatrix covariance;
    REQUIRE(marginal_covariance(normal_of(p.design), p.final_cost, 60, 4, covariance));
    REQUIRE(covariance.rows() == 4);
    REQUIRE(covariance.cols() == 4);
    const Eigen::MatrixXd expected = oracle(p).topLeftCorner(4, 4);
    CHECK((covariance - expected).norm() <= 1e-12 * expected.norm());
  }
}

TEST_CASE("marginal covariance: a parameter nothing measured is left out, not a singular matrix") {
  const LinearProblem p = random_problem(50, 7, 11);
  // The same problem with two more states no residual depends on (a frame
  // with no pairs), one between the others and one at the end.
  Eigen::MatrixXd padded = Eigen::MatrixXd::Zero(50, 9);
  padded.leftCols(5) = p.design.leftCols(5);
  padded.col(6) = p.design.col(5);
  padded.col(7) = p.design.col(6);
  ParamMatrix with_padding, without;
  REQUIRE(marginal_covariance(normal_of(padded), p.final_cost, 50, 2, with_padding));
  REQUIRE(marginal_covariance(normal_of(p.design), p.final_cost, 50, 2, without));
  CHECK((with_padding - without).norm() <= 1e-14 * without.norm());
  CHECK((without - oracle(p).topLeftCorner(2, 2)).norm() <= 1e-12 * without.norm());
}

TEST_CASE("marginal covariance: undetermined cases say so") {
  const LinearProblem p = random_problem(30, 5, 3);
  ParamMatrix covariance = ParamMatrix::Constant(2, 2, 7.0);
  SECTION("a leading parameter nothing measured") {
    Eigen::MatrixXd design = p.design;
    design.col(1).setZero();
    CHECK_FALSE(marginal_covariance(normal_of(design), p.final_cost, 30, 2, covariance));
  }
  SECTION("two parameters that move together") {
    Eigen::MatrixXd design = p.design;
    design.col(4) = design.col(3);
    CHECK_FALSE(marginal_covariance(normal_of(design), p.final_cost, 30, 2, covariance));
  }
  SECTION("no more residuals than parameters") {
    CHECK_FALSE(marginal_covariance(normal_of(p.design), p.final_cost, 5, 2, covariance));
  }
  SECTION("the leading block larger than the matrix") {
    CHECK_FALSE(marginal_covariance(normal_of(p.design), p.final_cost, 30, 6, covariance));
    CHECK_FALSE(marginal_covariance(ParamMatrix(), p.final_cost, 30, 2, covariance));
  }
  CHECK(covariance == ParamMatrix::Constant(2, 2, 7.0));  // untouched
}
