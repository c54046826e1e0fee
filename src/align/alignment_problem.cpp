#include "align/alignment_problem.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace artseg::align {

namespace {

using Mat36 = Eigen::Matrix<double, 3, 6>;
using Mat66 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

// A group's affine Jacobian J(p) = a[0] + d_x a[1] + d_y a[2] + d_z a[3] and
// motion y(p) = moved0 + rotation d, d = p - p0 (see add_group).
struct GroupTerms {
  const std::array<Mat36, 4>& a;
  const Vec3& p0;
  const Vec3& moved0;
  const Eigen::Matrix3d& rotation;
};

// r = moved0 + rotation d - q, the pair's residual, with the bits of Eigen's
// `group.moved0 + group.rotation * d - q.cast<double>()`, which Eigen does not
// inline here (a call per pair). Eigen 3.4 with SSE2 evaluates rows 0 and 1
// as one packet summed over the columns in order and row 2 by its scalar
// reduction, which adds the last two products first; elsewhere (no SSE2, or
// AVX's wider packets) the expression itself. tests/align/
// test_alignment_problem.cpp compares the normal equations with a loop that
// uses the expression, bit for bit.
inline Vec3 pair_residual(const GroupTerms& group, const Vec3& d, const Eigen::Vector3f& q) {
#if defined(__SSE2__) && !defined(__AVX__)
  const double* rotation = group.rotation.data();  // column-major
  const __m128d rows01 = _mm_add_pd(
      _mm_add_pd(_mm_mul_pd(_mm_loadu_pd(rotation), _mm_set1_pd(d.x())),
                 _mm_mul_pd(_mm_loadu_pd(rotation + 3), _mm_set1_pd(d.y()))),
      _mm_mul_pd(_mm_loadu_pd(rotation + 6), _mm_set1_pd(d.z())));
  const double row2 = rotation[2] * d.x() + (rotation[5] * d.y() + rotation[8] * d.z());
  const __m128d q01 = _mm_set_pd(static_cast<double>(q.y()), static_cast<double>(q.x()));
  Vec3 r;
  _mm_storeu_pd(r.data(), _mm_sub_pd(_mm_add_pd(_mm_loadu_pd(group.moved0.data()), rows01), q01));
  r.z() = (group.moved0.z() + row2) - static_cast<double>(q.z());
  return r;
#else
  return group.moved0 + group.rotation * d - q.cast<double>();
#endif
}

// J's columns padded with zeros to an even count, stored by rows, so that two
// columns' entries of a row are adjacent (one SSE2 lane pair).
template <size_t kPadded>
using RowJacobian = Eigen::Matrix<double, 3, static_cast<int>(kPadded), Eigen::RowMajor>;

// Column u of j dotted with x, summed left to right as Eigen sums a
// 3-vector's dot product.
template <size_t kPadded>
inline double column_dot(const RowJacobian<kPadded>& j, size_t u, const double* x) {
  const auto col = static_cast<Eigen::Index>(u);
  return j(0, col) * x[0] + j(1, col) * x[1] + j(2, col) * x[2];
}

// Columns u and v of j dotted, in the same order.
template <size_t kPadded>
inline double columns_dot(const RowJacobian<kPadded>& j, size_t u, size_t v) {
  const auto cu = static_cast<Eigen::Index>(u);
  const auto cv = static_cast<Eigen::Index>(v);
  return j(0, cu) * j(0, cv) + j(1, cu) * j(1, cv) + j(2, cu) * j(2, cv);
}

// jn = J^T n, every entry summed as column_dot sums it (with SSE2 two columns
// at a time: the same IEEE products and sums lane by lane, so the same bits;
// the build has -ffp-contract=off).
template <size_t kPadded>
inline void transpose_times(const RowJacobian<kPadded>& j, const double* n, double (&jn)[kPadded]) {
#if defined(__SSE2__)
  const __m128d n0 = _mm_set1_pd(n[0]);
  const __m128d n1 = _mm_set1_pd(n[1]);
  const __m128d n2 = _mm_set1_pd(n[2]);
  const double* row = j.data();
  for (size_t u = 0; u < kPadded; u += 2) {
    const __m128d sum01 = _mm_add_pd(_mm_mul_pd(_mm_loadu_pd(row + u), n0),
                                     _mm_mul_pd(_mm_loadu_pd(row + kPadded + u), n1));
    _mm_store_pd(jn + u, _mm_add_pd(sum01, _mm_mul_pd(_mm_loadu_pd(row + 2 * kPadded + u), n2)));
  }
#else
  for (size_t u = 0; u < kPadded; ++u) jn[u] = column_dot<kPadded>(j, u, n);
#endif
}

// Row kRow of one point-to-plane pair's h += (w jn) jn^T, for v >= kRow. With
// SSE2 two v at a time from kRow rounded down to even (the extra entry, left
// of the diagonal, is never read): the same products and sums lane by lane.
template <size_t kRow, size_t kPadded>
inline void add_plane_row(const double (&jn)[kPadded], double w, double (&h_row)[kPadded]) {
  const double w_jn = w * jn[kRow];
#if defined(__SSE2__)
  const __m128d w_jn2 = _mm_set1_pd(w_jn);
  for (size_t v = kRow & ~size_t{1}; v < kPadded; v += 2) {
    _mm_store_pd(h_row + v, _mm_add_pd(_mm_load_pd(h_row + v), _mm_mul_pd(w_jn2, _mm_load_pd(jn + v))));
  }
#else
  for (size_t v = kRow; v < kPadded; ++v) h_row[v] += w_jn * jn[v];
#endif
}

// One point-to-plane pair's terms, jn = J^T n (its padding included) and
// s = n . r: g[u] += (w jn[u]) s and h[u][v] += (w jn[u]) jn[v] for v >= u,
// the rows unrolled (kRow...).
template <size_t kSize, size_t kPadded, size_t... kRow>
inline void add_plane_pair(const double (&jn)[kPadded], double w, double s, double (&h)[kSize][kPadded],
                           double (&g)[kPadded], std::index_sequence<kRow...>) {
#if defined(__SSE2__)
  const __m128d w2 = _mm_set1_pd(w);
  const __m128d s2 = _mm_set1_pd(s);
  for (size_t u = 0; u < kPadded; u += 2) {
    const __m128d w_jn = _mm_mul_pd(w2, _mm_load_pd(jn + u));
    _mm_store_pd(g + u, _mm_add_pd(_mm_load_pd(g + u), _mm_mul_pd(w_jn, s2)));
  }
#else
  for (size_t u = 0; u < kPadded; ++u) g[u] += (w * jn[u]) * s;
#endif
  (add_plane_row<kRow, kPadded>(jn, w, h[kRow]), ...);
}

// The upper triangle of J^T W J and J^T W r over the pairs, for the first
// kUsed Jacobian columns (the others are zero): the arithmetic of the general
// loop, operation for operation, with the column count known to the compiler.
// kConstant: A1 = A2 = A3 = 0 (a prismatic joint: y = p + m t, whose
// Jacobian does not depend on p), so every pair's J is A0 and is not formed
// (A0 + d_x 0 + d_y 0 + d_z 0 has A0's bits; a -0 entry may become +0, which
// leaves every product sum the same). J is held by rows with its columns
// padded to an even count (zeros; RowJacobian): the sums go two lanes at a
// time, and the padded entries of h and g are never read.
template <int kUsed, bool kConstant>
void accumulate_pairs(const GroupTerms& group, Span<const Correspondence> pairs, const solve::RobustLoss& loss,
                      solve::Linearization& lin, Mat66& hessian, Vec6& gradient) {
  constexpr auto kSize = static_cast<size_t>(kUsed);
  constexpr size_t kPadded = (kSize + 1) / 2 * 2;
  using MatJ = RowJacobian<kPadded>;
  MatJ a0 = MatJ::Zero(), a1 = MatJ::Zero(), a2 = MatJ::Zero(), a3 = MatJ::Zero();
  a0.template leftCols<kUsed>() = group.a[0].leftCols<kUsed>();
  a1.template leftCols<kUsed>() = group.a[1].leftCols<kUsed>();
  a2.template leftCols<kUsed>() = group.a[2].leftCols<kUsed>();
  a3.template leftCols<kUsed>() = group.a[3].leftCols<kUsed>();
  alignas(16) double h[kSize][kPadded] = {};
  alignas(16) double g[kPadded] = {};
  for (const Correspondence& c : pairs) {
    const Vec3 d = c.p_a_m.cast<double>() - group.p0;
    MatJ j_at_p;
    if constexpr (!kConstant) j_at_p = a0 + d.x() * a1 + d.y() * a2 + d.z() * a3;
    const MatJ& j = kConstant ? a0 : j_at_p;
    const Vec3 r = pair_residual(group, d, c.q_b_m);
    const double weight = static_cast<double>(c.weight);
    if (c.normal_b.squaredNorm() > 0.5f) {
      const Vec3 n = c.normal_b.cast<double>();
      const double s = n.dot(r);
      alignas(16) double jn[kPadded];
      transpose_times<kPadded>(j, n.data(), jn);
      const double w = lin.add_robust_cost(s * s, loss, weight);
      add_plane_pair(jn, w, s, h, g, std::make_index_sequence<kSize>());
    } else {
      const double w = lin.add_robust_cost(r.squaredNorm(), loss, weight);
      for (size_t u = 0; u < kSize; ++u) {
        g[u] += w * column_dot<kPadded>(j, u, r.data());
        for (size_t v = u; v < kSize; ++v) h[u][v] += w * columns_dot<kPadded>(j, u, v);
      }
    }
  }
  for (size_t u = 0; u < kSize; ++u) {
    gradient(static_cast<Eigen::Index>(u)) = g[u];
    for (size_t v = u; v < kSize; ++v) hessian(static_cast<Eigen::Index>(u), static_cast<Eigen::Index>(v)) = h[u][v];
  }
}

}  // namespace

