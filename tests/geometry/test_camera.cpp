#include <catch2/catch.hpp>

#include "geometry/camera.hpp"
#include "support/random.hpp"

using artseg::Vec2;
using artseg::Vec3;
using artseg::geometry::PinholeCamera;

namespace {

PinholeCamera kinect_v2() {
  PinholeCamera camera;
  camera.width = 512;
  camera.height = 424;
  camera.fx = camera.fy = 365.5;
  camera.cx = 256.0;
  camera.cy = 212.0;
  return camera;
}

}  // namespace

TEST_CASE("back-projection and projection are inverse, z is the depth") {
  const PinholeCamera camera = kinect_v2();
  REQUIRE(camera.is_valid());
  REQUIRE_FALSE(camera.has_distortion());
  const Vec3 p = camera.back_project(256.0, 212.0, 2.0);
  CHECK((p - Vec3(0, 0, 2.0)).norm() == 0.0);
  const Vec3 q = camera.back_project(356.0, 112.0, 1.5);
  CHECK(q.z() == 1.5);
  CHECK(q.x() == Approx(100.0 / 365.5 * 1.5));
  CHECK(q.y() == Approx(-100.0 / 365.5 * 1.5));
  const Vec2 pixel = camera.project(q);
  CHECK(pixel.x() == Approx(356.0));
  CHECK(pixel.y() == Approx(112.0));
}

TEST_CASE("distortion round trip across the image") {
  PinholeCamera camera = kinect_v2();
  camera.distortion = {0.09, -0.27, 0.001, -0.0005, 0.09};  // Kinect v2-like
  REQUIRE(camera.has_distortion());
  for (double u = 0; u <= 512; u += 64) {
    for (double v = 0; v <= 424; v += 53) {
      const Vec3 p = camera.back_project(u, v, 2.0);
      const Vec2 pixel = camera.project(p);
      CHECK(pixel.x() == Approx(u).margin(1e-6));
      CHECK(pixel.y() == Approx(v).margin(1e-6));
    }
  }
}

TEST_CASE("invalid cameras are recognised") {
  PinholeCamera camera = kinect_v2();
  camera.width = 0;
  CHECK_FALSE(camera.is_valid());
  camera = kinect_v2();
  camera.fx = -1.0;
  CHECK_FALSE(camera.is_valid());
  camera = kinect_v2();
  camera.distortion[0] = std::nan("");
  CHECK_FALSE(camera.is_valid());
}
