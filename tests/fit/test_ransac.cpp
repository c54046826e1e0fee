// RANSAC line and circle fits: recovery under noise and 30 % outliers across
// seeds, best-not-last, degenerate inputs, bitwise determinism.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <vector>

#include "fit/circle_fit.hpp"
#include "fit/line_fit.hpp"
#include "util/random.hpp"
#include "fit_test_tracks.hpp"

using namespace artseg;
using namespace artseg::fit;
using test::angle_between_lines_rad;

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

// Stated tolerances: 40 points, noise sigma 5 mm per axis, 30 % of the points
// moved by gross jumps of 10-40 cm; a 40 cm segment / a 120-degree arc of
// radius 0.3-0.9 m. The worst errors measured over seeds 1..200 were: line
// direction 1.7 deg, offset 6.7 mm; circle centre 2.4 cm, radius 1.35 cm,
// normal 3.3 deg (the centre of a 120-degree arc is the least determined).
constexpr double kLineDirectionTol_rad = 2.0 * kDegToRad;
constexpr double kLineOffsetTol_m = 0.01;       // of the true line from the fitted one
constexpr double kCircleCentreTol_m = 0.03;
constexpr double kCircleRadiusTol_m = 0.02;
constexpr double kCircleNormalTol_rad = 4.0 * kDegToRad;

RansacSettings default_settings(uint64_t seed) {
  artseg_config_t config;
  artseg_config_default(&config);
  RansacSettings s = ransac_settings(config);
  s.seed = seed;
  return s;
}

// A circle near (0.1, 0, 2) m, any orientation, radius 0.3-0.9 m.
Circle3 random_circle(std::mt19937_64& rng) {
  return Circle3{Vec3(0.1, 0.0, 2.0) + test::random_vec(rng, 0.3), test::random_unit(rng),
                 test::random_uniform(rng, 0.3, 0.9)};
}

size_t count_true(const std::vector<uint8_t>& mask) {
  return static_cast<size_t>(std::count_if(mask.begin(), mask.end(), [](uint8_t m) { return m != 0; }));
}

}  // namespace

TEST_CASE("the RNG is deterministic and below() stays in range") {
  util::Xoshiro256ss a(42, 1);
  util::Xoshiro256ss b(42, 1);
  util::Xoshiro256ss c(42, 2);
  bool streams_differ = false;
  for (int i = 0; i < 1000; ++i) {
    const uint64_t x = a();
    CHECK(x == b());
    streams_differ |= (x != c());
    const size_t k = util::below(a, 7);
    util::below(b, 7);
    CHECK(k < 7);
    const double u = util::uniform01(a);
    util::uniform01(b);
    CHECK(u >= 0.0);
    CHECK(u < 1.0);
  }
  CHECK(streams_differ);
}

TEST_CASE("splitmix64 gives SplitMix64's published first outputs for seed 0") {
  CHECK(util::splitmix64(0) == 0xe220a8397b1dcdafULL);
  CHECK(util::splitmix64(util::kSplitMixIncrement) == 0x6e789e6aa1b965f4ULL);
}

TEST_CASE("RANSAC line recovers a noisy line with 30 % outliers across seeds") {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    const Line3 truth{Vec3(0.2, -0.1, 1.5) + test::random_vec(rng, 0.3), test::random_unit(rng)};
    std::vector<Vec3> points = test::noisy_line(truth, 0.4, 40, 0.005, rng);
    std::vector<bool> is_outlier;
    test::add_jumps(points, 0.3, 0.1, 0.4, rng, &is_outlier);
    std::vector<uint8_t> mask(points.size());
    const LineFit fit = fit_line(points.data(), points.size(), default_settings(seed), 0.01, mask.data());
    INFO("seed " << seed);
    REQUIRE(fit.status == FitStatus::kOk);
    CHECK(angle_between_lines_rad(fit.line.direction, truth.direction) < kLineDirectionTol_rad);
    CHECK(line_distance(fit.line, truth.point) < kLineOffsetTol_m);
    CHECK(line_distance(fit.line, truth.point + 0.4 * truth.direction) < kLineOffsetTol_m);
    // Every true inlier is found (5 sigma-ish of 5 mm is far below 5 cm).
    for (size_t i = 0; i < points.size(); ++i) {
      if (!is_outlier[i]) CHECK(mask[i] == 1);
    }
    CHECK(fit.inlier_count == count_true(mask));
    CHECK(fit.rms_inlier_m < 0.02);
  }
}

