// The threading rules of include/artseg/artseg.h: distinct estimators used
// from different threads at once give bitwise the results each gives alone,
// the functions without an estimator are reentrant, and an estimator whose
// search runs through a parallel-for (the port's thread pool) gives bitwise
// its serial results. Built with
// ThreadSanitizer in the `tsan` tree (scripts/test.sh step tsan), where any
// data race between the two is reported and fails the test.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <thread>
#include <utility>
#include <vector>

#include "api/result_bytes.hpp"
#include "artseg/artseg.h"
#include "support/mini_scene.hpp"
#include "support/reversed_tasks.hpp"
#include "threads/thread_pool.hpp"

namespace {

constexpr int kFrames = 10;

// The inputs, rendered once and shared (read-only) by every thread.
struct Inputs {
  artseg::test::MiniScene scene;
  artseg_camera_t camera{};
  std::vector<uint16_t> background;
  std::vector<std::vector<uint16_t>> depth;
  std::vector<std::vector<float>> keypoints;
  std::vector<double> hand_track_xyz;  // the handle's path, for artseg_fit_track
  explicit Inputs(const artseg::test::MiniScene& s, double last_state) : scene(s) {
    camera = artseg::test::to_c_camera(scene.camera);
    std::vector<uint8_t> part;
    scene.render(0.0, background, part);
    for (int k = 0; k < kFrames; ++k) {
      const double state = last_state * k / (kFrames - 1);
      depth.emplace_back();
      scene.render(state, depth.back(), part);
      keypoints.push_back(scene.keypoints(state));
      const artseg::Vec3 hand = artseg::geometry::joint_motion(scene.joint, state).apply(scene.handle_m);
      hand_track_xyz.insert(hand_track_xyz.end(), {hand.x(), hand.y(), hand.z()});
    }
  }
};

// Everything one run produces, compared bit for bit.
struct Outcome {
  artseg_status status = ARTSEG_ERR_INTERNAL;
  std::vector<unsigned char> result_bytes;  // the result's fields, timing excluded
  std::vector<double> states;
  std::vector<uint8_t> masks;
  artseg_status fit_status = ARTSEG_ERR_INTERNAL;
  std::vector<unsigned char> fit_bytes;
};

using artseg::api::result_bytes;
using artseg::api::track_fit_bytes;

// One whole run; no Catch2 macros here (they are not thread-safe): failures
// come back in the outcome.
// A parallel-for to set on the estimator (run NULL: none).
struct Parallel {
  artseg_parallel_for_fn run = nullptr;
  void* user = nullptr;
  uint32_t max_tasks = 1;
};

Outcome run(const Inputs& in, const Parallel& parallel = Parallel{}) {
  Outcome out;
  artseg_estimator* e = nullptr;
  if (artseg_create(nullptr, &in.camera, nullptr, 0, &e) != ARTSEG_OK) return out;
  if (artseg_set_parallel_for(e, parallel.run, parallel.user, parallel.max_tasks) != ARTSEG_OK) {
    artseg_destroy(e);
    return out;
  }
  const size_t w = in.camera.width;
  artseg_status status = artseg_set_background(e, in.background.data(), w);
  for (size_t k = 0; k < in.depth.size() && status == ARTSEG_OK; ++k) {
    status = artseg_push_frame(e, in.depth[k].data(), w, in.keypoints[k].data(), nullptr, 0, static_cast<double>(k));
  }
  artseg_result_t result;
  if (status == ARTSEG_OK) status = artseg_estimate(e, &result);
  out.status = status;
  if (status == ARTSEG_OK) {
    out.result_bytes = result_bytes(result);
    std::vector<uint8_t> mask(w * in.camera.height);
    for (size_t k = 0; k < in.depth.size(); ++k) {
      double state = 0.0;
      if (artseg_frame_state(e, k, &state) != ARTSEG_OK) out.status = ARTSEG_ERR_INTERNAL;
      out.states.push_back(state);
      if (artseg_frame_mask(e, k, mask.data(), w) != ARTSEG_OK) out.status = ARTSEG_ERR_INTERNAL;
      out.masks.insert(out.masks.end(), mask.begin(), mask.end());
    }
  }
  artseg_destroy(e);
  // The estimator-free functions on the same thread, at the same time as the other thread.
  artseg_config_t config;
  artseg_config_default(&config);
  char message[64];
  if (artseg_config_validate(&config, message, sizeof message) != ARTSEG_OK) out.fit_status = ARTSEG_ERR_INTERNAL;
  artseg_track_fit_t fit;
  out.fit_status = artseg_fit_track(&config, in.hand_track_xyz.data(), in.keypoints.size(), nullptr, &fit);
  out.fit_bytes = track_fit_bytes(fit);
  return out;
}

// run(first) and run(second) on two threads at once.
std::pair<Outcome, Outcome> run_together(const Inputs& first, const Inputs& second) {
  std::pair<Outcome, Outcome> out;
  std::thread ta([&] { out.first = run(first); });
  std::thread tb([&] { out.second = run(second); });
  ta.join();
  tb.join();
  return out;
}

using artseg::test::ReversedTasks;

void check_same(const Outcome& alone, const Outcome& together) {
  CHECK(together.status == alone.status);
  CHECK(together.result_bytes == alone.result_bytes);
  CHECK(std::memcmp(together.states.data(), alone.states.data(), alone.states.size() * sizeof(double)) == 0);
  CHECK(together.states.size() == alone.states.size());
  CHECK(together.masks == alone.masks);
  CHECK(together.fit_status == alone.fit_status);
  CHECK(together.fit_bytes == alone.fit_bytes);
}

}  // namespace

