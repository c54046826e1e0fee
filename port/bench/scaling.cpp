#include "bench/scaling.hpp"

#include <cstdio>

#include "bench/core_run.hpp"
#include "bench/push_breakdown.hpp"
#include "bench/stats.hpp"

namespace artseg::bench {
namespace {

ScalingPoint measure(const LoadedWorkload& workload, const CoreRunOptions& options, int repetitions) {
  ScalingPoint p;
  std::vector<double> push, estimate;
  for (int rep = 0; rep < repetitions; ++rep) {
    const CoreRun run = run_core(workload, options);
    p.status = artseg_status_name(run.create_status != ARTSEG_OK ? run.create_status : run.status);
    if (run.create_status != ARTSEG_OK) return p;
    push.push_back(summarize(run.push_ms).median);
    estimate.push_back(run.estimate_ms);
  }
  p.push_ms_per_frame = summarize(push).median;
  p.estimate_ms = summarize(estimate).median;
  p.points_per_frame = push_breakdown(workload, options.config).points_per_frame;
  return p;
}

}  // namespace

std::vector<ScalingPoint> sweep_frames(const LoadedWorkload& long_run, const std::vector<size_t>& push_counts,
                                       int repetitions) {
  std::vector<ScalingPoint> points;
  for (size_t pushes : push_counts) {
    CoreRunOptions options;
    options.push_count = pushes;
    options.masks = false;
    ScalingPoint p = measure(long_run, options, repetitions);
    p.sweep = "frames";
    p.label = sensor_label(long_run.spec.sensor);
    p.x = static_cast<double>(pushes);
    points.push_back(p);
  }
  return points;
}

std::vector<ScalingPoint> sweep_voxel(const LoadedWorkload& workload, const std::vector<double>& voxels_m,
                                      int repetitions) {
  std::vector<ScalingPoint> points;
  for (double voxel_m : voxels_m) {
    CoreRunOptions options;
    options.config.cloud_voxel_m = voxel_m;
    options.masks = false;
    ScalingPoint p = measure(workload, options, repetitions);
    p.sweep = "voxel";
    char label[32];
    std::snprintf(label, sizeof label, "voxel_%.3f_m", voxel_m);
    p.label = label;
    p.x = p.points_per_frame;
    points.push_back(p);
  }
  return points;
}

ScalingPoint resolution_point(const LoadedWorkload& workload, int repetitions) {
  CoreRunOptions options;
  options.masks = false;
  ScalingPoint p = measure(workload, options, repetitions);
  p.sweep = "resolution";
  p.label = sensor_label(workload.spec.sensor);
  p.x = static_cast<double>(workload.recording.camera.width) * workload.recording.camera.height;
  return p;
}

std::string scaling_csv(const std::vector<ScalingPoint>& points) {
  std::string csv = "sweep,label,x,push_ms_per_frame,estimate_ms,points_per_frame,status\n";
  for (const ScalingPoint& p : points) {
    char line[256];
    std::snprintf(line, sizeof line, "%s,%s,%.0f,%.3f,%.3f,%.0f,%s\n", p.sweep.c_str(), p.label.c_str(), p.x,
                  p.push_ms_per_frame, p.estimate_ms, p.points_per_frame, p.status.c_str());
    csv += line;
  }
  return csv;
}

}  // namespace artseg::bench
