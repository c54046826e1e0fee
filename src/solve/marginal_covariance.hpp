#pragma once
// The covariance of the leading parameters of a least-squares solution, from
// its normal matrix, for the result's 1-sigma axis uncertainty.

#include <cstddef>

#include "solve/linearization.hpp"

namespace artseg::solve {

// N = J^T W J at the solution of a problem with cost 0.5 sum rho (final_cost)
// over residual_count residuals. Writes the leading x leading top-left block of
// sigma^2 N^-1, with sigma^2 = 2 final_cost / (residual_count - p), p the
// parameters estimated. A parameter after the leading ones whose diagonal is 0
// has a zero row and column (nothing measured it: a frame with no pairs in the
// last iteration); it is left out, which changes nothing of the others' block,
// instead of making N singular. Returns false (covariance untouched) when the
// rest is singular, the leading block is not in N, or residual_count <= p.
bool marginal_covariance(const ParamMatrix& normal, double final_cost, int residual_count, int leading,
                         ParamMatrix& covariance);

}  // namespace artseg::solve
