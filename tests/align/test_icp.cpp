#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <vector>

#include "align/alignment_problem.hpp"
#include "align/icp.hpp"
#include "support/cloud_builder.hpp"
#include "support/random.hpp"
#include "support/reversed_tasks.hpp"

using artseg::Span;
using artseg::Vec3;
using artseg::cloud::Vec3f;
using namespace artseg::align;
using artseg::geometry::Joint;
using artseg::geometry::JointType;

namespace {

// Points of an axis-aligned box surface (all six faces) on a grid.
void box_surface(const Vec3& lo, const Vec3& hi, double step, std::vector<Vec3>& out) {
  for (int axis = 0; axis < 3; ++axis) {
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    for (double side : {lo[axis], hi[axis]}) {
      for (double s = lo[a1]; s <= hi[a1] + 1e-9; s += step) {
        for (double t = lo[a2]; t <= hi[a2] + 1e-9; t += step) {
          Vec3 p;
          p[axis] = side;
          p[a1] = s;
          p[a2] = t;
          out.push_back(p);
        }
      }
    }
  }
}

struct Scene {
  std::vector<Vec3> part;    // at state 0
  std::vector<Vec3> static_points;
  Vec3 handle;               // at state 0
};

// A drawer-like box with a handle in front of a wall, 2 m from the camera.
Scene drawer_scene() {
  Scene s;
  box_surface(Vec3(-0.2, -0.1, 1.8), Vec3(0.2, 0.1, 2.2), 0.02, s.part);
  box_surface(Vec3(-0.05, -0.02, 1.76), Vec3(0.05, 0.0, 1.8), 0.01, s.part);  // handle
  for (double x = -0.8; x <= 0.8; x += 0.03)
    for (double y = -0.6; y <= 0.6; y += 0.03) s.static_points.emplace_back(x, y, 2.3);
  s.handle = Vec3(0.0, -0.01, 1.76);
  return s;
}

// A door panel rotating about a vertical axis at its left edge.
Scene door_scene() {
  Scene s;
  box_surface(Vec3(-0.3, -0.4, 2.0), Vec3(0.3, 0.4, 2.03), 0.02, s.part);
  box_surface(Vec3(0.22, -0.05, 1.96), Vec3(0.25, 0.05, 2.0), 0.01, s.part);  // handle
  for (double x = -0.9; x <= 0.9; x += 0.03)
    for (double y = -0.7; y <= 0.7; y += 0.03) s.static_points.emplace_back(x, y, 2.4);
  s.handle = Vec3(0.235, 0.0, 1.96);
  return s;
}

struct Frames {
  std::vector<artseg::test::OwnedCloud> clouds;
  std::vector<std::vector<uint32_t>> queries;
  std::vector<AlignFrame> views;
};

// Frame 0 is the background (state 0); frame f has the part at states[f].
Frames make_frames(const Scene& scene, const Joint& joint, const std::vector<double>& states) {
  Frames f;
  f.clouds.resize(states.size());
  f.queries.resize(states.size());
  for (size_t k = 0; k < states.size(); ++k) {
    const auto motion = artseg::geometry::joint_motion(joint, states[k]);
    for (const Vec3& p : scene.part) {
      f.clouds[k].add(motion.apply(p).cast<float>(), Vec3f::Zero(), k > 0);
    }
    for (const Vec3& p : scene.static_points) f.clouds[k].add(p.cast<float>(), Vec3f::Zero(), false);
    f.clouds[k].finish();
    // Queries: every 5th dynamic point.
    for (uint32_t i = 0; i < f.clouds[k].positions.size(); i += 5) {
      if (f.clouds[k].labels[i] == artseg::cloud::PixelLabel::kDynamic) f.queries[k].push_back(i);
    }
  }
  for (size_t k = 0; k < states.size(); ++k) {
    AlignFrame view;
    view.cloud = &f.clouds[k].cloud;
    view.queries = Span<const uint32_t>(f.queries[k].data(), f.queries[k].size());
    view.hand_detected = k > 0;
    view.hand_m = artseg::geometry::joint_motion(joint, states[k]).apply(scene.handle).cast<float>();
    f.views.push_back(view);
  }
  return f;
}

JointEstimate start_from(const Joint& joint, const std::vector<double>& states) {
  JointEstimate e;
  e.joint = joint;
  e.frame_count = static_cast<int>(states.size());
  for (size_t k = 0; k < states.size(); ++k) e.states_m_or_rad[k] = states[k];
  return e;
}

double angle_deg(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(std::abs(a.normalized().dot(b.normalized())), 0.0, 1.0)) * 180.0 / M_PI;
}

