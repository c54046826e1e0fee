// Every figure of one workload (scene x sensor x frames), over repetitions.
#pragma once

#include <map>
#include <string>

#include "bench/child_run.hpp"
#include "bench/push_breakdown.hpp"
#include "bench/stats.hpp"
#include "bench/workload.hpp"

namespace artseg::bench {

struct MeasureOptions {
  int repetitions = 5;
  bool end_to_end = true;  // floor, in-process run_estimate and the CLI child
  std::string artseg_exe;  // empty: no CLI child
  std::string out_dir;     // the CLI child's --out
  // > 1: also the estimate on the wall clock with the search on this many
  // threads against one thread, repetitions interleaved.
  uint32_t threads = 1;
};

// The estimate on the wall clock, one thread against MeasureOptions::threads.
struct ThreadFigures {
  uint32_t threads = 1;
  // Wall ms on 1 and on n threads, by stage: "estimate" (the whole call) and
  // "alignment", "segmentation", "refinement" (the C API's timing).
  std::map<std::string, Summary> wall_ms_1, wall_ms_n;
  double speedup_estimate = 0.0, speedup_alignment = 0.0;  // medians, 1 thread / n threads
  bool identical = true;  // every result field (timing aside) the same bytes
};

struct WorkloadFigures {
  WorkloadSpec spec;
  int width = 0, height = 0;
  size_t frames = 0;
  std::string status;                       // of artseg_estimate, e.g. "ok", "no_segmentation"
  std::map<std::string, Summary> stage_ms;  // estimate stages, push per frame, masks, totals
  PushBreakdown push_stages;
  // End to end (30-frame workloads).
  // CPU time (the CLI child's user + system); cli_wall_ms for reference.
  Summary floor_ms, in_process_ms, cli_ms, cli_wall_ms;
  Summary floor_artseg_decoder_ms;  // the floor with port/io's PNG decoder instead of OpenCV's
  double ratio_in_process = 0.0, ratio_cli = 0.0;  // medians over the floor's median
  std::string cli_status;                           // "ok" or why not
  double cli_peak_rss_mb = 0.0;
  // Memory.
  size_t memory_required = 0;
  size_t heap_peak_in_process = 0;  // bytes above what was live before run_estimate
  uint64_t push_allocations = 0;    // over all pushes of one run
  uint64_t estimate_allocations = 0;
  ThreadFigures thread_figures;  // threads == 1: not measured
};

WorkloadFigures measure_workload(const LoadedWorkload& workload, const MeasureOptions& options);

}  // namespace artseg::bench
