// The type decision on realistic simulated hand tracks (tests/support/track_sim.hpp).
//
// Tuning protocol: revolute_bow_scale_m and revolute_min_log_odds were chosen
// on simulator seeds 3..1502 (500 tracks per kind); every figure below is
// measured on seeds from 1000000 up, never used in tuning. The simulator was
// written from the brief's parameters before the decision was tuned; its model
// was not changed afterwards. Session 2 made its draws portable (one draw
// per statement, our own distributions): the tracks of a seed changed, the
// model did not, the decision was not re-tuned and the figures were re-measured
// (re-tuning the two parameters on the new tuning tracks gained 0.5 %).
// Session 5 added the simulator's tracked-handle profile (1-3 mm noise, 0-5
// mm wobble; the first profile unchanged) and re-tuned revolute_bow_scale_m
// on both profiles' tuning seeds 3..1502 (1500 tracks per kind and profile):
// 6 mm -> 1.5 mm; tuning balanced accuracy 85.6 -> 85.1 % on the first
// profile, 89.2 -> 98.0 % on the tracked handle. Held out, the old 6 mm
// decision gets 84.0 % on the first profile and 90.2 % (doors 80.7) on the
// tracked handle; the figures of the new one are in the comments below.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "artseg/artseg.h"
#include "fit/circle_fit.hpp"
#include "fit/swept_angle.hpp"
#include "support/test_scale.hpp"
#include "support/track_sim.hpp"

using namespace artseg;
using test::SimKind;
using test::SimSpec;
using test::SimTrack;

namespace {

constexpr uint64_t kHeldOutSeed = 1000000;
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

artseg_config_t default_config() {
  artseg_config_t config;
  artseg_config_default(&config);
  return config;
}

// Our decision, through the C API.
artseg_joint_type our_type(const SimTrack& track, double* confidence = nullptr) {
  const artseg_config_t config = default_config();
  const std::vector<double> xyz = test::interleaved(track.points);
  artseg_track_fit_t result;
  const artseg_status status =
      artseg_fit_track(&config, xyz.data(), track.points.size(), nullptr, &result);
  if (confidence != nullptr) *confidence = result.type_confidence;
  return status == ARTSEG_OK ? result.type : ARTSEG_JOINT_UNKNOWN;
}

// The paper's bare rule: RANSAC circle + refinement on all points (with our
// best-not-last fix), revolute iff its swept angle exceeds 30 degrees.
double free_circle_swept_rad(const SimTrack& track) {
  const artseg_config_t config = default_config();
  std::vector<uint8_t> mask(track.points.size());
  const fit::CircleFit circle = fit::fit_circle(track.points.data(), track.points.size(),
                                                fit::ransac_settings(config),
                                                config.circle_loss_scale_m, mask.data());
  if (circle.status != fit::FitStatus::kOk) return 0.0;
  return fit::swept_angle(track.points.data(), mask.data(), track.points.size(), circle.circle)
      .max_abs_rad;
}

artseg_joint_type bare_rule_type(const SimTrack& track) {
  return free_circle_swept_rad(track) > default_config().revolute_min_swept_angle_rad
             ? ARTSEG_JOINT_REVOLUTE
             : ARTSEG_JOINT_PRISMATIC;
}

artseg_joint_type truth_type(const SimTrack& track) {
  return track.truth.type == geometry::JointType::kRevolute ? ARTSEG_JOINT_REVOLUTE
                                                           : ARTSEG_JOINT_PRISMATIC;
}

struct Rates {
  double ours = 0.0;
  double bare = 0.0;
};

// The fraction of `count` tracks of the spec (held-out seeds from `first`)
// that each decision types as `expected`.
Rates rates(const SimSpec& spec, uint64_t first, int count, artseg_joint_type expected) {
  int ours = 0;
  int bare = 0;
  for (int i = 0; i < count; ++i) {
    const SimTrack track = test::simulate_track(spec, first + static_cast<uint64_t>(i));
    ours += our_type(track) == expected;
    bare += bare_rule_type(track) == expected;
  }
  return {static_cast<double>(ours) / count, static_cast<double>(bare) / count};
}

}  // namespace