// The door opened to six states, and a start 5 degrees and a few centimetres
// off the true hinge, with a pair buffer: what the schedule tests share.
struct DoorRun {
  Scene scene = door_scene();
  Joint truth = Joint::revolute(Vec3(0.0, -1.0, 0.0), Vec3(-0.3, 0.0, 2.0));
  std::vector<double> states = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5};
  Frames frames = make_frames(scene, truth, states);
  Span<const AlignFrame> views{frames.views.data(), frames.views.size()};
  JointEstimate start = start_from(
      Joint::revolute(Eigen::AngleAxisd(5.0 * M_PI / 180.0, Vec3::UnitZ()) * truth.direction,
                      truth.point + Vec3(0.04, 0, 0.03)),
      states);
  std::vector<Correspondence> buffer = std::vector<Correspondence>(200000);
  Span<Correspondence> pairs{buffer.data(), buffer.size()};
};

}  // namespace

TEST_CASE("gate shrinks linearly from 0.5 m to 0.05 m over 10 iterations") {
  const IcpSchedule schedule;
  CHECK(gate_at(schedule, 0) == Approx(0.5));
  CHECK(gate_at(schedule, 9) == Approx(0.05));
  CHECK(gate_at(schedule, 3) == Approx(0.5 - 3.0 * 0.05));
}

TEST_CASE("Eq. 6 hand-distance weight") {
  CHECK(hand_distance_weight(Vec3f(0, 0, 1), true, Vec3f(0, 0, 1), 0.2f) == Approx(25.0));
  CHECK(hand_distance_weight(Vec3f(0, 0, 1.3f), true, Vec3f(0, 0, 1), 0.2f) == Approx(4.0));
  CHECK(hand_distance_weight(Vec3f(5, 5, 5), false, Vec3f(0, 0, 1), 0.2f) == 1.0f);
}

TEST_CASE("association pairs local frames first, all frames later, within the gate") {
  const Scene scene = drawer_scene();
  const Joint truth = Joint::prismatic(Vec3(0.1, 0.0, -1.0));
  const std::vector<double> states = {0.0, 0.05, 0.1, 0.15, 0.2};
  Frames frames = make_frames(scene, truth, states);
  std::vector<Correspondence> buffer(100000);
  bool truncated = false;
  const JointEstimate exact = start_from(truth, states);
  const size_t local = associate(Span<const AlignFrame>(frames.views.data(), frames.views.size()),
                                 exact, false, 0.05, 0.2f, false, Span<Correspondence>(buffer.data(), buffer.size()),
                                 &truncated);
  CHECK_FALSE(truncated);
  REQUIRE(local > 0);
  for (size_t k = 0; k < local; ++k) {
    const Correspondence& c = buffer[k];
    CHECK(c.frame_a != 0);
    CHECK((c.frame_b == 0 || std::abs(c.frame_b - c.frame_a) == 1));
    // At the true motion every query lands exactly on its twin.
    const Vec3 moved = exact.motion_b_from_a(c.frame_a, c.frame_b).apply(c.p_a_m.cast<double>());
    CHECK((moved - c.q_b_m.cast<double>()).norm() == Approx(0.0).margin(1e-5));
  }
  const size_t all = associate(Span<const AlignFrame>(frames.views.data(), frames.views.size()), exact,
                               true, 0.05, 0.2f, false, Span<Correspondence>(buffer.data(), buffer.size()),
                               &truncated);
  CHECK(all > local);
  // A small buffer truncates and says so.
  associate(Span<const AlignFrame>(frames.views.data(), frames.views.size()), exact, true, 0.05, 0.2f, false,
            Span<Correspondence>(buffer.data(), 10), &truncated);
  CHECK(truncated);
}

TEST_CASE("ICP recovers a prismatic joint from a perturbed start, also along the optical axis") {
  const Scene scene = drawer_scene();
  for (const Vec3& direction : {Vec3(0.0, 0.0, -1.0), Vec3(0.3, 0.1, -1.0)}) {
    const Joint truth = Joint::prismatic(direction);
    const std::vector<double> states = {0.0, 0.04, 0.09, 0.15, 0.2, 0.24};
    Frames frames = make_frames(scene, truth, states);
    // Start 8 degrees off with states 20 % short.
    const Vec3 tilted = Eigen::AngleAxisd(8.0 * M_PI / 180.0, Vec3::UnitY()) * truth.direction;
    std::vector<double> start_states = states;
    for (double& s : start_states) s *= 0.8;
    JointEstimate estimate = start_from(Joint::prismatic(tilted), start_states);
    std::vector<Correspondence> buffer(200000);
    const IcpReport report = align_frames(Span<const AlignFrame>(frames.views.data(), frames.views.size()),
                                          estimate, IcpSchedule{},
                                          Span<Correspondence>(buffer.data(), buffer.size()));
    INFO("direction " << direction.transpose());
    CHECK(report.outer_iterations == 10);
    CHECK_FALSE(report.pairs_truncated);
    CHECK(angle_deg(estimate.joint.direction, truth.direction) < 0.5);
    CHECK(estimate.joint.direction.dot(truth.direction) > 0.0);
    for (size_t k = 1; k < states.size(); ++k) {
      CHECK(estimate.states_m_or_rad[k] == Approx(states[k]).margin(0.005));
    }
  }
}

