// Small least-squares problems with known minima, shared by the solver tests.
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include "solve/levenberg_marquardt.hpp"

namespace artseg::test {

using solve::Linearization;
using solve::ParamVector;
using solve::RobustLoss;

// Rosenbrock as least squares: r1 = 10 (y - x^2), r2 = 1 - x; minimum (1, 1).
struct Rosenbrock {
  using Params = Eigen::Vector2d;
  int dim() const { return 2; }
  void evaluate(const Params& p, Linearization& lin) const {
    Eigen::Matrix<double, 2, 1> r(10.0 * (p.y() - p.x() * p.x()), 1.0 - p.x());
    Eigen::Matrix<double, 2, 2> jac;
    jac << -20.0 * p.x(), 10.0, -1.0, 0.0;
    lin.add_dense(r, jac, RobustLoss::trivial());
  }
  Params plus(const Params& p, const ParamVector& d) const { return p + d.head<2>(); }
};

// y = a x + b with optional gross outliers, under a chosen loss.
struct LineRegression {
  using Params = Eigen::Vector2d;  // (a, b)
  std::vector<double> xs, ys;
  RobustLoss loss = RobustLoss::trivial();
  int dim() const { return 2; }
  void evaluate(const Params& p, Linearization& lin) const {
    for (size_t i = 0; i < xs.size(); ++i) {
      Eigen::Matrix<double, 1, 1> r(p.x() * xs[i] + p.y() - ys[i]);
      Eigen::Matrix<double, 1, 2> jac(xs[i], 1.0);
      lin.add_dense(r, jac, loss);
    }
  }
  Params plus(const Params& p, const ParamVector& d) const { return p + d.head<2>(); }
};

// A cost that is NaN everywhere.
struct NanProblem {
  using Params = Eigen::Matrix<double, 1, 1>;
  int dim() const { return 1; }
  void evaluate(const Params&, Linearization& lin) const {
    Eigen::Matrix<double, 1, 1> r(std::numeric_limits<double>::quiet_NaN());
    lin.add_dense(r, Eigen::Matrix<double, 1, 1>(1.0), RobustLoss::trivial());
  }
  Params plus(const Params& p, const ParamVector& d) const { return p + d.head<1>(); }
};

// A Jacobian that lies: it points uphill, so no step ever decreases the cost.
struct LyingJacobian {
  using Params = Eigen::Matrix<double, 1, 1>;
  int dim() const { return 1; }
  void evaluate(const Params& p, Linearization& lin) const {
    Eigen::Matrix<double, 1, 1> r(p(0) - 3.0);
    lin.add_dense(r, Eigen::Matrix<double, 1, 1>(-1.0), RobustLoss::trivial());
  }
  Params plus(const Params& p, const ParamVector& d) const { return p + d.head<1>(); }
};

}  // namespace artseg::test
