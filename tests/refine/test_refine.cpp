#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "refine/refine.hpp"
#include "support/cloud_builder.hpp"

using artseg::Span;
using artseg::Vec3;
using artseg::cloud::Vec3f;
using namespace artseg::refine;
using artseg::align::JointEstimate;
using artseg::geometry::Joint;

namespace {

double angle_deg(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(std::abs(a.normalized().dot(b.normalized())), 0.0, 1.0)) * 180.0 / M_PI;
}

// A flat, featureless plate (a shallow drawer front) pulled toward the camera
// in front of a wall, with a hand of 21 keypoints holding its edge.
struct FlatDrawer {
  Joint truth = Joint::prismatic(Vec3(0.0, 0.0, -1.0));
  std::vector<double> states = {0.0, 0.03, 0.06, 0.1, 0.14, 0.18};
  std::vector<artseg::test::OwnedCloud> clouds;
  std::vector<const artseg::cloud::FrameCloud*> views;
  std::vector<uint8_t> flags;
  std::vector<FrameHand> hands;

  FlatDrawer() {
    clouds.resize(states.size());
    hands.resize(states.size());
    for (size_t k = 0; k < states.size(); ++k) {
      const auto motion = artseg::geometry::joint_motion(truth, states[k]);
      for (double x = -0.25; x <= 0.25; x += 0.01)
        for (double y = -0.15; y <= 0.15; y += 0.01)
          clouds[k].add(motion.apply(Vec3(x, y, 2.0)).cast<float>(), Vec3f(0, 0, -1), k > 0);
      for (double x = -0.8; x <= 0.8; x += 0.02)
        for (double y = -0.6; y <= 0.6; y += 0.02)
          if (std::abs(x) > 0.26 || std::abs(y) > 0.16)
            clouds[k].add(Vec3f(static_cast<float>(x), static_cast<float>(y), 2.05f), Vec3f(0, 0, -1), false);
      clouds[k].finish(0.01f);
      if (k == 0) continue;
      hands[k].detected = true;
      for (int l = 0; l < artseg::track::kHandKeypoints; ++l) {
        const Vec3 local(0.2 + 0.01 * (l % 5), -0.04 + 0.02 * (l / 5), 1.96 - 0.005 * (l % 3));
        hands[k].keypoints_m[static_cast<size_t>(l)] = motion.apply(local).cast<float>();
        hands[k].confidence[static_cast<size_t>(l)] = 0.8f;
      }
    }
    for (auto& c : clouds) views.push_back(&c.cloud);
    flags.assign(clouds[0].positions.size(), 0);
    for (size_t i = 0; i < flags.size(); ++i) flags[i] = std::abs(clouds[0].positions[i].z() - 2.0f) < 1e-4f;
  }

  JointEstimate tilted_start(double tilt_deg) const {
    JointEstimate e;
    e.joint = Joint::prismatic(Eigen::AngleAxisd(tilt_deg * M_PI / 180.0, Vec3::UnitY()) * truth.direction);
    e.frame_count = static_cast<int>(states.size());
    for (size_t k = 0; k < states.size(); ++k) e.states_m_or_rad[k] = states[k];
    return e;
  }

  double refined_error_deg(double lambda) {
    JointEstimate e = tilted_start(10.0);
    RefineSettings settings;
    settings.lambda = lambda;
    settings.point_to_plane = true;
    std::vector<artseg::align::Correspondence> buffer(100000);
    refine_joint(Span<const artseg::cloud::FrameCloud* const>(views.data(), views.size()),
                 Span<const uint8_t>(flags.data(), flags.size()),
                 Span<const FrameHand>(hands.data(), hands.size()), settings, e,
                 Span<artseg::align::Correspondence>(buffer.data(), buffer.size()));
    return angle_deg(e.joint.direction, truth.direction);
  }
};

}  // namespace

