#include <catch2/catch.hpp>

#include "solve/robust_loss.hpp"

using namespace artseg::solve;

TEST_CASE("robust loss weights are the derivative of rho") {
  for (const RobustLoss& loss :
       {RobustLoss::trivial(), RobustLoss::huber(0.03), RobustLoss::cauchy(0.03)}) {
    for (double s : {1e-6, 4e-4, 8.9e-4, 9.1e-4, 2.5e-3, 0.04, 1.0}) {  // not at the Huber kink c^2
      const double h = s * 1e-5;
      const double numeric = (loss.evaluate(s + h).rho - loss.evaluate(s - h).rho) / (2 * h);
      CHECK(loss.evaluate(s).weight == Approx(numeric).epsilon(1e-6));
    }
    // Near zero every loss is the plain square.
    CHECK(loss.evaluate(1e-12).rho == Approx(1e-12).epsilon(1e-6));
    CHECK(loss.evaluate(1e-12).weight == Approx(1.0).epsilon(1e-6));
  }
}

TEST_CASE("Cauchy and Huber bend where their scale says") {
  const RobustLoss cauchy = RobustLoss::cauchy(0.01);
  // rho'(c^2) = 1/2 for Cauchy; Huber's weight at 4c^2 is 1/2 too.
  CHECK(cauchy.evaluate(1e-4).weight == Approx(0.5));
  CHECK(RobustLoss::huber(0.01).evaluate(4e-4).weight == Approx(0.5));
  CHECK(RobustLoss::huber(0.01).evaluate(0.5e-4).weight == 1.0);
}
