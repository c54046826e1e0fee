// The constrained multi-frame alignment as a least-squares problem for our
// Levenberg-Marquardt solver (paper Eqs. 5-7 and 8-10): parameters are the
// joint's tangent step and the states of frames 1..N (frame 0 is fixed).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "align/correspondence.hpp"
#include "align/joint_estimate.hpp"
#include "solve/linearization.hpp"
#include "solve/robust_loss.hpp"
#include "util/span.hpp"

namespace artseg::align {

class AlignmentProblem {
 public:
  using Params = JointEstimate;

  // losses[g] applies to correspondences of loss_group g; scale multiplies
  // every weight (the 1/n of Eq. 10).
  AlignmentProblem(Span<const Correspondence> pairs, const solve::RobustLoss (&losses)[2],
                   int frame_count, geometry::JointType type);

  int joint_dim() const { return type_ == geometry::JointType::kPrismatic ? 2 : 4; }
  int dim() const { return joint_dim() + frame_count_ - 1; }
  // The parameter index of frame f's state, or -1 for the fixed reference.
  int state_column(int frame) const { return frame == 0 ? -1 : joint_dim() + frame - 1; }

  void evaluate(const Params& params, solve::Linearization& lin) const;
  Params plus(const Params& params, const solve::ParamVector& delta) const;

 private:
  void evaluate_cost(const Params& params, solve::Linearization& lin) const;
  // J^T W J and J^T W r of the pairs [begin, end), which share a frame pair and a loss.
  void add_group(const Params& params, size_t begin, size_t end, solve::Linearization& lin) const;

  // The end of the run of pairs from begin that share its frame pair and loss.
  size_t group_end(size_t begin) const;
  // Calls visit(begin, end) for each such run in order.
  template <typename Visit>
  void for_each_group(Visit&& visit) const;

  // The runs' ends, found once (every evaluation walks the same runs); none
  // stored (group_count_ == 0) when there are more than kMaxGroups: each
  // evaluation finds them anew.
  static constexpr size_t kMaxGroups = 512;
  std::array<uint32_t, kMaxGroups> group_ends_{};
  size_t group_count_ = 0;

  Span<const Correspondence> pairs_;
  solve::RobustLoss losses_[2];
  int frame_count_ = 1;
  geometry::JointType type_ = geometry::JointType::kPrismatic;
};

}  // namespace artseg::align
