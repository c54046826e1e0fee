#include "bench/core_run.hpp"

#include <vector>

#include <valgrind/callgrind.h>

#include <memory>

#include "app/posix_clock.hpp"
#include "bench/cpu_clock.hpp"
#include "bench/heap_counter.hpp"
#include "bench/push_order.hpp"
#include "io/pinhole_camera.hpp"
#include "threads/thread_pool.hpp"

namespace artseg::bench {

CoreRun run_core(const LoadedWorkload& workload, const CoreRunOptions& options) {
  CoreRun run;
  double (*const clock_s)(void*) = options.wall_clock ? &app::monotonic_seconds : &cpu_seconds;
  const auto now_ms = [clock_s] { return 1e3 * clock_s(nullptr); };
  // Made before the estimator, so that it outlives it.
  std::unique_ptr<threads::ThreadPool> pool;
  if (options.threads > 1) pool = std::make_unique<threads::ThreadPool>(options.threads);
  const artseg_camera_t camera = io::c_camera(workload.recording.camera, workload.recording.depth_unit_m);
  const auto width = static_cast<size_t>(camera.width);
  run.memory_required = artseg_memory_required(&options.config, &camera);
  std::vector<unsigned char> buffer(run.memory_required);
  artseg_estimator* estimator = nullptr;
  run.create_status = artseg_create(&options.config, &camera, buffer.data(), buffer.size(), &estimator);
  if (run.create_status != ARTSEG_OK) return run;
  artseg_set_clock(estimator, clock_s, nullptr);
  if (pool != nullptr &&
      artseg_set_parallel_for(estimator, &threads::ThreadPool::parallel_for, pool.get(), pool->threads()) != ARTSEG_OK) {
    run.create_status = ARTSEG_ERR_INVALID_ARGUMENT;  // not timed as "N threads" when it is serial
    artseg_destroy(estimator);
    return run;
  }
  artseg_set_background(estimator, workload.recording.background_depth.counts.data(), width);

  const size_t frames = workload.frames.size();
  const size_t pushes = options.push_count > 0 ? options.push_count : frames;
  run.push_ms.reserve(pushes);
  const bool collect_push = options.instrument == CoreRunOptions::Instrument::kPush;
  const bool collect_estimate = options.instrument == CoreRunOptions::Instrument::kEstimate;
  if (collect_push) CALLGRIND_TOGGLE_COLLECT;
  for (size_t k = 0; k < pushes; ++k) {
    const PushFrame& f = workload.frames[pushed_frame_index(k, pushes, frames)];
    const bool with_mask = options.person_masks && !f.person_mask.empty();
    const uint64_t before = heap_counts().allocations;
    const double start = now_ms();
    artseg_push_frame(estimator, f.depth.data(), width, f.has_hand ? f.keypoints_uvc.data() : nullptr,
                      with_mask ? f.person_mask.data() : nullptr, with_mask ? width : 0,
                      static_cast<double>(k));
    run.push_ms.push_back(now_ms() - start);
    run.push_allocations += heap_counts().allocations - before;
  }
  if (collect_push) CALLGRIND_TOGGLE_COLLECT;

  const uint64_t before = heap_counts().allocations;
  const double start = now_ms();
  if (collect_estimate) CALLGRIND_TOGGLE_COLLECT;
  run.status = artseg_estimate(estimator, &run.result);
  if (collect_estimate) CALLGRIND_TOGGLE_COLLECT;
  run.estimate_ms = now_ms() - start;
  run.estimate_allocations = heap_counts().allocations - before;

  if (run.status == ARTSEG_OK && options.masks) {
    std::vector<uint8_t> mask(width * camera.height);
    const double masks_start = now_ms();
    for (size_t k = 0; k < pushes; ++k) {
      double state = 0.0;
      artseg_frame_state(estimator, k, &state);
      if (artseg_frame_mask(estimator, k, mask.data(), width) == ARTSEG_ERR_FRAME_NOT_BUFFERED) {
        const PushFrame& f = workload.frames[pushed_frame_index(k, pushes, frames)];
        const bool with_mask = options.person_masks && !f.person_mask.empty();
        artseg_mask_from_depth(estimator, f.depth.data(), width, with_mask ? f.person_mask.data() : nullptr,
                               width, state, mask.data(), width);
      }
    }
    run.masks_ms = now_ms() - masks_start;
  }
  artseg_destroy(estimator);
  return run;
}

}  // namespace artseg::bench
