#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "fit/swept_angle.hpp"
#include "fit/track_extent.hpp"
#include "fit_test_tracks.hpp"

using namespace artseg;
using namespace artseg::fit;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST_CASE("swept angle of exact arcs, with sign and beyond 180 degrees (unwrapped)") {
  std::mt19937_64 rng(1);
  const Circle3 circle{Vec3(0.2, -0.3, 2.0), Vec3(0.3, -0.9, 0.2).normalized(), 0.6};
  for (const double sweep : {0.2, 0.5236, 1.5, 3.0, 3.5, 5.5}) {
    const std::vector<Vec3> points = test::noisy_arc(circle, sweep, 25, 0.0, rng);
    const SweptAngle forward = swept_angle(points.data(), nullptr, points.size(), circle);
    CHECK(forward.max_abs_rad == Approx(sweep).margin(1e-9));
    CHECK(forward.signed_rad == Approx(sweep).margin(1e-9));
    CHECK(forward.first_inlier == 0);
    Circle3 flipped = circle;
    flipped.normal = -circle.normal;
    const SweptAngle backward = swept_angle(points.data(), nullptr, points.size(), flipped);
    CHECK(backward.signed_rad == Approx(-sweep).margin(1e-9));
  }
}

TEST_CASE("swept angle skips outliers by the mask and starts at the first inlier") {
  std::mt19937_64 rng(2);
  const Circle3 circle{Vec3(0, 0, 1.5), Vec3::UnitY(), 0.5};
  std::vector<Vec3> points = test::noisy_arc(circle, 1.0, 11, 0.0, rng);
  std::vector<uint8_t> mask(points.size(), 1);
  mask[0] = 0;                          // the first point is excluded
  points[5] = Vec3(3.0, 3.0, 3.0);      // a gross outlier
  mask[5] = 0;
  const SweptAngle swept = swept_angle(points.data(), mask.data(), points.size(), circle);
  CHECK(swept.first_inlier == 1);
  CHECK(swept.inlier_count == 9);
  CHECK(swept.max_abs_rad == Approx(0.9).margin(1e-9));
}

TEST_CASE("track_extent: a still noisy hand does not move, a pull does, an outlier does not") {
  std::mt19937_64 rng(3);
  test::Normal noise(0.0, 0.003);
  std::vector<Vec3> still;
  for (int i = 0; i < 30; ++i) still.push_back(Vec3(0.1, 0.2, 1.5) + test::draw_vec3(noise, rng));
  CHECK(track_extent(still.data(), still.size()) < 0.01);
  still[12] += Vec3(0.3, 0, 0);  // one gross outlier
  CHECK(track_extent(still.data(), still.size()) < 0.01);
  const fit::Line3 line{Vec3(0.1, 0.2, 1.5), Vec3(0, 0, -1)};
  const std::vector<Vec3> pull = test::noisy_line(line, 0.2, 30, 0.003, rng);
  CHECK(track_extent(pull.data(), pull.size()) == Approx(0.2).margin(0.03));
  const Vec3 three[3] = {Vec3(0, 0, 1), Vec3(0.01, 0, 1), Vec3(0.05, 0, 1)};
  CHECK(track_extent(three, 3) == Approx(0.05));
  (void)kPi;
}
