// Soak (issue #6): a long stream (10,000 frames by default) with an estimate
// every 500 frames, the way a robot would feed the library for minutes. A
// counting allocator (support/counting_allocator.hpp, hence its own
// executable) tracks the heap the library holds: it must never exceed
// artseg_memory_required, and nothing may be allocated after artseg_create.
// Every result must stay valid: finite, a unit axis, the documented statuses.
//
// The stream is a door opened slowly over the whole run, with the faults a
// real detector and camera produce mixed in: frames without a detection,
// NaN keypoints, a frame of zero depth, a detector jump.
//
// Sizes: 10,000 frames (kFullFrames) in native builds (the dev tree); 2,000
// (kReducedFrames) where every frame costs 10-50x more: the sanitize tree
// (ARTSEG_SANITIZED_BUILD) and cross builds run under qemu
// (ARTSEG_EMULATED_BUILD, tests/reliability/CMakeLists.txt), where 10,000
// frames took 511 s. max_frame_records shrinks with the stream (4096 at
// 10,000 frames, 819 at 2,000), so the reduced stream is thinned too.
// ARTSEG_SOAK_FRAMES overrides the frame count (at least 1,000).
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "artseg/artseg.h"
#include "support/counting_allocator.hpp"
#include "support/mini_scene.hpp"

namespace {

constexpr int kFullFrames = 10000;
constexpr int kReducedFrames = 2000;
#if defined(ARTSEG_SANITIZED_BUILD) || defined(ARTSEG_EMULATED_BUILD)
constexpr int kDefaultFrames = kReducedFrames;
#else
constexpr int kDefaultFrames = kFullFrames;
#endif

int soak_frames() {
  const char* text = std::getenv("ARTSEG_SOAK_FRAMES");
  const int frames = text != nullptr ? std::atoi(text) : kDefaultFrames;
  return frames >= 1000 ? frames : 1000;
}

// The default max_frame_records at kFullFrames, scaled down with a shorter stream.
uint32_t frame_records_for(int frames, uint32_t full_stream_records) {
  const long long scaled = static_cast<long long>(full_stream_records) * std::min(frames, kFullFrames) / kFullFrames;
  return static_cast<uint32_t>(std::max(16LL, scaled));
}

}  // namespace

