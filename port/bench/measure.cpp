#include "bench/measure.hpp"

#include <algorithm>
#include <vector>

#include "api/result_bytes.hpp"
#include "app/run_estimate.hpp"
#include "bench/core_run.hpp"
#include "bench/cpu_clock.hpp"
#include "bench/floor.hpp"
#include "bench/heap_counter.hpp"

namespace artseg::bench {
namespace {

ThreadFigures measure_threads(const LoadedWorkload& workload, const MeasureOptions& options) {
  ThreadFigures fig;
  fig.threads = options.threads;
  std::map<std::string, std::vector<double>> samples_1, samples_n;
  const auto add = [](std::map<std::string, std::vector<double>>& samples, const CoreRun& run) {
    samples["estimate"].push_back(run.estimate_ms);
    samples["alignment"].push_back(run.result.timing.alignment_ms);
    samples["segmentation"].push_back(run.result.timing.segmentation_ms);
    samples["refinement"].push_back(run.result.timing.refinement_ms);
  };
  CoreRunOptions one;
  one.wall_clock = true;
  one.masks = false;
  CoreRunOptions many = one;
  many.threads = options.threads;
  for (int rep = 0; rep < options.repetitions; ++rep) {
    const CoreRun a = run_core(workload, one);
    const CoreRun b = run_core(workload, many);
    add(samples_1, a);
    add(samples_n, b);
    fig.identical = fig.identical && a.status == b.status && api::result_bytes(a.result) == api::result_bytes(b.result);
  }
  for (auto& [name, values] : samples_1) fig.wall_ms_1[name] = summarize(values);
  for (auto& [name, values] : samples_n) fig.wall_ms_n[name] = summarize(values);
  const auto speedup = [&fig](const std::string& name) {
    const double n = fig.wall_ms_n[name].median;
    return n > 0.0 ? fig.wall_ms_1[name].median / n : 0.0;
  };
  fig.speedup_estimate = speedup("estimate");
  fig.speedup_alignment = speedup("alignment");
  return fig;
}

}  // namespace

WorkloadFigures measure_workload(const LoadedWorkload& workload, const MeasureOptions& options) {
  WorkloadFigures fig;
  fig.spec = workload.spec;
  fig.width = workload.recording.camera.width;
  fig.height = workload.recording.camera.height;
  fig.frames = workload.frames.size();
  std::map<std::string, std::vector<double>> samples;
  CoreRunOptions core;
  for (int rep = 0; rep < options.repetitions; ++rep) {
    const CoreRun run = run_core(workload, core);
    fig.status = run.create_status != ARTSEG_OK ? artseg_status_name(run.create_status)
                                                : artseg_status_name(run.status);
    fig.memory_required = run.memory_required;
    fig.push_allocations = run.push_allocations;
    fig.estimate_allocations = run.estimate_allocations;
    if (run.create_status != ARTSEG_OK) return fig;
    const artseg_timing_t& t = run.result.timing;
    std::vector<double> pushes = run.push_ms;
    samples["push_per_frame"].push_back(summarize(pushes).median);
    samples["push_max"].push_back(*std::max_element(pushes.begin(), pushes.end()));
    const double n = static_cast<double>(pushes.size());
    samples["push_labels_per_frame"].push_back(t.push_labels_ms / n);
    samples["push_cloud_per_frame"].push_back(t.push_cloud_ms / n);
    samples["push_total"].push_back(t.push_total_ms);
    samples["initial_fit"].push_back(t.initial_fit_ms);
    samples["alignment"].push_back(t.alignment_ms);
    samples["segmentation"].push_back(t.segmentation_ms);
    samples["refinement"].push_back(t.refinement_ms);
    samples["estimate"].push_back(run.estimate_ms);
    samples["states_and_masks"].push_back(run.masks_ms);
  }
  for (auto& [name, values] : samples) fig.stage_ms[name] = summarize(values);
  fig.push_stages = push_breakdown(workload, core.config);
  if (options.threads > 1) fig.thread_figures = measure_threads(workload, options);

  if (!options.end_to_end) return fig;
  std::vector<double> floor, floor_artseg, in_process, cli, cli_wall;
  app::EstimateOptions estimate_options;
  for (int rep = 0; rep < options.repetitions; ++rep) {
    floor.push_back(decode_and_backproject(workload.dir, FloorDecoder::kOpenCv).ms);
    floor_artseg.push_back(decode_and_backproject(workload.dir, FloorDecoder::kArtseg).ms);
    const HeapCounts before = heap_counts();
    reset_heap_peak();
    const double start_ms = cpu_ms();
    const app::EstimateRun run = app::run_estimate(workload.dir, estimate_options);
    in_process.push_back(cpu_ms() - start_ms);
    fig.heap_peak_in_process = heap_counts().peak_bytes - before.live_bytes;
    if (!options.artseg_exe.empty()) {
      const ChildRun child = run_cli_estimate(options.artseg_exe, workload.dir, options.out_dir);
      if (!child.started) {
        fig.cli_status = "could not start " + options.artseg_exe;
      } else {
        // Exit 0 = ok; otherwise the estimator's failure (the same as the core's status).
        fig.cli_status = child.exit_code == 0 ? "ok" : "exit " + std::to_string(child.exit_code);
        cli.push_back(child.cpu_ms);
        cli_wall.push_back(child.wall_ms);
        fig.cli_peak_rss_mb = std::max(fig.cli_peak_rss_mb, child.peak_rss_mb);
      }
    }
  }
  fig.floor_ms = summarize(floor);
  fig.floor_artseg_decoder_ms = summarize(floor_artseg);
  fig.in_process_ms = summarize(in_process);
  fig.cli_ms = summarize(cli);
  fig.cli_wall_ms = summarize(cli_wall);
  if (fig.floor_ms.median > 0.0) {
    fig.ratio_in_process = fig.in_process_ms.median / fig.floor_ms.median;
    fig.ratio_cli = fig.cli_ms.median / fig.floor_ms.median;
  }
  return fig;
}

}  // namespace artseg::bench
