#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "align/alignment_problem.hpp"
#include "support/random.hpp"

using artseg::Span;
using artseg::Vec3;
using namespace artseg::align;
using artseg::geometry::Joint;
using artseg::geometry::JointType;

namespace {

double cost_at(const AlignmentProblem& problem, const JointEstimate& x) {
  artseg::solve::Linearization lin(problem.dim(), false);
  problem.evaluate(x, lin);
  return lin.cost();
}

}  // namespace

TEST_CASE("alignment gradient J^T W r matches finite differences of the cost", "[jacobian]") {
  std::mt19937_64 rng(31);
  for (JointType type : {JointType::kPrismatic, JointType::kRevolute}) {
    for (int trial = 0; trial < 10; ++trial) {
      JointEstimate x;
      const Vec3 dir = trial == 0 ? Vec3::UnitZ() : artseg::test::random_unit(rng);
      x.joint = type == JointType::kPrismatic
                    ? Joint::prismatic(dir)
                    : Joint::revolute(dir, artseg::test::random_vec(rng, 1.0));
      x.frame_count = 5;
      for (int f = 1; f < 5; ++f) {
        x.states_m_or_rad[static_cast<size_t>(f)] = artseg::test::random_uniform(rng, -0.5, 0.5);
      }
      std::vector<Correspondence> pairs;
      for (int k = 0; k < 60; ++k) {
        Correspondence c;
        c.p_a_m = artseg::test::random_vec(rng, 1.0).cast<float>();
        c.q_b_m = artseg::test::random_vec(rng, 1.0).cast<float>();
        c.frame_a = static_cast<uint8_t>(rng() % 5);
        c.frame_b = static_cast<uint8_t>((c.frame_a + 1 + rng() % 4) % 5);
        c.weight = static_cast<float>(artseg::test::random_uniform(rng, 0.1, 3.0));
        c.loss_group = static_cast<uint8_t>(k % 2);
        if (k % 3 == 0) c.normal_b = artseg::test::random_unit(rng).cast<float>();  // point-to-plane
        pairs.push_back(c);
      }
      const artseg::solve::RobustLoss losses[2] = {artseg::solve::RobustLoss::cauchy(0.3),
                                                   artseg::solve::RobustLoss::trivial()};
      const AlignmentProblem problem(Span<const Correspondence>(pairs.data(), pairs.size()), losses,
                                     5, type);
      artseg::solve::Linearization lin(problem.dim(), true);
      problem.evaluate(x, lin);
      CHECK(lin.cost() == Approx(cost_at(problem, x)).epsilon(1e-12));
      const double h = 1e-6;
      for (int k = 0; k < problem.dim(); ++k) {
        artseg::solve::ParamVector step = artseg::solve::ParamVector::Zero(problem.dim());
        step(k) = h;
        const double numeric =
            (cost_at(problem, problem.plus(x, step)) - cost_at(problem, problem.plus(x, -step))) /
            (2 * h);
        CHECK(lin.gradient()(k) == Approx(numeric).epsilon(1e-5).margin(1e-6));
      }
      // The reference's state never moves.
      artseg::solve::ParamVector step = artseg::solve::ParamVector::Ones(problem.dim());
      CHECK(problem.plus(x, step).states_m_or_rad[0] == 0.0);
    }
  }
}

