#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include "geometry/joint.hpp"
#include "geometry/unit_vector.hpp"
#include "support/random.hpp"

using artseg::Mat3;
using artseg::Vec3;
using namespace artseg::geometry;

namespace {

Joint random_joint(std::mt19937_64& rng, JointType type) {
  const Vec3 direction = artseg::test::random_unit(rng);
  if (type == JointType::kPrismatic) return Joint::prismatic(direction);
  return Joint::revolute(direction, artseg::test::random_vec(rng, 2.0));
}

}  // namespace

TEST_CASE("Eq. 3 rotation matches Eigen's angle-axis") {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 30; ++i) {
    const Vec3 n = artseg::test::random_unit(rng);
    const double angle = artseg::test::random_uniform(rng, -3.0, 3.0);
    const Mat3 expected = Eigen::AngleAxisd(angle, n).toRotationMatrix();
    CHECK((axis_angle_rotation(n, angle) - expected).norm() == Approx(0.0).margin(1e-12));
  }
}

TEST_CASE("revolute joint: Eq. 4 point, axis points fixed, inverse is the negative state") {
  const Vec3 n(0.0, -1.0, 0.0);
  const Joint joint = Joint::revolute(n, Vec3(0.31, 0.7, 1.92));
  CHECK(joint.direction.dot(joint.point) == Approx(0.0).margin(1e-15));
  CHECK((joint.point - Vec3(0.31, 0.0, 1.92)).norm() == Approx(0.0).margin(1e-15));
  const RigidMotion motion = joint_motion(joint, 0.7);
  for (double s : {-1.0, 0.0, 2.5}) {
    const Vec3 on_axis = joint.point + s * n;
    CHECK((motion.apply(on_axis) - on_axis).norm() == Approx(0.0).margin(1e-12));
  }
  const Vec3 p(0.9, -0.2, 2.4);
  const RigidMotion back = joint_motion(joint, -0.7);
  CHECK((back.apply(motion.apply(p)) - p).norm() == Approx(0.0).margin(1e-12));
  CHECK((motion.inverse().apply(motion.apply(p)) - p).norm() == Approx(0.0).margin(1e-12));
  // Distance to the axis is preserved; the rotation angle about the axis is the state.
  const Vec3 r0 = (p - joint.point) - (p - joint.point).dot(n) * n;
  const Vec3 q = motion.apply(p);
  const Vec3 r1 = (q - joint.point) - (q - joint.point).dot(n) * n;
  CHECK(r1.norm() == Approx(r0.norm()).epsilon(1e-12));
  CHECK(std::atan2(n.dot(r0.cross(r1)), r0.dot(r1)) == Approx(0.7).epsilon(1e-12));
}

TEST_CASE("prismatic joint: Eq. 1 translates by m t") {
  const Joint joint = Joint::prismatic(Vec3(0.0, 0.0, -2.0));
  CHECK(joint.direction.norm() == Approx(1.0));
  const RigidMotion motion = joint_motion(joint, 0.25);
  CHECK((motion.apply(Vec3(1, 2, 3)) - Vec3(1, 2, 2.75)).norm() == Approx(0.0).margin(1e-15));
  CHECK((motion.rotation - Mat3::Identity()).norm() == 0.0);
}

TEST_CASE("motion Jacobians match central finite differences", "[jacobian]") {
  std::mt19937_64 rng(42);
  const double h = 1e-6;
  for (JointType type : {JointType::kPrismatic, JointType::kRevolute}) {
    for (int trial = 0; trial < 40; ++trial) {
      Joint joint = random_joint(rng, type);
      if (trial == 0) joint.direction = Vec3::UnitZ();  // along the optical axis
      if (trial == 1) joint.direction = -Vec3::UnitZ();
      if (type == JointType::kRevolute) joint = Joint::revolute(joint.direction, joint.point);
      const double state = artseg::test::random_uniform(rng, -1.5, 1.5);
      const Vec3 p = artseg::test::random_vec(rng, 2.0);
      const MotionJacobian jac = motion_jacobian(joint, state, p);
      CHECK((jac.moved - joint_motion(joint, state).apply(p)).norm() ==
            Approx(0.0).margin(1e-12));

      const Vec3 d_state_numeric = (joint_motion(joint, state + h).apply(p) -
                                    joint_motion(joint, state - h).apply(p)) /
                                   (2 * h);
      CHECK((jac.d_state - d_state_numeric).norm() == Approx(0.0).margin(1e-7));

      for (int k = 0; k < kMaxJointTangentDim; ++k) {
        JointDelta delta = JointDelta::Zero();
        delta(k) = h;
        const Vec3 plus = joint_motion(joint_plus(joint, delta), state).apply(p);
        const Vec3 minus = joint_motion(joint_plus(joint, -delta), state).apply(p);
        const Vec3 numeric = (k < joint.tangent_dim()) ? Vec3((plus - minus) / (2 * h))
                                                       : Vec3::Zero();
        CHECK((jac.d_joint.col(k) - numeric).norm() == Approx(0.0).margin(1e-7));
      }
    }
  }
}

TEST_CASE("joint_plus keeps the revolute invariants n.l = 0 and |n| = 1") {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 30; ++i) {
    const Joint joint = random_joint(rng, JointType::kRevolute);
    JointDelta delta;
    delta << artseg::test::random_uniform(rng, -0.5, 0.5),
        artseg::test::random_uniform(rng, -0.5, 0.5), artseg::test::random_uniform(rng, -1, 1),
        artseg::test::random_uniform(rng, -1, 1);
    const Joint moved = joint_plus(joint, delta);
    CHECK(moved.direction.norm() == Approx(1.0).margin(1e-12));
    CHECK(moved.direction.dot(moved.point) == Approx(0.0).margin(1e-12));
  }
}