AlignmentProblem::AlignmentProblem(Span<const Correspondence> pairs, const solve::RobustLoss (&losses)[2],
                                   int frame_count, geometry::JointType type)
    : pairs_(pairs), losses_{losses[0], losses[1]}, frame_count_(frame_count), type_(type) {
  if (pairs_.size() > UINT32_MAX) return;
  size_t begin = 0;
  while (begin < pairs_.size()) {
    if (group_count_ == kMaxGroups) {
      group_count_ = 0;  // too many: found per evaluation
      return;
    }
    const size_t end = group_end(begin);
    group_ends_[group_count_++] = static_cast<uint32_t>(end);
    begin = end;
  }
}

size_t AlignmentProblem::group_end(size_t begin) const {
  const Correspondence& first = pairs_[begin];
  size_t end = begin + 1;
  while (end < pairs_.size() && pairs_[end].frame_a == first.frame_a && pairs_[end].frame_b == first.frame_b &&
         pairs_[end].loss_group == first.loss_group) {
    ++end;
  }
  return end;
}

template <typename Visit>
void AlignmentProblem::for_each_group(Visit&& visit) const {
  size_t begin = 0;
  if (group_count_ > 0) {
    for (size_t g = 0; g < group_count_; ++g) {
      const size_t end = group_ends_[g];
      visit(begin, end);
      begin = end;
    }
    return;
  }
  while (begin < pairs_.size()) {
    const size_t end = group_end(begin);
    visit(begin, end);
    begin = end;
  }
}