TEST_CASE("alignment normal equations equal the per-pair sum of w J^T J and w J^T r", "[jacobian]") {
  // The oracle evaluates the joint's Jacobian at every pair's point; the
  // problem evaluates it at four points per frame pair (it is affine in p).
  std::mt19937_64 rng(47);
  for (JointType type : {JointType::kPrismatic, JointType::kRevolute}) {
    for (int trial = 0; trial < 10; ++trial) {
      JointEstimate x;
      x.joint = type == JointType::kPrismatic
                    ? Joint::prismatic(artseg::test::random_unit(rng))
                    : Joint::revolute(artseg::test::random_unit(rng), artseg::test::random_vec(rng, 2.0));
      x.frame_count = 4;
      for (int f = 1; f < 4; ++f) {
        x.states_m_or_rad[static_cast<size_t>(f)] = artseg::test::random_uniform(rng, -0.8, 0.8);
      }
      std::vector<Correspondence> pairs;
      for (int a = 0; a < 4; ++a) {
        for (int b = 0; b < 4; ++b) {
          if (a == b) continue;
          for (int k = 0; k < 20; ++k) {
            Correspondence c;
            c.p_a_m = (Vec3(0.0, 0.0, 2.0) + artseg::test::random_vec(rng, 1.0)).cast<float>();
            c.q_b_m = (Vec3(0.0, 0.0, 2.0) + artseg::test::random_vec(rng, 1.0)).cast<float>();
            c.frame_a = static_cast<uint8_t>(a);
            c.frame_b = static_cast<uint8_t>(b);
            c.weight = static_cast<float>(artseg::test::random_uniform(rng, 0.1, 3.0));
            c.loss_group = static_cast<uint8_t>(k < 10 ? 0 : 1);
            if (k % 3 == 0) c.normal_b = artseg::test::random_unit(rng).cast<float>();
            pairs.push_back(c);
          }
        }
      }
      const artseg::solve::RobustLoss losses[2] = {artseg::solve::RobustLoss::cauchy(0.3),
                                                   artseg::solve::RobustLoss::trivial()};
      const AlignmentProblem problem(Span<const Correspondence>(pairs.data(), pairs.size()), losses, 4,
                                     type);
      artseg::solve::Linearization lin(problem.dim(), true);
      problem.evaluate(x, lin);
      const int dim = problem.dim();
      Eigen::MatrixXd hessian = Eigen::MatrixXd::Zero(dim, dim);
      Eigen::VectorXd gradient = Eigen::VectorXd::Zero(dim);
      double cost = 0.0;
      for (const Correspondence& c : pairs) {
        const double delta = x.states_m_or_rad[c.frame_b] - x.states_m_or_rad[c.frame_a];
        const artseg::geometry::MotionJacobian jac =
            artseg::geometry::motion_jacobian(x.joint, delta, c.p_a_m.cast<double>());
        Eigen::MatrixXd j = Eigen::MatrixXd::Zero(3, dim);
        j.leftCols(problem.joint_dim()) = jac.d_joint.leftCols(problem.joint_dim());
        if (problem.state_column(c.frame_b) >= 0) j.col(problem.state_column(c.frame_b)) += jac.d_state;
        if (problem.state_column(c.frame_a) >= 0) j.col(problem.state_column(c.frame_a)) -= jac.d_state;
        Eigen::VectorXd r = jac.moved - c.q_b_m.cast<double>();
        if (c.normal_b.squaredNorm() > 0.5f) {
          const Vec3 n = c.normal_b.cast<double>();
          j = (n.transpose() * j).eval();
          r = Eigen::VectorXd::Constant(1, n.dot(jac.moved - c.q_b_m.cast<double>()));
        }
        const artseg::solve::LossValue value = losses[c.loss_group].evaluate(r.squaredNorm());
        const double w = static_cast<double>(c.weight) * value.weight;
        cost += 0.5 * static_cast<double>(c.weight) * value.rho;
        hessian += w * j.transpose() * j;
        gradient += w * j.transpose() * r;
      }
      CHECK(lin.residual_count() == static_cast<int>(pairs.size()));
      CHECK(lin.cost() == Approx(cost).epsilon(1e-12));
      const double scale = hessian.cwiseAbs().maxCoeff();
      CHECK((lin.hessian() - hessian).cwiseAbs().maxCoeff() <= 1e-12 * scale);
      CHECK((lin.gradient() - gradient).cwiseAbs().maxCoeff() <= 1e-12 * gradient.cwiseAbs().maxCoeff());
    }
  }
}

