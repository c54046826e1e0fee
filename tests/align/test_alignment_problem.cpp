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
