// find_candidates with its scratch (the pruning by moved-back dynamic points)
// against the unpruned code it replaced (reference_candidates.hpp): the same
// flags and count on random scenes, estimates, settings and visibility; and
// through a parallel-for, the same again.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "geometry/joint.hpp"
#include "reference_candidates.hpp"
#include "segment/candidates.hpp"
#include "support/cloud_builder.hpp"
#include "support/random.hpp"
#include "support/reversed_tasks.hpp"

using artseg::Span;
using artseg::Vec3;
using artseg::align::JointEstimate;
using artseg::cloud::FrameCloud;
using artseg::cloud::Vec3f;
using artseg::geometry::Joint;
using artseg::test::ReversedTasks;
using namespace artseg::segment;

namespace {

double uni(std::mt19937_64& rng, double lo, double hi) { return artseg::test::random_uniform(rng, lo, hi); }

struct ScenePoint {
  Vec3 p, n;
  bool part;
};

// A part (a random box, its faces on a grid) in front of a wall, some random
// clutter; normals of a few points left zero (no normal).
std::vector<ScenePoint> random_scene(std::mt19937_64& rng) {
  std::vector<ScenePoint> pts;
  const Vec3 centre(uni(rng, -0.2, 0.2), uni(rng, -0.2, 0.2), uni(rng, 1.6, 2.4));
  const Vec3 half(uni(rng, 0.08, 0.25), uni(rng, 0.05, 0.2), uni(rng, 0.05, 0.2));
  const double step = uni(rng, 0.015, 0.03);
  for (int axis = 0; axis < 3; ++axis) {
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      for (double s = -half[a1]; s <= half[a1]; s += step) {
        for (double t = -half[a2]; t <= half[a2]; t += step) {
          Vec3 d, n = Vec3::Zero();
          d[axis] = side == 0 ? -half[axis] : half[axis];
          n[axis] = side == 0 ? -1.0 : 1.0;
          d[a1] = s;
          d[a2] = t;
          pts.push_back({centre + d, n, true});
        }
      }
    }
  }
  const double wall_z = centre.z() + half.z() + uni(rng, 0.0, 0.05);
  for (double x = -0.9; x <= 0.9; x += step) {
    for (double y = -0.7; y <= 0.7; y += step) {
      if (std::abs(x - centre.x()) > half.x() || std::abs(y - centre.y()) > half.y()) {
        pts.push_back({Vec3(x, y, wall_z), Vec3(0, 0, -1), false});
      }
    }
  }
  for (int k = 0; k < 300; ++k) {
    const Vec3 p(uni(rng, -0.9, 0.9), uni(rng, -0.7, 0.7), uni(rng, 1.2, wall_z));
    pts.push_back({p, artseg::test::random_unit(rng), false});
  }
  for (ScenePoint& s : pts) {
    if (uni(rng, 0.0, 1.0) < 0.02) s.n = Vec3::Zero();
  }
  return pts;
}

struct Frames {
  std::vector<artseg::test::OwnedCloud> clouds;
  std::vector<const FrameCloud*> views;
};

// Frame k: the part moved by the joint to states[k] (labelled dynamic, with
// jitter), the rest static, a dynamic "person" blob near the part, and a few
// static points mislabelled dynamic. Frame 0 (the reference) as is.
Frames make_frames(std::mt19937_64& rng, const std::vector<ScenePoint>& scene, const Joint& joint,
                   const std::vector<double>& states) {
  Frames f;
  f.clouds.resize(states.size());
  for (size_t k = 0; k < states.size(); ++k) {
    const auto motion = artseg::geometry::joint_motion(joint, states[k]);
    const double jitter = k == 0 ? 0.0 : 0.004;
    for (const ScenePoint& s : scene) {
      if (k > 0 && uni(rng, 0.0, 1.0) < 0.1) continue;  // not every point seen in every frame
      Vec3 p = s.part ? motion.apply(s.p) : s.p;
      p += Vec3(uni(rng, -jitter, jitter), uni(rng, -jitter, jitter), uni(rng, -jitter, jitter));
      const Vec3 n = s.part ? Vec3(motion.rotation * s.n) : s.n;
      const bool dynamic = k > 0 && (s.part || uni(rng, 0.0, 1.0) < 0.03);
      f.clouds[k].add(p.cast<float>(), n.cast<float>(), dynamic);
    }
    if (k > 0) {
      const Vec3 person(uni(rng, -0.4, 0.4), uni(rng, -0.4, 0.4), uni(rng, 1.3, 1.9));
      for (int j = 0; j < 400; ++j) {
        const Vec3 p = person + artseg::test::random_vec(rng, 0.15);
        f.clouds[k].add(p.cast<float>(), artseg::test::random_unit(rng).cast<float>(), true);
      }
    }
    f.clouds[k].finish(0.02f);
  }
  for (auto& c : f.clouds) f.views.push_back(&c.cloud);
  return f;
}

