// The bad-input matrix through the C API (issue #6): one case per row, each
// with the exact status it must produce. Valid frames come from the mini
// scene's ray caster; every other input is spoiled in one way at a time.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "artseg/artseg.h"
#include "support/mini_scene.hpp"

namespace {

constexpr float kNanF = std::numeric_limits<float>::quiet_NaN();
constexpr float kInfF = std::numeric_limits<float>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The mini scene's 192 x 144 camera and its cabinet door (a revolute joint
// the estimator solves: tests/pipeline/test_memory.cpp).
artseg::geometry::PinholeCamera small_pinhole() { return artseg::test::mini_camera(); }

artseg::test::MiniScene door() { return artseg::test::cabinet_door(); }

// An estimator in its own allocation, destroyed at the end of the scope.
struct Estimator {
  artseg_estimator* e = nullptr;
  explicit Estimator(const artseg_camera_t& camera, const artseg_config_t* config = nullptr) {
    REQUIRE(artseg_create(config, &camera, nullptr, 0, &e) == ARTSEG_OK);
  }
  ~Estimator() { artseg_destroy(e); }
  Estimator(const Estimator&) = delete;
  Estimator& operator=(const Estimator&) = delete;
};

// The rendered door opening over `frames` frames (state 0 -> 0.9 rad).
struct Stream {
  artseg::test::MiniScene scene = door();
  artseg_camera_t camera = artseg::test::to_c_camera(scene.camera);
  std::vector<uint16_t> background;
  std::vector<std::vector<uint16_t>> depth;
  std::vector<std::vector<float>> keypoints;
  explicit Stream(int frames) {
    std::vector<uint8_t> part;
    scene.render(0.0, background, part);
    for (int k = 0; k < frames; ++k) {
      const double state = 0.9 * k / (frames - 1);
      depth.emplace_back();
      scene.render(state, depth.back(), part);
      keypoints.push_back(scene.keypoints(state));
    }
  }
  size_t pixels() const { return static_cast<size_t>(camera.width) * camera.height; }
};

artseg_status push(artseg_estimator* e, const Stream& s, size_t k, const float* keypoints) {
  return artseg_push_frame(e, s.depth[k].data(), s.camera.width, keypoints, nullptr, 0, static_cast<double>(k));
}

// Pushes every frame with its keypoints changed by spoil(uvc, frame); returns the estimate's status.
template <typename Spoil>
artseg_status estimate_with_spoiled_keypoints(const Stream& s, Spoil spoil) {
  Estimator est(s.camera);
  REQUIRE(artseg_set_background(est.e, s.background.data(), s.camera.width) == ARTSEG_OK);
  for (size_t k = 0; k < s.depth.size(); ++k) {
    std::vector<float> uvc = s.keypoints[k];
    spoil(uvc, k);
    REQUIRE(push(est.e, s, k, uvc.data()) == ARTSEG_OK);
  }
  CHECK(artseg_frame_count(est.e) == s.depth.size());
  artseg_result_t result;
  const artseg_status status = artseg_estimate(est.e, &result);
  if (status != ARTSEG_OK) CHECK(result.type == ARTSEG_JOINT_UNKNOWN);
  return status;
}

// `camera` with one field changed.
template <typename T>
artseg_camera_t with(artseg_camera_t camera, T artseg_camera_t::*field, T value) {
  camera.*field = value;
  return camera;
}

std::string config_message(const artseg_config_t& config, artseg_status& status) {
  char message[256];
  status = artseg_config_validate(&config, message, sizeof message);
  return message;
}

}  // namespace

// ---------------------------------------------------------------------------
// Row: NULL pointers, to every function that takes one.
// ---------------------------------------------------------------------------
TEST_CASE("NULL pointers: every function returns null_argument or ignores it as documented") {
  const Stream s(3);
  std::vector<uint8_t> mask(s.pixels());
  double state = 0.0;
  artseg_result_t result;
  artseg_track_fit_t fit;
  const double points[9] = {0, 0, 1, 0.1, 0, 1, 0.2, 0, 1};

  SECTION("functions without an estimator") {
    artseg_config_default(nullptr);  // ignored
    CHECK(artseg_config_validate(nullptr, nullptr, 0) == ARTSEG_ERR_NULL_ARGUMENT);
    CHECK(artseg_fit_track(nullptr, points, 3, nullptr, nullptr) == ARTSEG_ERR_NULL_ARGUMENT);
    CHECK(artseg_fit_track(nullptr, nullptr, 3, nullptr, &fit) == ARTSEG_ERR_NULL_ARGUMENT);
    CHECK(fit.type == ARTSEG_JOINT_UNKNOWN);
    CHECK(artseg_memory_required(nullptr, nullptr) == 0);
    artseg_estimator* e = reinterpret_cast<artseg_estimator*>(&state);  // must be overwritten
    CHECK(artseg_create(nullptr, nullptr, nullptr, 0, &e) == ARTSEG_ERR_NULL_ARGUMENT);
    CHECK(e == nullptr);
    CHECK(artseg_create(nullptr, &s.camera, nullptr, 0, nullptr) == ARTSEG_ERR_NULL_ARGUMENT);
    artseg_destroy(nullptr);  // ignored
  }
  SECTION("a NULL estimator") {
    CHECK(artseg_set_clock(nullptr, nullptr, nullptr) == ARTSEG_ERR_NULL_ARGUMENT);
    CHECK(artseg_set_background(nullptr, s.background.data(), s.camera.width) == ARTSEG_ERR_NULL_ARGUMENT);
    CHECK(artseg_push_frame(nullptr, s.depth[0].data(), s.camera.width, s.keypoints[0].data(), nullptr, 0, 0) ==
          ARTSEG_ERR_NULL_ARGUMENT);
    CHECK(artseg_frame_count(nullptr) == 0);
    CHECK(artseg_estimate(nullptr, &result) == ARTSEG_ERR_NULL_ARGUMENT);
    CHECK(artseg_frame_state(nullptr, 0, &state) == ARTSEG_ERR_NULL_ARGUMENT);
    CHECK(artseg_frame_mask(nullptr, 0, mask.data(), s.camera.width) == ARTSEG_ERR_NULL_ARGUMENT);
    CHECK(artseg_mask_from_depth(nullptr, s.depth[0].data(), s.camera.width, nullptr, 0, 0.0, mask.data(),
                                 s.camera.width) == ARTSEG_ERR_NULL_ARGUMENT);
  }
  SECTION("NULL data with a valid estimator") {
    Estimator est(s.camera);
    CHECK(artseg_set_background(est.e, nullptr, s.camera.width) == ARTSEG_ERR_NULL_ARGUMENT);
    REQUIRE(artseg_set_background(est.e, s.background.data(), s.camera.width) == ARTSEG_OK);
    CHECK(artseg_push_frame(est.e, nullptr, s.camera.width, s.keypoints[0].data(), nullptr, 0, 0) ==
          ARTSEG_ERR_NULL_ARGUMENT);
    CHECK(artseg_frame_count(est.e) == 0);  // the refused push is not counted
    // NULL keypoints (no detection) and a NULL person mask are valid.
    CHECK(artseg_push_frame(est.e, s.depth[0].data(), s.camera.width, nullptr, nullptr, 0, 0) == ARTSEG_OK);
    CHECK(artseg_estimate(est.e, nullptr) == ARTSEG_ERR_NULL_ARGUMENT);
    CHECK(artseg_frame_state(est.e, 0, nullptr) == ARTSEG_ERR_NULL_ARGUMENT);
    CHECK(artseg_frame_mask(est.e, 0, nullptr, s.camera.width) == ARTSEG_ERR_NULL_ARGUMENT);
    CHECK(artseg_mask_from_depth(est.e, nullptr, s.camera.width, nullptr, 0, 0.0, mask.data(), s.camera.width) ==
          ARTSEG_ERR_NULL_ARGUMENT);
    CHECK(artseg_mask_from_depth(est.e, s.depth[0].data(), s.camera.width, nullptr, 0, 0.0, nullptr,
                                 s.camera.width) == ARTSEG_ERR_NULL_ARGUMENT);
    CHECK(artseg_set_clock(est.e, nullptr, nullptr) == ARTSEG_OK);  // NULL clock = no timing
  }
  SECTION("the string functions never return NULL, even for values outside their enums") {
    // (C++ may only form enum values within the enums' bit range: up to 31 and 3.)
    for (int v : {0, 5, static_cast<int>(ARTSEG_STATUS_COUNT), 31}) {
      CHECK(artseg_status_string(static_cast<artseg_status>(v)) != nullptr);
      CHECK(artseg_status_name(static_cast<artseg_status>(v)) != nullptr);
    }
    CHECK(std::string(artseg_status_name(ARTSEG_STATUS_COUNT)) == "unknown_status");
    CHECK(std::string(artseg_joint_type_name(static_cast<artseg_joint_type>(3))) == "unknown");
  }
}

