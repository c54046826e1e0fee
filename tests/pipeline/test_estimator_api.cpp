// The estimator's C API on bad input: every status a caller can act on.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "artseg/artseg.h"
#include "support/mini_scene.hpp"

namespace {

artseg_camera_t small_camera() { return artseg::test::to_c_camera(artseg::test::mini_camera()); }

struct Handle {
  artseg_estimator* e = nullptr;
  Handle() {
    const artseg_camera_t camera = small_camera();
    REQUIRE(artseg_create(nullptr, &camera, nullptr, 0, &e) == ARTSEG_OK);
  }
  ~Handle() { artseg_destroy(e); }
};

}  // namespace

TEST_CASE("create: NULL, invalid camera, invalid config, small buffer") {
  artseg_camera_t camera = small_camera();
  artseg_estimator* e = nullptr;
  CHECK(artseg_create(nullptr, &camera, nullptr, 0, nullptr) == ARTSEG_ERR_NULL_ARGUMENT);
  CHECK(artseg_create(nullptr, nullptr, nullptr, 0, &e) == ARTSEG_ERR_NULL_ARGUMENT);
  CHECK(e == nullptr);
  for (auto spoil : {+[](artseg_camera_t& c) { c.width = 0; }, +[](artseg_camera_t& c) { c.height = 1u << 30; },
                     +[](artseg_camera_t& c) { c.fx = std::nan(""); }, +[](artseg_camera_t& c) { c.fy = -5; },
                     +[](artseg_camera_t& c) { c.depth_unit_m = 0; },
                     +[](artseg_camera_t& c) { c.distortion[2] = INFINITY; }}) {
    artseg_camera_t bad = camera;
    spoil(bad);
    CHECK(artseg_create(nullptr, &bad, nullptr, 0, &e) == ARTSEG_ERR_INVALID_ARGUMENT);
    CHECK(artseg_memory_required(nullptr, &bad) == 0);
  }
  artseg_config_t config;
  artseg_config_default(&config);
  config.max_frames = 99;
  CHECK(artseg_create(&config, &camera, nullptr, 0, &e) == ARTSEG_ERR_INVALID_CONFIG);
  CHECK(artseg_memory_required(&config, &camera) == 0);
  const size_t needed = artseg_memory_required(nullptr, &camera);
  REQUIRE(needed > 0);
  std::vector<unsigned char> buffer(needed);
  CHECK(artseg_create(nullptr, &camera, buffer.data(), needed - 1, &e) == ARTSEG_ERR_BUFFER_TOO_SMALL);
  // Any alignment of the caller's buffer works.
  std::vector<unsigned char> unaligned(needed + 1);
  REQUIRE(artseg_create(nullptr, &camera, unaligned.data() + 1, needed, &e) == ARTSEG_OK);
  artseg_destroy(e);
  artseg_destroy(nullptr);
}

TEST_CASE("call order, NULL pointers and strides") {
  Handle h;
  const artseg_camera_t camera = small_camera();
  std::vector<uint16_t> depth(camera.width * camera.height, 2000);
  artseg_result_t result;
  CHECK(artseg_push_frame(h.e, depth.data(), camera.width, nullptr, nullptr, 0, 0) == ARTSEG_ERR_WRONG_CALL_ORDER);
  CHECK(artseg_estimate(h.e, &result) == ARTSEG_ERR_WRONG_CALL_ORDER);
  CHECK(result.type == ARTSEG_JOINT_UNKNOWN);
  CHECK(artseg_set_background(nullptr, depth.data(), camera.width) == ARTSEG_ERR_NULL_ARGUMENT);
  CHECK(artseg_set_background(h.e, nullptr, camera.width) == ARTSEG_ERR_NULL_ARGUMENT);
  CHECK(artseg_set_background(h.e, depth.data(), camera.width - 1) == ARTSEG_ERR_INVALID_ARGUMENT);
  REQUIRE(artseg_set_background(h.e, depth.data(), camera.width) == ARTSEG_OK);
  CHECK(artseg_push_frame(h.e, nullptr, camera.width, nullptr, nullptr, 0, 0) == ARTSEG_ERR_NULL_ARGUMENT);
  CHECK(artseg_push_frame(h.e, depth.data(), 3, nullptr, nullptr, 0, 0) == ARTSEG_ERR_INVALID_ARGUMENT);
  std::vector<uint8_t> mask(depth.size(), 0);
  CHECK(artseg_push_frame(h.e, depth.data(), camera.width, nullptr, mask.data(), 5, 0) ==
        ARTSEG_ERR_INVALID_ARGUMENT);
  CHECK(artseg_estimate(h.e, nullptr) == ARTSEG_ERR_NULL_ARGUMENT);
  CHECK(artseg_estimate(nullptr, &result) == ARTSEG_ERR_NULL_ARGUMENT);
  double state;
  CHECK(artseg_frame_state(h.e, 0, &state) == ARTSEG_ERR_WRONG_CALL_ORDER);  // no estimate yet
  CHECK(artseg_frame_state(h.e, 0, nullptr) == ARTSEG_ERR_NULL_ARGUMENT);
  CHECK(artseg_frame_mask(h.e, 0, nullptr, camera.width) == ARTSEG_ERR_NULL_ARGUMENT);
  CHECK(artseg_set_clock(nullptr, nullptr, nullptr) == ARTSEG_ERR_NULL_ARGUMENT);
  CHECK(artseg_frame_count(nullptr) == 0);
}