void AlignmentProblem::evaluate(const Params& params, solve::Linearization& lin) const {
  if (!lin.with_jacobian()) {
    evaluate_cost(params, lin);
    return;
  }
  // The pairs come grouped by frame pair: a group shares its state
  // difference, its parameter columns and its loss.
  for_each_group([&](size_t begin, size_t end) { add_group(params, begin, end, lin); });
}

void AlignmentProblem::evaluate_cost(const Params& params, solve::Linearization& lin) const {
  // Per group of pairs sharing a frame pair and a loss: one motion, then the
  // squared norms of up to kBatch pairs, then their costs in one run
  // (Linearization::add_costs). The same expressions, and the costs summed
  // in pair order: the bits of one add_cost per pair (test_alignment_problem).
  constexpr size_t kBatch = 64;
  double squared[kBatch];
  double weights[kBatch];
  for_each_group([&](size_t begin, size_t end) {
    const Correspondence& first = pairs_[begin];
    const double delta = params.states_m_or_rad[first.frame_b] - params.states_m_or_rad[first.frame_a];
    const geometry::RigidMotion motion = geometry::joint_motion(params.joint, delta);
    const solve::RobustLoss& loss = losses_[first.loss_group];
    for (size_t chunk = begin; chunk < end; chunk += kBatch) {
      const size_t count = std::min(kBatch, end - chunk);
      for (size_t i = 0; i < count; ++i) {
        const Correspondence& c = pairs_[chunk + i];
        const Vec3 r = motion.apply(c.p_a_m.cast<double>()) - c.q_b_m.cast<double>();
        if (c.normal_b.squaredNorm() > 0.5f) {
          const double s = c.normal_b.cast<double>().dot(r);
          squared[i] = s * s;
        } else {
          squared[i] = r.squaredNorm();
        }
        weights[i] = static_cast<double>(c.weight);
      }
      lin.add_costs(squared, weights, count, loss);
    }
  });
}

