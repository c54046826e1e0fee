// artseg_fit_track through the C API: clean door arc, clean drawer pull,
// states_out, and every failure status.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "artseg/artseg.h"
#include "fit_test_tracks.hpp"

using namespace artseg;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> xyz(const std::vector<Vec3>& points) {
  std::vector<double> out;
  for (const Vec3& p : points) {
    out.push_back(p.x());
    out.push_back(p.y());
    out.push_back(p.z());
  }
  return out;
}

Vec3 vec(const double* v) { return Vec3(v[0], v[1], v[2]); }

bool zeroed(const artseg_track_fit_t& r) {
  return r.type == ARTSEG_JOINT_UNKNOWN && r.type_confidence == 0.0 && r.radius_m == 0.0 &&
         r.inlier_count == 0 && vec(r.axis_direction).norm() == 0.0;
}

}  // namespace

TEST_CASE("a clean door arc is revolute with its axis, radius and angles") {
  std::mt19937_64 rng(1);
  // Hinge along the camera's -y (up), at x = -0.4, z = 2: the door opens toward the camera.
  const fit::Circle3 circle{Vec3(-0.4, 0.1, 2.0), Vec3(0, -1, 0), 0.7};
  const double sweep = 60.0 * kPi / 180.0;
  const std::vector<Vec3> points = test::noisy_arc(circle, sweep, 20, 0.0, rng);
  const std::vector<double> in = xyz(points);
  std::vector<double> states(points.size(), -99.0);
  artseg_track_fit_t result;
  REQUIRE(artseg_fit_track(nullptr, in.data(), points.size(), states.data(), &result) == ARTSEG_OK);
  CHECK(result.type == ARTSEG_JOINT_REVOLUTE);
  CHECK(result.type_confidence >= 0.9);
  CHECK(result.type_confidence <= 1.0);
  // The motion is counter-clockwise about -y, so the right-hand axis is -y.
  CHECK((vec(result.axis_direction) - Vec3(0, -1, 0)).norm() < 1e-6);
  // Eq. (4): l = c - (c.n) n.
  const Vec3 l = circle.centre - circle.centre.dot(circle.normal) * circle.normal;
  CHECK((vec(result.axis_point) - l).norm() < 1e-6);
  CHECK(vec(result.axis_point).dot(vec(result.axis_direction)) == Approx(0.0).margin(1e-9));
  CHECK(result.radius_m == Approx(0.7).margin(1e-6));
  CHECK(result.swept_angle_rad == Approx(sweep).margin(1e-6));
  CHECK(result.inlier_count == points.size());
  CHECK(result.rms_residual_m < 1e-6);
  for (size_t i = 0; i < points.size(); ++i) {
    const double expected = sweep * static_cast<double>(i) / static_cast<double>(points.size() - 1);
    CHECK(states[i] == Approx(expected).margin(1e-6));
  }
}

TEST_CASE("a clean drawer pull is prismatic along the motion with metric states") {
  std::mt19937_64 rng(2);
  // A drawer pulled straight toward the camera (the spherical-angle pole).
  const fit::Line3 line{Vec3(0.05, 0.2, 1.6), Vec3(0, 0, -1)};
  const std::vector<Vec3> points = test::noisy_line(line, 0.3, 16, 0.0, rng);
  const std::vector<double> in = xyz(points);
  std::vector<double> states(points.size());
  artseg_track_fit_t result;
  REQUIRE(artseg_fit_track(nullptr, in.data(), points.size(), states.data(), &result) == ARTSEG_OK);
  CHECK(result.type == ARTSEG_JOINT_PRISMATIC);
  CHECK(result.type_confidence >= 0.9);
  CHECK((vec(result.axis_direction) - Vec3(0, 0, -1)).norm() < 1e-6);
  CHECK(result.radius_m == 0.0);
  CHECK((vec(result.axis_point) - line.point).norm() < 1e-6);  // nearest the first inlier
  CHECK(result.inlier_count == points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    CHECK(states[i] == Approx(0.3 * static_cast<double>(i) / 15.0).margin(1e-9));
  }
  // states_out may be NULL.
  artseg_track_fit_t again;
  REQUIRE(artseg_fit_track(nullptr, in.data(), points.size(), nullptr, &again) == ARTSEG_OK);
  CHECK(again.type == result.type);
}

TEST_CASE("artseg_fit_track failure statuses leave the result zeroed") {
  std::mt19937_64 rng(3);
  const fit::Line3 line{Vec3(0, 0, 1.5), Vec3(1, 0, 0)};
  const std::vector<double> good = xyz(test::noisy_line(line, 0.2, 10, 0.002, rng));
  artseg_track_fit_t result;

  CHECK(artseg_fit_track(nullptr, good.data(), 10, nullptr, nullptr) == ARTSEG_ERR_NULL_ARGUMENT);
  CHECK(artseg_fit_track(nullptr, nullptr, 10, nullptr, &result) == ARTSEG_ERR_NULL_ARGUMENT);
  CHECK(zeroed(result));
  CHECK(artseg_fit_track(nullptr, nullptr, 0, nullptr, &result) == ARTSEG_ERR_TOO_FEW_POINTS);
  CHECK(artseg_fit_track(nullptr, good.data(), 2, nullptr, &result) == ARTSEG_ERR_TOO_FEW_POINTS);
  CHECK(zeroed(result));

  for (const double bad : {std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity()}) {
    std::vector<double> spoiled = good;
    spoiled[3 * 4 + 2] = bad;
    CHECK(artseg_fit_track(nullptr, spoiled.data(), 10, nullptr, &result) ==
          ARTSEG_ERR_NON_FINITE_INPUT);
    CHECK(zeroed(result));
  }

  const std::vector<double> still(3 * 12, 0.5);
  CHECK(artseg_fit_track(nullptr, still.data(), 12, nullptr, &result) == ARTSEG_ERR_DEGENERATE_MOTION);
  CHECK(zeroed(result));
  // A hand that never moves, with 3 mm noise, is no motion either.
  test::Normal noise(0.0, 0.003);
  std::vector<Vec3> jitter;
  for (int i = 0; i < 25; ++i) jitter.push_back(Vec3(0.1, 0.0, 1.2) + test::draw_vec3(noise, rng));
  CHECK(artseg_fit_track(nullptr, xyz(jitter).data(), jitter.size(), nullptr, &result) ==
        ARTSEG_ERR_DEGENERATE_MOTION);

  artseg_config_t config;
  artseg_config_default(&config);
  config.ransac_iterations = 0;
  CHECK(artseg_fit_track(&config, good.data(), 10, nullptr, &result) == ARTSEG_ERR_INVALID_CONFIG);
  CHECK(zeroed(result));
}

TEST_CASE("exactly collinear points are a line (the circle fit reports collinear internally)") {
  std::vector<Vec3> points;
  for (int i = 0; i < 12; ++i) points.push_back(Vec3(0.1, 0.1, 1.0) + 0.02 * i * Vec3(1, 1, 0).normalized());
  artseg_track_fit_t result;
  REQUIRE(artseg_fit_track(nullptr, xyz(points).data(), points.size(), nullptr, &result) == ARTSEG_OK);
  CHECK(result.type == ARTSEG_JOINT_PRISMATIC);
  CHECK(result.type_confidence == 1.0);
  CHECK(result.swept_angle_rad == 0.0);
}
