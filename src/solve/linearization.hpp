// The normal equations J^T W J, J^T W r and the robust cost of a least-squares
// problem at one parameter value, accumulated one residual block at a time.
// Storage has a fixed maximum dimension: no heap allocation, ever.
#pragma once

#include <array>
#include <cstddef>

#include <Eigen/Core>

#include "solve/robust_loss.hpp"

namespace artseg::solve {

// The joint (at most 4) plus one state per used frame (at most 15), with room.
inline constexpr int kMaxParams = 24;

using ParamVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxParams, 1>;
using ParamMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxParams, kMaxParams>;

class Linearization {
 public:
  // dim <= kMaxParams. Without the Jacobian only the cost is summed; without
  // the cost (when the caller has it from a cost-only evaluation at the same
  // parameters) only the normal equations, and cost() stays 0.
  Linearization(int dim, bool with_jacobian, bool with_cost = true)
      : dim_(dim), with_jacobian_(with_jacobian), with_cost_(with_cost || !with_jacobian) {
    if (with_jacobian_) {
      hessian_.setZero(dim, dim);
      gradient_.setZero(dim);
    }
  }

  int dim() const { return dim_; }
  bool with_jacobian() const { return with_jacobian_; }

  // Adds the residual block r (R rows) whose Jacobian's C columns are the
  // parameters with indices columns[0..C). cost += 0.5 * weight * rho(|r|^2);
  // H += weight * rho' * J^T J; g += weight * rho' * J^T r.
  template <int R, int C>
  void add(const Eigen::Matrix<double, R, 1>& residual,
           const Eigen::Matrix<double, R, C>& jacobian, const std::array<int, static_cast<std::size_t>(C)>& columns,
           const RobustLoss& loss, double weight = 1.0) {
    const double w = add_robust_cost(residual.squaredNorm(), loss, weight);
    if (!with_jacobian_) return;
    const Eigen::Matrix<double, C, C> jtj = w * (jacobian.transpose() * jacobian);
    const Eigen::Matrix<double, C, 1> jtr = w * (jacobian.transpose() * residual);
    for (int a = 0; a < C; ++a) {
      gradient_(columns[static_cast<size_t>(a)]) += jtr(a);
      for (int b = 0; b < C; ++b) {
        hessian_(columns[static_cast<size_t>(a)], columns[static_cast<size_t>(b)]) += jtj(a, b);
      }
    }
  }

  // The same with only the first `used` of at most MaxC columns in use (blocks
  // whose parameter count varies, e.g. a state column that is fixed).
  template <int R, int MaxC>
  void add_columns(const Eigen::Matrix<double, R, 1>& residual,
                   const Eigen::Matrix<double, R, MaxC>& jacobian,
                   const std::array<int, static_cast<std::size_t>(MaxC)>& columns, int used,
                   const RobustLoss& loss, double weight = 1.0) {
    const double w = add_robust_cost(residual.squaredNorm(), loss, weight);
    if (!with_jacobian_) return;
    for (int a = 0; a < used; ++a) {
      const int ca = columns[static_cast<size_t>(a)];
      gradient_(ca) += w * jacobian.col(a).dot(residual);
      for (int b = a; b < used; ++b) {
        const int cb = columns[static_cast<size_t>(b)];
        const double value_ab = w * jacobian.col(a).dot(jacobian.col(b));
        hessian_(ca, cb) += value_ab;
        if (cb != ca) hessian_(cb, ca) += value_ab;
      }
    }
  }

  // The same for a block whose Jacobian spans the first C parameters.
  template <int R, int C>
  void add_dense(const Eigen::Matrix<double, R, 1>& residual,
                 const Eigen::Matrix<double, R, C>& jacobian, const RobustLoss& loss,
                 double weight = 1.0) {
    const double w = add_robust_cost(residual.squaredNorm(), loss, weight);
    if (!with_jacobian_) return;
    hessian_.topLeftCorner<C, C>() += w * (jacobian.transpose() * jacobian);
    gradient_.head<C>() += w * (jacobian.transpose() * residual);
  }

  // For callers that sum J^T W J of many residual blocks themselves (then add
  // the sum with add_block): adds one block's cost 0.5 * weight * rho(s) for
  // s = |r|^2 and returns its weight in the normal equations, weight * rho'(s).
  double add_robust_cost(double squared_norm, const RobustLoss& loss, double weight = 1.0) {
    ++residual_count_;
    if (!with_cost_) return weight * loss.weight(squared_norm);
    const LossValue value = loss.evaluate(squared_norm);
    cost_ += 0.5 * weight * value.rho;
    return weight * value.weight;
  }

  // H[c, c] += hessian and g[c] += gradient over the first `used` of the
  // columns c (summed blocks, weights included; see add_robust_cost).
  template <int MaxC>
  void add_block(const Eigen::Matrix<double, MaxC, MaxC>& hessian,
                 const Eigen::Matrix<double, MaxC, 1>& gradient,
                 const std::array<int, static_cast<std::size_t>(MaxC)>& columns, int used) {
    if (!with_jacobian_) return;
    for (int a = 0; a < used; ++a) {
      const int ca = columns[static_cast<size_t>(a)];
      gradient_(ca) += gradient(a);
      for (int b = 0; b < used; ++b) hessian_(ca, columns[static_cast<size_t>(b)]) += hessian(a, b);
    }
  }

  // A residual that only adds to the cost (when with_jacobian() is false).
  template <int R>
  void add_cost(const Eigen::Matrix<double, R, 1>& residual, const RobustLoss& loss,
                double weight = 1.0) {
    cost_ += 0.5 * weight * loss.evaluate(residual.squaredNorm()).rho;
    ++residual_count_;
  }

  // The same as add_cost for `count` residual blocks in turn, given their
  // squared norms and weights: the loss's kind is read once, and the loop
  // holds little else, so nothing is kept across each logarithm's call
  // (the cost-only passes of the LM are a run of these). Identical sums:
  // cost += 0.5 * weight * rho(s), block by block.
  void add_costs(const double* squared_norms, const double* weights, size_t count, const RobustLoss& loss) {
    double cost = cost_;
    if (loss.kind == LossKind::kCauchy) {
      const double c2 = loss.scale * loss.scale;
      for (size_t k = 0; k < count; ++k) cost += 0.5 * weights[k] * RobustLoss::cauchy_rho(squared_norms[k], c2);
    } else {
      for (size_t k = 0; k < count; ++k) cost += 0.5 * weights[k] * loss.evaluate(squared_norms[k]).rho;
    }
    cost_ = cost;
    residual_count_ += static_cast<int>(count);
  }

  double cost() const { return cost_; }
  int residual_count() const { return residual_count_; }
  const ParamMatrix& hessian() const { return hessian_; }
  const ParamVector& gradient() const { return gradient_; }

 private:
  int dim_ = 0;
  bool with_jacobian_ = false;
  bool with_cost_ = true;
  double cost_ = 0.0;
  int residual_count_ = 0;
  ParamMatrix hessian_;
  ParamVector gradient_;
};

}  // namespace artseg::solve