TEST_CASE("hand pairs tie every frame's keypoints to the anchor's, weighted by confidence") {
  FlatDrawer scene;
  std::vector<artseg::align::Correspondence> out(1000);
  scene.hands[2].confidence[3] = 0.0f;  // one keypoint missing in frame 2
  const size_t n = hand_pairs(Span<const FrameHand>(scene.hands.data(), scene.hands.size()), 0.01,
                              Span<artseg::align::Correspondence>(out.data(), out.size()));
  CHECK(n == 4 * 21 - 1);  // frames 2..5 against anchor frame 1
  for (size_t k = 0; k < n; ++k) {
    CHECK(out[k].frame_b == 1);
    CHECK(out[k].loss_group == 1);
    CHECK(out[k].weight == Approx(0.01 * 0.64));
  }
  // No hand anywhere: no pairs.
  std::vector<FrameHand> none(4);
  CHECK(hand_pairs(Span<const FrameHand>(none.data(), none.size()), 0.01,
                   Span<artseg::align::Correspondence>(out.data(), out.size())) == 0);
}

TEST_CASE("the hand soft constraint fixes the direction of a flat, featureless drawer") {
  FlatDrawer scene;
  const double with_hand = scene.refined_error_deg(0.01);
  const double without_hand = scene.refined_error_deg(0.0);
  INFO("direction error with the hand " << with_hand << " deg, without " << without_hand << " deg");
  CHECK(with_hand < 0.5);
  CHECK(with_hand < without_hand);
}

TEST_CASE("a drawer front measures neither axis across its direction: both are held, a sliding face's normal is not") {
  FlatDrawer scene;
  std::vector<artseg::align::Correspondence> out(1000);
  const Span<const uint8_t> flags(scene.flags.data(), scene.flags.size());
  const JointEstimate pulled = scene.tilted_start(0.0);
  const size_t n = weak_direction_pairs(scene.clouds[0].cloud, flags, pulled, 0.1, 1.0,
                                        Span<artseg::align::Correspondence>(out.data(), out.size()));
  CHECK(n == 2 * 5);  // two axes, frames 1..5
  for (size_t k = 0; k < n; ++k) {
    const Vec3 r = pulled.motion_b_from_a(0, out[k].frame_b).apply(out[k].p_a_m.cast<double>()) -
                   out[k].q_b_m.cast<double>();
    CHECK(std::abs(out[k].normal_b.cast<double>().dot(pulled.joint.direction)) < 1e-6);  // across d
    CHECK(std::abs(out[k].normal_b.cast<double>().dot(r)) < 1e-6);  // zero at the estimate
  }
  // The same face sliding sideways (a sliding door): its normal measures the
  // axis along it; only the other axis is held.
  JointEstimate sliding = pulled;
  sliding.joint = Joint::prismatic(Vec3(1.0, 0.0, 0.0));
  const size_t m = weak_direction_pairs(scene.clouds[0].cloud, flags, sliding, 0.1, 1.0,
                                        Span<artseg::align::Correspondence>(out.data(), out.size()));
  CHECK(m == 5);
  for (size_t k = 0; k < m; ++k) CHECK(std::abs(out[k].normal_b.z()) < 1e-6);
  // A revolute estimate or no weight: nothing.
  JointEstimate door = pulled;
  door.joint = Joint::revolute(Vec3(0.0, 1.0, 0.0), Vec3(0.0, 0.0, 2.0));
  CHECK(weak_direction_pairs(scene.clouds[0].cloud, flags, door, 0.1, 1.0,
                             Span<artseg::align::Correspondence>(out.data(), out.size())) == 0);
  CHECK(weak_direction_pairs(scene.clouds[0].cloud, flags, pulled, 0.1, 0.0,
                             Span<artseg::align::Correspondence>(out.data(), out.size())) == 0);
}

TEST_CASE("without the hand term the refinement keeps the direction on the axes the front does not measure") {
  FlatDrawer scene;
  JointEstimate e = scene.tilted_start(3.0);
  const Vec3 start = e.joint.direction;
  RefineSettings settings;
  settings.lambda = 0.0;
  settings.point_to_plane = true;
  std::vector<artseg::align::Correspondence> buffer(100000);
  refine_joint(Span<const artseg::cloud::FrameCloud* const>(scene.views.data(), scene.views.size()),
               Span<const uint8_t>(scene.flags.data(), scene.flags.size()),
               Span<const FrameHand>(scene.hands.data(), scene.hands.size()), settings, e,
               Span<artseg::align::Correspondence>(buffer.data(), buffer.size()));
  CHECK(angle_deg(e.joint.direction, start) < 0.1);
}