// Random depth images (some holes, some surfaces in front) and person masks.
struct Images {
  artseg::geometry::PinholeCamera camera;
  std::vector<std::vector<uint16_t>> depth;
  std::vector<std::vector<uint8_t>> person;
  std::vector<FrameImage> images;

  Images(std::mt19937_64& rng, size_t frame_count) {
    camera.width = 80;
    camera.height = 60;
    camera.fx = camera.fy = 60.0;
    camera.cx = 40.0;
    camera.cy = 30.0;
    const auto pixels = static_cast<size_t>(camera.width * camera.height);
    depth.resize(frame_count);
    person.resize(frame_count);
    images.resize(frame_count);
    for (size_t f = 0; f < frame_count; ++f) {
      depth[f].resize(pixels);
      for (uint16_t& d : depth[f]) {
        const double r = uni(rng, 0.0, 1.0);
        d = static_cast<uint16_t>(r < 0.05 ? 0 : (r < 0.15 ? 1200 : 3000));
      }
      person[f].assign((pixels + 7) / 8, 0);
      for (uint8_t& b : person[f]) {
        if (uni(rng, 0.0, 1.0) < 0.1) b = static_cast<uint8_t>(uni(rng, 0.0, 255.0));
      }
      images[f].depth = artseg::cloud::DepthView{depth[f].data(), camera.width, camera.height,
                                                 static_cast<size_t>(camera.width), 0.001};
      images[f].person_bits = Span<const uint8_t>(person[f].data(), person[f].size());
    }
  }
  Visibility visibility() const { return Visibility{&camera, Span<const FrameImage>(images.data(), images.size())}; }
};

}  // namespace

