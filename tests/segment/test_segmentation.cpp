#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "segment/candidates.hpp"
#include "segment/clustering.hpp"
#include "support/cloud_builder.hpp"
#include "support/random.hpp"

using artseg::Span;
using artseg::Vec3;
using artseg::cloud::Vec3f;
using namespace artseg::segment;
using artseg::align::JointEstimate;
using artseg::geometry::Joint;

namespace {

struct SurfacePoint {
  Vec3 p, n;
  bool part;
};

// Box faces with outward normals, on a grid.
void box(const Vec3& lo, const Vec3& hi, double step, bool part, std::vector<SurfacePoint>& out) {
  for (int axis = 0; axis < 3; ++axis) {
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      Vec3 n = Vec3::Zero();
      n[axis] = side == 0 ? -1.0 : 1.0;
      for (double s = lo[a1]; s <= hi[a1] + 1e-9; s += step) {
        for (double t = lo[a2]; t <= hi[a2] + 1e-9; t += step) {
          Vec3 p;
          p[axis] = side == 0 ? lo[axis] : hi[axis];
          p[a1] = s;
          p[a2] = t;
          out.push_back({p, n, part});
        }
      }
    }
  }
}

// A drawer box in front of a wall, and a floor below it parallel to the pull.
std::vector<SurfacePoint> drawer_scene() {
  std::vector<SurfacePoint> pts;
  box(Vec3(-0.2, -0.1, 1.8), Vec3(0.2, 0.1, 2.2), 0.02, true, pts);
  for (double x = -0.8; x <= 0.8; x += 0.02)
    for (double y = -0.6; y <= 0.6; y += 0.02)
      if (std::abs(x) > 0.22 || std::abs(y) > 0.12) pts.push_back({Vec3(x, y, 2.2), Vec3(0, 0, -1), false});
  for (double x = -0.8; x <= 0.8; x += 0.02)
    for (double z = 1.4; z <= 2.2; z += 0.02) pts.push_back({Vec3(x, 0.5, z), Vec3(0, -1, 0), false});
  return pts;
}

struct Frames {
  std::vector<artseg::test::OwnedCloud> clouds;
  std::vector<const artseg::cloud::FrameCloud*> views;
};

Frames make_frames(const std::vector<SurfacePoint>& scene, const Joint& joint,
                   const std::vector<double>& states) {
  Frames f;
  f.clouds.resize(states.size());
  for (size_t k = 0; k < states.size(); ++k) {
    const auto motion = artseg::geometry::joint_motion(joint, states[k]);
    for (const SurfacePoint& s : scene) {
      const Vec3 p = s.part ? motion.apply(s.p) : s.p;
      const Vec3 n = s.part ? Vec3(motion.rotation * s.n) : s.n;
      f.clouds[k].add(p.cast<float>(), n.cast<float>(), s.part && k > 0);
    }
    f.clouds[k].finish(0.02f);
  }
  for (auto& c : f.clouds) f.views.push_back(&c.cloud);
  return f;
}

// The drawer scene pulled 20 cm toward the camera in 5 frames, with the true
// joint and states as the estimate.
struct DrawerPull {
  std::vector<SurfacePoint> scene = drawer_scene();
  Joint joint = Joint::prismatic(Vec3(0, 0, -1));
  std::vector<double> states = {0.0, 0.05, 0.1, 0.15, 0.2};
  Frames frames = make_frames(scene, joint, states);
  JointEstimate estimate;
  DrawerPull() {
    estimate.joint = joint;
    estimate.frame_count = static_cast<int>(states.size());
    for (size_t k = 0; k < states.size(); ++k) estimate.states_m_or_rad[k] = states[k];
  }
};

}  // namespace

TEST_CASE("candidates: the drawer's visible faces, not the wall nor the floor along the pull") {
  const DrawerPull pull;
  const std::vector<SurfacePoint>& scene = pull.scene;
  const Frames& frames = pull.frames;
  const JointEstimate& estimate = pull.estimate;
  std::vector<uint8_t> flags(scene.size());
  const size_t count = find_candidates(
      Span<const artseg::cloud::FrameCloud* const>(frames.views.data(), frames.views.size()), estimate,
      CandidateSettings{}, 0.01, Span<uint8_t>(flags.data(), flags.size()));
  REQUIRE(count > 0);
  size_t wall = 0, floor = 0, part_front = 0, part_front_total = 0;
  for (size_t k = 0; k < scene.size(); ++k) {
    // Front points off the box edges (edge points coincide with the side faces'
    // points, whose normals differ, so their nearest neighbour is ambiguous).
    const bool interior = std::abs(scene[k].p.x()) < 0.19 && std::abs(scene[k].p.y()) < 0.09;
    if (scene[k].part && scene[k].n.z() < -0.5 && interior) {
      ++part_front_total;
      part_front += flags[k];
    } else if (!scene[k].part && scene[k].n.z() < -0.5) {
      wall += flags[k];
    } else if (!scene[k].part && scene[k].n.y() < -0.5) {
      floor += flags[k];
    }
  }
  CHECK(part_front_total == 19 * 9);
  CHECK(part_front == part_front_total);  // every front point (faces the camera)
  CHECK(wall == 0);
  // The floor slides along itself; where a moved floor point lands the frame
  // shows the unchanged (static) floor, which says nothing about motion.
  CHECK(floor == 0);
}