TEST_CASE("ICP recovers a revolute joint (door) from a perturbed start") {
  DoorRun door;
  const Joint& truth = door.truth;
  const std::vector<double>& states = door.states;
  JointEstimate estimate = door.start;
  for (size_t k = 1; k < states.size(); ++k) estimate.states_m_or_rad[k] *= 0.85;
  align_frames(door.views, estimate, IcpSchedule{}, door.pairs);
  CHECK(angle_deg(estimate.joint.direction, truth.direction) < 0.5);
  const Vec3 offset = estimate.joint.point - truth.point;
  const Vec3 n = truth.direction;
  CHECK((offset - offset.dot(n) * n).norm() < 0.01);
  for (size_t k = 1; k < states.size(); ++k) {
    const double sign = estimate.joint.direction.dot(truth.direction) > 0 ? 1.0 : -1.0;
    CHECK(sign * estimate.states_m_or_rad[k] == Approx(states[k]).margin(0.01));
  }
}

TEST_CASE("the schedule run in two parts gives what it gives in one, bit for bit") {
  DoorRun door;
  const std::vector<double>& states = door.states;
  const Span<const AlignFrame> views = door.views;
  const JointEstimate& start = door.start;
  const Span<Correspondence> pairs = door.pairs;
  JointEstimate whole = start;
  const IcpReport one = align_frames(views, whole, IcpSchedule{}, pairs);
  for (int split : {0, 3, 7, 10}) {
    JointEstimate parts = start;
    IcpReport two;
    continue_alignment(views, parts, IcpSchedule{}, pairs, 0, split, two, nullptr);
    CHECK(two.outer_iterations == split);
    continue_alignment(views, parts, IcpSchedule{}, pairs, split, IcpSchedule{}.outer_iterations, two, nullptr);
    INFO("split after " << split);
    CHECK(two.outer_iterations == one.outer_iterations);
    CHECK(two.lm_iterations == one.lm_iterations);
    CHECK(two.pair_count == one.pair_count);
    CHECK(two.final_cost == one.final_cost);
    CHECK(parts.joint.direction == whole.joint.direction);
    CHECK(parts.joint.point == whole.joint.point);
    for (size_t k = 0; k < states.size(); ++k) CHECK(parts.states_m_or_rad[k] == whole.states_m_or_rad[k]);
  }
  // Once an iteration finds no pairs the schedule has ended: later parts do nothing.
  JointEstimate lost = start;
  IcpReport none;
  none.ran_out_of_pairs = true;
  continue_alignment(views, lost, IcpSchedule{}, pairs, 3, 10, none, nullptr);
  CHECK(none.outer_iterations == 0);
  CHECK(lost.joint.point == start.joint.point);
}

TEST_CASE("the schedule's last LM run leaves the normal equations at the solution") {
  // Oracle: the alignment problem of the last iteration's pairs (still in the
  // buffer), linearized afresh at the final estimate.
  DoorRun door;
  JointEstimate estimate = door.start;
  const IcpSchedule schedule;
  const IcpReport report = align_frames(door.views, estimate, schedule, door.pairs);
  REQUIRE(report.pair_count > 0);
  CHECK(report.last.final_linearized);
  const artseg::solve::RobustLoss losses[2] = {artseg::solve::RobustLoss::cauchy(schedule.loss_scale_m),
                                               artseg::solve::RobustLoss::cauchy(schedule.loss_scale_m)};
  const AlignmentProblem problem(Span<const Correspondence>(door.buffer.data(), report.pair_count), losses,
                                 estimate.frame_count, estimate.joint.type);
  artseg::solve::Linearization lin(problem.dim(), true);
  problem.evaluate(estimate, lin);
  CHECK(report.last.normal_matrix == lin.hessian());
  CHECK(report.last.gradient == lin.gradient());
  CHECK(report.last.residual_count == lin.residual_count());
  CHECK(report.last.final_cost == lin.cost());
}

