// The robust least-squares problem of a model's refinement (line, circle), in
// the shape solve_levenberg_marquardt wants: the Cauchy (or any) loss of each
// masked point's residual. One template on the model's traits:
//   using Shape;  static constexpr int kDim, kResidualDim;
//   static <residual with .residual, .jacobian> residual(const Shape&, const Vec3&);
//   static Shape plus(const Shape&, const Eigen::Matrix<double, kDim, 1>&);
#pragma once

#include <cstddef>
#include <cstdint>

#include "geometry/types.hpp"
#include "solve/levenberg_marquardt.hpp"

namespace artseg::fit {

template <class Traits>
struct RobustProblem {
  using Params = typename Traits::Shape;
  const Vec3* points;
  const uint8_t* mask;  // NULL: every point
  size_t n;
  solve::RobustLoss loss;

  int dim() const { return Traits::kDim; }
  void evaluate(const Params& shape, solve::Linearization& lin) const {
    for (size_t i = 0; i < n; ++i) {
      if (mask != nullptr && mask[i] == 0) continue;
      const auto r = Traits::residual(shape, points[i]);
      if (lin.with_jacobian()) {
        lin.template add_dense<Traits::kResidualDim, Traits::kDim>(r.residual, r.jacobian, loss);
      } else {
        lin.template add_cost<Traits::kResidualDim>(r.residual, loss);
      }
    }
  }
  Params plus(const Params& shape, const solve::ParamVector& delta) const {
    return Traits::plus(shape, delta.template head<Traits::kDim>());
  }
};

}  // namespace artseg::fit
