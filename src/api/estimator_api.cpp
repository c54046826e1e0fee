// The estimator's C boundary: argument checks, the one buffer, and no
// exception ever crossing into C.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <new>

#include "artseg/artseg.h"
#include "api/camera_conversion.hpp"
#include "pipeline/estimator.hpp"

struct artseg_estimator {
  artseg::pipeline::Estimator* impl = nullptr;
  unsigned char* owned_allocation = nullptr;  // non-null when artseg_create allocated
};

namespace {

using artseg::pipeline::Estimator;

constexpr size_t kAlign = 64;
constexpr uint32_t kMaxImageSide = 16384;

size_t align_up(size_t n) { return (n + kAlign - 1) / kAlign * kAlign; }

bool camera_valid(const artseg_camera_t& c) {
  if (c.width == 0 || c.height == 0 || c.width > kMaxImageSide || c.height > kMaxImageSide) return false;
  if (!(std::isfinite(c.depth_unit_m) && c.depth_unit_m > 0.0 && c.depth_unit_m < 1.0)) return false;
  return artseg::api::to_camera(c).is_valid();
}

// Validates config (NULL = defaults) and camera; fills the settings.
artseg_status prepare(const artseg_config_t* config, const artseg_camera_t* camera,
                      artseg::pipeline::EstimatorSettings& settings) {
  if (camera == nullptr) return ARTSEG_ERR_NULL_ARGUMENT;
  artseg_config_t defaults;
  if (config == nullptr) {
    artseg_config_default(&defaults);
    config = &defaults;
  }
  if (artseg_config_validate(config, nullptr, 0) != ARTSEG_OK) return ARTSEG_ERR_INVALID_CONFIG;
  if (!camera_valid(*camera)) return ARTSEG_ERR_INVALID_ARGUMENT;
  settings = artseg::pipeline::make_settings(*config);
  return ARTSEG_OK;
}

// [handle][estimator][arena], each aligned, plus slack to align the buffer's
// start; 0 when that does not fit size_t (a 32-bit size_t and a huge camera).
size_t total_bytes(const artseg::pipeline::EstimatorSettings& settings, const artseg_camera_t& camera) {
  const size_t fixed = kAlign + align_up(sizeof(artseg_estimator)) + align_up(sizeof(Estimator));
  const size_t arena = Estimator::arena_bytes(settings, artseg::api::to_camera(camera));
  if (arena == 0 || arena > SIZE_MAX - fixed - kAlign) return 0;
  return fixed + align_up(arena);
}

template <typename F>
artseg_status guarded(F&& body) {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return ARTSEG_ERR_OUT_OF_MEMORY;
  } catch (...) {
    return ARTSEG_ERR_INTERNAL;
  }
}

}  // namespace

extern "C" size_t artseg_memory_required(const artseg_config_t* config, const artseg_camera_t* camera) {
  try {
    artseg::pipeline::EstimatorSettings settings;
    if (prepare(config, camera, settings) != ARTSEG_OK) return 0;
    return total_bytes(settings, *camera);
  } catch (...) {
    return 0;
  }
}

extern "C" artseg_status artseg_create(const artseg_config_t* config, const artseg_camera_t* camera,
                                       void* buffer, size_t buffer_bytes, artseg_estimator** estimator_out) {
  if (estimator_out == nullptr) return ARTSEG_ERR_NULL_ARGUMENT;
  *estimator_out = nullptr;
  return guarded([&]() -> artseg_status {
    artseg::pipeline::EstimatorSettings settings;
    const artseg_status status = prepare(config, camera, settings);
    if (status != ARTSEG_OK) return status;
    const size_t needed = total_bytes(settings, *camera);
    if (needed == 0) return ARTSEG_ERR_OUT_OF_MEMORY;  // more than the address space
    if (buffer != nullptr && buffer_bytes < needed) return ARTSEG_ERR_BUFFER_TOO_SMALL;
    // Finite but absurd intrinsics (a distortion that cannot be undone, a
    // centre at 1e300) would give NaN or infinite rays (found by fuzz_c_api:
    // corpus/fuzz_c_api/crash_divergent_distortion, crash_huge_centre).
    if (!artseg::api::to_camera(*camera).rays_well_defined()) return ARTSEG_ERR_INVALID_ARGUMENT;
    unsigned char* owned = nullptr;
    if (buffer == nullptr) {
      owned = new (std::nothrow) unsigned char[needed];
      if (owned == nullptr) return ARTSEG_ERR_OUT_OF_MEMORY;
      buffer = owned;
      buffer_bytes = needed;
    }
    auto* base = static_cast<unsigned char*>(buffer);
    const auto address = reinterpret_cast<uintptr_t>(base);
    unsigned char* start = base + (kAlign - address % kAlign) % kAlign;
    auto* handle = new (start) artseg_estimator();
    unsigned char* impl_memory = start + align_up(sizeof(artseg_estimator));
    unsigned char* arena_memory = impl_memory + align_up(sizeof(Estimator));
    const size_t arena_capacity = buffer_bytes - static_cast<size_t>(arena_memory - base);
    handle->owned_allocation = owned;
    handle->impl = new (impl_memory) Estimator(settings, artseg::api::to_camera(*camera), camera->depth_unit_m,
                                               artseg::Arena(arena_memory, arena_capacity));
    *estimator_out = handle;
    return ARTSEG_OK;
  });
}