TEST_CASE("RANSAC circle recovers a noisy arc with 30 % outliers across seeds") {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed + 1000);
    const Circle3 truth = random_circle(rng);
    std::vector<Vec3> points = test::noisy_arc(truth, 120.0 * kDegToRad, 40, 0.005, rng);
    std::vector<bool> is_outlier;
    test::add_jumps(points, 0.3, 0.1, 0.4, rng, &is_outlier);
    std::vector<uint8_t> mask(points.size());
    const CircleFit fit =
        fit_circle(points.data(), points.size(), default_settings(seed), 0.01, mask.data());
    INFO("seed " << seed << " radius " << truth.radius_m);
    REQUIRE(fit.status == FitStatus::kOk);
    CHECK((fit.circle.centre - truth.centre).norm() < kCircleCentreTol_m);
    CHECK(std::abs(fit.circle.radius_m - truth.radius_m) < kCircleRadiusTol_m);
    CHECK(angle_between_lines_rad(fit.circle.normal, truth.normal) < kCircleNormalTol_rad);
    for (size_t i = 0; i < points.size(); ++i) {
      if (!is_outlier[i]) CHECK(mask[i] == 1);
    }
    CHECK(fit.inlier_count == count_true(mask));
  }
}

TEST_CASE("with outliers filling the disc the circle fit reaches the robust optimum") {
  // Uniform outliers in a box about the centre land near the circle too, so
  // the most-inliers hypothesis of a 5 cm threshold can be a wrong circle
  // (the authors' criterion). The refinement must still reach a minimum of
  // the Cauchy cost over all points at least as low as the oracle's: the
  // refinement started from the true circle.
  int lower_minimum = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed + 1000);
    const Circle3 truth = random_circle(rng);
    std::vector<Vec3> points = test::noisy_arc(truth, 100.0 * kDegToRad, 40, 0.005, rng);
    std::vector<bool> is_outlier;
    test::add_outliers(points, 0.3, truth.centre, truth.radius_m, rng, &is_outlier);
    std::vector<uint8_t> mask(points.size());
    const CircleFit fit =
        fit_circle(points.data(), points.size(), default_settings(seed), 0.01, mask.data());
    Circle3 oracle = truth;
    const solve::LmResult lm = refine_circle(points.data(), nullptr, points.size(), 0.01, &oracle);
    INFO("seed " << seed << ": robust cost " << fit.refine_cost << ", from the true circle "
                  << lm.final_cost);
    REQUIRE(fit.status == FitStatus::kOk);
    CHECK(fit.refine_cost <= lm.final_cost * (1.0 + 1e-6));
    // The same minimum as the oracle's, or a lower one (then the minimum next
    // to the true circle is only local: seeds 1, 10 and 17 here, costs lower
    // by 0.4 to 1.1 %, centres 2.7 to 3.7 cm apart).
    if (fit.refine_cost >= lm.final_cost * (1.0 - 1e-6)) {
      CHECK((fit.circle.centre - oracle.centre).norm() < 1e-3);
    } else {
      ++lower_minimum;
    }
  }
  WARN("fits that found a lower robust minimum than the one next to the true circle: "
       << lower_minimum << " of 20");
}

