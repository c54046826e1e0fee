// libFuzzer target: a sequence of C API calls driven by the fuzz bytes: config
// bytes, camera sizes and intrinsics, caller buffers, the call order, strides,
// depth and keypoint values (NaN, infinities, off-image, zero depth), states.
// Every call must return a status in range; results must be what the header
// promises (finite, unit axis, UNKNOWN on failure). Frames come from the mini
// scene's ray caster on a 48 x 36 camera (any size up to 64 x 48 when the
// bytes say so), where the door is segmented, so estimates really succeed and
// the per-frame state, mask and mask_from_depth calls are fuzzed on a solved
// estimator too.
//
// Speed (one core, fuzz build: ASan + UBSan + coverage at -O1): the bytes
// choose the same calls as before, but each one is cheap: the estimator's
// iteration and point counts are bounded (fuzz_config), renders are cached per
// camera and state (states are read in 0.01 steps), huge cameras (which
// would overflow the size arithmetic) stop after memory_required and a
// refused create, and the caller buffer is one allocation per process
// (the bytes outside the part handed over are poisoned under ASan).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <utility>
#include <vector>

#include "artseg/artseg.h"
#include "support/mini_scene.hpp"
#include "support/reversed_tasks.hpp"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ARTSEG_FUZZ_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define ARTSEG_FUZZ_ASAN 1
#endif
#if defined(ARTSEG_FUZZ_ASAN)
#include <sanitizer/asan_interface.h>
#define ARTSEG_POISON(p, n) ASAN_POISON_MEMORY_REGION(p, n)
#define ARTSEG_UNPOISON(p, n) ASAN_UNPOISON_MEMORY_REGION(p, n)
#else
#define ARTSEG_POISON(p, n) ((void)(p), (void)(n))
#define ARTSEG_UNPOISON(p, n) ((void)(p), (void)(n))
#endif