// ---------------------------------------------------------------------------
// Row: zero and huge image sizes in artseg_camera_t (and the rest of the camera).
// ---------------------------------------------------------------------------
TEST_CASE("camera sizes: zero, beyond the limit, and a size whose bytes overflow 32-bit size_t") {
  const artseg_camera_t good = artseg::test::to_c_camera(small_pinhole());
  artseg_estimator* e = nullptr;
  const auto refused = [&](const artseg_camera_t& camera) {
    CHECK(artseg_memory_required(nullptr, &camera) == 0);
    CHECK(artseg_create(nullptr, &camera, nullptr, 0, &e) == ARTSEG_ERR_INVALID_ARGUMENT);
    CHECK(e == nullptr);
  };
  SECTION("zero width") { refused(with(good, &artseg_camera_t::width, 0u)); }
  SECTION("zero height") { refused(with(good, &artseg_camera_t::height, 0u)); }
  SECTION("a side beyond 16384 px, up to UINT32_MAX") {
    for (uint32_t side : {16385u, 1u << 20, 1u << 31, UINT32_MAX}) {
      refused(with(good, &artseg_camera_t::width, side));
      refused(with(good, &artseg_camera_t::height, side));
    }
  }
  SECTION("16384 x 16384: the byte count does not fit a 32-bit size_t") {
    artseg_camera_t c = good;
    c.width = c.height = 16384;
    c.cx = c.cy = 8192.0;
    const size_t bytes = artseg_memory_required(nullptr, &c);
    const uint64_t pixels = uint64_t{16384} * 16384;
    if (sizeof(size_t) < 8) {
      // 2^28 pixels x (rays 8 + 16 depth copies 2 + labels ...) > 4 GiB: the
      // size arithmetic must detect it, not wrap to a small number.
      CHECK(bytes == 0);
      CHECK(artseg_create(nullptr, &c, nullptr, 0, &e) == ARTSEG_ERR_OUT_OF_MEMORY);
    } else {
      // At least the ray table (8 B) and 16 depth images (2 B each) per pixel.
      CHECK(static_cast<uint64_t>(bytes) >= pixels * (8 + 16 * 2));
    }
    // Never created here: it would take ~13 GB.
  }
  SECTION("the largest side with one row is fine") {
    artseg_camera_t c = good;
    c.width = 16384;
    c.height = 1;
    c.cx = 8192.0;
    c.cy = 0.5;
    CHECK(artseg_memory_required(nullptr, &c) > 0);
  }
  SECTION("non-finite or non-positive intrinsics, distortion and depth unit") {
    const double spoiled[] = {kNan, kInf, -kInf, 0.0, -1.0};
    for (double v : spoiled) {
      INFO("value " << v);
      refused(with(good, &artseg_camera_t::fx, v));
      refused(with(good, &artseg_camera_t::fy, v));
      // The depth's scale: NaN, infinite, zero or negative depth.
      refused(with(good, &artseg_camera_t::depth_unit_m, v));
      if (!std::isfinite(v)) {
        refused(with(good, &artseg_camera_t::cx, v));
        refused(with(good, &artseg_camera_t::cy, v));
        for (int k = 0; k < 5; ++k) {
          artseg_camera_t c = good;
          c.distortion[k] = v;
          refused(c);
        }
      }
    }
    artseg_camera_t c = good;
    c.depth_unit_m = 1.0;  // a metre per count: no depth sensor works like that
    refused(c);
  }
  SECTION("finite but absurd distortion, centre or focal length: create refuses it (no NaN rays)") {
    // Found by fuzz_c_api (corpus/fuzz_c_api/crash_divergent_distortion):
    // p1 = -1e300 passed the finite check, the undistortion diverged and the
    // NaN rays reached a float-to-integer conversion (UB) in the voxeliser.
    for (int k = 0; k < 5; ++k) {
      for (double v : {-1e300, 1e300, -1e3, 50.0}) {
        INFO("distortion[" << k << "] = " << v);
        artseg_camera_t c = good;
        c.distortion[k] = v;
        CHECK(artseg_memory_required(nullptr, &c) > 0);  // the cheap checks pass
        CHECK(artseg_create(nullptr, &c, nullptr, 0, &e) == ARTSEG_ERR_INVALID_ARGUMENT);
        CHECK(e == nullptr);
        // A caller buffer too small is still reported first.
        unsigned char small[64];
        CHECK(artseg_create(nullptr, &c, small, sizeof small, &e) == ARTSEG_ERR_BUFFER_TOO_SMALL);
      }
    }
    // Found by fuzz_c_api (corpus/fuzz_c_api/crash_huge_centre): a finite
    // centre or focal length that puts a ray beyond 89.4 degrees off the
    // axis (infinite as a float) is refused too.
    const auto rays_refused = [&](const artseg_camera_t& c) {
      CHECK(artseg_memory_required(nullptr, &c) > 0);
      CHECK(artseg_create(nullptr, &c, nullptr, 0, &e) == ARTSEG_ERR_INVALID_ARGUMENT);
      CHECK(e == nullptr);
    };
    artseg_camera_t c = good;
    c.cy = 1e300;
    rays_refused(c);
    c = good;
    c.cx = -1e300;
    rays_refused(c);
    c = good;
    c.fx = 1e-310;  // positive, but every off-centre ray is infinite
    rays_refused(c);
    c = good;
    c.fy = 1e-3;  // a ray 1e5 off the axis at the image edge
    rays_refused(c);
    // A depth camera's mild distortion (Kinect v2-like) is undone everywhere.
    c = good;
    c.distortion[0] = 0.09;
    c.distortion[1] = -0.27;
    c.distortion[4] = 0.09;
    REQUIRE(artseg_create(nullptr, &c, nullptr, 0, &e) == ARTSEG_OK);
    artseg_destroy(e);
  }
}

