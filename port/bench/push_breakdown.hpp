// push_frame's sub-stages, timed by calling the core's cloud functions in
// push_frame's order with the estimator's own settings (pipeline::make_settings).
// The library fuses back-projection, normals and voxelisation into one pass
// over the pixels, so those three are also timed as standalone loops over the
// same pixels; "voxel grid" is the fused pass minus the tree build.
#pragma once

#include "artseg/artseg.h"
#include "bench/workload.hpp"

namespace artseg::bench {

struct PushBreakdown {  // milliseconds per frame with a hand (medians over frames)
  double hand_ms = 0.0;            // keypoints -> hand observation
  double labels_ms = 0.0;          // static / dynamic / person labels
  double backproject_ms = 0.0;     // standalone: every labelled pixel to 3D
  double normals_ms = 0.0;         // standalone: normal of every labelled pixel in the ROI
  double cloud_ms = 0.0;           // build_frame_cloud (back-projection, normals, voxels, tree)
  double tree_ms = 0.0;            // its k-d tree build alone
  double queries_ms = 0.0;         // query point selection
  double voxel_grid_ms = 0.0;      // cloud_ms - tree_ms
  double points_per_frame = 0.0;   // mean stored points
  double labelled_pixels = 0.0;    // mean static + dynamic pixels
  size_t frames = 0;
};

PushBreakdown push_breakdown(const LoadedWorkload& workload, const artseg_config_t& config);

}  // namespace artseg::bench
