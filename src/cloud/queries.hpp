// The alignment's query points of a frame: its dynamic points, thinned to one
// per coarse voxel (the authors query at 5 cm).
#pragma once

#include "cloud/frame_cloud.hpp"

namespace artseg::cloud {

// Writes indices into cloud.positions_m to out and returns how many: the
// first dynamic point met in each voxel of edge voxel_m; when there are more
// voxels than out holds, an evenly strided subset of them. Uses the voxel
// scratch table (sized for the cloud's capacity).
size_t select_queries(const FrameCloud& cloud, float voxel_m, VoxelScratch& scratch,
                      Span<uint32_t> out);

}  // namespace artseg::cloud