extern "C" void artseg_destroy(artseg_estimator* estimator) {
  if (estimator == nullptr) return;
  unsigned char* owned = estimator->owned_allocation;
  estimator->impl->~Estimator();
  estimator->~artseg_estimator();
  delete[] owned;
}

extern "C" artseg_status artseg_set_clock(artseg_estimator* estimator, double (*now_s)(void*), void* user) {
  if (estimator == nullptr) return ARTSEG_ERR_NULL_ARGUMENT;
  estimator->impl->set_clock(artseg::pipeline::Clock{now_s, user});
  return ARTSEG_OK;
}

extern "C" artseg_status artseg_set_parallel_for(artseg_estimator* estimator, artseg_parallel_for_fn run,
                                                 void* user, uint32_t max_tasks) {
  if (estimator == nullptr) return ARTSEG_ERR_NULL_ARGUMENT;
  if (max_tasks < 1 || max_tasks > ARTSEG_MAX_TASKS) return ARTSEG_ERR_INVALID_ARGUMENT;
  artseg::ParallelFor parallel;
  parallel.run = run;
  parallel.user = user;
  parallel.max_tasks = max_tasks;
  estimator->impl->set_parallel_for(parallel);
  return ARTSEG_OK;
}

extern "C" artseg_status artseg_set_background(artseg_estimator* estimator, const uint16_t* depth,
                                               size_t stride_px) {
  if (estimator == nullptr || depth == nullptr) return ARTSEG_ERR_NULL_ARGUMENT;
  return guarded([&] { return estimator->impl->set_background(depth, stride_px); });
}

extern "C" artseg_status artseg_push_frame(artseg_estimator* estimator, const uint16_t* depth, size_t stride_px,
                                           const float* keypoints, const uint8_t* person_mask,
                                           size_t mask_stride, double timestamp_s) {
  if (estimator == nullptr || depth == nullptr) return ARTSEG_ERR_NULL_ARGUMENT;
  return guarded([&] {
    return estimator->impl->push_frame(depth, stride_px, keypoints, person_mask, mask_stride, timestamp_s);
  });
}

extern "C" size_t artseg_frame_count(const artseg_estimator* estimator) {
  return estimator == nullptr ? 0 : estimator->impl->frame_count();
}

extern "C" artseg_status artseg_estimate(artseg_estimator* estimator, artseg_result_t* result) {
  if (estimator == nullptr || result == nullptr) return ARTSEG_ERR_NULL_ARGUMENT;
  std::memset(result, 0, sizeof *result);
  return guarded([&] { return estimator->impl->estimate(*result); });
}

extern "C" artseg_status artseg_frame_state(const artseg_estimator* estimator, size_t frame_index,
                                            double* state_out) {
  if (estimator == nullptr || state_out == nullptr) return ARTSEG_ERR_NULL_ARGUMENT;
  return guarded([&] { return estimator->impl->frame_state(frame_index, *state_out); });
}

extern "C" artseg_status artseg_frame_mask(artseg_estimator* estimator, size_t frame_index, uint8_t* mask_out,
                                           size_t mask_stride) {
  if (estimator == nullptr || mask_out == nullptr) return ARTSEG_ERR_NULL_ARGUMENT;
  return guarded([&] { return estimator->impl->frame_mask(frame_index, mask_out, mask_stride); });
}

extern "C" artseg_status artseg_mask_from_depth(artseg_estimator* estimator, const uint16_t* depth,
                                                size_t stride_px, const uint8_t* person_mask, size_t mask_stride,
                                                double state, uint8_t* mask_out, size_t out_stride) {
  if (estimator == nullptr || depth == nullptr || mask_out == nullptr) return ARTSEG_ERR_NULL_ARGUMENT;
  if (!std::isfinite(state)) return ARTSEG_ERR_NON_FINITE_INPUT;
  return guarded([&] {
    return estimator->impl->mask_from_depth(depth, stride_px, person_mask, mask_stride, state, mask_out,
                                            out_stride);
  });
}