namespace {

// The fuzz bytes, read front to back; zeros once they run out.
class Bytes {
 public:
  Bytes(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  bool empty() const { return size_ == 0; }
  uint8_t u8() {
    if (size_ == 0) return 0;
    --size_;
    return *data_++;
  }
  uint16_t u16() { return static_cast<uint16_t>(u8() | (u8() << 8)); }
  double unit() { return u16() / 65535.0; }
  // A joint state in [-0.1, 1.1] in steps of 0.01 (so renders can be cached):
  // step k = round(unit * 120), state = k / 100 - 0.1.
  int state_step() { return static_cast<int>(std::lround(unit() * kStateSteps)); }
  static constexpr int kStateSteps = 120;
  // A float that is often special.
  float special_float() {
    static constexpr float kSpecials[] = {std::numeric_limits<float>::quiet_NaN(),
                                          std::numeric_limits<float>::infinity(),
                                          -std::numeric_limits<float>::infinity(),
                                          -1.0f, 0.0f, 1e30f, -1e30f, 1e-40f, 0.5f, 31.4f, 31.6f, 32.0f,
                                          23.5f, 24.0f, std::numeric_limits<float>::max(), 1.0f};
    return kSpecials[u8() % (sizeof kSpecials / sizeof kSpecials[0])];
  }
  double special_double() {
    static constexpr double kSpecials[] = {std::numeric_limits<double>::quiet_NaN(),
                                           std::numeric_limits<double>::infinity(),
                                           -std::numeric_limits<double>::infinity(),
                                           -1.0, 0.0, 1e300, -1e300, 1e-310, 0.5, 16.0, 28.0, 1e6};
    return kSpecials[u8() % (sizeof kSpecials / sizeof kSpecials[0])];
  }

 private:
  const uint8_t* data_;
  size_t size_;
};

// Frames buffered by the estimator under test (max_frames is bounded to it).
constexpr uint32_t kMaxFrames = 5;
// Calls after create per input (each reads its own bytes; fewer when they run out),
// and of those, estimates that run (an estimate takes ~100 ms here, the
// other calls ~1-10 ms: an input of 30 estimates took 15 s and timed out;
// later estimate calls are skipped).
constexpr int kMaxCalls = 32;
constexpr int kMaxEstimates = 4;
// The default camera (the door is segmented at this size) and the largest one
// that gets frames; larger ones only go through memory_required and create.
constexpr int kWidth = 48, kHeight = 36;
constexpr int kMaxWidth = 64, kMaxHeight = 48;
// Image sides for the size-arithmetic probe: refused (0 is drawn elsewhere,
// > 16384), the largest accepted, and sizes whose products are large.
constexpr uint32_t kProbeSides[] = {0xFFFFFFFFu, 16385, 16384, 16383, 65536, 0x80000000u, 1, 4096};
// Above this, create gets a small caller buffer (and must refuse it): a
// fuzz input never allocates what a 16384 x 16384 camera needs.
constexpr size_t kMaxCreateBytes = size_t{64} << 20;

double state_of(int step) { return step / 100.0 - 0.1; }
constexpr int kBackgroundStep = 10;  // state 0: the door closed

void require(bool ok) {
  if (!ok) std::abort();
}

void require_status(artseg_status s) { require(static_cast<int>(s) >= 0 && s < ARTSEG_STATUS_COUNT); }

bool finite3(const double* v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

void check_result(artseg_status status, const artseg_result_t& r) {
  require_status(status);
  if (status != ARTSEG_OK) {
    require(r.type == ARTSEG_JOINT_UNKNOWN);
    return;
  }
  require(r.type == ARTSEG_JOINT_PRISMATIC || r.type == ARTSEG_JOINT_REVOLUTE);
  require(finite3(r.axis_direction) && finite3(r.axis_point));
  const double* d = r.axis_direction;
  require(std::abs(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) - 1.0) < 1e-6);
  require(r.type_confidence >= 0.5 && r.type_confidence <= 1.0);
  require(std::isfinite(r.range[0]) && std::isfinite(r.range[1]) && r.range[0] <= r.range[1]);
  require(std::isfinite(r.residual_m) && r.residual_m >= 0.0);
  require(r.frames_used >= 1 && r.frames_used <= ARTSEG_MAX_FRAMES);
  for (uint32_t k = 1; k < r.frames_used; ++k) require(r.frames_used_index[k] > r.frames_used_index[k - 1]);
}

// The config: defaults with a few raw byte writes anywhere in the struct.
// Validation sees them all; the estimator then gets the expensive counts
// bounded so one input stays fast.
artseg_config_t fuzz_config(Bytes& in, bool& valid) {
  artseg_config_t config;
  artseg_config_default(&config);
  const int writes = in.u8() % 6;
  for (int k = 0; k < writes; ++k) {
    const size_t offset = in.u16() % sizeof config;
    unsigned char* bytes = reinterpret_cast<unsigned char*>(&config);
    bytes[offset] = in.u8();
  }
  char message[64];
  const size_t message_size = in.u8() % (sizeof message + 1);
  const artseg_status status = artseg_config_validate(&config, message_size > 0 ? message : nullptr, message_size);
  require(status == ARTSEG_OK || status == ARTSEG_ERR_INVALID_CONFIG);
  if (message_size > 0) require(std::memchr(message, '\0', message_size) != nullptr);
  if (status == ARTSEG_OK) require(message_size == 0 || message[0] == '\0');
  valid = status == ARTSEG_OK;
  if (!valid) return config;  // the estimator must refuse it too
  // The estimator's work grows with these counts; bounded, one input takes
  // milliseconds, not seconds, and every stage still runs (the alignment's
  // local and global phases, refinement, buffer eviction, record thinning).
  const auto at_most = [](uint32_t& count, uint32_t bound) { count = std::min(count, bound); };
  at_most(config.max_frames, kMaxFrames);
  at_most(config.min_frames, config.max_frames);
  at_most(config.ransac_iterations, 20);
  at_most(config.max_points_per_frame, 160);
  at_most(config.max_queries_per_frame, 24);
  at_most(config.max_frame_records, 32);
  at_most(config.icp_iterations, 3);
  at_most(config.icp_local_iterations, 2);
  at_most(config.lm_iterations, 3);
  at_most(config.refine_iterations, 3);
  at_most(config.refine_rounds, 2);
  at_most(config.refine_max_points, 128);
  // The image is small, not 512 x 424: a part has tens of points, not thousands.
  at_most(config.cluster_min_points, 8);
  return config;
}

// The door on a camera of the given size, with the mini scene's field of view.
struct Scene {
  artseg::test::MiniScene scene = artseg::test::cabinet_door();
  std::map<int, std::vector<uint16_t>> renders;  // by state step
  Scene(int width, int height) {
    scene.camera.width = width;
    scene.camera.height = height;
    scene.camera.fx = scene.camera.fy = 28.0 * width / 32.0;
    scene.camera.cx = width / 2.0;
    scene.camera.cy = height / 2.0;
  }
  // The depth image (mm) at a state step: rendered once per process.
  const std::vector<uint16_t>& depth(int step) {
    auto it = renders.find(step);
    if (it == renders.end()) {
      std::vector<uint16_t> dense;
      std::vector<uint8_t> part;
      scene.render(state_of(step), dense, part);
      it = renders.emplace(step, std::move(dense)).first;
    }
    return it->second;
  }
};

// One scene per camera size, kept for the process (at most 64 sizes at a
// time, of at most 121 renders of at most 64 x 48 pixels).
Scene& scene_for(int width, int height) {
  static std::map<std::pair<int, int>, Scene> scenes;
  if (scenes.size() >= 64) scenes.clear();  // bounds the cache to ~50 MB
  auto it = scenes.find({width, height});
  if (it == scenes.end()) it = scenes.emplace(std::make_pair(width, height), Scene(width, height)).first;
  return it->second;
}

// The caller buffer: one allocation per process, grown when needed. Only
// [offset, offset + bytes) is handed to create, filled with a fixed pattern
// (not zeros: the estimator must not rely on zeroed memory); under ASan the
// rest is poisoned, so a write past the bytes given is still caught.
class CallerBuffer {
 public:
  unsigned char* lend(size_t offset, size_t bytes) {
    if (storage_.size() < offset + bytes) storage_.resize(offset + bytes);
    ARTSEG_UNPOISON(storage_.data(), storage_.size());
    std::memset(storage_.data() + offset, 0xA5, bytes);
    ARTSEG_POISON(storage_.data(), offset);
    ARTSEG_POISON(storage_.data() + offset + bytes, storage_.size() - offset - bytes);
    return storage_.data() + offset;
  }
  void give_back() { ARTSEG_UNPOISON(storage_.data(), storage_.size()); }