// ---------------------------------------------------------------------------
// Row: strides smaller than a row (and strides whose row offsets overflow).
// ---------------------------------------------------------------------------
TEST_CASE("strides smaller than a row, or so large that row offsets overflow, are invalid_argument") {
  const Stream s(6);
  const size_t w = s.camera.width;
  Estimator est(s.camera);
  std::vector<uint8_t> mask(s.pixels(), 0);
  const size_t huge = std::numeric_limits<size_t>::max();
  SECTION("background") {
    for (size_t stride : {size_t{0}, w - 1, huge, huge / 2 + 1}) {
      INFO("stride " << stride);
      CHECK(artseg_set_background(est.e, s.background.data(), stride) == ARTSEG_ERR_INVALID_ARGUMENT);
    }
    // A refused background is no background.
    CHECK(push(est.e, s, 0, s.keypoints[0].data()) == ARTSEG_ERR_WRONG_CALL_ORDER);
  }
  SECTION("frame depth and person mask") {
    REQUIRE(artseg_set_background(est.e, s.background.data(), w) == ARTSEG_OK);
    for (size_t stride : {size_t{0}, w - 1, huge, huge / 2 + 1}) {
      INFO("stride " << stride);
      CHECK(artseg_push_frame(est.e, s.depth[0].data(), stride, s.keypoints[0].data(), nullptr, 0, 0) ==
            ARTSEG_ERR_INVALID_ARGUMENT);
      CHECK(artseg_push_frame(est.e, s.depth[0].data(), w, s.keypoints[0].data(), mask.data(), stride, 0) ==
            ARTSEG_ERR_INVALID_ARGUMENT);
    }
    CHECK(artseg_frame_count(est.e) == 0);  // refused frames are not counted
    // Without a mask its stride is not read.
    CHECK(artseg_push_frame(est.e, s.depth[0].data(), w, s.keypoints[0].data(), nullptr, 0, 0) == ARTSEG_OK);
  }
  SECTION("masks out, after a successful estimate") {
    REQUIRE(artseg_set_background(est.e, s.background.data(), w) == ARTSEG_OK);
    for (size_t k = 0; k < s.depth.size(); ++k) REQUIRE(push(est.e, s, k, s.keypoints[k].data()) == ARTSEG_OK);
    artseg_result_t result;
    REQUIRE(artseg_estimate(est.e, &result) == ARTSEG_OK);
    for (size_t stride : {size_t{0}, w - 1, huge, huge / 2 + 1}) {
      INFO("stride " << stride);
      CHECK(artseg_frame_mask(est.e, 0, mask.data(), stride) == ARTSEG_ERR_INVALID_ARGUMENT);
      CHECK(artseg_mask_from_depth(est.e, s.depth[1].data(), stride, nullptr, 0, 0.1, mask.data(), w) ==
            ARTSEG_ERR_INVALID_ARGUMENT);
      CHECK(artseg_mask_from_depth(est.e, s.depth[1].data(), w, mask.data(), stride, 0.1, mask.data(), w) ==
            ARTSEG_ERR_INVALID_ARGUMENT);
      CHECK(artseg_mask_from_depth(est.e, s.depth[1].data(), w, nullptr, 0, 0.1, mask.data(), stride) ==
            ARTSEG_ERR_INVALID_ARGUMENT);
    }
    CHECK(artseg_frame_mask(est.e, 0, mask.data(), w) == ARTSEG_OK);
  }
}

// ---------------------------------------------------------------------------
// Rows: all-zero depth; depth at the uint16 limit.
// ---------------------------------------------------------------------------
TEST_CASE("all-zero depth") {
  const Stream s(6);
  const std::vector<uint16_t> zeros(s.pixels(), 0);
  artseg_result_t result;
  SECTION("in every frame: no hand depth, so no hand") {
    Estimator est(s.camera);
    REQUIRE(artseg_set_background(est.e, s.background.data(), s.camera.width) == ARTSEG_OK);
    for (size_t k = 0; k < s.depth.size(); ++k) {
      REQUIRE(artseg_push_frame(est.e, zeros.data(), s.camera.width, s.keypoints[k].data(), nullptr, 0, 0) ==
              ARTSEG_OK);
    }
    CHECK(artseg_estimate(est.e, &result) == ARTSEG_ERR_NO_HAND);
  }
  SECTION("in the background only: nothing to segment the part from") {
    // The frames align with each other, but the part is segmented in the
    // background's cloud, which is empty.
    Estimator est(s.camera);
    REQUIRE(artseg_set_background(est.e, zeros.data(), s.camera.width) == ARTSEG_OK);
    for (size_t k = 0; k < s.depth.size(); ++k) REQUIRE(push(est.e, s, k, s.keypoints[k].data()) == ARTSEG_OK);
    CHECK(artseg_estimate(est.e, &result) == ARTSEG_ERR_NO_SEGMENTATION);
    CHECK(result.type == ARTSEG_JOINT_UNKNOWN);
  }
}

TEST_CASE("depth at the uint16 limit (65535 counts = 65 m, beyond max_depth_m) is no measurement") {
  const Stream s(6);
  const std::vector<uint16_t> far(s.pixels(), 0xFFFF);
  Estimator est(s.camera);
  REQUIRE(artseg_set_background(est.e, far.data(), s.camera.width) == ARTSEG_OK);
  for (size_t k = 0; k < s.depth.size(); ++k) {
    REQUIRE(artseg_push_frame(est.e, far.data(), s.camera.width, s.keypoints[k].data(), nullptr, 0, 0) ==
            ARTSEG_OK);
  }
  artseg_result_t result;
  CHECK(artseg_estimate(est.e, &result) == ARTSEG_ERR_NO_HAND);
}