namespace {

// The normal equations as the general loop computed them before the loop was
// specialised on the column count (alignment_problem.cpp before est5): every
// pair's Jacobian over six columns, unused ones zero. The specialised loop
// must give the same bits.
void general_loop_evaluate(const AlignmentProblem& problem, Span<const Correspondence> pairs,
                           const artseg::solve::RobustLoss (&losses)[2], const JointEstimate& params,
                           artseg::solve::Linearization& lin) {
  using Mat36 = Eigen::Matrix<double, 3, 6>;
  using Mat66 = Eigen::Matrix<double, 6, 6>;
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  size_t begin = 0;
  while (begin < pairs.size()) {
    size_t end = begin + 1;
    while (end < pairs.size() && pairs[end].frame_a == pairs[begin].frame_a &&
           pairs[end].frame_b == pairs[begin].frame_b && pairs[end].loss_group == pairs[begin].loss_group) {
      ++end;
    }
    const Correspondence& first = pairs[begin];
    const double delta = params.states_m_or_rad[first.frame_b] - params.states_m_or_rad[first.frame_a];
    const artseg::geometry::JointStateTerms terms = artseg::geometry::joint_state_terms(params.joint, delta);
    std::array<int, 6> columns{};
    int used = 0;
    const int jd = problem.joint_dim();
    for (int k = 0; k < jd; ++k) columns[static_cast<size_t>(used++)] = k;
    const int col_b = problem.state_column(first.frame_b);
    const int col_a = problem.state_column(first.frame_a);
    const int slot_b = col_b >= 0 ? used : -1;
    if (col_b >= 0) columns[static_cast<size_t>(used++)] = col_b;
    const int slot_a = (col_a >= 0 && col_a != col_b) ? used : -1;
    if (slot_a >= 0) columns[static_cast<size_t>(used++)] = col_a;
    const auto jacobian_at = [&](const Vec3& p, Vec3& moved) {
      const artseg::geometry::MotionJacobian jac = artseg::geometry::motion_jacobian(params.joint, delta, terms, p);
      Mat36 j = Mat36::Zero();
      j.leftCols(jd) = jac.d_joint.leftCols(jd);
      if (slot_b >= 0) j.col(slot_b) = jac.d_state;
      if (slot_a >= 0) j.col(slot_a) = -jac.d_state;
      moved = jac.moved;
      return j;
    };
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
    const artseg::solve::RobustLoss& loss = losses[first.loss_group];
    Mat66 hessian = Mat66::Zero();
    Vec6 gradient = Vec6::Zero();
    for (size_t k = begin; k < end; ++k) {
      const Correspondence& c = pairs[k];
      const Vec3 d = c.p_a_m.cast<double>() - p0;
      const Mat36 j = a[0] + d.x() * a[1] + d.y() * a[2] + d.z() * a[3];
      const Vec3 r = moved0 + rotation * d - c.q_b_m.cast<double>();
      const double weight = static_cast<double>(c.weight);
      if (c.normal_b.squaredNorm() > 0.5f) {
        const Vec3 n = c.normal_b.cast<double>();
        const double s = n.dot(r);
        const Vec6 jn = j.transpose() * n;
        const double w = lin.add_robust_cost(s * s, loss, weight);
        for (int u = 0; u < used; ++u) {
          const double w_jn = w * jn(u);
          gradient(u) += w_jn * s;
          for (int v = u; v < used; ++v) hessian(u, v) += w_jn * jn(v);
        }
      } else {
        const double w = lin.add_robust_cost(r.squaredNorm(), loss, weight);
        for (int u = 0; u < used; ++u) {
          gradient(u) += w * j.col(u).dot(r);
          for (int v = u; v < used; ++v) hessian(u, v) += w * j.col(u).dot(j.col(v));
        }
      }
    }
    for (int u = 0; u < used; ++u) {
      for (int v = 0; v < u; ++v) hessian(u, v) = hessian(v, u);
    }
    lin.add_block(hessian, gradient, columns, used);
    begin = end;
  }
}

}  // namespace

