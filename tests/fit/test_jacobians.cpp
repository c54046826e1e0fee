// Analytic Jacobians of the line and circle residuals against central finite
// differences through the same tangent-space update (line_plus, circle_plus).
#include <catch2/catch.hpp>

#include <random>

#include "fit/circle_fit.hpp"
#include "fit/line_fit.hpp"
#include "support/random.hpp"

using namespace artseg;
using namespace artseg::fit;

namespace {

constexpr double kStep = 1e-6;
constexpr double kTolerance = 1e-7;  // absolute, residuals and entries are O(1)

// The central-difference Jacobian of residual_at(delta) at delta = 0, over
// the kDim unit steps of the tangent update.
template <int kRows, int kDim, class ResidualAt>
Eigen::Matrix<double, kRows, kDim> central_differences(const ResidualAt& residual_at) {
  Eigen::Matrix<double, kRows, kDim> numeric;
  for (int k = 0; k < kDim; ++k) {
    Eigen::Matrix<double, kDim, 1> delta = Eigen::Matrix<double, kDim, 1>::Zero();
    delta(k) = kStep;
    const Eigen::Matrix<double, kRows, 1> plus = residual_at(delta);
    const Eigen::Matrix<double, kRows, 1> minus = residual_at(-delta);
    numeric.col(k) = (plus - minus) / (2.0 * kStep);
  }
  return numeric;
}

}  // namespace

TEST_CASE("line residual Jacobian matches central differences") {
  std::mt19937_64 rng(101);
  for (int trial = 0; trial < 200; ++trial) {
    Line3 line{test::random_vec(rng, 2.0), test::random_unit(rng)};
    if (trial == 0) line.direction = Vec3::UnitZ();  // along the optical axis
    const Vec3 p = test::random_vec(rng, 2.0);
    const LineResidual analytic = line_residual(line, p);
    CHECK(analytic.residual.norm() == Approx(line_distance(line, p)).margin(1e-12));
    const Eigen::Matrix<double, 3, 4> numeric = central_differences<3, 4>(
        [&](const LineDelta& delta) { return line_residual(line_plus(line, delta), p).residual; });
    INFO("trial " << trial << "\nanalytic\n" << analytic.jacobian << "\nnumeric\n" << numeric);
    CHECK((analytic.jacobian - numeric).cwiseAbs().maxCoeff() < kTolerance);
  }
}

TEST_CASE("circle residual Jacobian matches central differences") {
  std::mt19937_64 rng(202);
  for (int trial = 0; trial < 200; ++trial) {
    Circle3 circle{test::random_vec(rng, 2.0), test::random_unit(rng),
                   test::random_uniform(rng, 0.05, 2.0)};
    if (trial == 0) circle.normal = -Vec3::UnitZ();
    const Vec3 p = test::random_vec(rng, 2.0);
    const CircleResidual analytic = circle_residual(circle, p);
    CHECK(analytic.residual.norm() == Approx(circle_distance(circle, p)).margin(1e-12));
    const Eigen::Matrix<double, 2, 6> numeric = central_differences<2, 6>(
        [&](const CircleDelta& delta) { return circle_residual(circle_plus(circle, delta), p).residual; });
    INFO("trial " << trial << "\nanalytic\n" << analytic.jacobian << "\nnumeric\n" << numeric);
    CHECK((analytic.jacobian - numeric).cwiseAbs().maxCoeff() < kTolerance);
  }
}

TEST_CASE("circle_through gives the circumcircle and flags collinear points") {
  std::mt19937_64 rng(303);
  for (int trial = 0; trial < 100; ++trial) {
    const Vec3 a = test::random_vec(rng, 1.0);
    const Vec3 b = test::random_vec(rng, 1.0);
    const Vec3 c = test::random_vec(rng, 1.0);
    Circle3 circle;
    REQUIRE(circle_through(a, b, c, &circle) == FitStatus::kOk);
    CHECK(circle_distance(circle, a) < 1e-9);
    CHECK(circle_distance(circle, b) < 1e-9);
    CHECK(circle_distance(circle, c) < 1e-9);
    CHECK(circle.normal.norm() == Approx(1.0));
  }
  Circle3 circle;
  const Vec3 a(0.1, 0.2, 1.0);
  const Vec3 d(0.3, -0.1, 0.2);
  CHECK(circle_through(a, a + d, a + 2.5 * d, &circle) == FitStatus::kDegenerate);
  CHECK(circle_through(a, a, a + d, &circle) == FitStatus::kDegenerate);
}