TEST_CASE("a looser LM cost tolerance ends the runs sooner and still recovers the joint") {
  DoorRun door;
  const std::vector<double>& states = door.states;
  const Span<const AlignFrame> views = door.views;
  const JointEstimate& start = door.start;
  const Span<Correspondence> pairs = door.pairs;
  IcpSchedule tight;
  CHECK(tight.lm_cost_tolerance == 1e-9);  // the default: the runs take their lm_iterations
  JointEstimate a = start;
  const IcpReport full = align_frames(views, a, tight, pairs);
  IcpSchedule loose;
  loose.lm_cost_tolerance = 1e-4;
  JointEstimate b = start;
  const IcpReport early = align_frames(views, b, loose, pairs);
  CHECK(early.outer_iterations == full.outer_iterations);
  CHECK(early.lm_iterations < full.lm_iterations);
  CHECK(angle_deg(b.joint.direction, door.truth.direction) < 0.5);
  for (size_t k = 1; k < states.size(); ++k) CHECK(b.states_m_or_rad[k] == Approx(states[k]).margin(0.01));
}

namespace {

using artseg::test::ReversedTasks;

bool same_pair(const Correspondence& a, const Correspondence& b) {
  const auto same = [](const auto& x, const auto& y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  return same(a.p_a_m, b.p_a_m) && same(a.q_b_m, b.q_b_m) && same(a.normal_b, b.normal_b) &&
         same(a.weight, b.weight) && a.frame_a == b.frame_a && a.frame_b == b.frame_b && a.loss_group == b.loss_group;
}

}  // namespace

TEST_CASE("association through a parallel-for: the serial pairs and truncation, bit for bit, any tasks and buffer") {
  DoorRun run;  // the perturbed start: some queries find no pair within the gate
  size_t total_queries_all = 0;
  for (size_t k = 1; k < run.frames.views.size(); ++k) total_queries_all += run.frames.views[k].queries.size();
  for (const bool all_pairs : {false, true}) {
    for (const double gate : {0.05, 0.5}) {
      bool serial_truncated = false;
      const size_t serial = associate(run.views, run.start, all_pairs, gate, 0.2f, true, run.pairs, &serial_truncated);
      REQUIRE(serial > 0);
      REQUIRE_FALSE(serial_truncated);
      const std::vector<Correspondence> expected(run.buffer.begin(), run.buffer.begin() + static_cast<std::ptrdiff_t>(serial));
      // Buffers: room for every query, exactly the pairs, one short, a few, none.
      for (const size_t capacity :
           {run.buffer.size(), total_queries_all * 5, serial, serial - 1, size_t{7}, size_t{0}}) {
        bool serial_cut = false;
        std::vector<Correspondence> reference(std::max<size_t>(capacity, 1));
        const size_t reference_count = associate(run.views, run.start, all_pairs, gate, 0.2f, true,
                                                 Span<Correspondence>(reference.data(), capacity), &serial_cut);
        for (const uint32_t tasks : {2u, 3u, 7u, 64u}) {
          INFO("all pairs " << all_pairs << ", gate " << gate << " m, capacity " << capacity << ", tasks " << tasks);
          ReversedTasks reversed;
          artseg::ParallelFor parallel;
          parallel.run = &ReversedTasks::run;
          parallel.user = &reversed;
          parallel.max_tasks = tasks;
          std::vector<Correspondence> out(std::max<size_t>(capacity, 1));
          bool cut = false, gathered = false;
          const size_t count = associate(run.views, run.start, all_pairs, gate, 0.2f, true,
                                         Span<Correspondence>(out.data(), capacity), &cut, nullptr, 0.0, 0.0, parallel,
                                         &gathered);
          // With room for every query the tasks' pairs are used (no serial rerun).
          if (capacity >= total_queries_all * 5) CHECK(gathered);
          if (capacity == 0) CHECK_FALSE(gathered);
          CHECK(count == reference_count);
          CHECK(cut == serial_cut);
          size_t differing = 0;
          for (size_t k = 0; k < std::min(count, reference_count); ++k) {
            differing += same_pair(out[k], reference[k]) ? 0u : 1u;
          }
          CHECK(differing == 0);
          if (capacity >= serial) {
            CHECK(count == serial);
            CHECK(std::equal(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(count), expected.begin(), same_pair));
          }
          // The search went through the parallel-for whenever the buffer was not empty.
          CHECK((reversed.tasks_run > 0) == (capacity > 0));
          CHECK(reversed.tasks_run <= tasks);
        }
      }
    }
  }
}