TEST_CASE("alignment normal equations are bit-identical to the general six-column loop", "[jacobian]") {
  std::mt19937_64 rng(515);
  for (JointType type : {JointType::kPrismatic, JointType::kRevolute}) {
    for (int trial = 0; trial < 20; ++trial) {
      JointEstimate x;
      x.joint = type == JointType::kPrismatic
                    ? Joint::prismatic(artseg::test::random_unit(rng))
                    : Joint::revolute(artseg::test::random_unit(rng), artseg::test::random_vec(rng, 2.0));
      const int frames = 6;
      x.frame_count = frames;
      for (int f = 1; f < frames; ++f) {
        // Two frames share a state: a group whose state difference is 0.
        x.states_m_or_rad[static_cast<size_t>(f)] =
            f == 2 ? x.states_m_or_rad[1] : artseg::test::random_uniform(rng, -0.8, 0.8);
      }
      // Frame pairs with the reference on either side (fewer columns) and between moving frames.
      std::vector<Correspondence> pairs;
      for (int a = 0; a < frames; ++a) {
        for (int b = 0; b < frames; ++b) {
          if (a == b) continue;
          const int count = 1 + static_cast<int>(rng() % 40);
          for (int k = 0; k < count; ++k) {
            Correspondence c;
            c.p_a_m = (Vec3(0.0, 0.0, 2.0) + artseg::test::random_vec(rng, 1.0)).cast<float>();
            c.q_b_m = (Vec3(0.0, 0.0, 2.0) + artseg::test::random_vec(rng, 1.0)).cast<float>();
            c.frame_a = static_cast<uint8_t>(a);
            c.frame_b = static_cast<uint8_t>(b);
            c.weight = static_cast<float>(artseg::test::random_uniform(rng, 0.1, 3.0));
            c.loss_group = static_cast<uint8_t>(k < count / 2 ? 0 : 1);
            if (rng() % 2 == 0) c.normal_b = artseg::test::random_unit(rng).cast<float>();
            pairs.push_back(c);
          }
        }
      }
      const artseg::solve::RobustLoss losses[2] = {artseg::solve::RobustLoss::cauchy(0.03),
                                                   artseg::solve::RobustLoss::huber(0.1)};
      const Span<const Correspondence> span(pairs.data(), pairs.size());
      const AlignmentProblem problem(span, losses, frames, type);
      for (bool with_cost : {true, false}) {
        artseg::solve::Linearization got(problem.dim(), true, with_cost);
        problem.evaluate(x, got);
        artseg::solve::Linearization expected(problem.dim(), true, with_cost);
        general_loop_evaluate(problem, span, losses, x, expected);
        CHECK(got.residual_count() == expected.residual_count());
        CHECK(got.cost() == expected.cost());
        // Exact equality, element by element (the same operations in the same order).
        CHECK(got.hessian() == expected.hessian());
        CHECK(got.gradient() == expected.gradient());
      }
    }
  }
}

namespace {

// The cost-only pass as it was before est12 batched it: one add_cost per
// pair, the motion made anew whenever the state difference's bits change.
double per_pair_cost(Span<const Correspondence> pairs, const artseg::solve::RobustLoss (&losses)[2],
                     const JointEstimate& params, int dim, int& residual_count) {
  artseg::solve::Linearization lin(dim, false);
  for (const Correspondence& c : pairs) {
    const double delta = params.states_m_or_rad[c.frame_b] - params.states_m_or_rad[c.frame_a];
    const artseg::geometry::RigidMotion motion = artseg::geometry::joint_motion(params.joint, delta);
    const Vec3 r = motion.apply(c.p_a_m.cast<double>()) - c.q_b_m.cast<double>();
    const artseg::solve::RobustLoss& loss = losses[c.loss_group];
    const double weight = static_cast<double>(c.weight);
    if (c.normal_b.squaredNorm() > 0.5f) {
      lin.add_cost(Eigen::Matrix<double, 1, 1>(c.normal_b.cast<double>().dot(r)), loss, weight);
    } else {
      lin.add_cost(Eigen::Matrix<double, 3, 1>(r), loss, weight);
    }
  }
  residual_count = lin.residual_count();
  return lin.cost();
}

}  // namespace

