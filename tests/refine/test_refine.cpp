#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

#include "refine/refine.hpp"
#include "support/cloud_builder.hpp"
#include "support/reversed_tasks.hpp"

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

  // face_normal_min_dot > 1: the held axes are held where the estimate has them.
  double refined_error_deg(double lambda, double face_normal_min_dot = 2.0) {
    JointEstimate e = tilted_start(10.0);
    RefineSettings settings;
    settings.lambda = lambda;
    settings.face_normal_min_dot = face_normal_min_dot;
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
  RefineSettings settings;
  const JointEstimate pulled = scene.tilted_start(0.0);
  const size_t n = weak_direction_pairs(scene.clouds[0].cloud, flags, pulled, settings,
                                        Span<artseg::align::Correspondence>(out.data(), out.size()));
  CHECK(n == 2 * 5);  // two axes, frames 1..5
  for (size_t k = 0; k < n; ++k) {
    const Vec3 r = pulled.motion_b_from_a(0, out[k].frame_b).apply(out[k].p_a_m.cast<double>()) -
                   out[k].q_b_m.cast<double>();
    CHECK(std::abs(out[k].normal_b.cast<double>().dot(pulled.joint.direction)) < 1e-6);  // across d
    CHECK(std::abs(out[k].normal_b.cast<double>().dot(r)) < 1e-6);  // zero at the estimate (= the normal)
  }
  // The same face sliding sideways (a sliding door): its normal measures the
  // axis along it; only the other axis is held.
  JointEstimate sliding = pulled;
  sliding.joint = Joint::prismatic(Vec3(1.0, 0.0, 0.0));
  const size_t m = weak_direction_pairs(scene.clouds[0].cloud, flags, sliding, settings,
                                        Span<artseg::align::Correspondence>(out.data(), out.size()));
  CHECK(m == 5);
  for (size_t k = 0; k < m; ++k) CHECK(std::abs(out[k].normal_b.z()) < 1e-6);
  // A revolute estimate or no weight: nothing.
  JointEstimate door = pulled;
  door.joint = Joint::revolute(Vec3(0.0, 1.0, 0.0), Vec3(0.0, 0.0, 2.0));
  CHECK(weak_direction_pairs(scene.clouds[0].cloud, flags, door, settings,
                             Span<artseg::align::Correspondence>(out.data(), out.size())) == 0);
  RefineSettings no_weight;
  no_weight.weak_direction_weight = 0.0;
  CHECK(weak_direction_pairs(scene.clouds[0].cloud, flags, pulled, no_weight,
                             Span<artseg::align::Correspondence>(out.data(), out.size())) == 0);
}

TEST_CASE("a front's held axes hold its normal's direction, not the estimate's, within the limit") {
  FlatDrawer scene;  // the front's normal is the true direction
  std::vector<artseg::align::Correspondence> out(1000);
  const Span<const uint8_t> flags(scene.flags.data(), scene.flags.size());
  RefineSettings settings;
  settings.face_normal_min_dot = std::cos(20.0 * M_PI / 180.0);
  settings.face_normal_max_view_dot = 1.0;  // any view (this front is seen head-on; see the view test)
  const JointEstimate tilted = scene.tilted_start(5.0);
  const size_t n = weak_direction_pairs(scene.clouds[0].cloud, flags, tilted, settings,
                                        Span<artseg::align::Correspondence>(out.data(), out.size()));
  REQUIRE(n == 2 * 5);
  JointEstimate at_normal = tilted;
  at_normal.joint = scene.truth;
  double at_estimate = 0.0;
  for (size_t k = 0; k < n; ++k) {
    const auto residual = [&](const JointEstimate& e) {
      return out[k].normal_b.cast<double>().dot(e.motion_b_from_a(0, out[k].frame_b).apply(out[k].p_a_m.cast<double>()) -
                                                out[k].q_b_m.cast<double>());
    };
    CHECK(std::abs(residual(at_normal)) < 1e-5);  // zero at the face's normal
    at_estimate = std::max(at_estimate, std::abs(residual(tilted)));
  }
  CHECK(at_estimate > 0.01);  // 5 deg over the last frame's 0.18 m: 1.6 cm
  // Beyond the limit (a face sliding obliquely, say) the estimate's components are held.
  settings.face_normal_min_dot = std::cos(4.0 * M_PI / 180.0);
  const size_t m = weak_direction_pairs(scene.clouds[0].cloud, flags, tilted, settings,
                                        Span<artseg::align::Correspondence>(out.data(), out.size()));
  REQUIRE(m == 2 * 5);
  for (size_t k = 0; k < m; ++k) {
    const Vec3 r = tilted.motion_b_from_a(0, out[k].frame_b).apply(out[k].p_a_m.cast<double>()) -
                   out[k].q_b_m.cast<double>();
    CHECK(std::abs(out[k].normal_b.cast<double>().dot(r)) < 1e-6);
  }
}