TEST_CASE("candidates: a frame votes only where it saw the moved point") {
  const DrawerPull pull;
  const std::vector<SurfacePoint>& scene = pull.scene;
  const Frames& frames = pull.frames;
  const JointEstimate& estimate = pull.estimate;
  const Span<const artseg::cloud::FrameCloud* const> clouds(frames.views.data(), frames.views.size());
  std::vector<uint8_t> without(scene.size());
  const size_t reference_count =
      find_candidates(clouds, estimate, CandidateSettings{}, 0.01, Span<uint8_t>(without.data(), without.size()));
  REQUIRE(reference_count > 0);

  artseg::geometry::PinholeCamera camera;
  camera.width = 64;
  camera.height = 48;
  camera.fx = camera.fy = 40.0;
  camera.cx = 32.0;
  camera.cy = 24.0;
  const auto pixels = static_cast<size_t>(camera.width * camera.height);
  const auto run = [&](uint16_t depth_mm, bool person) {
    std::vector<uint16_t> depth(pixels, depth_mm);
    std::vector<uint8_t> bits((pixels + 7) / 8, person ? 0xff : 0x00);
    std::vector<FrameImage> images(5);
    for (FrameImage& image : images) {
      image.depth = artseg::cloud::DepthView{depth.data(), camera.width, camera.height,
                                             static_cast<size_t>(camera.width), 0.001};
      image.person_bits = Span<const uint8_t>(bits.data(), bits.size());
    }
    std::vector<uint8_t> flags(scene.size());
    const size_t count = find_candidates(clouds, estimate, CandidateSettings{}, 0.01,
                                         Span<uint8_t>(flags.data(), flags.size()),
                                         Visibility{&camera, Span<const FrameImage>(images.data(), images.size())});
    return std::make_pair(count, flags);
  };
  // Everything seen behind the moved points: every frame votes as before.
  const auto behind = run(5000, false);
  CHECK(behind.first == reference_count);
  CHECK(behind.second == without);
  // Something 1 m from the camera in front of everything: no frame saw them.
  CHECK(run(1000, false).first == 0);
  // The person covers the image: no frame votes either.
  CHECK(run(5000, true).first == 0);
  // No depth measured anywhere: nothing seen.
  CHECK(run(0, false).first == 0);
}

namespace {

// The paper's candidate rule written plainly (ALGORITHM.md stage 5), with a
// brute-force nearest neighbour within search_radius_m: the oracle of the
// pruned search in find_candidates.
std::vector<uint8_t> candidates_oracle(const Frames& frames, const JointEstimate& estimate,
                                       const CandidateSettings& settings, double min_motion) {
  const artseg::cloud::FrameCloud& reference = *frames.views[0];
  std::vector<uint8_t> flags(reference.count, 0);
  const double search2 = settings.search_radius_m * settings.search_radius_m;
  for (size_t k = 0; k < reference.count; ++k) {
    const Eigen::Vector3d n = reference.normals[k].cast<double>();
    if (n.squaredNorm() < 0.5) continue;
    const Eigen::Vector3d p = reference.positions_m[k].cast<double>();
    std::vector<double> values;
    for (int f = 1; f < estimate.frame_count; ++f) {
      if (!(std::abs(estimate.states_m_or_rad[static_cast<size_t>(f)]) > min_motion)) continue;
      const auto motion = estimate.motion_b_from_a(0, f);
      const Eigen::Vector3d moved = motion.apply(p);
      const Eigen::Vector3d moved_n = motion.rotation * n;
      if (moved.normalized().dot(moved_n) > settings.grazing_dot) continue;
      const artseg::cloud::FrameCloud& target = *frames.views[static_cast<size_t>(f)];
      double best = search2;
      size_t best_index = target.count;
      for (size_t j = 0; j < target.count; ++j) {
        const double d2 = (target.positions_m[j].cast<double>() - moved).squaredNorm();
        if (d2 < best) {
          best = d2;
          best_index = j;
        }
      }
      double value = search2;
      if (best_index < target.count) {
        if (target.labels[best_index] != artseg::cloud::PixelLabel::kDynamic) continue;
        value = best;
        if (target.normals[best_index].cast<double>().dot(moved_n) <= settings.normal_agree_dot) {
          value += settings.normal_penalty_m2;
        }
      }
      values.push_back(value);
    }
    if (static_cast<int>(values.size()) < settings.min_frames) continue;
    std::sort(values.begin(), values.end());
    flags[k] = values[values.size() / 2] < settings.tau_m * settings.tau_m ? 1 : 0;
  }
  return flags;
}

}  // namespace