TEST_CASE("alignment cost-only pass is bit-identical to one add_cost per pair", "[cost]") {
  std::mt19937_64 rng(1212);
  for (JointType type : {JointType::kPrismatic, JointType::kRevolute}) {
    for (int trial = 0; trial < 20; ++trial) {
      JointEstimate x;
      x.joint = type == JointType::kPrismatic
                    ? Joint::prismatic(artseg::test::random_unit(rng))
                    : Joint::revolute(artseg::test::random_unit(rng), artseg::test::random_vec(rng, 2.0));
      const int frames = 6;
      x.frame_count = frames;
      for (int f = 1; f < frames; ++f) {
        x.states_m_or_rad[static_cast<size_t>(f)] =
            f == 2 ? x.states_m_or_rad[1] : artseg::test::random_uniform(rng, -0.8, 0.8);
      }
      // Groups longer than the pass's batch (64) as well as short ones, near
      // pairs (residuals about the loss scale) and far ones.
      std::vector<Correspondence> pairs;
      for (int a = 0; a < frames; ++a) {
        for (int b = 0; b < frames; ++b) {
          if (a == b) continue;
          const int count = 1 + static_cast<int>(rng() % 150);
          for (int k = 0; k < count; ++k) {
            Correspondence c;
            c.p_a_m = (Vec3(0.0, 0.0, 2.0) + artseg::test::random_vec(rng, 1.0)).cast<float>();
            const double spread = rng() % 2 == 0 ? 0.05 : 1.0;
            c.q_b_m = (c.p_a_m.cast<double>() + artseg::test::random_vec(rng, spread)).cast<float>();
            c.frame_a = static_cast<uint8_t>(a);
            c.frame_b = static_cast<uint8_t>(b);
            c.weight = static_cast<float>(artseg::test::random_uniform(rng, 0.1, 3.0));
            c.loss_group = static_cast<uint8_t>(k < count / 2 ? 0 : 1);
            if (rng() % 2 == 0) c.normal_b = artseg::test::random_unit(rng).cast<float>();
            pairs.push_back(c);
          }
        }
      }
      const artseg::solve::RobustLoss cauchy_huber[2] = {artseg::solve::RobustLoss::cauchy(0.03),
                                                         artseg::solve::RobustLoss::huber(0.1)};
      const artseg::solve::RobustLoss cauchy_cauchy[2] = {artseg::solve::RobustLoss::cauchy(0.03),
                                                          artseg::solve::RobustLoss::cauchy(0.01)};
      const artseg::solve::RobustLoss trivial[2] = {artseg::solve::RobustLoss::trivial(),
                                                    artseg::solve::RobustLoss::trivial()};
      const Span<const Correspondence> span(pairs.data(), pairs.size());
      for (const auto* losses : {&cauchy_huber, &cauchy_cauchy, &trivial}) {
        const AlignmentProblem problem(span, *losses, frames, type);
        artseg::solve::Linearization got(problem.dim(), false);
        problem.evaluate(x, got);
        int expected_count = 0;
        const double expected = per_pair_cost(span, *losses, x, problem.dim(), expected_count);
        CHECK(got.residual_count() == expected_count);
        CHECK(got.cost() == expected);  // exact: the same operations in the same order
      }
    }
  }
}

TEST_CASE("alignment problem with more runs of pairs than it stores gives the same bits", "[cost][jacobian]") {
  // Pairs alternating between frame pairs: one run per pair, 1,200 runs (the
  // problem keeps the ends of at most 512; beyond, it finds them per evaluation),
  // and the counts either side of that limit.
  std::mt19937_64 rng(77);
  JointEstimate x;
  x.joint = Joint::revolute(artseg::test::random_unit(rng), artseg::test::random_vec(rng, 2.0));
  const int frames = 4;
  x.frame_count = frames;
  for (int f = 1; f < frames; ++f) x.states_m_or_rad[static_cast<size_t>(f)] = artseg::test::random_uniform(rng, -0.8, 0.8);
  for (size_t runs : {size_t{40}, size_t{511}, size_t{512}, size_t{513}, size_t{1200}}) {
    std::vector<Correspondence> pairs;
    for (size_t k = 0; k < runs; ++k) {
      Correspondence c;
      c.p_a_m = (Vec3(0.0, 0.0, 2.0) + artseg::test::random_vec(rng, 1.0)).cast<float>();
      c.q_b_m = (c.p_a_m.cast<double>() + artseg::test::random_vec(rng, 0.05)).cast<float>();
      c.frame_a = static_cast<uint8_t>(1 + k % 3);
      c.frame_b = 0;
      c.weight = static_cast<float>(artseg::test::random_uniform(rng, 0.1, 3.0));
      if (k % 2 == 0) c.normal_b = artseg::test::random_unit(rng).cast<float>();
      pairs.push_back(c);
    }
    const artseg::solve::RobustLoss losses[2] = {artseg::solve::RobustLoss::cauchy(0.03),
                                                 artseg::solve::RobustLoss::cauchy(0.03)};
    const Span<const Correspondence> span(pairs.data(), pairs.size());
    const AlignmentProblem problem(span, losses, frames, JointType::kRevolute);
    artseg::solve::Linearization got(problem.dim(), true);
    problem.evaluate(x, got);
    artseg::solve::Linearization expected(problem.dim(), true);
    general_loop_evaluate(problem, span, losses, x, expected);
    CHECK(got.cost() == expected.cost());
    CHECK(got.hessian() == expected.hessian());
    CHECK(got.gradient() == expected.gradient());
    artseg::solve::Linearization cost_only(problem.dim(), false);
    problem.evaluate(x, cost_only);
    int expected_count = 0;
    CHECK(cost_only.cost() == per_pair_cost(span, losses, x, problem.dim(), expected_count));
    CHECK(cost_only.residual_count() == expected_count);
  }
}