TEST_CASE("two estimators on two threads at once: bitwise the results of one at a time") {
  const Inputs door(artseg::test::cabinet_door(), 0.9);
  const Inputs drawer(artseg::test::flush_drawer(), 0.25);
  const Outcome door_alone = run(door);
  const Outcome drawer_alone = run(drawer);
  REQUIRE(door_alone.status == ARTSEG_OK);
  REQUIRE(drawer_alone.status == ARTSEG_OK);
  REQUIRE(door_alone.fit_status == ARTSEG_OK);

  SECTION("the same inputs on both threads") {
    const auto [a, b] = run_together(door, door);
    check_same(door_alone, a);
    check_same(door_alone, b);
  }
  SECTION("different inputs on the two threads") {
    const auto [a, b] = run_together(door, drawer);
    check_same(door_alone, a);
    check_same(drawer_alone, b);
  }
  SECTION("an estimator handed from one thread to another between calls") {
    artseg_estimator* e = nullptr;
    REQUIRE(artseg_create(nullptr, &door.camera, nullptr, 0, &e) == ARTSEG_OK);
    const size_t w = door.camera.width;
    artseg_status status = ARTSEG_ERR_INTERNAL;
    std::thread([&] { status = artseg_set_background(e, door.background.data(), w); }).join();
    REQUIRE(status == ARTSEG_OK);
    for (size_t k = 0; k < door.depth.size(); ++k) {
      std::thread([&] {
        status = artseg_push_frame(e, door.depth[k].data(), w, door.keypoints[k].data(), nullptr, 0, 0.0);
      }).join();
      REQUIRE(status == ARTSEG_OK);
    }
    artseg_result_t result;
    std::thread([&] { status = artseg_estimate(e, &result); }).join();
    REQUIRE(status == ARTSEG_OK);
    CHECK(result_bytes(result) == door_alone.result_bytes);
    artseg_destroy(e);
  }
}