TEST_CASE("the simulator is deterministic and follows its spec") {
  for (const SimKind kind : {SimKind::kDoorArc, SimKind::kDrawerPull, SimKind::kNearlyStraight}) {
    const SimSpec spec = SimSpec::of(kind);
    for (uint64_t seed = 1; seed <= 30; ++seed) {
      const SimTrack a = test::simulate_track(spec, seed);
      const SimTrack b = test::simulate_track(spec, seed);
      REQUIRE(a.points.size() == b.points.size());
      for (size_t i = 0; i < a.points.size(); ++i) CHECK(a.points[i] == b.points[i]);
      CHECK(a.points.size() >= 10);
      CHECK(a.points.size() <= 40);
      CHECK(a.still_samples <= 3);
      CHECK(a.outliers <= 3);
      CHECK(a.noise_sigma_m >= 0.005);
      CHECK(a.noise_sigma_m <= 0.010);
      CHECK(a.wobble_m >= 0.01);
      CHECK(a.wobble_m <= 0.03);
      CHECK(a.states.front() == 0.0);
      if (kind == SimKind::kDoorArc) {
        CHECK(a.truth.type == geometry::JointType::kRevolute);
        CHECK(a.radius_m >= 0.25);
        CHECK(a.radius_m <= 1.0);
        CHECK(a.states.back() == Approx(a.sweep_rad));
        CHECK(a.sweep_rad >= 15.0 * kDegToRad);
        CHECK(a.sweep_rad <= 90.0 * kDegToRad);
      } else {
        CHECK(a.truth.type == geometry::JointType::kPrismatic);
        CHECK(a.states.back() == Approx(a.length_m));
        CHECK(a.length_m >= 0.08);
        CHECK(a.length_m <= 0.45);
      }
    }
  }
}

TEST_CASE("the simulator's noise-free door is an exact arc about its true axis") {
  SimSpec spec = SimSpec::of(SimKind::kDoorArc);
  spec.noise_sigma_m = {0, 0};
  spec.wobble_m = {0, 0};
  spec.outliers = {0, 0};
  const SimTrack track = test::simulate_track(spec, 5);
  for (size_t i = 0; i < track.points.size(); ++i) {
    const Vec3 moved = geometry::joint_motion(track.truth, track.states[i]).apply(track.points[0]);
    CHECK((moved - track.points[i]).norm() < 1e-9);
  }
}

// Measured (x86-64 and aarch64 alike): 53 of 60 (88.3 %; 55 of 60 with the old 6 mm bow scale).
TEST_CASE("straight pulls whose free circle sweeps more than 30 degrees are prismatic") {
  // Find such pulls among held-out drawer tracks: the bare rule fails each of
  // them by construction (checked), ours must type them prismatic.
  const SimSpec spec = SimSpec::of(SimKind::kDrawerPull);
  int found = 0;
  int ours_right = 0;
  for (uint64_t seed = kHeldOutSeed; found < 60 && seed < kHeldOutSeed + 1000; ++seed) {
    const SimTrack track = test::simulate_track(spec, seed);
    if (!(free_circle_swept_rad(track) > 30.0 * kDegToRad)) continue;
    ++found;
    CHECK(bare_rule_type(track) == ARTSEG_JOINT_REVOLUTE);
    ours_right += our_type(track) == ARTSEG_JOINT_PRISMATIC;
  }
  REQUIRE(found == 60);
  const double rate = ours_right / 60.0;
  WARN("straight pulls with free-circle sweep > 30 deg: ours prismatic " << 100.0 * rate
                                                                         << " %, bare rule 0 %");
  CHECK(rate >= 0.85);
}

TEST_CASE("nearly straight tracks (radius 5-50 m) are prismatic") {
  const Rates r = rates(SimSpec::of(SimKind::kNearlyStraight), kHeldOutSeed + 2000, 100,
                        ARTSEG_JOINT_PRISMATIC);
  WARN("nearly straight tracks typed prismatic: ours " << 100.0 * r.ours << " %, bare rule "
                                                        << 100.0 * r.bare << " %");
  CHECK(r.ours >= 0.9);
  CHECK(r.ours > r.bare);
}