TEST_CASE("RANSAC keeps the best hypothesis, not the last") {
  // Replay the RANSAC sample sequence with the same stream: the returned
  // hypothesis has the maximum inlier count over all drawn ones.
  std::mt19937_64 rng(77);
  const Line3 truth{Vec3(0, 0, 1), Vec3(1, 0, 0)};
  std::vector<Vec3> points = test::noisy_line(truth, 0.3, 20, 0.004, rng);
  std::vector<bool> is_outlier;
  test::add_outliers(points, 0.45, Vec3(0.15, 0, 1), 0.4, rng, &is_outlier);
  // The test only proves something when the last hypothesis is worse than
  // the best: take the first RANSAC seed from 5 on where it is.
  bool discriminating = false;
  for (uint64_t seed = 5; seed < 25 && !discriminating; ++seed) {
    RansacSettings settings = default_settings(seed);
    settings.stop_inlier_fraction = 1.0;  // no early stop
    settings.iterations = 50;
    std::vector<uint8_t> mask(points.size());
    const LineFit fit = ransac_line(points.data(), points.size(), settings, 0.01, mask.data());
    REQUIRE(fit.status == FitStatus::kOk);

    util::Xoshiro256ss replay(settings.seed, kLineRansacStream);
    const size_t n = points.size();
    size_t max_count = 0;
    size_t last_count = 0;
    for (uint32_t it = 0; it < settings.iterations; ++it) {
      const size_t i = util::below(replay, n);
      size_t j = util::below(replay, n - 1);
      if (j >= i) ++j;
      const Line3 h{points[i], (points[j] - points[i]).normalized()};
      std::vector<uint8_t> m(n);
      last_count = mark_line_inliers(points.data(), n, h, settings.inlier_distance_m, m.data(), nullptr);
      max_count = std::max(max_count, last_count);
    }
    INFO("RANSAC seed " << seed);
    CHECK(fit.inlier_count == max_count);
    discriminating = last_count < max_count;
  }
  CHECK(discriminating);
}

TEST_CASE("degenerate inputs get their own fit status") {
  const RansacSettings settings = default_settings(1);
  std::vector<uint8_t> mask(10);
  SECTION("too few points") {
    const Vec3 two[2] = {Vec3(0, 0, 1), Vec3(0.1, 0, 1)};
    CHECK(fit_circle(two, 2, settings, 0.01, mask.data()).status == FitStatus::kTooFewPoints);
    CHECK(fit_line(two, 1, settings, 0.01, mask.data()).status == FitStatus::kTooFewPoints);
  }
  SECTION("identical points: no line, no circle") {
    const std::vector<Vec3> same(10, Vec3(0.3, 0.2, 1.1));
    CHECK(fit_line(same.data(), same.size(), settings, 0.01, mask.data()).status ==
          FitStatus::kDegenerate);
    CHECK(fit_circle(same.data(), same.size(), settings, 0.01, mask.data()).status ==
          FitStatus::kDegenerate);
  }
  SECTION("exactly collinear points: a line, no circle") {
    std::vector<Vec3> line;
    for (int i = 0; i < 10; ++i) line.push_back(Vec3(0.1, 0.2, 1.0) + 0.03 * i * Vec3(1, 2, -1).normalized());
    const LineFit lf = fit_line(line.data(), line.size(), settings, 0.01, mask.data());
    CHECK(lf.status == FitStatus::kOk);
    CHECK(lf.inlier_count == 10);
    CHECK(fit_circle(line.data(), line.size(), settings, 0.01, mask.data()).status ==
          FitStatus::kDegenerate);
  }
}

TEST_CASE("same seed, bitwise identical fits") {
  std::mt19937_64 rng(9);
  const Circle3 truth{Vec3(0, 0.1, 1.8), Vec3(0.2, 1, 0.1).normalized(), 0.5};
  std::vector<Vec3> points = test::noisy_arc(truth, 1.2, 30, 0.008, rng);
  std::vector<bool> is_outlier;
  test::add_outliers(points, 0.3, truth.centre, 0.5, rng, &is_outlier);
  std::vector<uint8_t> m1(points.size()), m2(points.size());
  const CircleFit a = fit_circle(points.data(), points.size(), default_settings(3), 0.01, m1.data());
  const CircleFit b = fit_circle(points.data(), points.size(), default_settings(3), 0.01, m2.data());
  CHECK(std::memcmp(a.circle.centre.data(), b.circle.centre.data(), 3 * sizeof(double)) == 0);
  CHECK(std::memcmp(a.circle.normal.data(), b.circle.normal.data(), 3 * sizeof(double)) == 0);
  CHECK(std::memcmp(&a.circle.radius_m, &b.circle.radius_m, sizeof(double)) == 0);
  CHECK(m1 == m2);
  const LineFit la = fit_line(points.data(), points.size(), default_settings(3), 0.01, m1.data());
  const LineFit lb = fit_line(points.data(), points.size(), default_settings(3), 0.01, m2.data());
  CHECK(std::memcmp(la.line.point.data(), lb.line.point.data(), 3 * sizeof(double)) == 0);
  CHECK(std::memcmp(la.line.direction.data(), lb.line.direction.data(), 3 * sizeof(double)) == 0);
}