// ---------------------------------------------------------------------------
// Rows: NaN / Inf / negative keypoints and confidences; keypoints outside the image.
// A keypoint that is not finite, has confidence <= keypoint_min_confidence or
// lies outside the image is "not detected" (it never becomes a 3D point).
// ---------------------------------------------------------------------------
TEST_CASE("keypoints: NaN, infinite, negative, outside the image") {
  const Stream s(8);
  using Uvc = std::vector<float>;
  const auto every = [](float value, int component) {
    return [=](Uvc& uvc, size_t) {
      for (size_t k = 0; k < uvc.size(); k += 3) uvc[k + static_cast<size_t>(component)] = value;
    };
  };
  SECTION("all coordinates NaN: no hand") { CHECK(estimate_with_spoiled_keypoints(s, every(kNanF, 0)) == ARTSEG_ERR_NO_HAND); }
  SECTION("all v +Inf: no hand") { CHECK(estimate_with_spoiled_keypoints(s, every(kInfF, 1)) == ARTSEG_ERR_NO_HAND); }
  SECTION("all u -Inf: no hand") { CHECK(estimate_with_spoiled_keypoints(s, every(-kInfF, 0)) == ARTSEG_ERR_NO_HAND); }
  SECTION("all u negative: outside the image, no hand") {
    CHECK(estimate_with_spoiled_keypoints(s, every(-3.0f, 0)) == ARTSEG_ERR_NO_HAND);
  }
  SECTION("all v past the last row: outside the image, no hand") {
    CHECK(estimate_with_spoiled_keypoints(s, every(static_cast<float>(s.camera.height), 1)) == ARTSEG_ERR_NO_HAND);
  }
  SECTION("huge coordinates (1e30): outside the image, no hand") {
    CHECK(estimate_with_spoiled_keypoints(s, every(1e30f, 0)) == ARTSEG_ERR_NO_HAND);
  }
  SECTION("all confidences NaN: no hand") { CHECK(estimate_with_spoiled_keypoints(s, every(kNanF, 2)) == ARTSEG_ERR_NO_HAND); }
  SECTION("all confidences +Inf: no hand") { CHECK(estimate_with_spoiled_keypoints(s, every(kInfF, 2)) == ARTSEG_ERR_NO_HAND); }
  SECTION("all confidences negative: no hand") { CHECK(estimate_with_spoiled_keypoints(s, every(-0.8f, 2)) == ARTSEG_ERR_NO_HAND); }
  SECTION("all confidences zero (OpenPose's 'not detected'): no hand") {
    CHECK(estimate_with_spoiled_keypoints(s, every(0.0f, 2)) == ARTSEG_ERR_NO_HAND);
  }
  SECTION("a few bad keypoints per frame are dropped; the rest still give the answer") {
    const auto few_bad = [](Uvc& uvc, size_t frame) {
      const float bad[] = {kNanF, kInfF, -5.0f, 1e30f};
      uvc[0] = bad[frame % 4];                 // wrist u
      uvc[3 * 4 + 1] = bad[(frame + 1) % 4];   // thumb tip v
      uvc[3 * 8 + 2] = bad[(frame + 2) % 4];   // index tip confidence
      uvc[3 * 20 + 2] = -1.0f;                 // pinky tip: negative confidence
    };
    CHECK(estimate_with_spoiled_keypoints(s, few_bad) == ARTSEG_OK);
  }
}

// ---------------------------------------------------------------------------
// Rows: call order, too few frames, a hand that never moves, a hand never detected.
// ---------------------------------------------------------------------------
TEST_CASE("call order: frames and estimates before a background are wrong_call_order") {
  const Stream s(3);
  Estimator est(s.camera);
  artseg_result_t result;
  double state = 0.0;
  std::vector<uint8_t> mask(s.pixels());
  CHECK(push(est.e, s, 0, s.keypoints[0].data()) == ARTSEG_ERR_WRONG_CALL_ORDER);
  CHECK(artseg_frame_count(est.e) == 0);
  CHECK(artseg_estimate(est.e, &result) == ARTSEG_ERR_WRONG_CALL_ORDER);
  CHECK(result.type == ARTSEG_JOINT_UNKNOWN);
  // No estimate yet: states and masks are wrong_call_order too.
  CHECK(artseg_frame_state(est.e, 0, &state) == ARTSEG_ERR_WRONG_CALL_ORDER);
  CHECK(artseg_frame_mask(est.e, 0, mask.data(), s.camera.width) == ARTSEG_ERR_WRONG_CALL_ORDER);
  CHECK(artseg_mask_from_depth(est.e, s.depth[0].data(), s.camera.width, nullptr, 0, 0.0, mask.data(),
                               s.camera.width) == ARTSEG_ERR_WRONG_CALL_ORDER);
}

TEST_CASE("estimate before enough frames is too_few_frames, then ok once there are enough") {
  const Stream s(6);
  artseg_config_t config;
  artseg_config_default(&config);
  config.min_frames = 4;
  Estimator est(s.camera, &config);
  REQUIRE(artseg_set_background(est.e, s.background.data(), s.camera.width) == ARTSEG_OK);
  artseg_result_t result;
  CHECK(artseg_estimate(est.e, &result) == ARTSEG_ERR_TOO_FEW_FRAMES);  // none
  for (size_t k = 0; k < 3; ++k) {
    REQUIRE(push(est.e, s, k, s.keypoints[k].data()) == ARTSEG_OK);
    CHECK(artseg_estimate(est.e, &result) == ARTSEG_ERR_TOO_FEW_FRAMES);
  }
  for (size_t k = 3; k < s.depth.size(); ++k) REQUIRE(push(est.e, s, k, s.keypoints[k].data()) == ARTSEG_OK);
  CHECK(artseg_estimate(est.e, &result) == ARTSEG_OK);
  CHECK(result.type == ARTSEG_JOINT_REVOLUTE);
}

TEST_CASE("a hand that never moves is degenerate_motion") {
  const Stream s(2);
  Estimator est(s.camera);
  REQUIRE(artseg_set_background(est.e, s.background.data(), s.camera.width) == ARTSEG_OK);
  for (int f = 0; f < 12; ++f) REQUIRE(push(est.e, s, 0, s.keypoints[0].data()) == ARTSEG_OK);
  artseg_result_t result;
  CHECK(artseg_estimate(est.e, &result) == ARTSEG_ERR_DEGENERATE_MOTION);
  CHECK(result.type == ARTSEG_JOINT_UNKNOWN);
  double state = 0.0;
  CHECK(artseg_frame_state(est.e, 0, &state) == ARTSEG_ERR_WRONG_CALL_ORDER);  // no solution
}