TEST_CASE("a clean 35-degree door arc is revolute, a clean pull prismatic") {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    SimSpec door = SimSpec::of(SimKind::kDoorArc);
    door.door_sweep_deg = {35, 35};
    door.door_radius_m = {0.5, 1.0};
    door.noise_sigma_m = {0.003, 0.003};
    door.wobble_m = {0, 0};
    door.outliers = {0, 0};
    double confidence = 0.0;
    CHECK(our_type(test::simulate_track(door, seed), &confidence) == ARTSEG_JOINT_REVOLUTE);
    CHECK(confidence > 0.5);
    SimSpec pull = SimSpec::of(SimKind::kDrawerPull);
    pull.noise_sigma_m = door.noise_sigma_m;
    pull.wobble_m = door.wobble_m;
    pull.outliers = door.outliers;
    CHECK(our_type(test::simulate_track(pull, seed)) == ARTSEG_JOINT_PRISMATIC);
  }
}

// KNOWN FAILURE (measured, see the WARN lines in the log; x86-64 and aarch64 alike):
// 20-degree doors 24 % revolute (bare rule 41 %), 35-degree doors 76 %
// (bare rule 82 %). With the simulator's 1-3 cm wobble a 20-degree door
// of radius <= 1 m bends by at most 1.5 cm, the same as a wobbling straight
// pull (pulls: fitted bow median 1.1 cm, 90th percentile 2.3 cm on the tuning
// seeds); the decision tuned for balanced accuracy calls most of them prismatic.
TEST_CASE("door arcs of 20 and 35 degrees are revolute", "[!shouldfail]") {
  SimSpec door20 = SimSpec::of(SimKind::kDoorArc);
  door20.door_sweep_deg = {20, 20};
  door20.door_radius_m = {0.7, 1.0};
  SimSpec door35 = SimSpec::of(SimKind::kDoorArc);
  door35.door_sweep_deg = {35, 35};
  door35.door_radius_m = {0.4, 1.0};
  const Rates r20 = rates(door20, kHeldOutSeed + 3000, 100, ARTSEG_JOINT_REVOLUTE);
  const Rates r35 = rates(door35, kHeldOutSeed + 4000, 100, ARTSEG_JOINT_REVOLUTE);
  WARN("20-degree doors (r 0.7-1.0 m) typed revolute: ours " << 100.0 * r20.ours
                                                             << " %, bare rule " << 100.0 * r20.bare << " %");
  WARN("35-degree doors (r 0.4-1.0 m) typed revolute: ours " << 100.0 * r35.ours
                                                             << " %, bare rule " << 100.0 * r35.bare << " %");
  CHECK(r20.ours >= 0.9);
  CHECK(r35.ours >= 0.9);
}

// The same doors on the tracked-handle profile (1-3 mm noise, 0-5 mm
// wobble), where a bow of a few millimetres stands out of the noise.
// Measured (x86-64 and aarch64 alike): 20-degree doors 97 % (bare rule 5 %), 35-degree 99 %
// (bare rule 97 %).
TEST_CASE("tracked-handle door arcs of 20 and 35 degrees are revolute") {
  SimSpec door20 = SimSpec::tracked_handle(SimKind::kDoorArc);
  door20.door_sweep_deg = {20, 20};
  door20.door_radius_m = {0.7, 1.0};
  SimSpec door35 = SimSpec::tracked_handle(SimKind::kDoorArc);
  door35.door_sweep_deg = {35, 35};
  door35.door_radius_m = {0.4, 1.0};
  const Rates r20 = rates(door20, kHeldOutSeed + 5000, 100, ARTSEG_JOINT_REVOLUTE);
  const Rates r35 = rates(door35, kHeldOutSeed + 6000, 100, ARTSEG_JOINT_REVOLUTE);
  WARN("tracked-handle 20-degree doors (r 0.7-1.0 m) typed revolute: ours "
       << 100.0 * r20.ours << " %, bare rule " << 100.0 * r20.bare << " %");
  WARN("tracked-handle 35-degree doors (r 0.4-1.0 m) typed revolute: ours "
       << 100.0 * r35.ours << " %, bare rule " << 100.0 * r35.bare << " %");
  CHECK(r20.ours >= 0.9);
  CHECK(r35.ours >= 0.9);
}

