// The box window (segment/box_window.hpp) against the test it stands in front
// of: every pixel whose point, at any depth, moved back to the reference
// (float arithmetic, as part_mask computes it) falls in the box has its ray in
// the window; and the window does restrict.
#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "cloud/ray_table.hpp"
#include "geometry/joint.hpp"
#include "segment/box_window.hpp"
#include "support/random.hpp"

using artseg::Span;
using artseg::geometry::RigidMotion;
using artseg::Vec3;
using artseg::segment::Box3f;
using artseg::segment::box_window;
using artseg::segment::BoxWindow;
using artseg::segment::swept_box_window;

namespace {

// A small Kinect-v2-like camera with its barrel distortion.
artseg::geometry::PinholeCamera distorted_camera() {
  artseg::geometry::PinholeCamera camera;
  camera.width = 128;
  camera.height = 106;
  camera.fx = camera.fy = 91.5;
  camera.cx = 64.3;
  camera.cy = 52.6;
  camera.distortion = {0.09, -0.27, 0.0, 0.0, 0.09};
  return camera;
}

double uni(std::mt19937_64& rng, double lo, double hi) { return artseg::test::random_uniform(rng, lo, hi); }

Vec3 random_vector(std::mt19937_64& rng, double lo, double hi) {
  const double x = uni(rng, lo, hi);
  const double y = uni(rng, lo, hi);
  const double z = uni(rng, lo, hi);
  return Vec3(x, y, z);
}

// A box of half-sizes in [half_low, half_high) around centre.
Box3f box_around(std::mt19937_64& rng, const Vec3& centre, double half_low, double half_high, Vec3& half) {
  half = random_vector(rng, half_low, half_high);
  Box3f box;
  box.low = (centre - half).cast<float>();
  box.high = (centre + half).cast<float>();
  return box;
}

}  // namespace

TEST_CASE("box window: every pixel whose moved-back point falls in the box has its ray in the window") {
  const artseg::geometry::PinholeCamera camera = distorted_camera();
  std::vector<artseg::cloud::Vec2f> storage(artseg::cloud::RayTable::entries(camera));
  std::vector<artseg::cloud::Vec2f> bounds(artseg::cloud::RayTable::bound_entries(camera));
  artseg::cloud::RayTable rays;
  rays.build(camera, Span<artseg::cloud::Vec2f>(storage.data(), storage.size()),
             Span<artseg::cloud::Vec2f>(bounds.data(), bounds.size()));
  REQUIRE(rays.has_bounds());
  std::mt19937_64 rng(20261225);
  size_t pixels_outside_rect = 0;
  size_t inside = 0, restricted = 0, trials_with_window = 0;
  for (int trial = 0; trial < 60; ++trial) {
    // A box in the reference, in front of the camera, and a frame moved by a
    // turn of up to 40 degrees about a random axis and up to 0.3 m.
    const Vec3 centre = Vec3(uni(rng, -0.8, 0.8), uni(rng, -0.6, 0.6), uni(rng, 0.8, 3.5));
    Vec3 half;
    const Box3f box = box_around(rng, centre, 0.03, 0.5, half);
    RigidMotion T_ref_frame;
    T_ref_frame.rotation =
        artseg::geometry::axis_angle_rotation(random_vector(rng, -1.0, 1.0).normalized(), uni(rng, -0.7, 0.7));
    T_ref_frame.translation = random_vector(rng, -0.3, 0.3);
    const BoxWindow window = box_window(box, T_ref_frame);
    if (!window.everywhere) ++trials_with_window;
    const Eigen::Matrix3f rotation = T_ref_frame.rotation.cast<float>();
    const Eigen::Vector3f translation = T_ref_frame.translation.cast<float>();
    // Depths over the span the box can take in the frame, finely enough that
    // every pixel crossing the box has samples in it.
    const double z_low = std::max(0.1, centre.z() - 2.0 * half.norm() - 0.4);
    const double z_high = centre.z() + 2.0 * half.norm() + 0.4;
    // The window's rows and columns: a pixel outside them is outside the window.
    const artseg::segment::PixelRect rect = artseg::segment::window_rect(window, rays, camera.width, camera.height);
    for (size_t pixel = 0; pixel < storage.size(); ++pixel) {
      const bool in_window = window.contains(rays.ray(pixel));
      if (!in_window) ++restricted;
      const auto u = static_cast<int>(pixel % static_cast<size_t>(camera.width));
      const auto v = static_cast<int>(pixel / static_cast<size_t>(camera.width));
      if (u < rect.u_begin || u >= rect.u_end || v < rect.v_begin || v >= rect.v_end) {
        ++pixels_outside_rect;
        if (in_window) FAIL("pixel " << pixel << " is in the window outside its rows and columns");
      }
      for (int k = 0; k <= 400; ++k) {
        const auto z = static_cast<float>(z_low + (z_high - z_low) * k / 400.0);
        const Eigen::Vector3f x_ref = rotation * rays.point(pixel, z) + translation;
        if (!box.contains(x_ref)) continue;
        ++inside;
        if (!in_window) FAIL("pixel " << pixel << " at " << z << " m falls in the box outside the window");
      }
    }
  }
  CHECK(trials_with_window >= 50);
  CHECK(inside > 100000);                     // the check is not vacuous
  CHECK(restricted > storage.size() * 60 / 4);  // and the window leaves most rays out
  CHECK(pixels_outside_rect > restricted / 2);   // most of them outside its rows and columns
}

