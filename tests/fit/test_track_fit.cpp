// The core fit_track: both joint candidates, the jump rejection, determinism.
#include <catch2/catch.hpp>

#include <cstring>
#include <vector>

#include "fit/track_fit.hpp"
#include "fit_test_tracks.hpp"

using namespace artseg;
using namespace artseg::fit;

namespace {

struct Run {
  artseg_status status;
  TrackFit fit;
  std::vector<double> states;
};

Run run(const std::vector<Vec3>& points, const artseg_config_t& config) {
  std::vector<unsigned char> buffer(track_fit_scratch_bytes(points.size()));
  const TrackFitScratch scratch = make_track_fit_scratch(buffer.data(), points.size());
  Run r;
  r.states.resize(points.size());
  r.status = fit_track(points.data(), points.size(), config, scratch, r.states.data(), &r.fit);
  return r;
}

artseg_config_t defaults() {
  artseg_config_t config;
  artseg_config_default(&config);
  return config;
}

}  // namespace

TEST_CASE("fit_track gives both candidates; the chosen one is the decided type") {
  std::mt19937_64 rng(8);
  const Circle3 circle{Vec3(0.3, -0.2, 2.2), Vec3(0.1, 1, 0.2).normalized(), 0.55};
  const std::vector<Vec3> arc = test::noisy_arc(circle, 1.2, 25, 0.004, rng);
  const Run r = run(arc, defaults());
  REQUIRE(r.status == ARTSEG_OK);
  CHECK(r.fit.joint.type == geometry::JointType::kRevolute);
  REQUIRE(r.fit.revolute_available);
  CHECK(r.fit.revolute_candidate.direction.dot(circle.normal) > 0.999);  // counter-clockwise motion
  CHECK(r.fit.prismatic_candidate.type == geometry::JointType::kPrismatic);
  // The prismatic candidate points from the first inlier toward the last.
  CHECK(r.fit.prismatic_candidate.direction.dot(arc.back() - arc.front()) > 0.0);
  CHECK(r.states.back() == Approx(1.2).margin(0.03));

  std::vector<Vec3> line;
  for (int i = 0; i < 15; ++i) line.push_back(Vec3(0, 0, 1) + 0.02 * i * Vec3(0, 1, 0));
  const Run l = run(line, defaults());
  REQUIRE(l.status == ARTSEG_OK);
  CHECK(l.fit.joint.type == geometry::JointType::kPrismatic);
  CHECK_FALSE(l.fit.revolute_available);  // exactly collinear: no circle
  CHECK(l.fit.decision.reason == DecisionReason::kCircleFailed);
}

TEST_CASE("a jump off the smooth track is dropped before the fits") {
  std::mt19937_64 rng(9);
  const Line3 truth{Vec3(0.1, 0.1, 1.4), Vec3(1, 0, -1).normalized()};
  std::vector<Vec3> points = test::noisy_line(truth, 0.25, 20, 0.003, rng);
  points[7] += Vec3(0, 0.2, 0);
  points[13] += Vec3(0.12, -0.1, 0.05);
  const Run r = run(points, defaults());
  REQUIRE(r.status == ARTSEG_OK);
  CHECK(r.fit.smooth_count == 18);
  CHECK(r.fit.joint.type == geometry::JointType::kPrismatic);
  CHECK(r.fit.inlier_count == 18);  // counted over all input points
  CHECK(r.fit.joint.direction.dot(truth.direction) > 0.999);
}

TEST_CASE("fit_track is bitwise deterministic for a seed") {
  std::mt19937_64 rng(10);
  const Circle3 circle{Vec3(0, 0, 2), Vec3(0, 1, 0), 0.8};
  std::vector<Vec3> points = test::noisy_arc(circle, 0.6, 30, 0.008, rng);
  std::vector<bool> is_outlier;
  test::add_jumps(points, 0.1, 0.1, 0.3, rng, &is_outlier);
  const Run a = run(points, defaults());
  const Run b = run(points, defaults());
  REQUIRE(a.status == ARTSEG_OK);
  CHECK(std::memcmp(a.states.data(), b.states.data(), a.states.size() * sizeof(double)) == 0);
  CHECK(std::memcmp(a.fit.joint.direction.data(), b.fit.joint.direction.data(), 3 * sizeof(double)) == 0);
  CHECK(std::memcmp(&a.fit.type_confidence, &b.fit.type_confidence, sizeof(double)) == 0);
}
