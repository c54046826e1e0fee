// The memory contract, proven with the counting allocator
// (support/counting_allocator.hpp): an estimator created in a caller buffer
// allocates nothing, however many frames are pushed, and
// artseg_memory_required stays within its budget for a Kinect v2.
#include <catch2/catch.hpp>

#include <vector>

#include "artseg/artseg.h"
#include "support/counting_allocator.hpp"
#include "support/mini_scene.hpp"
#include "support/test_scale.hpp"


TEST_CASE("memory_required for the default Kinect v2 config is at most 24 MB") {
  artseg_camera_t kinect{};
  kinect.width = 512;
  kinect.height = 424;
  kinect.fx = kinect.fy = 365.5;
  kinect.cx = 256.0;
  kinect.cy = 212.0;
  kinect.depth_unit_m = 0.001;
  const size_t bytes = artseg_memory_required(nullptr, &kinect);
  WARN("artseg_memory_required(default, Kinect v2) = " << bytes << " bytes");
  CHECK(bytes > 0);
  CHECK(bytes <= 24u * 1000u * 1000u);
}

TEST_CASE("a caller-buffer estimator allocates nothing over a long stream with estimates") {
  const artseg::test::MiniScene scene = artseg::test::cabinet_door();
  const artseg_camera_t camera = artseg::test::to_c_camera(scene.camera);
  const size_t bytes = artseg_memory_required(nullptr, &camera);
  std::vector<unsigned char> buffer(bytes);
  // Pre-render the frames (the renderer allocates; the estimator must not).
  const int distinct = 40;
  std::vector<std::vector<uint16_t>> depths(distinct);
  std::vector<std::vector<float>> keypoints(distinct);
  std::vector<uint8_t> part;
  std::vector<uint16_t> background;
  scene.render(0.0, background, part);
  for (int k = 0; k < distinct; ++k) {
    const double state = 0.9 * k / (distinct - 1);
    scene.render(state, depths[static_cast<size_t>(k)], part);
    keypoints[static_cast<size_t>(k)] = scene.keypoints(state);
  }
  std::vector<uint8_t> mask(camera.width * camera.height);

  artseg::test::start_heap_counting();
  artseg_estimator* e = nullptr;
  REQUIRE(artseg_create(nullptr, &camera, buffer.data(), bytes, &e) == ARTSEG_OK);
  REQUIRE(artseg_set_background(e, background.data(), camera.width) == ARTSEG_OK);
  artseg_result_t result;
  int estimates_ok = 0;
  // 2000 frames (each rendered state held for 50) with 4 estimates; under the
  // sanitizers 400 frames (each held for 10), still far more than the
  // estimator keeps, with 2 estimates (one mid-stream, one at the end).
  const int pushed = artseg::test::kReducedWork ? 400 : 2000;
  const int estimates = artseg::test::kReducedWork ? 2 : 4;
  const int estimate_every = pushed / estimates;
  for (int f = 0; f < pushed; ++f) {
    // A person opening the door slowly.
    const auto k = static_cast<size_t>(f * distinct / pushed);
    REQUIRE(artseg_push_frame(e, depths[k].data(), camera.width, keypoints[k].data(), nullptr, 0, 0) == ARTSEG_OK);
    if (f % estimate_every == estimate_every - 1) {
      estimates_ok += artseg_estimate(e, &result) == ARTSEG_OK ? 1 : 0;
      REQUIRE(artseg_frame_mask(e, static_cast<size_t>(f), mask.data(), camera.width) == ARTSEG_OK);
    }
  }
  artseg::test::stop_heap_counting();
  artseg_destroy(e);
  CHECK(artseg::test::heap_counts().allocations == 0);
  CHECK(estimates_ok == estimates);
  CHECK(artseg_frame_count(nullptr) == 0);
}