TEST_CASE("box window: a corner behind or at the camera, or an empty box, restricts nothing") {
  Box3f box;
  box.low = Eigen::Vector3f(-0.2f, -0.2f, 0.01f);
  box.high = Eigen::Vector3f(0.2f, 0.2f, 1.0f);
  CHECK(box_window(box, RigidMotion{}).everywhere);
  box.low.z() = 0.5f;
  const BoxWindow in_front = box_window(box, RigidMotion{});
  REQUIRE_FALSE(in_front.everywhere);
  CHECK(in_front.contains(Eigen::Vector2f(0.0f, 0.0f)));
  CHECK(in_front.contains(Eigen::Vector2f(0.4f, -0.4f)));  // the near face's corner: 0.2 / 0.5
  CHECK_FALSE(in_front.contains(Eigen::Vector2f(0.41f, 0.0f)));
  CHECK(box_window(Box3f{}, RigidMotion{}).everywhere);  // no part: low above high
  RigidMotion behind;
  behind.translation = Vec3(0.0, 0.0, 2.0);  // the frame sees the box 2 m nearer: behind it
  CHECK(box_window(box, behind).everywhere);
  // No bounds in the table, or a window everywhere: the whole image.
  const artseg::geometry::PinholeCamera camera = distorted_camera();
  std::vector<artseg::cloud::Vec2f> storage(artseg::cloud::RayTable::entries(camera));
  std::vector<artseg::cloud::Vec2f> bounds(artseg::cloud::RayTable::bound_entries(camera));
  artseg::cloud::RayTable plain, bounded;
  plain.build(camera, Span<artseg::cloud::Vec2f>(storage.data(), storage.size()));
  const artseg::segment::PixelRect whole = artseg::segment::window_rect(in_front, plain, camera.width, camera.height);
  CHECK((whole.u_begin == 0 && whole.u_end == camera.width && whole.v_begin == 0 && whole.v_end == camera.height));
  bounded.build(camera, Span<artseg::cloud::Vec2f>(storage.data(), storage.size()),
                Span<artseg::cloud::Vec2f>(bounds.data(), bounds.size()));
  CHECK(artseg::segment::window_rect(BoxWindow{}, bounded, camera.width, camera.height).u_end == camera.width);
  // A window off the image: no pixel.
  BoxWindow aside;
  aside.everywhere = false;
  aside.x_low = 50.0f;
  aside.x_high = 51.0f;
  const artseg::segment::PixelRect none = artseg::segment::window_rect(aside, bounded, camera.width, camera.height);
  CHECK((none.u_begin == none.u_end || none.v_begin == none.v_end));
  // A table of another size than the image: the whole image.
  const artseg::segment::PixelRect other = artseg::segment::window_rect(aside, bounded, camera.width + 1, camera.height);
  CHECK((other.u_begin == 0 && other.u_end == camera.width + 1 && other.v_begin == 0 && other.v_end == camera.height));
}

TEST_CASE("swept box window: every pixel whose point, moved along the line, meets the box has its ray in the window") {
  const artseg::geometry::PinholeCamera camera = distorted_camera();
  std::vector<artseg::cloud::Vec2f> storage(artseg::cloud::RayTable::entries(camera));
  artseg::cloud::RayTable rays;
  rays.build(camera, Span<artseg::cloud::Vec2f>(storage.data(), storage.size()));
  std::mt19937_64 rng(20261226);
  size_t met = 0, restricted = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Vec3 centre = Vec3(uni(rng, -0.6, 0.6), uni(rng, -0.5, 0.5), uni(rng, 1.0, 3.0));
    Vec3 half;
    const Box3f box = box_around(rng, centre, 0.03, 0.3, half);
    const Eigen::Vector3f t = random_vector(rng, -1.0, 1.0).normalized().cast<float>();
    const auto reach_m = static_cast<float>(uni(rng, 0.05, 0.5));
    const BoxWindow window = swept_box_window(box, t.cast<double>(), static_cast<double>(reach_m));
    REQUIRE_FALSE(window.everywhere);
    const double z_low = std::max(0.1, centre.z() - 2.0 * half.norm() - 0.6);
    const double z_high = centre.z() + 2.0 * half.norm() + 0.6;
    for (size_t pixel = 0; pixel < storage.size(); ++pixel) {
      const bool in_window = window.contains(rays.ray(pixel));
      if (!in_window) ++restricted;
      for (int k = 0; k <= 100; ++k) {
        const Eigen::Vector3f x = rays.point(pixel, static_cast<float>(z_low + (z_high - z_low) * k / 100.0));
        bool meets = false;
        for (int j = 0; j <= 40 && !meets; ++j) meets = box.contains(x + (reach_m * static_cast<float>(j) / 40.0f) * t);
        if (!meets) continue;
        ++met;
        if (!in_window) FAIL("pixel " << pixel << " meets the swept box outside the window");
      }
    }
  }
  CHECK(met > 50000);
  CHECK(restricted > storage.size() * 40 / 4);
}
