// A seeded generator of hand / handle trajectories like real ones, for the
// trajectory-fit tests (ALGORITHM.md stage 2). Every random choice comes from
// the seed through util/random.hpp (xoshiro256**, our own distributions, one
// draw per statement), so a seed gives the same track on every platform,
// compiler and standard library.
//
// The model (defaults of SimSpec; fixed once the decision was tuned):
//   samples        10..40 hand positions (uniform integer)
//   still samples  0..3 at the start (the hand grasps before it pulls)
//   timing         progress s(t) = (1 - a) t + a (1 - cos(pi t)) / 2, a in [0.5, 1]
//                  (ease-in / ease-out), t evenly spaced over the moving samples
//   door arc       (revolute) radius 0.25..1.0 m, sweep 15..90 deg about the hinge
//   drawer pull    (prismatic) straight, length 0.08..0.45 m
//   nearly straight(prismatic) an arc of radius 5..50 m, length 0.08..0.45 m
//   noise          white, sigma 5..10 mm per axis
//   wobble         a slow smooth 3-D drift of the grip: a random Fourier series
//                  sum_{k=1..3} c_k sin(k pi t + phi_k), c_k ~ N(0, 1/k^2) per axis,
//                  phases uniform, scaled so that max_t |w(t) - w(0)| is 1..3 cm
//   outliers       0..3 gross jumps (a detector on the wrong blob) of 0.10..0.30 m
//                  in a uniform direction, at samples other than the first
//   pose           a uniform random rotation; the hinge / drawer start at
//                  x, y in [-0.5, 0.5] m, z in [1, 3] m in the camera frame
// Every range can be narrowed in SimSpec for a targeted case.
//
// A second, milder profile (SimSpec::tracked_handle, added after the first
// was fixed; the first and its defaults are unchanged): a handle tracked by a
// marker or motion capture rather than a hand seen in depth: the same paths,
// timing, outliers and poses, white noise 1..3 mm and wobble 0..5 mm (the
// tracker sits on the handle, no grip slides). The paper's bare 30-degree
// rule gets about 85 % on it (75 % on the first profile; about 91 % on the
// issue's real handle set, whose doors presumably seldom sweep less than 30
// degrees: both profiles keep sweeps of 15..90 degrees).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "geometry/joint.hpp"
#include "geometry/types.hpp"

namespace artseg::test {

enum class SimKind { kDoorArc, kDrawerPull, kNearlyStraight };

struct SimRange {
  double lo = 0.0;
  double hi = 0.0;
};

struct SimSpec {
  SimKind kind = SimKind::kDoorArc;
  SimRange samples{10, 40};
  SimRange still_samples{0, 3};
  SimRange ease{0.5, 1.0};
  SimRange door_radius_m{0.25, 1.0};
  SimRange door_sweep_deg{15.0, 90.0};
  SimRange pull_length_m{0.08, 0.45};
  SimRange straight_radius_m{5.0, 50.0};
  SimRange noise_sigma_m{0.005, 0.010};
  SimRange wobble_m{0.01, 0.03};
  SimRange outliers{0, 3};
  SimRange outlier_jump_m{0.10, 0.30};

  static SimSpec of(SimKind kind) {
    SimSpec spec;
    spec.kind = kind;
    return spec;
  }
  // The tracked-handle profile (see the header comment).
  static SimSpec tracked_handle(SimKind kind) {
    SimSpec spec = of(kind);
    spec.noise_sigma_m = {0.001, 0.003};
    spec.wobble_m = {0.0, 0.005};
    return spec;
  }
};

struct SimTrack {
  SimKind kind = SimKind::kDoorArc;
  geometry::Joint truth;          // the true joint (revolute: right-hand axis of the motion)
  std::vector<Vec3> points;       // camera frame, time order
  std::vector<double> states;     // the true state of each sample (m or rad), 0 at the start
  std::vector<bool> is_outlier;   // gross outliers
  // The drawn parameters (for messages).
  double radius_m = 0.0;          // door / nearly straight
  double sweep_rad = 0.0;         // door (and the arc of a nearly straight track)
  double length_m = 0.0;          // path length
  double noise_sigma_m = 0.0;
  double wobble_m = 0.0;
  size_t still_samples = 0;
  size_t outliers = 0;
};

SimTrack simulate_track(const SimSpec& spec, uint64_t seed);

// The points as x, y, z interleaved (for the C API).
std::vector<double> interleaved(const std::vector<Vec3>& points);

const char* sim_kind_name(SimKind kind);

}  // namespace artseg::test
