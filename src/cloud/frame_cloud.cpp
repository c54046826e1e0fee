#include "cloud/frame_cloud.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cloud/voxel_key.hpp"

namespace artseg::cloud {
namespace {

// Adds the pixels of one label to the table at one voxel edge; false when the
// cells would outnumber `limit` (then the table holds a partial pass). Without
// normals only the cells and their point sums are made (a trial of an edge:
// the cells and where a partial pass stops do not depend on the normals).
bool voxelise(const DepthView& depth, Span<const PixelLabel> labels, const RayTable& rays,
              const Vec3f* roi_centre_m, PixelLabel only, float voxel_m, const CloudSettings& settings,
              size_t limit, bool with_normals, VoxelScratch& scratch, size_t& cell_count) {
  const size_t mask = scratch.cells.size() - 1;
  const float inverse_voxel = 1.0f / voxel_m;
  const float roi2 = settings.roi_radius_m * settings.roi_radius_m;
  const uint64_t tag = only == PixelLabel::kDynamic ? 1u : 0u;
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const size_t pixel = static_cast<size_t>(v) * static_cast<size_t>(depth.width) + static_cast<size_t>(u);
      if (labels[pixel] != only) continue;
      const float z = depth_or_zero_m(depth.at(u, v), depth.unit_m, settings.labels);
      if (z <= 0.0f) continue;
      const Vec3f p = rays.point(pixel, z);
      if (roi_centre_m != nullptr && (p - *roi_centre_m).squaredNorm() > roi2) continue;
      const int64_t key = voxel_key(p, inverse_voxel, tag);
      size_t slot = static_cast<size_t>(hash_key(key)) & mask;
      while (scratch.cells[slot].key != kEmptyKey && scratch.cells[slot].key != key) {
        slot = (slot + 1) & mask;
      }
      VoxelScratch::Cell& cell = scratch.cells[slot];
      if (cell.key == kEmptyKey) {
        if (cell_count == limit) return false;
        cell = VoxelScratch::Cell{key, {0, 0, 0}, {0, 0, 0}, 0, static_cast<uint32_t>(pixel)};
        scratch.insertion_order[cell_count++] = static_cast<uint32_t>(slot);
      }
      cell.sum[0] += p.x();
      cell.sum[1] += p.y();
      cell.sum[2] += p.z();
      Vec3f n = Vec3f::Zero();
      if (with_normals && normal_at(depth, rays, settings.labels, u, v, z, settings.normals, n)) {
        cell.normal_sum[0] += n.x();
        cell.normal_sum[1] += n.y();
        cell.normal_sum[2] += n.z();
      }
      ++cell.count;
    }
  }
  return true;
}

void clear(VoxelScratch& scratch) {
  for (VoxelScratch::Cell& cell : scratch.cells) cell.key = kEmptyKey;
}

}  // namespace

void FrameCloud::reserve(Arena& arena, size_t capacity) {
  positions_m = arena.allocate<Vec3f>(capacity);
  normals = arena.allocate<Vec3f>(capacity);
  pixels = arena.allocate<uint32_t>(capacity);
  labels = arena.allocate<PixelLabel>(capacity);
  tree_order = arena.allocate<uint32_t>(capacity);
  tree_nodes = arena.allocate<KdNode>(KdTree::node_capacity(capacity));
  count = 0;
}

void VoxelScratch::reserve(Arena& arena, size_t cloud_capacity) {
  cells = arena.allocate<Cell>(next_power_of_two(cloud_capacity + cloud_capacity / 3 + 1));
  insertion_order = arena.allocate<uint32_t>(cloud_capacity);
}

void build_frame_cloud(const DepthView& depth, Span<const PixelLabel> labels,
                       const RayTable& rays, const Vec3f* roi_centre_m,
                       const CloudSettings& settings, VoxelScratch& scratch, FrameCloud& out) {
  const size_t capacity = std::min(out.capacity(), scratch.insertion_order.size());
  // The dynamic points first, at the fine edge: they carry the motion. They may
  // take at most half the capacity before their edge grows too. The first
  // attempt makes the normals; coarser edges are tried without them, and the
  // table is then made once more, with normals, at the edges found. The result
  // is that of making every attempt with normals.
  float dynamic_voxel_m = settings.voxel_m;
  float static_voxel_m = settings.voxel_m;
  size_t cell_count = 0;
  clear(scratch);
  bool fits = voxelise(depth, labels, rays, roi_centre_m, PixelLabel::kDynamic, dynamic_voxel_m, settings,
                       capacity / 2, true, scratch, cell_count);
  bool table_final = fits;  // the table holds the dynamic pass, with normals, at the final edge
  for (int step = 1; step <= settings.max_coarsening && !fits; ++step) {
    dynamic_voxel_m *= settings.coarsening_factor;
    clear(scratch);
    cell_count = 0;
    fits = voxelise(depth, labels, rays, roi_centre_m, PixelLabel::kDynamic, dynamic_voxel_m, settings,
                    capacity / 2, false, scratch, cell_count);
  }
  const size_t dynamic_cells = cell_count;
  // The static points into what is left, coarsened as needed. A trial counts
  // the static cells on their own, after the dynamic ones (the two never share
  // a key).
  bool static_fits = false;
  int step = 0;
  if (table_final) {
    static_fits = voxelise(depth, labels, rays, roi_centre_m, PixelLabel::kStatic, static_voxel_m, settings,
                           capacity, true, scratch, cell_count);
    table_final = static_fits;
    step = 1;
  }
  for (; step <= settings.max_coarsening && !static_fits; ++step) {
    if (step > 0) static_voxel_m *= settings.coarsening_factor;
    clear(scratch);
    size_t static_cells = dynamic_cells;
    static_fits = voxelise(depth, labels, rays, roi_centre_m, PixelLabel::kStatic, static_voxel_m, settings,
                           capacity, false, scratch, static_cells);
  }
  if (!table_final) {
    clear(scratch);
    cell_count = 0;
    voxelise(depth, labels, rays, roi_centre_m, PixelLabel::kDynamic, dynamic_voxel_m, settings, capacity / 2,
             true, scratch, cell_count);
    voxelise(depth, labels, rays, roi_centre_m, PixelLabel::kStatic, static_voxel_m, settings, capacity, true,
             scratch, cell_count);
  }
  fits = fits && static_fits;
  const float voxel_m = static_voxel_m;
  out.dynamic_voxel_m = dynamic_voxel_m;
  out.truncated = !fits;
  out.voxel_m = voxel_m;
  out.count = cell_count;
  out.dynamic_count = 0;
  for (size_t k = 0; k < cell_count; ++k) {
    const VoxelScratch::Cell& cell = scratch.cells[scratch.insertion_order[k]];
    const float inverse_count = 1.0f / static_cast<float>(cell.count);
    out.positions_m[k] = Vec3f(cell.sum[0], cell.sum[1], cell.sum[2]) * inverse_count;
    const Vec3f normal_sum(cell.normal_sum[0], cell.normal_sum[1], cell.normal_sum[2]);
    const float length = normal_sum.norm();
    out.normals[k] = length > 1e-6f ? Vec3f(normal_sum / length) : Vec3f::Zero();
    out.pixels[k] = cell.pixel;
    const bool dynamic = (cell.key >> 60) & 1;  // the tag of voxelise()
    out.labels[k] = dynamic ? PixelLabel::kDynamic : PixelLabel::kStatic;
    if (dynamic) ++out.dynamic_count;
  }
  out.tree.build(out.positions_m.data(), out.count, out.tree_order, out.tree_nodes);
}

}  // namespace artseg::cloud