 private:
  std::vector<unsigned char> storage_;
};

// The door's depth at `state`, copied into rows of `stride`, then spoiled in a few rectangles.
std::vector<uint16_t> fuzz_depth(Bytes& in, Scene& s, int step, size_t stride) {
  const std::vector<uint16_t>& dense = s.depth(step);
  const auto w = static_cast<size_t>(s.scene.camera.width);
  const auto h = static_cast<size_t>(s.scene.camera.height);
  std::vector<uint16_t> depth(stride * h, 0);
  for (size_t v = 0; v < h; ++v) std::memcpy(&depth[v * stride], &dense[v * w], w * sizeof(uint16_t));
  const int spoils = in.u8() % 4;
  for (int k = 0; k < spoils; ++k) {
    const size_t u0 = in.u8() % w, v0 = in.u8() % h;
    const size_t du = 1 + in.u8() % w, dv = 1 + in.u8() % h;
    const uint8_t kind = in.u8() % 3;
    const uint16_t value = kind == 0 ? 0 : kind == 1 ? 0xFFFF : in.u16();
    for (size_t v = v0; v < std::min(h, v0 + dv); ++v) {
      for (size_t u = u0; u < std::min(w, u0 + du); ++u) depth[v * stride + u] = value;
    }
  }
  return depth;
}

std::vector<float> fuzz_keypoints(Bytes& in, const Scene& s, double state) {
  std::vector<float> uvc = s.scene.keypoints(state);
  const int spoils = in.u8() % 5;
  for (int k = 0; k < spoils; ++k) {
    const size_t index = in.u8() % uvc.size();
    uvc[index] = in.special_float();
  }
  if (in.u8() % 8 == 0) {  // the whole hand shifted (a detector jump)
    const float du = static_cast<float>(in.u8() % 64) - 32.0f;
    for (size_t k = 0; k < uvc.size(); k += 3) uvc[k] += du;
  }
  return uvc;
}

// A stride: usually the width plus padding, sometimes too small.
size_t fuzz_stride(Bytes& in, size_t width) {
  const uint8_t b = in.u8();
  if (b % 16 == 0) return width - 1;
  if (b % 16 == 1) return 0;
  return width + b % 3;
}

// ARTSEG_FUZZ_TRACE=1 prints each call, its status and the milliseconds
// since the previous line (the harness's work included): to read a crasher,
// and to see where an input spends its time.
void trace(const char* call, artseg_status status) {
  static const bool enabled = std::getenv("ARTSEG_FUZZ_TRACE") != nullptr;
  if (!enabled) return;
  static auto last = std::chrono::steady_clock::now();
  const auto now = std::chrono::steady_clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - last).count();
  last = now;
  std::fprintf(stderr, "fuzz_c_api: %s -> %s (%.2f ms)\n", call, artseg_status_name(status), ms);
}

double counter_clock(void* user) {
  double* t = static_cast<double*>(user);
  *t += 0.001;
  return *t;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Bytes in(data, size);
  trace("input", ARTSEG_OK);
  bool config_ok = false;
  const artseg_config_t config = fuzz_config(in, config_ok);

  // The camera: 48 x 36 or any size up to 64 x 48 (zero included); sometimes
  // spoiled, or huge (size arithmetic that would overflow).
  int width = kWidth, height = kHeight;
  const uint8_t size_choice = in.u8() % 8;
  if (size_choice == 0) {
    width = in.u8() % (kMaxWidth + 1);
    height = in.u8() % (kMaxHeight + 1);
  }
  artseg_camera_t camera = artseg::test::to_c_camera(Scene(std::max(width, 1), std::max(height, 1)).scene.camera);
  camera.width = static_cast<uint32_t>(width);
  camera.height = static_cast<uint32_t>(height);
  const uint8_t camera_choice = in.u8() % 10;
  const bool intrinsics_spoiled = camera_choice <= 3;
  switch (camera_choice) {
    case 0: camera.fx = in.special_double(); break;
    case 1: camera.cy = in.special_double(); break;
    case 2: camera.distortion[in.u8() % 5] = in.special_double(); break;
    case 3: camera.depth_unit_m = in.special_double(); break;
    case 4: {  // huge: refused (> 16384), or accepted with a huge product
      constexpr size_t kSides = sizeof kProbeSides / sizeof kProbeSides[0];
      const uint8_t b = in.u8();
      camera.width = kProbeSides[b % kSides];
      camera.height = kProbeSides[b / kSides % kSides];
      break;
    }
    default: break;
  }
  const bool side_ok = camera.width >= 1 && camera.width <= 16384 && camera.height >= 1 && camera.height <= 16384;
  const size_t needed = artseg_memory_required(&config, &camera);
  // A size_t of 64 bits holds what any accepted camera needs.
  if (sizeof(size_t) >= 8 && side_ok && config_ok) require(needed > 0 || intrinsics_spoiled);
  if (!side_ok) require(needed == 0);
  artseg_estimator* e = nullptr;
  static CallerBuffer buffer;
  artseg_status status;
  if (needed > kMaxCreateBytes || (needed > 0 && (camera.width > kMaxWidth || camera.height > kMaxHeight))) {
    // Too large to create here: a caller buffer that is too small must be refused.
    unsigned char* small = buffer.lend(0, 4096);
    status = artseg_create(&config, &camera, small, 4096, &e);
    buffer.give_back();
    trace("create (huge camera)", status);
    require(status == ARTSEG_ERR_BUFFER_TOO_SMALL && e == nullptr);
    return 0;
  }
  if (in.u8() % 2 == 0 && needed > 0) {
    const size_t short_by = in.u8() % 4 == 0 ? 1 + in.u8() : 0;
    const size_t bytes = needed > short_by ? needed - short_by : 0;
    const size_t offset = in.u8() % 64;
    status = artseg_create(&config, &camera, buffer.lend(offset, bytes), bytes, &e);
    // A spoiled distortion can be one that cannot be undone: refused at create.
    const bool undone = status != ARTSEG_ERR_INVALID_ARGUMENT || !intrinsics_spoiled;
    require(short_by == 0 ? status == ARTSEG_OK || !undone : status == ARTSEG_ERR_BUFFER_TOO_SMALL);
  } else {
    status = artseg_create(&config, &camera, nullptr, 0, &e);
    const bool undone = status != ARTSEG_ERR_INVALID_ARGUMENT || !intrinsics_spoiled;
    require(needed > 0 ? status == ARTSEG_OK || !undone : status != ARTSEG_OK);
  }
  require_status(status);
  trace("create", status);
  if (status != ARTSEG_OK) {
    require(e == nullptr);
    buffer.give_back();
    return 0;
  }
  // The frames are rendered at the camera's final size (at most 64 x 48 here).
  Scene& scene = scene_for(static_cast<int>(camera.width), static_cast<int>(camera.height));
  const auto w = static_cast<size_t>(camera.width);
  const auto h = static_cast<size_t>(camera.height);
  double clock_s = 0.0;
  artseg::test::ReversedTasks reversed;  // the header's contract: checked at the end
  bool background = false;
  size_t pushed = 0;
  bool solved = false;
  int estimates = 0;
  artseg_result_t result;
  for (int op = 0; op < kMaxCalls && !in.empty(); ++op) {
    const int step = in.state_step();
    const double state = state_of(step);
    switch (in.u8() % 9) {
      case 0: {
        const size_t stride = fuzz_stride(in, w);
        const std::vector<uint16_t> depth = fuzz_depth(in, scene, kBackgroundStep, std::max(stride, w));
        status = artseg_set_background(e, depth.data(), stride);
        trace("set_background", status);
        require(stride < w ? status == ARTSEG_ERR_INVALID_ARGUMENT : status == ARTSEG_OK);
        if (status == ARTSEG_OK) {
          background = true;
          pushed = 0;
          solved = false;
        }
        break;
      }
      case 1:
      case 2:
      case 3: {
        const size_t stride = fuzz_stride(in, w);
        const std::vector<uint16_t> depth = fuzz_depth(in, scene, step, std::max(stride, w));
        const std::vector<float> keypoints = fuzz_keypoints(in, scene, state);
        const bool with_mask = in.u8() % 4 == 0;
        const size_t mask_stride = with_mask ? fuzz_stride(in, w) : 0;
        std::vector<uint8_t> mask(std::max(mask_stride, w) * h, 0);
        for (size_t k = 0; k < mask.size() && with_mask; k += 1u + in.u8()) mask[k] = 1;
        status = artseg_push_frame(e, depth.data(), stride, in.u8() % 8 == 0 ? nullptr : keypoints.data(),
                                   with_mask ? mask.data() : nullptr, mask_stride, state);
        trace("push_frame", status);
        require_status(status);
        if (!background) {
          require(status == ARTSEG_ERR_WRONG_CALL_ORDER);
        } else if (stride < w || (with_mask && mask_stride < w)) {
          require(status == ARTSEG_ERR_INVALID_ARGUMENT);
        } else {
          require(status == ARTSEG_OK);
          ++pushed;
        }
        require(artseg_frame_count(e) == pushed);
        break;
      }
      case 4:
        if (++estimates > kMaxEstimates) break;
        status = artseg_estimate(e, &result);
        trace("estimate", status);
        check_result(status, result);
        if (!background) require(status == ARTSEG_ERR_WRONG_CALL_ORDER);
        solved = status == ARTSEG_OK;
        break;
      case 5: {
        double s = 0.0;
        const size_t index = in.u8() % (pushed + 2);
        status = artseg_frame_state(e, index, &s);
        trace("frame_state", status);
        require_status(status);
        if (!solved) require(status == ARTSEG_ERR_WRONG_CALL_ORDER);
        if (solved && index >= pushed) require(status == ARTSEG_ERR_INVALID_ARGUMENT);
        if (status == ARTSEG_OK) require(std::isfinite(s));
        break;
      }
      case 6: {
        const size_t stride = fuzz_stride(in, w);
        std::vector<uint8_t> mask(std::max(stride, w) * h, 7);
        status = artseg_frame_mask(e, in.u8() % (pushed + 2), mask.data(), stride);
        trace("frame_mask", status);
        require_status(status);
        if (!solved) require(status == ARTSEG_ERR_WRONG_CALL_ORDER);
        if (status == ARTSEG_OK) {
          for (size_t v = 0; v < h; ++v) {
            for (size_t u = 0; u < w; ++u) require(mask[v * stride + u] == 0 || mask[v * stride + u] == 255);
          }
        }
        break;
      }
      case 7: {
        const size_t stride = fuzz_stride(in, w);
        const std::vector<uint16_t> depth = fuzz_depth(in, scene, step, std::max(stride, w));
        std::vector<uint8_t> mask(w * h, 7);
        const double mask_state = in.u8() % 4 == 0 ? in.special_double() : state;
        status = artseg_mask_from_depth(e, depth.data(), stride, nullptr, 0, mask_state, mask.data(), w);
        trace("mask_from_depth", status);
        require_status(status);
        if (!std::isfinite(mask_state)) require(status == ARTSEG_ERR_NON_FINITE_INPUT);
        else if (!solved) require(status == ARTSEG_ERR_WRONG_CALL_ORDER);
        else if (stride < w) require(status == ARTSEG_ERR_INVALID_ARGUMENT);
        else require(status == ARTSEG_OK);
        break;
      }
      case 8: {
        // One byte: its lowest bit sets or clears the clock, the next two a
        // parallel-for (none, or tasks run last to first, up to 2, 5 or 64).
        const uint8_t v = in.u8();
        require(artseg_set_clock(e, v % 2 == 0 ? &counter_clock : nullptr, &clock_s) == ARTSEG_OK);
        const uint32_t choice = (v / 2u) % 4u;
        reversed.max_tasks = choice == 1 ? 2u : choice == 2 ? 5u : 64u;
        require(artseg_set_parallel_for(e, choice == 0 ? nullptr : &artseg::test::ReversedTasks::run, &reversed,
                                        reversed.max_tasks) == ARTSEG_OK);
        break;
      }
      default:
        break;
    }
  }
  artseg_destroy(e);
  require(!reversed.too_many);
  buffer.give_back();
  return 0;
}