TEST_CASE("a hand never detected is no_hand, however many frames") {
  const Stream s(8);
  Estimator est(s.camera);
  REQUIRE(artseg_set_background(est.e, s.background.data(), s.camera.width) == ARTSEG_OK);
  for (int round = 0; round < 5; ++round) {
    for (size_t k = 0; k < s.depth.size(); ++k) REQUIRE(push(est.e, s, k, nullptr) == ARTSEG_OK);
  }
  CHECK(artseg_frame_count(est.e) == 40);
  artseg_result_t result;
  CHECK(artseg_estimate(est.e, &result) == ARTSEG_ERR_NO_HAND);
}

TEST_CASE("a hand detected in fewer than min_frames frames is no_hand") {
  const Stream s(8);
  Estimator est(s.camera);
  REQUIRE(artseg_set_background(est.e, s.background.data(), s.camera.width) == ARTSEG_OK);
  for (size_t k = 0; k < s.depth.size(); ++k) {
    REQUIRE(push(est.e, s, k, k < 2 ? s.keypoints[k].data() : nullptr) == ARTSEG_OK);
  }
  artseg_result_t result;
  CHECK(artseg_estimate(est.e, &result) == ARTSEG_ERR_NO_HAND);
}

// ---------------------------------------------------------------------------
// Row: a person mask of the wrong size. The API takes no mask size, only its
// stride: a stride below the width is refused (see the stride case); a mask of
// the image's size with any content is accepted.
// ---------------------------------------------------------------------------
TEST_CASE("person masks: a narrower stride is refused, any content of the right size is accepted") {
  const Stream s(6);
  const size_t w = s.camera.width;
  Estimator est(s.camera);
  REQUIRE(artseg_set_background(est.e, s.background.data(), w) == ARTSEG_OK);
  std::vector<uint8_t> narrow(s.pixels(), 255);
  CHECK(artseg_push_frame(est.e, s.depth[0].data(), w, s.keypoints[0].data(), narrow.data(), w / 2, 0) ==
        ARTSEG_ERR_INVALID_ARGUMENT);
  // Everything marked person: every frame loses its dynamic points; no segmentation.
  const std::vector<uint8_t> everyone(s.pixels(), 1);
  for (size_t k = 0; k < s.depth.size(); ++k) {
    REQUIRE(artseg_push_frame(est.e, s.depth[k].data(), w, s.keypoints[k].data(), everyone.data(), w, 0) ==
            ARTSEG_OK);
  }
  artseg_result_t result;
  const artseg_status status = artseg_estimate(est.e, &result);
  INFO("status " << artseg_status_name(status));
  CHECK((status == ARTSEG_ERR_NOT_CONVERGED || status == ARTSEG_ERR_NO_SEGMENTATION));
}

// ---------------------------------------------------------------------------
// Row: a buffer smaller than artseg_memory_required.
// ---------------------------------------------------------------------------
TEST_CASE("a caller buffer smaller than artseg_memory_required is buffer_too_small") {
  const artseg_camera_t camera = artseg::test::to_c_camera(small_pinhole());
  const size_t needed = artseg_memory_required(nullptr, &camera);
  REQUIRE(needed > 0);
  std::vector<unsigned char> buffer(needed + 64);
  artseg_estimator* e = nullptr;
  for (size_t bytes : {size_t{0}, size_t{1}, needed / 2, needed - 1}) {
    INFO("bytes " << bytes);
    CHECK(artseg_create(nullptr, &camera, buffer.data(), bytes, &e) == ARTSEG_ERR_BUFFER_TOO_SMALL);
    CHECK(e == nullptr);
  }
  // Exactly the size works at any alignment of the start.
  for (size_t offset : {size_t{0}, size_t{1}, size_t{7}, size_t{63}}) {
    INFO("offset " << offset);
    REQUIRE(artseg_create(nullptr, &camera, buffer.data() + offset, needed, &e) == ARTSEG_OK);
    artseg_destroy(e);
  }
  // The size depends on the config: a bigger config needs more than the default's buffer.
  artseg_config_t config;
  artseg_config_default(&config);
  config.max_points_per_frame *= 2;
  CHECK(artseg_memory_required(&config, &camera) > needed);
  CHECK(artseg_create(&config, &camera, buffer.data(), needed, &e) == ARTSEG_ERR_BUFFER_TOO_SMALL);
}