TEST_CASE("a front's normal is held only where the camera sees the front obliquely") {
  // One plate (normal -z) pushed along a direction 5 deg off its normal, in
  // two places: centred on the optical axis (seen head-on: the alignment's
  // components across d are kept) and 0.8 m to the side at 2 m (seen 22 deg
  // off its normal: the normal's are held).
  const Vec3 normal(0.0, 0.0, -1.0);
  JointEstimate tilted;
  tilted.joint = Joint::prismatic(Eigen::AngleAxisd(5.0 * M_PI / 180.0, Vec3::UnitY()) * normal);
  tilted.frame_count = 6;
  for (int f = 0; f < 6; ++f) tilted.states_m_or_rad[static_cast<size_t>(f)] = 0.03 * f;
  JointEstimate at_normal = tilted;
  at_normal.joint = Joint::prismatic(normal);
  // The same at other states: the held pairs must not tie a frame's state to
  // its starting value (the held axes lie across the held direction).
  JointEstimate at_normal_moved = at_normal;
  for (int f = 1; f < 6; ++f) at_normal_moved.states_m_or_rad[static_cast<size_t>(f)] += 0.1;
  const RefineSettings settings;  // the defaults: on
  for (const double x0 : {0.0, 0.8}) {
    artseg::test::OwnedCloud plate;
    for (double x = -0.2; x <= 0.2; x += 0.01)
      for (double y = -0.1; y <= 0.1; y += 0.01)
        plate.add(Vec3f(static_cast<float>(x0 + x), static_cast<float>(y), 2.0f), normal.cast<float>(), false);
    plate.finish(0.01f);
    const std::vector<uint8_t> flags(plate.positions.size(), 1);
    std::vector<artseg::align::Correspondence> out(100);
    const size_t n = weak_direction_pairs(plate.cloud, Span<const uint8_t>(flags.data(), flags.size()), tilted,
                                          settings, Span<artseg::align::Correspondence>(out.data(), out.size()));
    REQUIRE(n == 2 * 5);
    double at_estimate = 0.0, at_face = 0.0;
    for (size_t k = 0; k < n; ++k) {
      const auto residual = [&](const JointEstimate& e) {
        return std::abs(out[k].normal_b.cast<double>().dot(
            e.motion_b_from_a(0, out[k].frame_b).apply(out[k].p_a_m.cast<double>()) - out[k].q_b_m.cast<double>()));
      };
      at_estimate = std::max(at_estimate, residual(tilted));
      at_face = std::max({at_face, residual(at_normal), residual(at_normal_moved)});
    }
    INFO("plate at x = " << x0 << " m: largest residual at the estimate " << at_estimate << " m, at the normal "
                         << at_face << " m");
    if (x0 == 0.0) {
      CHECK(at_estimate < 1e-6);  // head-on: held where the estimate has it
      CHECK(at_face > 0.01);      // 5 deg over the last frame's 0.15 m: 1.3 cm
    } else {
      CHECK(at_face < 1e-5);  // oblique: held at the front's normal
      CHECK(at_estimate > 0.01);
    }
  }
}

TEST_CASE("the faces' normal leaves the edges' tilted normals out and turns every normal to one side") {
  artseg::test::OwnedCloud cloud;
  const Vec3f front(0.0f, 0.0f, -1.0f);
  const Vec3f edge = Vec3f(0.7071f, 0.0f, -0.7071f);  // mixed pixels along one edge
  for (int k = 0; k < 200; ++k) {
    const Vec3f p(0.01f * static_cast<float>(k % 20), 0.01f * static_cast<float>(k / 20), 2.0f);
    cloud.add(p, (k % 2 == 0) ? front : Vec3f(-front), true);  // either sign
  }
  for (int k = 0; k < 40; ++k) cloud.add(Vec3f(0.2f, 0.005f * static_cast<float>(k), 2.0f), edge, true);
  cloud.add(Vec3f(0.5f, 0.5f, 2.0f), Vec3f(1.0f, 0.0f, 0.0f), false);  // not segmented
  cloud.finish(0.01f);
  std::vector<uint8_t> flags(cloud.positions.size(), 1);
  flags.back() = 0;
  const Span<const uint8_t> span(flags.data(), flags.size());
  const Vec3 side(0.0, 0.1, -1.0);
  const Vec3 trimmed = face_normal(cloud.cloud, span, side, 0.99);
  CHECK(angle_deg(trimmed, front.cast<double>()) < 1e-3);
  CHECK(trimmed.dot(side) > 0.0);
  const Vec3 plain = face_normal(cloud.cloud, span, side, -1.0);  // no trimming: the plain mean
  CHECK(angle_deg(plain, front.cast<double>()) > 5.0);
  // Nothing segmented: the side given.
  std::vector<uint8_t> none(flags.size(), 0);
  CHECK(angle_deg(face_normal(cloud.cloud, Span<const uint8_t>(none.data(), none.size()), side, 0.99), side) < 1e-9);
}

