#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "geometry/unit_vector.hpp"
#include "support/random.hpp"

using artseg::Mat32;
using artseg::Vec2;
using artseg::Vec3;
using namespace artseg::geometry;

namespace {

std::vector<Vec3> test_directions() {
  std::vector<Vec3> dirs = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitZ(),
                            Vec3(1, 1, 1).normalized(), Vec3(1e-9, 0, 1).normalized()};
  std::mt19937_64 rng(7);
  for (int i = 0; i < 50; ++i) dirs.push_back(artseg::test::random_unit(rng));
  return dirs;
}

}  // namespace

TEST_CASE("tangent_basis is orthonormal and orthogonal to n, including the optical axis") {
  for (const Vec3& n : test_directions()) {
    const Mat32 basis = tangent_basis(n);
    CHECK(basis.col(0).norm() == Approx(1.0).margin(1e-12));
    CHECK(basis.col(1).norm() == Approx(1.0).margin(1e-12));
    CHECK(basis.col(0).dot(basis.col(1)) == Approx(0.0).margin(1e-12));
    CHECK(basis.col(0).dot(n) == Approx(0.0).margin(1e-12));
    CHECK(basis.col(1).dot(n) == Approx(0.0).margin(1e-12));
    // Right-handed: b1 x b2 = n.
    CHECK((basis.col(0).cross(basis.col(1)) - n).norm() == Approx(0.0).margin(1e-12));
  }
}

TEST_CASE("unit_plus moves along the sphere by |delta| and unit_minus inverts it") {
  std::mt19937_64 rng(11);
  for (const Vec3& n : test_directions()) {
    const double d0 = artseg::test::random_uniform(rng, -1.0, 1.0);  // one draw per statement
    const double d1 = artseg::test::random_uniform(rng, -1.0, 1.0);
    const Vec2 delta(d0, d1);
    const Vec3 moved = unit_plus(n, delta);
    CHECK(moved.norm() == Approx(1.0).margin(1e-12));
    // The angle between n and moved is |delta| (|delta| < pi here).
    CHECK(std::acos(std::clamp(n.dot(moved), -1.0, 1.0)) == Approx(delta.norm()).margin(1e-9));
    const Vec2 back = unit_minus(moved, n);
    CHECK((back - delta).norm() == Approx(0.0).margin(1e-9));
  }
  CHECK((unit_plus(Vec3::UnitZ(), Vec2::Zero()) - Vec3::UnitZ()).norm() == 0.0);
}

TEST_CASE("skew(v) * w equals v x w") {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 20; ++i) {
    const Vec3 v = artseg::test::random_vec(rng, 2.0);
    const Vec3 w = artseg::test::random_vec(rng, 2.0);
    CHECK((skew(v) * w - v.cross(w)).norm() == Approx(0.0).margin(1e-12));
  }
}