TEST_CASE("too few frames, no hand, a hand that never moves") {
  const artseg::test::MiniScene scene = artseg::test::flush_drawer();
  const artseg_camera_t camera = small_camera();
  std::vector<uint16_t> depth;
  std::vector<uint8_t> part;
  scene.render(0.0, depth, part);
  artseg_result_t result;
  SECTION("too few frames") {
    Handle h;
    REQUIRE(artseg_set_background(h.e, depth.data(), camera.width) == ARTSEG_OK);
    const std::vector<float> keypoints = scene.keypoints(0.0);
    REQUIRE(artseg_push_frame(h.e, depth.data(), camera.width, keypoints.data(), nullptr, 0, 0) == ARTSEG_OK);
    CHECK(artseg_estimate(h.e, &result) == ARTSEG_ERR_TOO_FEW_FRAMES);
  }
  SECTION("no hand: keypoints NULL, all zero, NaN, or off the image") {
    Handle h;
    REQUIRE(artseg_set_background(h.e, depth.data(), camera.width) == ARTSEG_OK);
    const std::vector<float> zeros(63, 0.0f);
    const std::vector<float> nans(63, std::numeric_limits<float>::quiet_NaN());
    std::vector<float> outside = scene.keypoints(0.0);
    for (size_t k = 0; k < 63; k += 3) outside[k] = -1000.0f;
    for (int f = 0; f < 8; ++f) {
      const float* kp = f % 4 == 0 ? nullptr : f % 4 == 1 ? zeros.data() : f % 4 == 2 ? nans.data() : outside.data();
      REQUIRE(artseg_push_frame(h.e, depth.data(), camera.width, kp, nullptr, 0, 0) == ARTSEG_OK);
    }
    CHECK(artseg_frame_count(h.e) == 8);
    CHECK(artseg_estimate(h.e, &result) == ARTSEG_ERR_NO_HAND);
  }
  SECTION("a hand that never moves") {
    Handle h;
    REQUIRE(artseg_set_background(h.e, depth.data(), camera.width) == ARTSEG_OK);
    const std::vector<float> keypoints = scene.keypoints(0.0);
    for (int f = 0; f < 10; ++f) {
      REQUIRE(artseg_push_frame(h.e, depth.data(), camera.width, keypoints.data(), nullptr, 0, 0) == ARTSEG_OK);
    }
    CHECK(artseg_estimate(h.e, &result) == ARTSEG_ERR_DEGENERATE_MOTION);
    CHECK(result.type == ARTSEG_JOINT_UNKNOWN);
  }
  SECTION("all-zero depth: nothing to measure, no hand") {
    Handle h;
    const std::vector<uint16_t> zeros(depth.size(), 0);
    REQUIRE(artseg_set_background(h.e, zeros.data(), camera.width) == ARTSEG_OK);
    for (int f = 0; f < 6; ++f) {
      const std::vector<float> keypoints = scene.keypoints(0.05 * f);
      REQUIRE(artseg_push_frame(h.e, zeros.data(), camera.width, keypoints.data(), nullptr, 0, 0) == ARTSEG_OK);
    }
    CHECK(artseg_estimate(h.e, &result) == ARTSEG_ERR_NO_HAND);
  }
}
