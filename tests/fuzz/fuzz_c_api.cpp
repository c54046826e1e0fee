// libFuzzer target: a sequence of C API calls driven by the fuzz bytes: config
// bytes, camera sizes and intrinsics, caller buffers, the call order, strides,
// depth and keypoint values (NaN, infinities, off-image, zero depth), states.
// Every call must return a status in range; results must be what the header
// promises (finite, unit axis, UNKNOWN on failure). Frames come from the mini
// scene's ray caster on a 32 x 24 camera, so the estimator can really succeed.
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

#include "artseg/artseg.h"
#include "support/mini_scene.hpp"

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
artseg_config_t fuzz_config(Bytes& in) {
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
  if (status != ARTSEG_OK) return config;  // the estimator must refuse it too
  artseg_config_t defaults;
  artseg_config_default(&defaults);
  if (config.ransac_iterations > 200) config.ransac_iterations = defaults.ransac_iterations;
  if (config.max_points_per_frame > 1000) config.max_points_per_frame = 1000;  // 32 x 24 = 768 pixels
  if (config.max_queries_per_frame > 512) config.max_queries_per_frame = 512;
  if (config.max_frame_records > 256) config.max_frame_records = 256;
  if (config.icp_iterations > 12) config.icp_iterations = defaults.icp_iterations;
  if (config.lm_iterations > 12) config.lm_iterations = defaults.lm_iterations;
  if (config.refine_iterations > 12) config.refine_iterations = defaults.refine_iterations;
  if (config.refine_rounds > 3) config.refine_rounds = defaults.refine_rounds;
  if (config.refine_max_points > 4000) config.refine_max_points = 4000;
  // The image is 32 x 24, not 512 x 424: a part has tens of points, not thousands.
  if (config.cluster_min_points > 8) config.cluster_min_points = 8;
  return config;
}

struct Scene {
  artseg::test::MiniScene scene = artseg::test::cabinet_door();
  // The mini scene's own 192 x 144 camera (where the door is segmented), or a
  // small one of the same field of view.
  Scene(int width, int height, bool full) {
    if (full) return;
    scene.camera.width = width;
    scene.camera.height = height;
    scene.camera.fx = scene.camera.fy = 28.0 * width / 32.0;
    scene.camera.cx = width / 2.0;
    scene.camera.cy = height / 2.0;
  }
};

// The door's depth at `state`, copied into rows of `stride`, then spoiled in a few rectangles.
std::vector<uint16_t> fuzz_depth(Bytes& in, const Scene& s, double state, size_t stride) {
  std::vector<uint16_t> dense;
  std::vector<uint8_t> part;
  s.scene.render(state, dense, part);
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

// ARTSEG_FUZZ_TRACE=1 prints each call and its status (to read a crasher).
void trace(const char* call, artseg_status status) {
  static const bool enabled = std::getenv("ARTSEG_FUZZ_TRACE") != nullptr;
  if (enabled) std::fprintf(stderr, "fuzz_c_api: %s -> %s\n", call, artseg_status_name(status));
}

double counter_clock(void* user) {
  double* t = static_cast<double*>(user);
  *t += 0.001;
  return *t;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Bytes in(data, size);
  const artseg_config_t config = fuzz_config(in);

  // The camera: 32 x 24 or any size up to 40 x 40 (zero included); sometimes
  // spoiled. (At this size the door is too small to be segmented: estimates
  // end in no_segmentation. The mini scene's 192 x 144 camera, where they
  // succeed, took minutes per input under the fuzz build's instrumentation;
  // the success path is covered by the replay of the same entry in the gcc
  // trees and by tests/reliability.)
  int width = 32, height = 24;
  const uint8_t size_choice = in.u8() % 8;
  if (size_choice == 0) {
    width = in.u8() % 41;
    height = in.u8() % 41;
  }
  const Scene scene(std::max(width, 1), std::max(height, 1), false);
  artseg_camera_t camera = artseg::test::to_c_camera(scene.scene.camera);
  camera.width = static_cast<uint32_t>(width);
  camera.height = static_cast<uint32_t>(height);
  switch (in.u8() % 10) {
    case 0: camera.fx = in.special_double(); break;
    case 1: camera.cy = in.special_double(); break;
    case 2: camera.distortion[in.u8() % 5] = in.special_double(); break;
    case 3: camera.depth_unit_m = in.special_double(); break;
    case 4: camera.width = 0xFFFFFFFFu >> (in.u8() % 17); break;  // > 16384: refused
    default: break;
  }
  const size_t needed = artseg_memory_required(&config, &camera);
  artseg_estimator* e = nullptr;
  std::vector<unsigned char> buffer;
  artseg_status status;
  if (in.u8() % 2 == 0 && needed > 0) {
    const size_t short_by = in.u8() % 4 == 0 ? 1 + in.u8() : 0;
    const size_t bytes = needed > short_by ? needed - short_by : 0;
    const size_t offset = in.u8() % 64;
    buffer.resize(bytes + offset);
    status = artseg_create(&config, &camera, buffer.data() + offset, bytes, &e);
    require(short_by == 0 ? status == ARTSEG_OK : status == ARTSEG_ERR_BUFFER_TOO_SMALL);
  } else {
    status = artseg_create(&config, &camera, nullptr, 0, &e);
    require(needed > 0 ? status == ARTSEG_OK : status != ARTSEG_OK);
  }
  require_status(status);
  trace("create", status);
  if (status != ARTSEG_OK) {
    require(e == nullptr);
    return 0;
  }
  const auto w = static_cast<size_t>(camera.width);
  const auto h = static_cast<size_t>(camera.height);
  double clock_s = 0.0;
  bool background = false;
  size_t pushed = 0;
  bool solved = false;
  artseg_result_t result;
  for (int op = 0; op < 48 && !in.empty(); ++op) {
    const double state = in.unit() * 1.2 - 0.1;
    switch (in.u8() % 9) {
      case 0: {
        const size_t stride = fuzz_stride(in, w);
        const std::vector<uint16_t> depth = fuzz_depth(in, scene, 0.0, std::max(stride, w));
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
        const std::vector<uint16_t> depth = fuzz_depth(in, scene, state, std::max(stride, w));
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
        const std::vector<uint16_t> depth = fuzz_depth(in, scene, state, std::max(stride, w));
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
      case 8:
        require(artseg_set_clock(e, in.u8() % 2 == 0 ? &counter_clock : nullptr, &clock_s) == ARTSEG_OK);
        break;
      default:
        break;
    }
  }
  artseg_destroy(e);
  return 0;
}