TEST_CASE("soak: a long stream with estimates in between stays within memory_required and valid") {
  artseg::test::MiniScene scene = artseg::test::cabinet_door();
  const artseg_camera_t camera = artseg::test::to_c_camera(scene.camera);
  const size_t w = camera.width;
  const int frames = soak_frames();
  artseg_config_t config;
  artseg_config_default(&config);
  config.max_frame_records = frame_records_for(frames, config.max_frame_records);
  const size_t memory_required = artseg_memory_required(&config, &camera);
  REQUIRE(memory_required > 0);

  // Pre-rendered frames (the renderer allocates; the estimator must not).
  const int distinct = 200;
  const double last_state = 1.0;  // rad, about 57 degrees
  std::vector<std::vector<uint16_t>> depth(distinct);
  std::vector<std::vector<float>> keypoints(distinct);
  std::vector<uint8_t> part;
  std::vector<uint16_t> background;
  scene.render(0.0, background, part);
  for (int k = 0; k < distinct; ++k) {
    const double state = last_state * k / (distinct - 1);
    scene.render(state, depth[static_cast<size_t>(k)], part);
    keypoints[static_cast<size_t>(k)] = scene.keypoints(state);
  }
  const std::vector<uint16_t> zero_depth(w * camera.height, 0);
  const std::vector<float> nan_keypoints(63, std::numeric_limits<float>::quiet_NaN());
  std::vector<float> jumped = keypoints[0];
  for (size_t k = 0; k < jumped.size(); k += 3) jumped[k] += 40.0f;  // 40 px sideways: ~0.9 m at 2 m
  std::vector<uint8_t> mask(w * camera.height);

  artseg::test::start_heap_counting();
  const auto start = std::chrono::steady_clock::now();
  artseg_estimator* e = nullptr;
  REQUIRE(artseg_create(&config, &camera, nullptr, 0, &e) == ARTSEG_OK);
  const long allocations_at_create = artseg::test::heap_counts().allocations;
  REQUIRE(artseg_set_background(e, background.data(), w) == ARTSEG_OK);

  int estimates = 0, estimates_ok = 0, revolute = 0;
  int pushes_failed = 0, bad_results = 0, bad_statuses = 0, bad_states = 0, bad_masks = 0, states_thinned = 0;
  for (int f = 0; f < frames; ++f) {
    const auto k = static_cast<size_t>(static_cast<long long>(f) * distinct / frames);
    const uint16_t* frame_depth = depth[k].data();
    const float* frame_keypoints = keypoints[k].data();
    if (f % 97 == 13) frame_keypoints = nullptr;              // no detection
    if (f % 251 == 7) frame_keypoints = nan_keypoints.data();  // a detector writing NaN
    if (f % 313 == 5) frame_depth = zero_depth.data();        // a dropped depth frame
    if (f % 709 == 3) frame_keypoints = jumped.data();        // a jump to another blob
    if (artseg_push_frame(e, frame_depth, w, frame_keypoints, nullptr, 0, f / 30.0) != ARTSEG_OK) ++pushes_failed;
    if (f % 500 != 499) continue;
    artseg_result_t r;
    const artseg_status status = artseg_estimate(e, &r);
    ++estimates;
    if (status != ARTSEG_OK) {
      // Early on the door has hardly moved: those are the only failures allowed.
      if (status != ARTSEG_ERR_DEGENERATE_MOTION && status != ARTSEG_ERR_NO_SEGMENTATION) ++bad_statuses;
      if (r.type != ARTSEG_JOINT_UNKNOWN) ++bad_results;
      continue;
    }
    ++estimates_ok;
    revolute += r.type == ARTSEG_JOINT_REVOLUTE ? 1 : 0;
    const double* d = r.axis_direction;
    const double norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const bool finite = std::isfinite(r.axis_point[0]) && std::isfinite(r.axis_point[1]) &&
                        std::isfinite(r.axis_point[2]) && std::isfinite(r.range[0]) && std::isfinite(r.range[1]) &&
                        std::isfinite(r.residual_m) && std::isfinite(r.type_confidence);
    if (!finite || !(std::abs(norm - 1.0) < 1e-9) || r.frames_used < 2 || r.frames_used > ARTSEG_MAX_FRAMES ||
        r.range[0] > r.range[1]) {
      ++bad_results;
    }
    // The newest frame's state. Past max_frame_records pushed frames the
    // records are thinned (every 2nd, 4th, ... kept): a thinned-out frame
    // has no state any more and says so.
    double state = 0.0;
    artseg_status state_status = artseg_frame_state(e, static_cast<size_t>(f), &state);
    if (state_status == ARTSEG_ERR_FRAME_NOT_BUFFERED && f >= static_cast<int>(config.max_frame_records)) {
      ++states_thinned;
      // The nearest earlier frame that was kept (at most a record stride back).
      for (int g = f - 1; g >= 0 && g > f - 64 && state_status == ARTSEG_ERR_FRAME_NOT_BUFFERED; --g) {
        state_status = artseg_frame_state(e, static_cast<size_t>(g), &state);
      }
    }
    if (state_status != ARTSEG_OK || !std::isfinite(state)) ++bad_states;
    artseg_status masked = artseg_frame_mask(e, static_cast<size_t>(f), mask.data(), w);
    if (masked == ARTSEG_ERR_FRAME_NOT_BUFFERED) {  // its hand was not detected: hand the frame in again
      masked = artseg_mask_from_depth(e, frame_depth, w, nullptr, 0, state, mask.data(), w);
    }
    if (masked != ARTSEG_OK) ++bad_masks;
  }
  const long allocations_after_create = artseg::test::heap_counts().allocations - allocations_at_create;
  const long long peak = artseg::test::heap_counts().peak_bytes;
  artseg_destroy(e);
  artseg::test::stop_heap_counting();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  WARN("soak: " << frames << " frames (max_frame_records " << config.max_frame_records << "), " << estimates << " estimates (" << estimates_ok << " ok, " << revolute
                << " revolute) in " << seconds << " s; peak library heap " << peak << " B, memory_required "
                << memory_required << " B; allocations after create " << allocations_after_create
                << "; newest-frame states thinned out " << states_thinned);
  CHECK(pushes_failed == 0);
  CHECK(allocations_at_create >= 1);  // the counter saw the estimator's own allocation
  CHECK(allocations_after_create == 0);
  CHECK(peak <= static_cast<long long>(memory_required));
  CHECK(artseg::test::heap_counts().live_bytes == 0);  // destroy freed it all
  CHECK(bad_statuses == 0);
  CHECK(bad_results == 0);
  CHECK(bad_states == 0);
  CHECK(bad_masks == 0);
  // Once the door is open by more than a tenth of its travel, every estimate succeeds.
  CHECK(estimates_ok >= estimates - estimates / 10 - 1);
  CHECK(revolute == estimates_ok);
}