void AlignmentProblem::add_group(const Params& params, size_t begin, size_t end,
                                 solve::Linearization& lin) const {
  const Correspondence& first = pairs_[begin];
  const double delta = params.states_m_or_rad[first.frame_b] - params.states_m_or_rad[first.frame_a];
  const geometry::JointStateTerms terms = geometry::joint_state_terms(params.joint, delta);
  // Columns: the joint's tangent step, then d r / d m_b = +d_state and
  // d r / d m_a = -d_state (frames at the reference have no column).
  std::array<int, 6> columns{};
  int used = 0;
  const int jd = joint_dim();
  for (int k = 0; k < jd; ++k) columns[static_cast<size_t>(used++)] = k;
  const int col_b = state_column(first.frame_b);
  const int col_a = state_column(first.frame_a);
  const int slot_b = col_b >= 0 ? used : -1;
  if (col_b >= 0) columns[static_cast<size_t>(used++)] = col_b;
  const int slot_a = (col_a >= 0 && col_a != col_b) ? used : -1;
  if (slot_a >= 0) columns[static_cast<size_t>(used++)] = col_a;
  const auto jacobian_at = [&](const Vec3& p, Vec3& moved) {
    const geometry::MotionJacobian jac = geometry::motion_jacobian(params.joint, delta, terms, p);
    Mat36 j = Mat36::Zero();
    j.leftCols(jd) = jac.d_joint.leftCols(jd);
    if (slot_b >= 0) j.col(slot_b) = jac.d_state;
    if (slot_a >= 0) j.col(slot_a) = -jac.d_state;
    moved = jac.moved;
    return j;
  };
  // A rigid motion y = R(x) p + t(x) has an affine Jacobian in p, so with
  // d = p - p0: y = y0 + R d and J(p) = A0 + d_x A1 + d_y A2 + d_z A3. The
  // four are evaluated once per group instead of once per pair.
  const Vec3 p0 = first.p_a_m.cast<double>();
  Vec3 moved0;
  std::array<Mat36, 4> a;
  a[0] = jacobian_at(p0, moved0);
  Eigen::Matrix3d rotation;
  for (int i = 0; i < 3; ++i) {
    Vec3 moved_i;
    a[static_cast<size_t>(i + 1)] = jacobian_at(p0 + Vec3::Unit(i), moved_i) - a[0];
    rotation.col(i) = moved_i - moved0;
  }
  const solve::RobustLoss& loss = losses_[first.loss_group];
  Mat66 hessian = Mat66::Zero();
  Vec6 gradient = Vec6::Zero();
  const GroupTerms group{a, p0, moved0, rotation};
  const Span<const Correspondence> pairs(pairs_.data() + begin, end - begin);
  const bool constant = (a[1].array() == 0.0).all() && (a[2].array() == 0.0).all() && (a[3].array() == 0.0).all();
  if (constant) {
    switch (used) {
      case 2: accumulate_pairs<2, true>(group, pairs, loss, lin, hessian, gradient); break;
      case 3: accumulate_pairs<3, true>(group, pairs, loss, lin, hessian, gradient); break;
      case 4: accumulate_pairs<4, true>(group, pairs, loss, lin, hessian, gradient); break;
      case 5: accumulate_pairs<5, true>(group, pairs, loss, lin, hessian, gradient); break;
      default: accumulate_pairs<6, true>(group, pairs, loss, lin, hessian, gradient); break;
    }
  } else {
    switch (used) {
      case 2: accumulate_pairs<2, false>(group, pairs, loss, lin, hessian, gradient); break;
      case 3: accumulate_pairs<3, false>(group, pairs, loss, lin, hessian, gradient); break;
      case 4: accumulate_pairs<4, false>(group, pairs, loss, lin, hessian, gradient); break;
      case 5: accumulate_pairs<5, false>(group, pairs, loss, lin, hessian, gradient); break;
      default: accumulate_pairs<6, false>(group, pairs, loss, lin, hessian, gradient); break;
    }
  }
  for (int u = 0; u < used; ++u) {
    for (int v = 0; v < u; ++v) hessian(u, v) = hessian(v, u);
  }
  lin.add_block(hessian, gradient, columns, used);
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