namespace {

struct Accuracy {
  int count[3] = {0, 0, 0};
  int ours[3] = {0, 0, 0};
  int bare[3] = {0, 0, 0};
  double confidence_sum_right = 0.0;
  double confidence_sum_wrong = 0.0;
  double balanced(const int* right) const {
    // Balanced types: revolute = doors, prismatic = pulls + nearly straight.
    const double revolute = static_cast<double>(right[0]) / count[0];
    const double prismatic = static_cast<double>(right[1] + right[2]) / (count[1] + count[2]);
    return 0.5 * (revolute + prismatic);
  }
};

using ProfileFn = std::function<SimSpec(SimKind)>;

Accuracy measure(uint64_t first_seed, int doors, const ProfileFn& profile = &SimSpec::of) {
  Accuracy acc;
  const int per_kind[3] = {doors, doors / 2, doors / 2};
  const SimKind kinds[3] = {SimKind::kDoorArc, SimKind::kDrawerPull, SimKind::kNearlyStraight};
  for (int k = 0; k < 3; ++k) {
    for (int i = 0; i < per_kind[k]; ++i) {
      const SimTrack track = test::simulate_track(
          profile(kinds[k]), first_seed + static_cast<uint64_t>(10000 * k + i));
      double confidence = 0.0;
      const bool right = our_type(track, &confidence) == truth_type(track);
      ++acc.count[k];
      acc.ours[k] += right;
      acc.bare[k] += bare_rule_type(track) == truth_type(track);
      (right ? acc.confidence_sum_right : acc.confidence_sum_wrong) += confidence;
    }
  }
  return acc;
}

// The accuracy line of the log, and the mean confidences.
struct Report {
  double mean_confidence_right = 0.0;
  double mean_confidence_wrong = 0.0;
};

Report report(const Accuracy& acc, const char* profile) {
  const int ours_right = acc.ours[0] + acc.ours[1] + acc.ours[2];
  const int total = acc.count[0] + acc.count[1] + acc.count[2];
  char line[600];
  std::snprintf(line, sizeof line,
                "%s held-out accuracy (%d doors, %d pulls, %d nearly straight): "
                "ours %.1f %% (doors %.1f, pulls %.1f, nearly straight %.1f), "
                "bare 30-deg rule %.1f %% (doors %.1f, pulls %.1f, nearly straight %.1f); "
                "mean confidence right %.3f, wrong %.3f",
                profile, acc.count[0], acc.count[1], acc.count[2], 100.0 * acc.balanced(acc.ours),
                100.0 * acc.ours[0] / acc.count[0], 100.0 * acc.ours[1] / acc.count[1],
                100.0 * acc.ours[2] / acc.count[2], 100.0 * acc.balanced(acc.bare),
                100.0 * acc.bare[0] / acc.count[0], 100.0 * acc.bare[1] / acc.count[1],
                100.0 * acc.bare[2] / acc.count[2],
                acc.confidence_sum_right / std::max(1, ours_right),
                acc.confidence_sum_wrong / std::max(1, total - ours_right));
  WARN(line);
  std::printf("%s\n", line);
  return {acc.confidence_sum_right / std::max(1, ours_right),
          acc.confidence_sum_wrong / std::max(1, total - ours_right)};
}

}  // namespace

TEST_CASE("type accuracy over held-out realistic tracks, ours vs the bare 30-degree rule") {
  const Accuracy acc = measure(kHeldOutSeed + 100000, 300);
  const Report r = report(acc, "hand-in-depth profile:");
  // What this decision does reach (a regression guard; the target is below).
  CHECK(acc.balanced(acc.ours) > acc.balanced(acc.bare) + 0.03);
  // Confidence means something: right decisions are surer than wrong ones.
  CHECK(r.mean_confidence_right > r.mean_confidence_wrong);
}

