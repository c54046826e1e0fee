#include "geometry/joint.hpp"

#include <cmath>

#include "geometry/unit_vector.hpp"

namespace artseg::geometry {

Joint Joint::prismatic(const Vec3& direction) {
  Joint joint;
  joint.type = JointType::kPrismatic;
  joint.direction = direction.normalized();
  joint.point = Vec3::Zero();
  return joint;
}

Joint Joint::revolute(const Vec3& axis_direction, const Vec3& any_point_on_axis) {
  Joint joint;
  joint.type = JointType::kRevolute;
  joint.direction = axis_direction.normalized();
  // Eq. (4): l = c - (c . n) n.
  joint.point = any_point_on_axis - any_point_on_axis.dot(joint.direction) * joint.direction;
  return joint;
}

Mat3 axis_angle_rotation(const Vec3& n_unit, double angle_rad) {
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  // Eq. (3): R = cos(theta) I + (1 - cos(theta)) n n^T + sin(theta) [n]x.
  return c * Mat3::Identity() + (1.0 - c) * (n_unit * n_unit.transpose()) + s * skew(n_unit);
}

RigidMotion joint_motion(const Joint& joint, double state) {
  RigidMotion motion;
  if (joint.type == JointType::kPrismatic) {
    motion.translation = state * joint.direction;  // Eq. (1)
  } else {
    motion.rotation = axis_angle_rotation(joint.direction, state);
    motion.translation = joint.point - motion.rotation * joint.point;  // Eq. (2)
  }
  return motion;
}

Joint joint_plus(const Joint& joint, const JointDelta& delta) {
  Joint out = joint;
  out.direction = unit_plus(joint.direction, delta.head<2>());
  if (joint.type == JointType::kRevolute) {
    // The point moves in the plane orthogonal to the old axis, then is put back
    // on the plane orthogonal to the new one (a shift along the axis does not
    // change the motion).
    const Vec3 moved = joint.point + tangent_basis(joint.direction) * delta.segment<2>(2);
    out.point = moved - moved.dot(out.direction) * out.direction;
  }
  return out;
}

JointStateTerms joint_state_terms(const Joint& joint, double state) {
  JointStateTerms terms;
  terms.basis = tangent_basis(joint.direction);
  if (joint.type == JointType::kPrismatic) {
    terms.state_basis = state * terms.basis;
    return terms;
  }
  terms.cos_state = std::cos(state);
  terms.sin_state = std::sin(state);
  terms.rotation = axis_angle_rotation(joint.direction, state);
  // d y / d l = I - R; the re-projection of l onto n^perp moves it along n,
  // which (I - R) annihilates.
  terms.i_minus_r_basis = (Mat3::Identity() - terms.rotation) * terms.basis;
  return terms;
}

MotionJacobian motion_jacobian(const Joint& joint, double state, const JointStateTerms& terms, const Vec3& p) {
  MotionJacobian jac;
  if (joint.type == JointType::kPrismatic) {
    // y = p + m t.
    jac.moved = p + state * joint.direction;
    jac.d_state = joint.direction;
    jac.d_joint.leftCols<2>() = terms.state_basis;
    return jac;
  }
  // y = R(theta, n)(p - l) + l.
  const Vec3& n = joint.direction;
  const Vec3 v = p - joint.point;
  const Vec3 rotated = terms.rotation * v;
  jac.moved = rotated + joint.point;
  jac.d_state = n.cross(rotated);
  // d(R v)/dn for a free n: (1 - cos) (n v^T + (n . v) I) - sin [v]x.
  const Mat3 d_rv_d_n = (1.0 - terms.cos_state) * (n * v.transpose() + n.dot(v) * Mat3::Identity()) -
                        terms.sin_state * skew(v);
  jac.d_joint.leftCols<2>() = d_rv_d_n * terms.basis;
  jac.d_joint.rightCols<2>() = terms.i_minus_r_basis;
  return jac;
}

MotionJacobian motion_jacobian(const Joint& joint, double state, const Vec3& p) {
  return motion_jacobian(joint, state, joint_state_terms(joint, state), p);
}

}  // namespace artseg::geometry