TEST_CASE("without the hand term the refinement turns a front's direction to its normal, within the limit only") {
  FlatDrawer scene;
  RefineSettings settings;
  settings.lambda = 0.0;
  settings.point_to_plane = true;
  settings.face_normal_min_dot = std::cos(20.0 * M_PI / 180.0);
  settings.face_normal_max_view_dot = 1.0;  // any view (this front is seen head-on; see the view test)
  std::vector<artseg::align::Correspondence> buffer(100000);
  const auto refined = [&](JointEstimate e) {
    refine_joint(Span<const artseg::cloud::FrameCloud* const>(scene.views.data(), scene.views.size()),
                 Span<const uint8_t>(scene.flags.data(), scene.flags.size()),
                 Span<const FrameHand>(scene.hands.data(), scene.hands.size()), settings, e,
                 Span<artseg::align::Correspondence>(buffer.data(), buffer.size()));
    return e.joint.direction;
  };
  const Vec3 near = refined(scene.tilted_start(5.0));
  INFO("5 deg start: " << angle_deg(near, scene.truth.direction) << " deg from the normal");
  CHECK(angle_deg(near, scene.truth.direction) < 0.2);
  // 30 deg off the normal, beyond the limit: what the refinement gives with the
  // held axes held at the estimate (the edges move it a little, not to the normal).
  const Vec3 beyond = refined(scene.tilted_start(30.0));
  settings.face_normal_min_dot = 2.0;
  const Vec3 held_at_estimate = refined(scene.tilted_start(30.0));
  CHECK(angle_deg(beyond, held_at_estimate) < 1e-9);
  CHECK(angle_deg(beyond, scene.truth.direction) > 10.0);
}

using artseg::test::ReversedTasks;

TEST_CASE("the refinement through a parallel-for gives bitwise its serial estimate") {
  FlatDrawer drawer;
  const auto refine = [&](const artseg::ParallelFor& parallel, size_t buffer_pairs) {
    JointEstimate e = drawer.tilted_start(10.0);
    RefineSettings settings;
    settings.point_to_plane = true;
    std::vector<artseg::align::Correspondence> buffer(buffer_pairs);
    const artseg::align::IcpReport report =
        refine_joint(Span<const artseg::cloud::FrameCloud* const>(drawer.views.data(), drawer.views.size()),
                     Span<const uint8_t>(drawer.flags.data(), drawer.flags.size()),
                     Span<const FrameHand>(drawer.hands.data(), drawer.hands.size()), settings, e,
                     Span<artseg::align::Correspondence>(buffer.data(), buffer.size()), artseg::segment::Visibility{},
                     parallel);
    return std::make_pair(e, report);
  };
  // 100,000 pairs hold every frame's bound; 3,000 do not (the serial loop, truncated).
  for (const size_t buffer_pairs : {size_t{100000}, size_t{3000}}) {
    const auto [serial, serial_report] = refine(artseg::ParallelFor{}, buffer_pairs);
    CHECK(serial_report.pairs_truncated == (buffer_pairs == 3000));
    for (const uint32_t tasks : {2u, 3u, 64u}) {
      INFO("tasks " << tasks << ", buffer " << buffer_pairs);
      ReversedTasks reversed;
      const auto [e, report] = refine(artseg::ParallelFor{&ReversedTasks::run, &reversed, tasks}, buffer_pairs);
      CHECK(std::memcmp(e.joint.direction.data(), serial.joint.direction.data(), 3 * sizeof(double)) == 0);
      CHECK(std::memcmp(e.states_m_or_rad.data(), serial.states_m_or_rad.data(),
                        e.states_m_or_rad.size() * sizeof(double)) == 0);
      CHECK(report.pair_count == serial_report.pair_count);
      CHECK(report.pairs_truncated == serial_report.pairs_truncated);
      CHECK(report.lm_iterations == serial_report.lm_iterations);
      // The search went through the parallel-for only where the bounds fit.
      CHECK((reversed.tasks_run > 0) == (buffer_pairs == 100000));
    }
  }
}