TEST_CASE("an estimator searching through a parallel-for: bitwise its serial results, for any task count") {
  const Inputs door(artseg::test::cabinet_door(), 0.9);
  const Inputs drawer(artseg::test::flush_drawer(), 0.25);
  for (const Inputs* in : {&door, &drawer}) {
    const Outcome serial = run(*in);
    REQUIRE(serial.status == ARTSEG_OK);
    {
      INFO("the port's thread pool, 2 and 3 threads");
      for (uint32_t threads : {2u, 3u}) {
        artseg::threads::ThreadPool pool(threads);
        REQUIRE(pool.threads() == threads);
        check_same(serial, run(*in, Parallel{&artseg::threads::ThreadPool::parallel_for, &pool, pool.threads()}));
      }
    }
    {
      INFO("tasks run last to first, up to 2, 5 and 64 of them");
      for (uint32_t tasks : {2u, 5u, 64u}) {
        ReversedTasks reversed;
        reversed.max_tasks = tasks;
        check_same(serial, run(*in, Parallel{&ReversedTasks::run, &reversed, tasks}));
        CHECK(reversed.calls > 0);  // the search did go through it
        CHECK_FALSE(reversed.too_many);
      }
    }
    {
      INFO("two estimators sharing one pool from two threads");
      artseg::threads::ThreadPool pool(2);
      const Parallel shared{&artseg::threads::ThreadPool::parallel_for, &pool, pool.threads()};
      Outcome a, b;
      std::thread ta([&] { a = run(*in, shared); });
      std::thread tb([&] { b = run(*in, shared); });
      ta.join();
      tb.join();
      check_same(serial, a);
      check_same(serial, b);
    }
  }
}

TEST_CASE("artseg_set_parallel_for refuses a NULL estimator and a task count outside [1, ARTSEG_MAX_TASKS]") {
  const Inputs door(artseg::test::cabinet_door(), 0.9);
  ReversedTasks reversed;
  CHECK(artseg_set_parallel_for(nullptr, &ReversedTasks::run, &reversed, 2) == ARTSEG_ERR_NULL_ARGUMENT);
  artseg_estimator* e = nullptr;
  REQUIRE(artseg_create(nullptr, &door.camera, nullptr, 0, &e) == ARTSEG_OK);
  CHECK(artseg_set_parallel_for(e, &ReversedTasks::run, &reversed, 0) == ARTSEG_ERR_INVALID_ARGUMENT);
  CHECK(artseg_set_parallel_for(e, &ReversedTasks::run, &reversed, ARTSEG_MAX_TASKS + 1) ==
        ARTSEG_ERR_INVALID_ARGUMENT);
  CHECK(artseg_set_parallel_for(e, &ReversedTasks::run, &reversed, ARTSEG_MAX_TASKS) == ARTSEG_OK);
  CHECK(artseg_set_parallel_for(e, nullptr, nullptr, 1) == ARTSEG_OK);  // back to serial
  artseg_destroy(e);
}

TEST_CASE("the thread pool runs every task once, and a pool of 1 runs them on the caller") {
  struct Counts {
    std::vector<int> hits;
    std::thread::id caller;
    bool elsewhere = false;
  };
  const auto count_task = [](void* context, uint32_t index) {
    auto* c = static_cast<Counts*>(context);
    ++c->hits[index];  // each index once: no two tasks touch the same element
  };
  for (uint32_t threads : {1u, 2u, 4u}) {
    artseg::threads::ThreadPool pool(threads);
    for (uint32_t count : {0u, 1u, 3u, 64u, 1000u}) {
      Counts c;
      c.hits.assign(count, 0);
      artseg::threads::ThreadPool::parallel_for(&pool, count, count_task, &c);
      CHECK(std::count(c.hits.begin(), c.hits.end(), 1) == static_cast<std::ptrdiff_t>(count));
    }
  }
  artseg::threads::ThreadPool single(1);
  CHECK(single.threads() == 1);
  Counts c;
  c.caller = std::this_thread::get_id();
  c.hits.assign(8, 0);
  single.run(8, [](void* context, uint32_t) {
    auto* counts = static_cast<Counts*>(context);
    counts->elsewhere = counts->elsewhere || std::this_thread::get_id() != counts->caller;
  }, &c);
  CHECK_FALSE(c.elsewhere);
}
