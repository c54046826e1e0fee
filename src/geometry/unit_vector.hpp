// Unit vectors as points on the sphere S^2 with a local 2-DoF update.
//
// The authors parameterise directions with spherical angles, which are singular
// at the poles: exactly a drawer pulled straight toward the camera. Here a unit
// vector is stored as itself and updated through the exponential map of its
// tangent plane, whose basis is built from the vector (no fixed pole).
#pragma once

#include "geometry/types.hpp"

namespace artseg::geometry {

// An orthonormal basis (two columns) of the plane orthogonal to the unit vector
// n_unit. Continuous in n_unit except where the helper axis switches, which
// changes only the basis, never the span. Requires |n_unit| = 1.
Mat32 tangent_basis(const Vec3& n_unit);

// The exponential map: n_unit moved along the great circle in the direction
// tangent_basis(n_unit) * delta by the angle |delta| (rad). Result is unit.
Vec3 unit_plus(const Vec3& n_unit, const Vec2& delta);

// The 2-vector delta with unit_plus(from, delta) == to (the logarithmic map in
// from's tangent basis). Requires to != -from.
Vec2 unit_minus(const Vec3& to_unit, const Vec3& from_unit);

// [v]x, the 3x3 matrix with skew(v) * w == v.cross(w).
Mat3 skew(const Vec3& v);

}  // namespace artseg::geometry
