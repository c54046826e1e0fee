#include "geometry/unit_vector.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace artseg::geometry {

Mat32 tangent_basis(const Vec3& n_unit) {
  // Helper axis: the coordinate axis least aligned with n, so |n x helper| >= sqrt(2/3).
  Eigen::Index smallest = 0;
  n_unit.cwiseAbs().minCoeff(&smallest);
  const Vec3 helper = Vec3::Unit(smallest);
  const Vec3 b1 = n_unit.cross(helper).normalized();
  const Vec3 b2 = n_unit.cross(b1);
  Mat32 basis;
  basis.col(0) = b1;
  basis.col(1) = b2;
  return basis;
}

Vec3 unit_plus(const Vec3& n_unit, const Vec2& delta) {
  const double angle_rad = delta.norm();
  if (angle_rad < 1e-12) {
    return (n_unit + tangent_basis(n_unit) * delta).normalized();
  }
  const Vec3 tangent_unit = tangent_basis(n_unit) * (delta / angle_rad);
  return (std::cos(angle_rad) * n_unit + std::sin(angle_rad) * tangent_unit).normalized();
}

Vec2 unit_minus(const Vec3& to_unit, const Vec3& from_unit) {
  const Mat32 basis = tangent_basis(from_unit);
  const Vec2 in_plane = basis.transpose() * to_unit;
  const double sin_angle = in_plane.norm();
  const double cos_angle = from_unit.dot(to_unit);
  const double angle_rad = std::atan2(sin_angle, cos_angle);
  if (sin_angle < 1e-15) return Vec2::Zero();
  return in_plane * (angle_rad / sin_angle);
}

Mat3 skew(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v.z(), v.y(),  //
      v.z(), 0.0, -v.x(),   //
      -v.y(), v.x(), 0.0;
  return m;
}

}  // namespace artseg::geometry
