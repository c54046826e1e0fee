// A rigid motion y = R x + t, named by the frames it maps between at use sites
// (T_ref_frame maps frame coordinates into the reference frame).
#pragma once

#include "geometry/types.hpp"

namespace artseg::geometry {

struct RigidMotion {
  Mat3 rotation = Mat3::Identity();
  Vec3 translation = Vec3::Zero();

  Vec3 apply(const Vec3& p) const { return rotation * p + translation; }
  Vec3 apply_to_direction(const Vec3& v) const { return rotation * v; }
  RigidMotion inverse() const {
    RigidMotion inv;
    inv.rotation = rotation.transpose();
    inv.translation = -(inv.rotation * translation);
    return inv;
  }
  // (this * other)(x) == this->apply(other.apply(x)).
  RigidMotion operator*(const RigidMotion& other) const {
    RigidMotion out;
    out.rotation = rotation * other.rotation;
    out.translation = rotation * other.translation + translation;
    return out;
  }
};

}  // namespace artseg::geometry
