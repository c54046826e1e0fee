// One run of the estimator through the C API on a recording held in memory:
// background, N pushes (the recording ping-ponged when N exceeds it), one
// estimate, then every frame's state and mask. Timed with the library's clock
// hook and from outside; heap allocations counted inside push and estimate.
#pragma once

#include <cstdint>
#include <vector>

#include "artseg/artseg.h"
#include "bench/workload.hpp"

namespace artseg::bench {

struct CoreRunOptions {
  artseg_config_t config{};
  size_t push_count = 0;   // 0: the recording's frame count
  bool masks = true;       // the final states and masks stage
  bool person_masks = true;
  // Under valgrind --collect-atstart=no: collect instructions in this region only.
  enum class Instrument { kNone, kPush, kEstimate } instrument = Instrument::kNone;
  // The estimator's searches through a thread pool of this many threads
  // (artseg_set_parallel_for); 1: none.
  uint32_t threads = 1;
  // Time with the wall clock (CLOCK_MONOTONIC) instead of this thread's CPU
  // time: what a run on several threads saves is only seen on the wall.
  bool wall_clock = false;
  CoreRunOptions() { artseg_config_default(&config); }
};

struct CoreRun {
  artseg_status create_status = ARTSEG_OK;
  artseg_status status = ARTSEG_OK;  // of artseg_estimate
  artseg_result_t result{};          // timing filled even on failure
  std::vector<double> push_ms;       // per push, wall clock
  double estimate_ms = 0.0;          // wall clock around artseg_estimate
  double masks_ms = 0.0;             // states + masks of every pushed frame (0 unless ok)
  uint64_t push_allocations = 0;     // heap allocations inside all artseg_push_frame calls
  uint64_t estimate_allocations = 0; // inside artseg_estimate
  size_t memory_required = 0;
};

CoreRun run_core(const LoadedWorkload& workload, const CoreRunOptions& options);

}  // namespace artseg::bench
