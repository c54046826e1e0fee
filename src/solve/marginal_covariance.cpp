#include "solve/marginal_covariance.hpp"

#include <array>

#include <Eigen/LU>

namespace artseg::solve {

bool marginal_covariance(const ParamMatrix& normal, double final_cost, int residual_count, int leading,
                         ParamMatrix& covariance) {
  const int dim = static_cast<int>(normal.rows());
  if (leading < 1 || dim < leading || normal.cols() != dim) return false;
  std::array<int, kMaxParams> kept{};
  int p = 0;
  for (int i = 0; i < dim; ++i) {
    if (i < leading || normal(i, i) != 0.0) kept[static_cast<size_t>(p++)] = i;
  }
  if (residual_count <= p) return false;
  ParamMatrix reduced(p, p);
  for (int a = 0; a < p; ++a) {
    for (int b = 0; b < p; ++b) reduced(a, b) = normal(kept[static_cast<size_t>(a)], kept[static_cast<size_t>(b)]);
  }
  const Eigen::FullPivLU<ParamMatrix> lu(reduced);
  if (!lu.isInvertible()) return false;
  const double sigma2 = 2.0 * final_cost / static_cast<double>(residual_count - p);
  const ParamMatrix full = sigma2 * lu.inverse();
  covariance = full.topLeftCorner(leading, leading);
  return true;
}

}  // namespace artseg::solve