TEST_CASE("candidates: the pruned search marks exactly the points the plain rule marks") {
  // Wrong estimates (a tilted pull, states off by up to 4 cm) and both passes'
  // tau put many points near the median's threshold, where the short search
  // leaves frames unresolved.
  const DrawerPull pull;
  const Span<const artseg::cloud::FrameCloud* const> clouds(pull.frames.views.data(), pull.frames.views.size());
  std::mt19937_64 rng(20261214);
  const auto uni = [](std::mt19937_64& r, double lo, double hi) { return artseg::test::random_uniform(r, lo, hi); };
  size_t marked_total = 0, disagreements = 0, compared = 0;
  for (int trial = 0; trial < 12; ++trial) {
    JointEstimate estimate = pull.estimate;
    const Vec3 tilt(uni(rng, -0.15, 0.15), uni(rng, -0.15, 0.15), 0.0);
    estimate.joint = Joint::prismatic((Vec3(0, 0, -1) + tilt).normalized());
    for (size_t k = 1; k < pull.states.size(); ++k) {
      estimate.states_m_or_rad[k] = pull.states[k] + uni(rng, -0.04, 0.04);
    }
    CandidateSettings settings;
    settings.tau_m = trial % 2 == 0 ? 0.05 : 0.03;
    const std::vector<uint8_t> expected = candidates_oracle(pull.frames, estimate, settings, 0.01);
    std::vector<uint8_t> flags(pull.scene.size());
    const size_t count =
        find_candidates(clouds, estimate, settings, 0.01, Span<uint8_t>(flags.data(), flags.size()));
    size_t expected_count = 0;
    for (size_t k = 0; k < flags.size(); ++k) {
      expected_count += expected[k];
      disagreements += flags[k] != expected[k] ? 1u : 0u;
    }
    ++compared;
    CHECK(count == expected_count);
    marked_total += count;
  }
  CHECK(compared == 12);
  CHECK(disagreements == 0);
  CHECK(marked_total > 0);  // the comparison saw candidates, not only empty sets
}

TEST_CASE("clusters attached to the hand survive; the floor and small specks do not") {
  const DrawerPull pull;
  const std::vector<SurfacePoint>& scene = pull.scene;
  const Frames& frames = pull.frames;
  const JointEstimate& estimate = pull.estimate;
  std::vector<uint8_t> flags(scene.size());
  find_candidates(Span<const artseg::cloud::FrameCloud* const>(frames.views.data(), frames.views.size()),
                  estimate, CandidateSettings{}, 0.01, Span<uint8_t>(flags.data(), flags.size()));
  // A speck of 3 candidates on the wall near the hand: too small to keep.
  size_t speck = 0;
  for (size_t k = 0; k < scene.size() && speck < 3; ++k) {
    if (!scene[k].part && scene[k].n.z() < -0.5 && std::abs(scene[k].p.x() - 0.5) < 0.03 &&
        std::abs(scene[k].p.y()) < 0.03) {
      flags[k] = 1;
      ++speck;
    }
  }
  std::vector<int32_t> cluster_of(scene.size());
  std::vector<uint32_t> queue(scene.size());
  const Vec3f hand(0.0f, 0.0f, 1.78f);  // at the drawer front, reference frame
  const size_t kept = select_attached_clusters(
      frames.clouds[0].cloud, Span<const Vec3f>(&hand, 1), ClusterSettings{},
      ClusterScratch{Span<int32_t>(cluster_of.data(), cluster_of.size()),
                     Span<uint32_t>(queue.data(), queue.size())},
      Span<uint8_t>(flags.data(), flags.size()));
  REQUIRE(kept > 0);
  for (size_t k = 0; k < scene.size(); ++k) {
    if (flags[k]) CHECK(scene[k].part);
  }
  // No cluster near a hand far from everything.
  std::vector<uint8_t> again(scene.size());
  find_candidates(Span<const artseg::cloud::FrameCloud* const>(frames.views.data(), frames.views.size()),
                  estimate, CandidateSettings{}, 0.01, Span<uint8_t>(again.data(), again.size()));
  const Vec3f far_hand(3, 3, 3);
  CHECK(select_attached_clusters(frames.clouds[0].cloud, Span<const Vec3f>(&far_hand, 1), ClusterSettings{},
                                 ClusterScratch{Span<int32_t>(cluster_of.data(), cluster_of.size()),
                                                Span<uint32_t>(queue.data(), queue.size())},
                                 Span<uint8_t>(again.data(), again.size())) == 0);
}
