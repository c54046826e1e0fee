// How cost grows: against frames pushed (the recording ping-ponged), points
// per frame (the cloud voxel edge) and image resolution (the two sensors).
#pragma once

#include <string>
#include <vector>

#include "bench/workload.hpp"

namespace artseg::bench {

struct ScalingPoint {
  std::string sweep;  // "frames" | "voxel" | "resolution"
  std::string label;  // "kinect", "azure", or empty
  double x = 0.0;     // frames pushed, points per frame, or pixels
  double push_ms_per_frame = 0.0;  // median push over a run, median over repetitions
  double estimate_ms = 0.0;        // median over repetitions
  double points_per_frame = 0.0;
  std::string status;
};

// frames sweep on `long_run` (pushes = each of `push_counts`).
std::vector<ScalingPoint> sweep_frames(const LoadedWorkload& long_run, const std::vector<size_t>& push_counts,
                                       int repetitions);
// voxel sweep: cloud_voxel_m = each of `voxels_m`.
std::vector<ScalingPoint> sweep_voxel(const LoadedWorkload& workload, const std::vector<double>& voxels_m,
                                      int repetitions);
// resolution: one point per workload (its pixel count).
ScalingPoint resolution_point(const LoadedWorkload& workload, int repetitions);

std::string scaling_csv(const std::vector<ScalingPoint>& points);

}  // namespace artseg::bench
