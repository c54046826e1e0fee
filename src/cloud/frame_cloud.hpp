// One frame's point cloud as the estimator keeps it: the valid, non-person
// pixels within a radius of the hand, voxel-downsampled into a fixed capacity,
// with normals, labels, the pixel each point came from, and a k-d tree.
#pragma once

#include <cstdint>

#include "cloud/depth_table.hpp"
#include "cloud/image_view.hpp"
#include "cloud/kd_tree.hpp"
#include "cloud/labels.hpp"
#include "cloud/normals.hpp"
#include "cloud/ray_table.hpp"
#include "util/arena.hpp"

namespace artseg::cloud {

struct CloudSettings {
  float voxel_m = 0.015f;      // voxel edge of the stored cloud
  float roi_radius_m = 1.2f;   // keep points this close to the hand (a door's far edge)
  // Dynamic and static points are voxelised apart (no voxel mixes them), the
  // dynamic ones first. When they outnumber half the capacity their edge grows
  // by this factor, at most max_coarsening times; the static points then fill
  // the rest, their edge growing the same way. If they still do not fit, the
  // cloud keeps the voxels first met in scan order (top rows first) and
  // FrameCloud::truncated is set.
  float coarsening_factor = 1.5f;
  int max_coarsening = 4;
  NormalSettings normals;
  LabelSettings labels;
};

struct FrameCloud {
  // Capacity-sized storage (from the arena); the first `count` entries are used.
  Span<Vec3f> positions_m;   // camera frame of this frame
  Span<Vec3f> normals;       // unit; zero where no normal could be estimated
  Span<uint32_t> pixels;     // v * width + u of a representative pixel
  Span<PixelLabel> labels;   // kStatic or kDynamic (the voxel's majority)
  size_t count = 0;
  size_t dynamic_count = 0;
  float voxel_m = 0.0f;          // the edge used for the static points
  float dynamic_voxel_m = 0.0f;  // ... and for the dynamic points
  bool truncated = false;    // capacity reached even after coarsening
  Span<uint32_t> tree_order;
  Span<KdNode> tree_nodes;
  KdTree tree;

  size_t capacity() const { return positions_m.size(); }
  // Reserves storage for `capacity` points (works on a measuring arena too).
  void reserve(Arena& arena, size_t capacity);
};

// Scratch of the voxeliser: an open-addressing table (a power of two, at most
// 3/4 full at the cloud capacity) and the frame's eligible pixels (valid depth,
// labelled static or dynamic, within the region of interest), gathered in one
// scan so that the coarsening trials and the final pass visit only those.
struct VoxelScratch {
  struct Cell {
    int64_t key;
    float sum[3];
    float normal_sum[3];
    uint32_t count;
    uint32_t pixel;
  };
  struct Sample {  // its depth is read again from the image (4 bytes a pixel, not 8)
    uint16_t u;    // the image is at most 16384 px a side (checked at create)
    uint16_t v;
  };
  // A key known to be in the table and its slot; a pass remembers the last
  // key of each image column here (the pixel above mostly shares its voxel).
  struct RecentKey {
    int64_t key;
    size_t slot;
  };
  static constexpr size_t kRecentKeys = 1024;  // a power of two: columns u mod 1024
  Span<Cell> cells;
  Span<uint32_t> insertion_order;  // cell indices in first-seen order
  Span<RecentKey> recent;          // kRecentKeys entries
  Span<KdSortKey> tree_keys;       // the cloud's tree build (cloud_capacity entries)
  // pixel_count entries: the dynamic samples from the front, the static ones
  // from the back (both in scan order when read toward the middle).
  Span<Sample> samples;
  // The coarsening step at which the last build's dynamic [0] and static [1]
  // samples fitted: this build's guess, where the pass itself is the trial
  // (a wrong guess costs time only, never changes the cloud).
  int fitted_step[2] = {0, 0};
  void reserve(Arena& arena, size_t cloud_capacity, size_t pixel_count);
  // The front of cells a table of at most cell_limit cells uses: at most half
  // full (3/4 when cells is smaller), so a small cloud's probes and its
  // clearing stay within a few hundred kilobytes instead of the whole table.
  Span<Cell> table_for(size_t cell_limit) const;
};

// Builds out from the frame's depth and labels (from label_pixels). With
// roi_centre_m == nullptr every valid non-person pixel counts. table converts
// depth's counts (built for depth.unit_m and settings.labels); scratch was
// reserved for at least depth.width * depth.height pixels (else the cloud is
// left empty and marked truncated). Deterministic; no allocation.
void build_frame_cloud(const DepthView& depth, Span<const PixelLabel> labels,
                       const RayTable& rays, const DepthTable& table, const Vec3f* roi_centre_m,
                       const CloudSettings& settings, VoxelScratch& scratch, FrameCloud& out);

}  // namespace artseg::cloud