// The second simulator profile (a tracked handle: 1-3 mm noise, 0-5 mm
// wobble; tests/support/track_sim.hpp), measured on its own held-out seeds
// with the same decision (tuned on both profiles' tuning seeds 3..1502).
TEST_CASE("type accuracy over held-out tracked-handle tracks, ours vs the bare 30-degree rule") {
  const Accuracy acc = measure(kHeldOutSeed + 200000, 300, &SimSpec::tracked_handle);
  const Report r = report(acc, "tracked-handle profile:");
  CHECK(acc.balanced(acc.ours) > acc.balanced(acc.bare) + 0.05);
  CHECK(acc.balanced(acc.ours) >= 0.95);
  CHECK(r.mean_confidence_right > r.mean_confidence_wrong);
}

// Where the two profiles part: the first profile's noise (5-10 mm white)
// with the grip's slow wobble held at one amplitude per row, on held-out
// seeds of their own. Measured (session 7), ours / bare rule, balanced:
//   wobble  0 mm  89.5 / 83.8 %  (doors 79.7 / 88.0)
//   wobble  5 mm  90.7 / 79.7 %  (doors 81.3 / 87.0)
//   wobble 10 mm  87.7 / 76.8 %  (doors 77.3 / 83.0)
//   wobble 15 mm  86.7 / 75.2 %  (doors 80.3 / 88.0)
//   wobble 20 mm  84.2 / 72.5 %  (doors 79.3 / 87.7)
//   wobble 30 mm  78.7 / 67.7 %  (doors 77.0 / 87.7)
// So the white noise, not only the wobble, holds the doors back: with no
// wobble at all a fifth of the doors (15-90 degrees, radius 0.25-1 m, 10-40
// samples) bow less than 5-10 mm noise can show, and are typed prismatic.
// The bare rule reaches the 91 % on no row (its free circles sweep
// past 30 degrees on a quarter of the pulls), so these rows do not calibrate
// against the real tracks.
TEST_CASE("type accuracy against the grip's wobble (5-10 mm noise), ours vs the bare 30-degree rule") {
  const double wobbles_m[] = {0.0, 0.005, 0.010, 0.015, 0.020, 0.030};
  for (size_t level = 0; level < sizeof(wobbles_m) / sizeof(wobbles_m[0]); ++level) {
    const double wobble_m = wobbles_m[level];
    const ProfileFn profile = [wobble_m](SimKind kind) {
      SimSpec spec = SimSpec::of(kind);
      spec.wobble_m = {wobble_m, wobble_m};
      return spec;
    };
    // A third of the tracks under the sanitizers (support/test_scale.hpp).
    const Accuracy acc = measure(kHeldOutSeed + 300000 + 40000 * level, test::kReducedWork ? 100 : 300, profile);
    char label[80];
    std::snprintf(label, sizeof label, "wobble %.0f mm, noise 5-10 mm:", 1000.0 * wobble_m);
    report(acc, label);
    INFO(label);
    CHECK(acc.balanced(acc.ours) > acc.balanced(acc.bare));
  }
}

// KNOWN FAILURE: the project's target of 95 % is not reached on the first
// (hand-in-depth) profile: measured 83.8 % (doors 78.3, pulls 88.0, nearly
// straight 90.7; bare rule 75.5 %; the old 6 mm bow scale 84.0 %). It is
// reached on the tracked-handle profile (97.7 %, the test above). On the
// tuning seeds 22 % of the first profile's doors have a true sagitta under
// 2 cm, where the pulls' fitted wobble bows lie (median 1.1 cm, 90th
// percentile 2.3 cm); our decision types 30 % of those doors revolute, and every
// shape cue we tried left the tuning accuracy at 85-86.5 % (see
// fit/type_decision.hpp). The hand-orientation cue of ALGORITHM.md stage 2
// needs the keypoints, which this API does not get.
TEST_CASE("type accuracy reaches the project's 95 % target", "[!shouldfail]") {
  const Accuracy acc = measure(kHeldOutSeed + 100000, 300);
  CHECK(acc.balanced(acc.ours) >= 0.95);
}
