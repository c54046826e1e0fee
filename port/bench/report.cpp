#include "bench/report.hpp"

#include <cstdarg>
#include <cstdio>

namespace artseg::bench {
namespace {

// The targets (one core), each in one place.
constexpr double kTargetEstimateMs = 150.0;    // 30-frame Kinect v2
constexpr double kTargetPushMs = 5.0;          // per Kinect v2 frame
constexpr double kTargetCliMs = 500.0;         // 30 frames, PNG decoding included
constexpr double kTargetFloorRatio = 3.0;
constexpr double kTargetMemoryMb = 24.0;
constexpr double kTargetRssMb = 64.0;
constexpr double kMb = 1024.0 * 1024.0;

std::string line(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string line(const char* format, ...) {
  char text[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(text, sizeof text, format, args);
  va_end(args);
  return std::string(text) + "\n";
}

std::string spread(const Summary& s) {
  char text[96];
  std::snprintf(text, sizeof text, "%8.2f [%7.2f %7.2f]", s.median, s.min, s.max);
  return text;
}

const char* verdict(bool met) { return met ? "met" : "MISSED"; }

nlohmann::json summary_json(const Summary& s) {
  return {{"median", s.median}, {"min", s.min}, {"max", s.max}, {"q1", s.q1}, {"q3", s.q3}, {"n", s.n}};
}

}  // namespace

std::string format_table(const std::vector<WorkloadFigures>& figures, int repetitions) {
  std::string out = line("artseg_bench: one thread, %d repetitions; CPU ms as median [min max]", repetitions);
  const char* stage_rows[][2] = {{"push_per_frame", "push_frame, per frame"},
                                 {"push_max", "push_frame, slowest"},
                                 {"push_labels_per_frame", "  labels (C API timing)"},
                                 {"push_cloud_per_frame", "  cloud (C API timing)"},
                                 {"initial_fit", "estimate: initial fit"},
                                 {"alignment", "  alignment"},
                                 {"segmentation", "  segmentation"},
                                 {"refinement", "  refinement"},
                                 {"estimate", "  estimate total"},
                                 {"states_and_masks", "final states and masks"}};
  for (const WorkloadFigures& f : figures) {
    out += line("\n== %s  %dx%d, %zu frames, estimate status: %s", f.spec.stem().c_str(), f.width, f.height,
                f.frames, f.status.c_str());
    for (const auto& row : stage_rows) {
      const auto it = f.stage_ms.find(row[0]);
      if (it != f.stage_ms.end()) out += line("  %-28s %s", row[1], spread(it->second).c_str());
    }
    const PushBreakdown& b = f.push_stages;
    out += line("  push sub-stages (median over %zu hand frames, ms): hand %.2f, labels %.2f, cloud %.2f "
                "(voxel grid %.2f + tree %.2f), queries %.2f; standalone loops: back-projection %.2f, "
                "normals %.2f; %.0f points from %.0f labelled pixels",
                b.frames, b.hand_ms, b.labels_ms, b.cloud_ms, b.voxel_grid_ms, b.tree_ms, b.queries_ms,
                b.backproject_ms, b.normals_ms, b.points_per_frame, b.labelled_pixels);
    if (f.floor_ms.n > 0) {
      out += line("  floor: decode + back-project   %s  (OpenCV's PNG decoder)", spread(f.floor_ms).c_str());
      out += line("    the same, artseg's decoder   %s", spread(f.floor_artseg_decoder_ms).c_str());
      out += line("  end to end, in process         %s  = %.2fx floor", spread(f.in_process_ms).c_str(),
                  f.ratio_in_process);
      if (f.cli_ms.n > 0) {
        out += line("  end to end, `artseg estimate`  %s  = %.2fx floor (%s), peak RSS %.1f MB, wall %.0f ms",
                    spread(f.cli_ms).c_str(), f.ratio_cli, f.cli_status.c_str(), f.cli_peak_rss_mb,
                    f.cli_wall_ms.median);
      }
      out += line("  heap peak of run_estimate      %.1f MB", static_cast<double>(f.heap_peak_in_process) / kMb);
    }
    const ThreadFigures& t = f.thread_figures;
    if (t.threads > 1) {
      const auto one = [&t](const char* stage) { return t.wall_ms_1.at(stage); };
      const auto many = [&t](const char* stage) { return t.wall_ms_n.at(stage); };
      out += line("  wall ms, search on 1 / %u threads: estimate %s / %s = %.2fx, alignment %s / %s = %.2fx; "
                  "results %s",
                  t.threads, spread(one("estimate")).c_str(), spread(many("estimate")).c_str(), t.speedup_estimate,
                  spread(one("alignment")).c_str(), spread(many("alignment")).c_str(), t.speedup_alignment,
                  t.identical ? "identical" : "DIFFERENT");
      out += line("    segmentation %.2f / %.2f, refinement %.2f / %.2f (medians)", one("segmentation").median,
                  many("segmentation").median, one("refinement").median, many("refinement").median);
    }
    out += line("  memory_required %.1f MB; allocations: push_frame %llu (all pushes), estimate %llu",
                static_cast<double>(f.memory_required) / kMb, static_cast<unsigned long long>(f.push_allocations),
                static_cast<unsigned long long>(f.estimate_allocations));
  }
  // The targets, on the 30-frame Kinect v2 workloads.
  out += line("\nTargets (30-frame Kinect v2 workloads):");
  for (const WorkloadFigures& f : figures) {
    if (f.spec.sensor != kKinectV2Sensor || f.frames != 30) continue;
    const double estimate = f.stage_ms.count("estimate") ? f.stage_ms.at("estimate").median : 0.0;
    const double push = f.stage_ms.count("push_per_frame") ? f.stage_ms.at("push_per_frame").median : 0.0;
    const double memory = static_cast<double>(f.memory_required) / kMb;
    out += line("  %s (status %s)", f.spec.scene.c_str(), f.status.c_str());
    out += line("    estimate %.1f ms <= %.0f: %s", estimate, kTargetEstimateMs, verdict(estimate <= kTargetEstimateMs));
    out += line("    push_frame %.2f ms/frame <= %.0f: %s", push, kTargetPushMs, verdict(push <= kTargetPushMs));
    if (f.cli_ms.n > 0) {
      out += line("    CLI %.0f ms <= %.0f: %s; %.2fx floor <= %.0fx: %s", f.cli_ms.median, kTargetCliMs,
                  verdict(f.cli_ms.median <= kTargetCliMs), f.ratio_cli, kTargetFloorRatio,
                  verdict(f.ratio_cli <= kTargetFloorRatio));
      out += line("    CLI peak RSS %.1f MB <= %.0f: %s", f.cli_peak_rss_mb, kTargetRssMb,
                  verdict(f.cli_peak_rss_mb <= kTargetRssMb));
    }
    out += line("    memory_required %.1f MB <= %.0f: %s", memory, kTargetMemoryMb, verdict(memory <= kTargetMemoryMb));
    out += line("    allocations in estimate %llu (target 0): %s",
                static_cast<unsigned long long>(f.estimate_allocations), verdict(f.estimate_allocations == 0));
  }
  return out;
}

nlohmann::json figures_json(const std::vector<WorkloadFigures>& figures, const std::vector<ScalingPoint>& scaling,
                            int repetitions) {
  nlohmann::json j;
  j["format"] = "artseg-bench/1";
  j["repetitions"] = repetitions;
  j["clock"] = "thread CPU time (CLI child: user + system)";
  j["workloads"] = nlohmann::json::array();
  for (const WorkloadFigures& f : figures) {
    nlohmann::json w;
    w["name"] = f.spec.stem();
    w["scene"] = f.spec.scene;
    w["sensor"] = f.spec.sensor;
    w["width"] = f.width;
    w["height"] = f.height;
    w["frames"] = f.frames;
    w["status"] = f.status;
    for (const auto& [name, s] : f.stage_ms) w["stage_ms"][name] = summary_json(s);
    const PushBreakdown& b = f.push_stages;
    w["push_stages_ms"] = {{"hand", b.hand_ms},           {"labels", b.labels_ms},
                           {"cloud", b.cloud_ms},         {"voxel_grid", b.voxel_grid_ms},
                           {"tree", b.tree_ms},           {"queries", b.queries_ms},
                           {"backproject_loop", b.backproject_ms}, {"normals_loop", b.normals_ms},
                           {"points_per_frame", b.points_per_frame}, {"labelled_pixels", b.labelled_pixels},
                           {"frames", b.frames}};
    if (f.floor_ms.n > 0) {
      w["end_to_end"] = {{"floor_ms", summary_json(f.floor_ms)},
                         {"floor_artseg_decoder_ms", summary_json(f.floor_artseg_decoder_ms)},
                         {"in_process_ms", summary_json(f.in_process_ms)},
                         {"cli_cpu_ms", summary_json(f.cli_ms)},
                         {"cli_wall_ms", summary_json(f.cli_wall_ms)},
                         {"ratio_in_process", f.ratio_in_process},
                         {"ratio_cli", f.ratio_cli},
                         {"cli_status", f.cli_status},
                         {"cli_peak_rss_mb", f.cli_peak_rss_mb}};
    }
    const ThreadFigures& t = f.thread_figures;
    if (t.threads > 1) {
      w["threads"] = {{"threads", t.threads},
                      {"speedup_estimate", t.speedup_estimate},
                      {"speedup_alignment", t.speedup_alignment},
                      {"identical", t.identical}};
      for (const auto& [stage, summary] : t.wall_ms_1) w["threads"][stage + "_wall_ms_1"] = summary_json(summary);
      for (const auto& [stage, summary] : t.wall_ms_n) w["threads"][stage + "_wall_ms_n"] = summary_json(summary);
    }
    w["memory"] = {{"memory_required_bytes", f.memory_required},
                   {"heap_peak_in_process_bytes", f.heap_peak_in_process},
                   {"push_allocations", f.push_allocations},
                   {"estimate_allocations", f.estimate_allocations}};
    j["workloads"].push_back(w);
  }
  j["scaling"] = nlohmann::json::array();
  for (const ScalingPoint& p : scaling) {
    j["scaling"].push_back({{"sweep", p.sweep}, {"label", p.label}, {"x", p.x},
                            {"push_ms_per_frame", p.push_ms_per_frame}, {"estimate_ms", p.estimate_ms},
                            {"points_per_frame", p.points_per_frame}, {"status", p.status}});
  }
  return j;
}

}  // namespace artseg::bench
