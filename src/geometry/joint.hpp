// Joint models of the paper, SII-B: prismatic (Eq. 1) and revolute (Eqs. 2-3),
// the motion T(J, m) by a joint state m, its local update and its Jacobian.
#pragma once

#include <Eigen/Core>

#include "geometry/rigid_motion.hpp"
#include "geometry/types.hpp"

namespace artseg::geometry {

enum class JointType { kPrismatic, kRevolute };

// The largest tangent dimension of a joint (revolute: axis 2 + point 2).
inline constexpr int kMaxJointTangentDim = 4;
using JointDelta = Eigen::Matrix<double, kMaxJointTangentDim, 1>;

struct Joint {
  JointType type = JointType::kPrismatic;
  // Prismatic: the unit motion direction t (Eq. 1). Revolute: the unit axis n.
  Vec3 direction = Vec3::UnitX();
  // Revolute: the axis point l with n . l = 0 (Eq. 4). Prismatic: unused, zero.
  Vec3 point = Vec3::Zero();

  static Joint prismatic(const Vec3& direction);
  // Any point on the axis is accepted; it is stored as the one with n . l = 0.
  static Joint revolute(const Vec3& axis_direction, const Vec3& any_point_on_axis);

  // 2 for prismatic (direction on S^2), 4 for revolute (axis on S^2, point in
  // the plane orthogonal to the axis).
  int tangent_dim() const { return type == JointType::kPrismatic ? 2 : 4; }
};

// Eq. (3): rotation by angle_rad about the unit axis n_unit (Rodrigues).
Mat3 axis_angle_rotation(const Vec3& n_unit, double angle_rad);

// T(J, m): Eq. (1) for prismatic (state in m), Eq. (2) for revolute (state in rad).
RigidMotion joint_motion(const Joint& joint, double state);

// The joint moved by a tangent-space step; only the first tangent_dim()
// entries of delta are read.
Joint joint_plus(const Joint& joint, const JointDelta& delta);

// y = T(J, m) p and its derivatives with respect to the joint's tangent step
// (columns beyond tangent_dim() are zero) and the state, at a zero step.
struct MotionJacobian {
  Vec3 moved = Vec3::Zero();
  Eigen::Matrix<double, 3, kMaxJointTangentDim> d_joint =
      Eigen::Matrix<double, 3, kMaxJointTangentDim>::Zero();
  Vec3 d_state = Vec3::Zero();
};
MotionJacobian motion_jacobian(const Joint& joint, double state, const Vec3& p);

// What motion_jacobian computes from the joint and the state alone, to be
// computed once for many points at one state (the alignment's frame pairs);
// the two-step form gives bit-identical results.
struct JointStateTerms {
  Mat32 basis = Mat32::Zero();          // tangent_basis(direction)
  Mat32 state_basis = Mat32::Zero();    // prismatic: state * basis
  double cos_state = 1.0, sin_state = 0.0;  // revolute
  Mat3 rotation = Mat3::Identity();     // revolute: R(state, n)
  Mat32 i_minus_r_basis = Mat32::Zero();  // revolute: (I - R) basis
};
JointStateTerms joint_state_terms(const Joint& joint, double state);
MotionJacobian motion_jacobian(const Joint& joint, double state, const JointStateTerms& terms, const Vec3& p);

}  // namespace artseg::geometry
