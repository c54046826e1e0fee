#include "align/alignment_problem.hpp"

#include <cstring>

namespace artseg::align {

namespace {

// Equal bits: the same motion (0.0 and -0.0 are kept apart).
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

void AlignmentProblem::evaluate(const Params& params, solve::Linearization& lin) const {
  const int jd = joint_dim();
  // The pairs come grouped by frame pair, so consecutive pairs share the state
  // difference: what depends on it alone is computed once per group.
  bool have_terms = false;
  double terms_delta = 0.0;
  geometry::RigidMotion motion;
  geometry::JointStateTerms terms;
  for (const Correspondence& c : pairs_) {
    const double delta = params.states_m_or_rad[c.frame_b] - params.states_m_or_rad[c.frame_a];
    if (!have_terms || !same_bits(delta, terms_delta)) {
      if (lin.with_jacobian()) {
        terms = geometry::joint_state_terms(params.joint, delta);
      } else {
        motion = geometry::joint_motion(params.joint, delta);
      }
      terms_delta = delta;
      have_terms = true;
    }
    const Vec3 p = c.p_a_m.cast<double>();
    const Vec3 q = c.q_b_m.cast<double>();
    const solve::RobustLoss& loss = losses_[c.loss_group];
    const double weight = static_cast<double>(c.weight);
    const bool to_plane = c.normal_b.squaredNorm() > 0.5f;
    const Vec3 n = c.normal_b.cast<double>();
    if (!lin.with_jacobian()) {
      const Vec3 r = motion.apply(p) - q;
      if (to_plane) {
        lin.add_cost(Eigen::Matrix<double, 1, 1>(n.dot(r)), loss, weight);
      } else {
        lin.add_cost(Eigen::Matrix<double, 3, 1>(r), loss, weight);
      }
      continue;
    }
    const geometry::MotionJacobian jac = geometry::motion_jacobian(params.joint, delta, terms, p);
    const Eigen::Matrix<double, 3, 1> r = jac.moved - q;
    // Columns: the joint's tangent step, then d r / d m_b = +d_state and
    // d r / d m_a = -d_state (frames at the reference have no column).
    Eigen::Matrix<double, 3, 6> j = Eigen::Matrix<double, 3, 6>::Zero();
    std::array<int, 6> columns{};
    int used = 0;
    for (int k = 0; k < jd; ++k) {
      j.col(used) = jac.d_joint.col(k);
      columns[static_cast<size_t>(used++)] = k;
    }
    const int col_b = state_column(c.frame_b);
    const int col_a = state_column(c.frame_a);
    if (col_b >= 0) {
      j.col(used) = jac.d_state;
      columns[static_cast<size_t>(used++)] = col_b;
    }
    if (col_a >= 0 && col_a != col_b) {
      j.col(used) = -jac.d_state;
      columns[static_cast<size_t>(used++)] = col_a;
    }
    if (to_plane) {
      const Eigen::Matrix<double, 1, 6> jn = n.transpose() * j;
      lin.add_columns(Eigen::Matrix<double, 1, 1>(n.dot(r)), jn, columns, used, loss, weight);
    } else {
      lin.add_columns(r, j, columns, used, loss, weight);
    }
  }
}

AlignmentProblem::Params AlignmentProblem::plus(const Params& params,
                                                const solve::ParamVector& delta) const {
  Params out = params;
  geometry::JointDelta joint_delta = geometry::JointDelta::Zero();
  joint_delta.head(joint_dim()) = delta.head(joint_dim());
  out.joint = geometry::joint_plus(params.joint, joint_delta);
  for (int f = 1; f < frame_count_; ++f) {
    out.states_m_or_rad[static_cast<size_t>(f)] += delta(state_column(f));
  }
  return out;
}

}  // namespace artseg::align