TEST_CASE("candidates: the pruned search marks exactly what the unpruned search marked") {
  std::mt19937_64 rng(20261214);
  size_t trials = 0, marked = 0, skipped = 0, disagreements = 0, parallel_runs = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const std::vector<ScenePoint> scene = random_scene(rng);
    const bool revolute = trial % 2 == 1;
    const size_t frame_count = 3 + static_cast<size_t>(trial % 5) * 3;  // 3 .. 15
    const Joint joint = revolute ? Joint::revolute(artseg::test::random_unit(rng), Vec3(uni(rng, -0.5, 0.5),
                                                                                       uni(rng, -0.5, 0.5),
                                                                                       uni(rng, 1.5, 2.5)))
                                 : Joint::prismatic(artseg::test::random_unit(rng));
    std::vector<double> states(frame_count, 0.0);
    for (size_t k = 1; k < frame_count; ++k) {
      // Some frames barely moved (they do not vote).
      states[k] = uni(rng, 0.0, 1.0) < 0.1 ? 0.005 : uni(rng, 0.02, revolute ? 0.6 : 0.3);
    }
    const Frames frames = make_frames(rng, scene, joint, states);
    // The estimate: the true joint, tilted and with states off, so that many
    // points lie near the median's threshold.
    JointEstimate estimate;
    estimate.frame_count = static_cast<int>(frame_count);
    const Vec3 tilt = trial % 4 == 0 ? Vec3::Zero() : Vec3(artseg::test::random_vec(rng, 0.1));
    estimate.joint = revolute ? Joint::revolute((joint.direction + tilt).normalized(),
                                                joint.point + artseg::test::random_vec(rng, 0.03))
                              : Joint::prismatic((joint.direction + tilt).normalized());
    for (size_t k = 0; k < frame_count; ++k) {
      estimate.states_m_or_rad[k] = states[k] + (k == 0 ? 0.0 : uni(rng, -0.03, 0.03));
    }
    CandidateSettings settings;
    settings.tau_m = trial % 3 == 0 ? 0.05 : 0.03;
    settings.min_frames = 1 + trial % 3;
    if (trial % 7 == 3) settings.search_radius_m = 0.02;  // below tau: nothing found is small (no pruning)
    if (trial % 7 == 5) settings.normal_penalty_m2 = -0.01;  // a negative penalty (no pruning)
    if (trial % 7 == 6) settings.search_radius_m = 0.04;  // just over tau 0.03, under 0.05
    const Images images(rng, frame_count);
    const Visibility visibility = trial % 2 == 0 ? images.visibility() : Visibility{};
    const Span<const FrameCloud* const> clouds(frames.views.data(), frames.views.size());
    const size_t n = frames.views[0]->count;

    std::vector<uint8_t> expected(n), flags(n, 7);
    std::vector<uint32_t> scratch(n, 0xdeadbeefu);
    const size_t expected_count = artseg::test::reference::find_candidates_unpruned(
        clouds, estimate, settings, 0.01, Span<uint8_t>(expected.data(), n), visibility);
    const size_t count = find_candidates(clouds, estimate, settings, 0.01, Span<uint8_t>(flags.data(), n),
                                         visibility, Span<uint32_t>(scratch.data(), n));
    CHECK(count == expected_count);
    for (size_t k = 0; k < n; ++k) disagreements += flags[k] != expected[k] ? 1u : 0u;
    // Through a parallel-for (tasks last to first, up to 2 .. 5 or 64): the same flags and count.
    ReversedTasks reversed;
    const uint32_t tasks = trial % 6 == 5 ? 64u : 2u + static_cast<uint32_t>(trial % 4);
    const artseg::ParallelFor parallel{&ReversedTasks::run, &reversed, tasks};
    std::vector<uint8_t> parallel_flags(n, 7);
    std::vector<uint32_t> parallel_scratch(n, 0xdeadbeefu);
    const size_t parallel_count =
        find_candidates(clouds, estimate, settings, 0.01, Span<uint8_t>(parallel_flags.data(), n), visibility,
                        Span<uint32_t>(parallel_scratch.data(), n), parallel);
    CHECK(parallel_count == count);
    CHECK(parallel_flags == flags);
    parallel_runs += reversed.tasks_run > 1 ? 1u : 0u;
    const bool pruned = !(settings.search_radius_m < settings.tau_m) && settings.normal_penalty_m2 >= 0.0;
    if (pruned) {
      for (size_t k = 0; k < n; ++k) {
        skipped += scratch[k] == 0 ? 1u : 0u;
        // A candidate must have had some frame that could give it a small value.
        if (flags[k] != 0) CHECK(scratch[k] != 0);
      }
    }
    marked += count;
    ++trials;
  }
  CHECK(trials == 24);
  CHECK(disagreements == 0);
  CHECK(marked > 1000);   // the comparison saw many candidates ...
  CHECK(skipped > 10000);  // ... and many points the fast path skipped
  CHECK(parallel_runs >= 12);  // the parallel-for split most references into tasks
}

TEST_CASE("candidates: scratch too short for the reference means the unpruned search") {
  std::mt19937_64 rng(7);
  const std::vector<ScenePoint> scene = random_scene(rng);
  const std::vector<double> states = {0.0, 0.05, 0.1, 0.15};
  const Joint joint = Joint::prismatic(Vec3(0, 0, -1));
  const Frames frames = make_frames(rng, scene, joint, states);
  JointEstimate estimate;
  estimate.joint = joint;
  estimate.frame_count = 4;
  for (size_t k = 0; k < states.size(); ++k) estimate.states_m_or_rad[k] = states[k];
  const Span<const FrameCloud* const> clouds(frames.views.data(), frames.views.size());
  const size_t n = frames.views[0]->count;
  std::vector<uint8_t> expected(n), flags(n);
  std::vector<uint32_t> scratch(n - 1, 0xdeadbeefu);
  const size_t expected_count = artseg::test::reference::find_candidates_unpruned(
      clouds, estimate, CandidateSettings{}, 0.01, Span<uint8_t>(expected.data(), n), Visibility{});
  REQUIRE(expected_count > 0);
  CHECK(find_candidates(clouds, estimate, CandidateSettings{}, 0.01, Span<uint8_t>(flags.data(), n), Visibility{},
                        Span<uint32_t>(scratch.data(), scratch.size())) == expected_count);
  CHECK(flags == expected);
  for (uint32_t s : scratch) CHECK(s == 0xdeadbeefu);  // left alone
}