// ---------------------------------------------------------------------------
// Row: out-of-range config values, every field, each named in the message.
// ---------------------------------------------------------------------------
namespace {

struct Spoil {
  const char* field;
  void (*apply)(artseg_config_t&);
};

#define ARTSEG_SPOIL(field_name, value) \
  Spoil { #field_name, [](artseg_config_t& c) { c.field_name = value; } }

// One spoiled value per row; fields appear more than once for both ends of their range.
const Spoil kSpoils[] = {
    ARTSEG_SPOIL(ransac_iterations, 0u),
    ARTSEG_SPOIL(ransac_iterations, 100001u),
    ARTSEG_SPOIL(ransac_inlier_distance_m, 0.0),
    ARTSEG_SPOIL(ransac_inlier_distance_m, kNan),
    ARTSEG_SPOIL(ransac_stop_inlier_fraction, 1.01),
    ARTSEG_SPOIL(circle_loss_scale_m, -0.01),
    ARTSEG_SPOIL(line_loss_scale_m, kInf),
    ARTSEG_SPOIL(revolute_min_swept_angle_rad, 3.2),
    ARTSEG_SPOIL(revolute_max_radius_m, kNan),
    ARTSEG_SPOIL(revolute_min_radius_m, 0.0),
    ARTSEG_SPOIL(revolute_min_radius_m, 1.6),  // above revolute_max_radius_m
    ARTSEG_SPOIL(min_motion_m, 0.0),
    ARTSEG_SPOIL(revolute_bow_scale_m, -1.0),
    ARTSEG_SPOIL(revolute_min_log_odds, 101.0),
    ARTSEG_SPOIL(max_frames, 1u),
    ARTSEG_SPOIL(max_frames, 16u),
    ARTSEG_SPOIL(max_points_per_frame, 99u),
    ARTSEG_SPOIL(max_points_per_frame, 1000001u),
    ARTSEG_SPOIL(max_queries_per_frame, 7u),
    ARTSEG_SPOIL(max_frame_records, 15u),
    ARTSEG_SPOIL(max_frame_records, UINT32_MAX),
    ARTSEG_SPOIL(cloud_voxel_m, 0.0),
    ARTSEG_SPOIL(cloud_voxel_m, 1e-300),  // below 1 mm (0 as a float: infinite voxel keys)
    ARTSEG_SPOIL(query_voxel_m, kNan),
    ARTSEG_SPOIL(query_voxel_m, 0.0009),
    ARTSEG_SPOIL(roi_radius_m, -1.0),
    ARTSEG_SPOIL(min_depth_m, 0.0),
    ARTSEG_SPOIL(min_depth_m, 5.0),  // above max_depth_m
    ARTSEG_SPOIL(max_depth_m, kInf),
    ARTSEG_SPOIL(static_min_threshold_m, 0.0),
    ARTSEG_SPOIL(static_sigma_factor, kNan),
    ARTSEG_SPOIL(person_grow_px, 65u),
    ARTSEG_SPOIL(normal_half_window_px, 0u),
    ARTSEG_SPOIL(normal_max_depth_change, -0.1),
    ARTSEG_SPOIL(keypoint_min_confidence, 0.0),
    ARTSEG_SPOIL(keypoint_min_confidence, kNan),
    ARTSEG_SPOIL(hand_min_keypoints, 0u),
    ARTSEG_SPOIL(hand_min_keypoints, 22u),
    ARTSEG_SPOIL(hand_depth_window_px, 8u),
    ARTSEG_SPOIL(hand_weight_c_m, 0.0),
    ARTSEG_SPOIL(icp_iterations, 0u),
    ARTSEG_SPOIL(icp_gate_start_m, kNan),
    ARTSEG_SPOIL(icp_gate_end_m, -0.05),
    ARTSEG_SPOIL(icp_local_iterations, 1001u),
    ARTSEG_SPOIL(icp_loss_scale_m, 0.0),
    ARTSEG_SPOIL(lm_iterations, 0u),
    ARTSEG_SPOIL(icp_lm_cost_tolerance, -1e-6),
    ARTSEG_SPOIL(icp_lm_cost_tolerance, kNan),
    ARTSEG_SPOIL(icp_lm_cost_tolerance, 0.6),
    ARTSEG_SPOIL(point_to_plane, 2u),
    ARTSEG_SPOIL(segment_tau_first_m, 0.0),
    ARTSEG_SPOIL(segment_tau_m, kInf),
    ARTSEG_SPOIL(segment_grazing_dot, 1.5),
    ARTSEG_SPOIL(segment_normal_dot, kNan),
    ARTSEG_SPOIL(cluster_tolerance_m, 0.0),
    ARTSEG_SPOIL(cluster_min_points, 0u),
    ARTSEG_SPOIL(cluster_attach_m, -1.0),
    ARTSEG_SPOIL(refine_rounds, 11u),
    ARTSEG_SPOIL(refine_lambda, -0.01),
    ARTSEG_SPOIL(refine_lambda, kNan),
    ARTSEG_SPOIL(refine_gate_start_m, 0.0),
    ARTSEG_SPOIL(refine_gate_end_m, kNan),
    ARTSEG_SPOIL(refine_iterations, 0u),
    ARTSEG_SPOIL(refine_max_points, 9u),
    ARTSEG_SPOIL(hand_loss_scale_m, 0.0),
    ARTSEG_SPOIL(type_depth_check_max_confidence, 0.49),
    ARTSEG_SPOIL(type_revolute_cost_ratio, 0.0),
    ARTSEG_SPOIL(hand_jump_gate_m, kNan),
    ARTSEG_SPOIL(min_frames, 1u),
    ARTSEG_SPOIL(min_frames, 16u),
};

#undef ARTSEG_SPOIL

}  // namespace

TEST_CASE("out-of-range config values: invalid_config everywhere, the message names the field") {
  const artseg_camera_t camera = artseg::test::to_c_camera(small_pinhole());
  const double points[9] = {0, 0, 1, 0.1, 0, 1, 0.2, 0, 1};
  for (const Spoil& spoil : kSpoils) {
    artseg_config_t config;
    artseg_config_default(&config);
    spoil.apply(config);
    artseg_status status = ARTSEG_OK;
    const std::string message = config_message(config, status);
    INFO(spoil.field << ": \"" << message << "\"");
    CHECK(status == ARTSEG_ERR_INVALID_CONFIG);
    CHECK(message.find(spoil.field) != std::string::npos);
    CHECK(artseg_memory_required(&config, &camera) == 0);
    artseg_estimator* e = nullptr;
    CHECK(artseg_create(&config, &camera, nullptr, 0, &e) == ARTSEG_ERR_INVALID_CONFIG);
    CHECK(e == nullptr);
    artseg_track_fit_t fit;
    CHECK(artseg_fit_track(&config, points, 3, nullptr, &fit) == ARTSEG_ERR_INVALID_CONFIG);
  }
}

TEST_CASE("a config whose min_frames exceeds max_frames could never estimate: invalid_config") {
  artseg_config_t config;
  artseg_config_default(&config);
  config.max_frames = 4;
  config.min_frames = 5;
  artseg_status status = ARTSEG_OK;
  const std::string message = config_message(config, status);
  INFO(message);
  CHECK(status == ARTSEG_ERR_INVALID_CONFIG);
  CHECK(message.find("min_frames") != std::string::npos);
  CHECK(message.find("max_frames") != std::string::npos);
  config.min_frames = 4;
  CHECK(config_message(config, status).empty());
  CHECK(status == ARTSEG_OK);
}

// ---------------------------------------------------------------------------
// Rows of the other state arguments: frame indices, mask states.
// ---------------------------------------------------------------------------
TEST_CASE("frame indices past the stream and non-finite mask states") {
  const Stream s(6);
  const size_t w = s.camera.width;
  Estimator est(s.camera);
  REQUIRE(artseg_set_background(est.e, s.background.data(), w) == ARTSEG_OK);
  for (size_t k = 0; k < s.depth.size(); ++k) REQUIRE(push(est.e, s, k, s.keypoints[k].data()) == ARTSEG_OK);
  artseg_result_t result;
  REQUIRE(artseg_estimate(est.e, &result) == ARTSEG_OK);
  double state = 0.0;
  std::vector<uint8_t> mask(s.pixels());
  for (size_t index : {s.depth.size(), std::numeric_limits<size_t>::max()}) {
    CHECK(artseg_frame_state(est.e, index, &state) == ARTSEG_ERR_INVALID_ARGUMENT);
    CHECK(artseg_frame_mask(est.e, index, mask.data(), w) == ARTSEG_ERR_INVALID_ARGUMENT);
  }
  for (double bad : {kNan, kInf, -kInf}) {
    CHECK(artseg_mask_from_depth(est.e, s.depth[1].data(), w, nullptr, 0, bad, mask.data(), w) ==
          ARTSEG_ERR_NON_FINITE_INPUT);
  }
  // A finite but absurd state (1e30 rad or m) is a mask, not a crash.
  CHECK(artseg_mask_from_depth(est.e, s.depth[1].data(), w, nullptr, 0, 1e30, mask.data(), w) == ARTSEG_OK);
}

TEST_CASE("trajectory fit: NaN, infinite, too few and motionless points") {
  artseg_track_fit_t fit;
  std::vector<double> points;
  for (int k = 0; k < 20; ++k) {
    points.insert(points.end(), {0.01 * k, 0.0, 1.5});
  }
  CHECK(artseg_fit_track(nullptr, points.data(), 20, nullptr, &fit) == ARTSEG_OK);
  CHECK(artseg_fit_track(nullptr, nullptr, 0, nullptr, &fit) == ARTSEG_ERR_TOO_FEW_POINTS);
  CHECK(artseg_fit_track(nullptr, points.data(), 2, nullptr, &fit) == ARTSEG_ERR_TOO_FEW_POINTS);
  for (double bad : {kNan, kInf, -kInf}) {
    std::vector<double> spoiled = points;
    spoiled[31] = bad;
    CHECK(artseg_fit_track(nullptr, spoiled.data(), 20, nullptr, &fit) == ARTSEG_ERR_NON_FINITE_INPUT);
    CHECK(fit.type == ARTSEG_JOINT_UNKNOWN);
  }
  const std::vector<double> still(60, 1.0);
  CHECK(artseg_fit_track(nullptr, still.data(), 20, nullptr, &fit) == ARTSEG_ERR_DEGENERATE_MOTION);
}

// ---------------------------------------------------------------------------
// Row: every config field at the extremes its range allows. A config that
// artseg_config_validate() accepts must never give a crash, a NaN or a
// result that breaks the header's promises (a fuzzed icp_loss_scale_m of
// 1e-207 did: its square is 0 in double). One field at a time, at the
// smallest and largest value of a logarithmic sweep the validator accepts,
// the rest at defaults made cheap (the fuzz harness's bounds); the door is
// rendered on a 48 x 36 camera, where it is segmented.
// ---------------------------------------------------------------------------
namespace {

struct DoubleField {
  const char* name;
  double artseg_config_t::*member;
};
struct CountField {
  const char* name;
  uint32_t artseg_config_t::*member;
  bool costly;  // its largest value makes an estimate slow or big: only the smallest is run
};

#define ARTSEG_DOUBLE(f) DoubleField{#f, &artseg_config_t::f}
#define ARTSEG_COUNT(f, costly) CountField{#f, &artseg_config_t::f, costly}

const DoubleField kDoubleFields[] = {
    ARTSEG_DOUBLE(ransac_inlier_distance_m), ARTSEG_DOUBLE(ransac_stop_inlier_fraction),
    ARTSEG_DOUBLE(circle_loss_scale_m), ARTSEG_DOUBLE(line_loss_scale_m),
    ARTSEG_DOUBLE(revolute_min_swept_angle_rad), ARTSEG_DOUBLE(revolute_max_radius_m),
    ARTSEG_DOUBLE(revolute_min_radius_m), ARTSEG_DOUBLE(min_motion_m), ARTSEG_DOUBLE(revolute_bow_scale_m),
    ARTSEG_DOUBLE(revolute_min_log_odds), ARTSEG_DOUBLE(cloud_voxel_m), ARTSEG_DOUBLE(query_voxel_m),
    ARTSEG_DOUBLE(roi_radius_m), ARTSEG_DOUBLE(min_depth_m), ARTSEG_DOUBLE(max_depth_m),
    ARTSEG_DOUBLE(static_min_threshold_m), ARTSEG_DOUBLE(static_sigma_factor),
    ARTSEG_DOUBLE(normal_max_depth_change), ARTSEG_DOUBLE(keypoint_min_confidence),
    ARTSEG_DOUBLE(hand_weight_c_m), ARTSEG_DOUBLE(icp_gate_start_m), ARTSEG_DOUBLE(icp_gate_end_m),
    ARTSEG_DOUBLE(icp_loss_scale_m), ARTSEG_DOUBLE(icp_lm_cost_tolerance), ARTSEG_DOUBLE(segment_tau_first_m),
    ARTSEG_DOUBLE(segment_tau_m), ARTSEG_DOUBLE(segment_grazing_dot), ARTSEG_DOUBLE(segment_normal_dot),
    ARTSEG_DOUBLE(cluster_tolerance_m), ARTSEG_DOUBLE(cluster_attach_m), ARTSEG_DOUBLE(refine_lambda),
    ARTSEG_DOUBLE(refine_gate_start_m), ARTSEG_DOUBLE(refine_gate_end_m), ARTSEG_DOUBLE(hand_loss_scale_m),
    ARTSEG_DOUBLE(type_depth_check_max_confidence), ARTSEG_DOUBLE(type_revolute_cost_ratio),
    ARTSEG_DOUBLE(hand_jump_gate_m),
};

const CountField kCountFields[] = {
    ARTSEG_COUNT(ransac_iterations, true), ARTSEG_COUNT(max_frames, false),
    ARTSEG_COUNT(max_points_per_frame, true), ARTSEG_COUNT(max_queries_per_frame, true),
    ARTSEG_COUNT(max_frame_records, true), ARTSEG_COUNT(person_grow_px, false),
    ARTSEG_COUNT(normal_half_window_px, false), ARTSEG_COUNT(hand_min_keypoints, false),
    ARTSEG_COUNT(hand_depth_window_px, false), ARTSEG_COUNT(icp_iterations, true),
    ARTSEG_COUNT(icp_local_iterations, true), ARTSEG_COUNT(lm_iterations, true),
    ARTSEG_COUNT(point_to_plane, false), ARTSEG_COUNT(cluster_min_points, false),
    ARTSEG_COUNT(refine_rounds, false), ARTSEG_COUNT(refine_iterations, true),
    ARTSEG_COUNT(refine_max_points, true), ARTSEG_COUNT(min_frames, false),
};

#undef ARTSEG_DOUBLE
#undef ARTSEG_COUNT

// The default config with the estimator's costly counts bounded (as fuzz_c_api does).
artseg_config_t cheap_config() {
  artseg_config_t c;
  artseg_config_default(&c);
  c.max_frames = 5;
  c.min_frames = std::min(c.min_frames, c.max_frames);
  c.ransac_iterations = 20;
  c.max_points_per_frame = 160;
  c.max_queries_per_frame = 24;
  c.max_frame_records = 32;
  c.icp_iterations = 3;
  c.icp_local_iterations = 2;
  c.lm_iterations = 3;
  c.refine_iterations = 3;
  c.refine_rounds = 2;
  c.refine_max_points = 128;
  c.cluster_min_points = 8;
  return c;
}

// The smallest and largest accepted values of a sweep (nothing if none is accepted).
template <typename T, typename Set>
std::vector<T> accepted_extremes(const std::vector<T>& sweep, Set set) {
  std::vector<T> accepted;
  for (const T value : sweep) {
    artseg_config_t c = cheap_config();
    set(c, value);
    if (artseg_config_validate(&c, nullptr, 0) == ARTSEG_OK) accepted.push_back(value);
  }
  if (accepted.size() > 2) accepted = {accepted.front(), accepted.back()};
  return accepted;
}

// The door on a 48 x 36 camera: 6 frames opening it by 0.9 rad.
struct SmallDoor {
  artseg::test::MiniScene scene = door();
  artseg_camera_t camera{};
  std::vector<uint16_t> background;
  std::vector<std::vector<uint16_t>> depth;
  std::vector<std::vector<float>> keypoints;
  SmallDoor() {
    scene.camera.width = 48;
    scene.camera.height = 36;
    scene.camera.fx = scene.camera.fy = 28.0 * 48 / 32.0;
    scene.camera.cx = 24.0;
    scene.camera.cy = 18.0;
    camera = artseg::test::to_c_camera(scene.camera);
    std::vector<uint8_t> part;
    scene.render(0.0, background, part);
    for (int k = 0; k < 6; ++k) {
      const double state = 0.9 * k / 5.0;
      depth.emplace_back();
      scene.render(state, depth.back(), part);
      keypoints.push_back(scene.keypoints(state));
    }
  }
};

bool finite3(const double* v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

// The whole call sequence under `config`; every promise of the header checked.
// Returns whether the estimate was OK.
bool check_estimate_contract(const SmallDoor& s, const artseg_config_t& config) {
  artseg_estimator* e = nullptr;
  REQUIRE(artseg_create(&config, &s.camera, nullptr, 0, &e) == ARTSEG_OK);
  REQUIRE(artseg_set_background(e, s.background.data(), s.camera.width) == ARTSEG_OK);
  for (size_t k = 0; k < s.depth.size(); ++k) {
    CHECK(artseg_push_frame(e, s.depth[k].data(), s.camera.width, s.keypoints[k].data(), nullptr, 0,
                            static_cast<double>(k)) == ARTSEG_OK);
  }
  artseg_result_t r;
  const artseg_status status = artseg_estimate(e, &r);
  CHECK(static_cast<int>(status) >= 0);
  CHECK(status < ARTSEG_STATUS_COUNT);
  if (status != ARTSEG_OK) {
    CHECK(r.type == ARTSEG_JOINT_UNKNOWN);
  } else {
    CHECK((r.type == ARTSEG_JOINT_PRISMATIC || r.type == ARTSEG_JOINT_REVOLUTE));
    CHECK(finite3(r.axis_direction));
    CHECK(finite3(r.axis_point));
    const double* d = r.axis_direction;
    CHECK(std::abs(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) - 1.0) < 1e-6);
    CHECK(r.type_confidence >= 0.5);
    CHECK(r.type_confidence <= 1.0);
    CHECK(std::isfinite(r.range[0]));
    CHECK(std::isfinite(r.range[1]));
    CHECK(r.range[0] <= r.range[1]);
    CHECK(std::isfinite(r.residual_m));
    CHECK(r.residual_m >= 0.0);
    CHECK(std::isfinite(r.direction_uncertainty_deg));
    CHECK(std::isfinite(r.point_uncertainty_m));
    CHECK(r.frames_used >= 1);
    CHECK(r.frames_used <= ARTSEG_MAX_FRAMES);
    const size_t w = static_cast<size_t>(s.camera.width);
    std::vector<uint8_t> mask(w * static_cast<size_t>(s.camera.height));
    for (size_t k = 0; k < s.depth.size(); ++k) {
      double state = 0.0;
      const artseg_status st = artseg_frame_state(e, k, &state);
      CHECK((st == ARTSEG_OK || st == ARTSEG_ERR_FRAME_NOT_BUFFERED));
      if (st == ARTSEG_OK) CHECK(std::isfinite(state));
      const artseg_status sm = artseg_mask_from_depth(e, s.depth[k].data(), w, nullptr, 0, 0.5, mask.data(), w);
      CHECK(sm == ARTSEG_OK);
      for (uint8_t m : mask) CHECK((m == 0 || m == 255));
    }
  }
  artseg_destroy(e);
  return status == ARTSEG_OK;
}

}  // namespace

TEST_CASE("every config field at the extremes its range allows: a status, and OK results keep the header's promises") {
  const SmallDoor s;
  {
    INFO("the cheap defaults themselves estimate the door");
    REQUIRE(check_estimate_contract(s, cheap_config()));
  }
  const std::vector<double> sweep = {-1e300, -10.0, -1.0, -0.5, -1e-300, -5e-324, 0.0, 5e-324, 1e-300, 1e-200, 1e-150, 1e-100,
                                     1e-40, 1e-20, 1e-12, 1e-9, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 0.01,
                                     0.1, 0.5, 0.99, 1.0, 3.0, 3.14, 10.0, 100.0, 1e3, 1e6,
                                     1e12, 1e100, 1e300};
  int runs = 0, solved = 0;
  // The cheap config with one field set to each of `values`, checked.
  const auto run_each = [&](const char* name, const auto& values, const auto& set) {
    for (const auto v : values) {
      artseg_config_t c = cheap_config();
      set(c, v);
      INFO(name << " = " << v);
      if (check_estimate_contract(s, c)) ++solved;
      ++runs;
    }
  };
  for (const DoubleField& f : kDoubleFields) {
    const auto set = [&](artseg_config_t& c, double v) { c.*(f.member) = v; };
    const std::vector<double> extremes = accepted_extremes(sweep, set);
    CHECK(!extremes.empty());
    run_each(f.name, extremes, set);
  }
  const std::vector<uint32_t> counts = {0u, 1u, 2u, 3u, 4u, 5u, 7u, 8u, 10u, 15u, 16u, 21u, 22u, 64u, 65u, 100u,
                                        1000u, 100000u, 1000000u, 10000000u, 0xFFFFFFFFu};
  for (const CountField& f : kCountFields) {
    const auto set = [&](artseg_config_t& c, uint32_t v) { c.*(f.member) = v; };
    std::vector<uint32_t> extremes = accepted_extremes(counts, set);
    CHECK(!extremes.empty());
    if (f.costly && extremes.size() == 2) extremes.pop_back();
    run_each(f.name, extremes, set);
  }
  // Most extremes still solve the door (not a test of refusals alone).
  INFO(solved << " of " << runs << " runs solved the door");
  CHECK(runs > 80);
  CHECK(solved > runs / 2);
}
