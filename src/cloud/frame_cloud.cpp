#include "cloud/frame_cloud.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "cloud/voxel_key.hpp"

namespace artseg::cloud {
namespace {

using Sample = VoxelScratch::Sample;

// One label's samples in scan order: first, first + step, ... (step -1 walks
// the static samples stored from the back).
struct SampleRun {
  const Sample* first = nullptr;
  std::ptrdiff_t step = 1;
  size_t count = 0;
  uint64_t tag = 0;  // the voxel key's tag: 1 for the dynamic points
  const Sample& operator[](size_t k) const { return first[static_cast<std::ptrdiff_t>(k) * step]; }
};

struct FrameInputs {
  const DepthView& depth;
  const RayTable& rays;
  const DepthTable& table;
  const CloudSettings& settings;
};

size_t pixel_of(const Sample& s, int width) {
  return static_cast<size_t>(s.v) * static_cast<size_t>(width) + static_cast<size_t>(s.u);
}

float depth_of(const Sample& s, const FrameInputs& in) { return in.table.metres(in.depth.at(s.u, s.v)); }

// GCC's -O2 heuristics kept normal_here a function called for every sample
// (its prologue and epilogue were ~10 % of the normals' instructions).
#if defined(__GNUC__)
#define ARTSEG_FORCE_INLINE __attribute__((always_inline)) inline
#define ARTSEG_NO_INLINE __attribute__((noinline))
#else
#define ARTSEG_FORCE_INLINE inline
#define ARTSEG_NO_INLINE
#endif

// The normal of a sample whose window leaves the image (few pixels): a call.
ARTSEG_NO_INLINE bool normal_near_border(const FrameInputs& in, const Sample& s, float depth_m, Vec3f& normal_out) {
  const DepthTable& table = in.table;
  const auto metres_of = [&table](uint16_t count) { return table.metres(count); };
  return detail::normal_in<false>(in.depth, metres_of, in.rays, s.u, s.v, depth_m, in.settings.normals, normal_out);
}

// normal_at's table form, bit for bit (the same template and the same
// inside-the-image test as detail::normal_from), inlined into the pass that
// sums the normals for the pixels whose whole window is in the image.
ARTSEG_FORCE_INLINE bool normal_here(const FrameInputs& in, const Sample& s, float depth_m, Vec3f& normal_out) {
  const int reach = in.settings.normals.half_window_px;
  const int u = s.u;
  const int v = s.v;
  if (u >= reach && v >= reach && u < in.depth.width - reach && v < in.depth.height - reach) {
    const DepthTable& table = in.table;
    const auto metres_of = [&table](uint16_t count) { return table.metres(count); };
    return detail::normal_in<true>(in.depth, metres_of, in.rays, u, v, depth_m, in.settings.normals, normal_out);
  }
  return normal_near_border(in, s, depth_m, normal_out);
}

// The voxel passes compute each sample's key kKeysAhead samples before they
// use it, and prefetch its table slot then (unless it is the key in use: most
// samples share the voxel of the ones before): a new key's slot is a cache
// miss in a table of megabytes, and the pass would otherwise wait for it. The
// same keys, in the same order. The lid_chest push (98 K samples and two
// coarsening trials a frame) 5.4 -> 4.6 ms, the drawer's 4.4 -> 3.9 ms. (The
// ring written as a class, its keys and the run behind references, measured
// 6.0 and 4.4 ms: no faster than no prefetch. Each pass keeps its ring in a
// local array, and the helpers below are inlined into it.)
constexpr size_t kKeysAhead = 8;

// Sample k's voxel key at the edge of inverse_voxel.
ARTSEG_FORCE_INLINE int64_t sample_key(const SampleRun& run, const FrameInputs& in, float inverse_voxel, size_t k) {
  const Sample& s = run[k];
  return voxel_key(in.rays.point(pixel_of(s, in.depth.width), depth_of(s, in)), inverse_voxel, run.tag);
}

ARTSEG_FORCE_INLINE void prefetch_slot(Span<const VoxelScratch::Cell> table, int64_t key) {
#if defined(__GNUC__)
  __builtin_prefetch(&table[static_cast<size_t>(hash_key(key)) & (table.size() - 1)]);
#else
  (void)table;
  (void)key;
#endif
}

// The ring's start: the keys of samples [0, kKeysAhead), their slots prefetched.
ARTSEG_FORCE_INLINE void prime_keys(int64_t (&ahead)[kKeysAhead], const SampleRun& run, const FrameInputs& in,
                                    float inverse_voxel, Span<const VoxelScratch::Cell> table) {
  for (size_t k = 0; k < kKeysAhead && k < run.count; ++k) {
    ahead[k] = sample_key(run, in, inverse_voxel, k);
    prefetch_slot(table, ahead[k]);
  }
}

// Sample k's key (k = 0, 1, ... in turn); the ring takes sample k +
// kKeysAhead's in its place, its slot prefetched unless it is the same key.
ARTSEG_FORCE_INLINE int64_t take_key(int64_t (&ahead)[kKeysAhead], size_t k, const SampleRun& run,
                                     const FrameInputs& in, float inverse_voxel,
                                     Span<const VoxelScratch::Cell> table) {
  const int64_t key = ahead[k % kKeysAhead];
  if (k + kKeysAhead < run.count) {
    const int64_t next = sample_key(run, in, inverse_voxel, k + kKeysAhead);
    ahead[k % kKeysAhead] = next;
    if (next != key) prefetch_slot(table, next);
  }
  return key;
}

// The slot of key in the table: its cell, or the empty slot where it goes.
size_t find_slot(Span<const VoxelScratch::Cell> table, int64_t key) {
  const size_t mask = table.size() - 1;
  size_t slot = static_cast<size_t>(hash_key(key)) & mask;
  while (table[slot].key != kEmptyKey && table[slot].key != key) slot = (slot + 1) & mask;
  return slot;
}

// Empties the cells insertion_order[begin, end) names (the table held only those).
void clear_inserted(Span<VoxelScratch::Cell> table, const VoxelScratch& scratch, size_t begin, size_t end) {
  for (size_t k = begin; k < end; ++k) table[scratch.insertion_order[k]].key = kEmptyKey;
}

// Forgets the remembered keys (a pass's table changes between passes).
void forget_recent(VoxelScratch& scratch) {
  for (VoxelScratch::RecentKey& r : scratch.recent) r = VoxelScratch::RecentKey{kEmptyKey, 0};
}

VoxelScratch::RecentKey& recent_of(VoxelScratch& scratch, const Sample& s) {
  return scratch.recent[static_cast<size_t>(s.u) & (VoxelScratch::kRecentKeys - 1)];
}

// A coarsening trial: whether the run's cells at this edge fit, i.e. whether
// at most limit - cells_before new cells are needed. The table is left as it
// was. A key equal to the previous sample's or to the last one of its column
// (mod kRecentKeys) is in the table already: no probe.
bool run_fits(const SampleRun& run, const FrameInputs& in, float voxel_m, size_t cells_before, size_t limit,
              Span<VoxelScratch::Cell> table, VoxelScratch& scratch) {
  if (cells_before >= limit) return run.count == 0;
  // Each sample makes at most one cell.
  if (run.count <= limit - cells_before) return true;
  forget_recent(scratch);
  const float inverse_voxel = 1.0f / voxel_m;
  size_t cell_count = cells_before;
  VoxelScratch::RecentKey last{kEmptyKey, 0};
  bool fits = true;
  int64_t ahead[kKeysAhead];
  prime_keys(ahead, run, in, inverse_voxel, table);
  for (size_t k = 0; k < run.count; ++k) {
    const Sample& s = run[k];
    const int64_t key = take_key(ahead, k, run, in, inverse_voxel, table);
    VoxelScratch::RecentKey& recent = recent_of(scratch, s);
    if (key == last.key || key == recent.key) {
      if (key == last.key) recent = last;
      continue;
    }
    const size_t slot = find_slot(table, key);
    last = VoxelScratch::RecentKey{key, slot};
    recent = last;
    if (table[slot].key == key) continue;
    if (cell_count == limit) {
      fits = false;
      break;
    }
    table[slot].key = key;
    scratch.insertion_order[cell_count++] = static_cast<uint32_t>(slot);
  }
  clear_inserted(table, scratch, cells_before, cell_count);
  return fits;
}

// Adds the run's samples to the table at one edge, with their normals, until
// a new cell would outnumber limit (the pass then stops, as a partial pass,
// and returns false: exactly when run_fits says the run does not fit).
bool add_run(const SampleRun& run, const FrameInputs& in, float voxel_m, size_t limit, Span<VoxelScratch::Cell> table,
             VoxelScratch& scratch, size_t& cell_count) {
  forget_recent(scratch);
  const float inverse_voxel = 1.0f / voxel_m;
  VoxelScratch::RecentKey last{kEmptyKey, 0};
  int64_t ahead[kKeysAhead];
  prime_keys(ahead, run, in, inverse_voxel, table);
  for (size_t k = 0; k < run.count; ++k) {
    const Sample& s = run[k];
    const size_t pixel = pixel_of(s, in.depth.width);
    const float depth_m = depth_of(s, in);
    const Vec3f p = in.rays.point(pixel, depth_m);
    const int64_t key = take_key(ahead, k, run, in, inverse_voxel, table);
    VoxelScratch::RecentKey& recent = recent_of(scratch, s);
    if (key == last.key) {
      recent = last;
    } else if (key == recent.key) {
      last = recent;
    } else {
      const size_t slot = find_slot(table, key);
      VoxelScratch::Cell& cell = table[slot];
      if (cell.key == kEmptyKey) {
        if (cell_count == limit) return false;
        cell = VoxelScratch::Cell{key, {0, 0, 0}, {0, 0, 0}, 0, static_cast<uint32_t>(pixel)};
        scratch.insertion_order[cell_count++] = static_cast<uint32_t>(slot);
      }
      last = VoxelScratch::RecentKey{key, slot};
      recent = last;
    }
    VoxelScratch::Cell& cell = table[last.slot];
    cell.sum[0] += p.x();
    cell.sum[1] += p.y();
    cell.sum[2] += p.z();
    Vec3f n = Vec3f::Zero();
    if (normal_here(in, s, depth_m, n)) {
      cell.normal_sum[0] += n.x();
      cell.normal_sum[1] += n.y();
      cell.normal_sum[2] += n.z();
    }
    ++cell.count;
  }
  return true;
}

// Adds the run at the first edge of voxel_m, voxel_m * factor, ... (at most
// max_coarsening steps) where it fits, or partially at the last edge; returns
// whether it fitted and sets voxel_out to the edge. The same cells as trials
// (run_fits) at each edge followed by one add_run at the chosen edge: at the
// step where the last build fitted (scratch.fitted_step) and at the last one,
// add_run is the trial itself (undone when it stops short and a coarser edge
// remains); before it run_fits tries the finer edges.
bool add_coarsened(const SampleRun& run, const FrameInputs& in, size_t limit, int& fitted_step,
                   Span<VoxelScratch::Cell> table, VoxelScratch& scratch, size_t& cell_count, float& voxel_out) {
  const size_t cells_before = cell_count;
  float voxel_m = in.settings.voxel_m;
  for (int step = 0;; ++step) {
    const bool last = step >= in.settings.max_coarsening;
    if (last || step >= fitted_step) {
      const bool fits = add_run(run, in, voxel_m, limit, table, scratch, cell_count);
      if (fits || last) {
        fitted_step = step;
        voxel_out = voxel_m;
        return fits;
      }
      clear_inserted(table, scratch, cells_before, cell_count);
      cell_count = cells_before;
    } else if (run_fits(run, in, voxel_m, cells_before, limit, table, scratch)) {
      add_run(run, in, voxel_m, limit, table, scratch, cell_count);
      fitted_step = step;
      voxel_out = voxel_m;
      return true;
    }
    voxel_m *= in.settings.coarsening_factor;
  }
}

// The one scan of the image: the eligible pixels of each label, in scan order.
void gather(const DepthView& depth, Span<const PixelLabel> labels, const RayTable& rays, const DepthTable& table,
            const Vec3f* roi_centre_m, float roi_radius_m, VoxelScratch& scratch, SampleRun& dynamic_run,
            SampleRun& static_run) {
  const float roi2 = roi_radius_m * roi_radius_m;
  Sample* samples = scratch.samples.data();
  size_t dynamic_end = 0;
  size_t static_begin = scratch.samples.size();
  for (int v = 0; v < depth.height; ++v) {
    const uint16_t* row = depth.counts + static_cast<size_t>(v) * depth.stride;
    const size_t row_start = static_cast<size_t>(v) * static_cast<size_t>(depth.width);
    for (int u = 0; u < depth.width; ++u) {
      const size_t pixel = row_start + static_cast<size_t>(u);
      const PixelLabel label = labels[pixel];
      if (label != PixelLabel::kDynamic && label != PixelLabel::kStatic) continue;
      const float z = table.metres(row[u]);
      if (z <= 0.0f) continue;
      if (roi_centre_m != nullptr && (rays.point(pixel, z) - *roi_centre_m).squaredNorm() > roi2) continue;
      const Sample s{static_cast<uint16_t>(u), static_cast<uint16_t>(v)};
      if (label == PixelLabel::kDynamic) {
        samples[dynamic_end++] = s;
      } else {
        samples[--static_begin] = s;
      }
    }
  }
  dynamic_run = SampleRun{samples, 1, dynamic_end, 1};
  static_run = SampleRun{samples + scratch.samples.size() - 1, -1, scratch.samples.size() - static_begin, 0};
}

#undef ARTSEG_FORCE_INLINE
#undef ARTSEG_NO_INLINE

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

void VoxelScratch::reserve(Arena& arena, size_t cloud_capacity, size_t pixel_count) {
  cells = arena.allocate<Cell>(next_power_of_two(cloud_capacity + cloud_capacity / 3 + 1));
  insertion_order = arena.allocate<uint32_t>(cloud_capacity);
  recent = arena.allocate<RecentKey>(kRecentKeys);
  tree_keys = arena.allocate<KdSortKey>(cloud_capacity);
  samples = arena.allocate<Sample>(pixel_count);
  fitted_step[0] = 0;
  fitted_step[1] = 0;
}

Span<VoxelScratch::Cell> VoxelScratch::table_for(size_t cell_limit) const {
  return cells.first(std::min(cells.size(), next_power_of_two(2 * cell_limit + 1)));
}

void build_frame_cloud(const DepthView& depth, Span<const PixelLabel> labels,
                       const RayTable& rays, const DepthTable& table, const Vec3f* roi_centre_m,
                       const CloudSettings& settings, VoxelScratch& scratch, FrameCloud& out) {
  const size_t capacity = std::min(out.capacity(), scratch.insertion_order.size());
  const size_t pixels = static_cast<size_t>(depth.width) * static_cast<size_t>(depth.height);
  out.count = 0;
  out.dynamic_count = 0;
  out.voxel_m = settings.voxel_m;
  out.dynamic_voxel_m = settings.voxel_m;
  if (scratch.samples.size() < pixels || labels.size() < pixels) {
    out.truncated = true;  // scratch not reserved for this image: no cloud rather than a partial scan
    out.tree.build(out.positions_m.data(), 0, out.tree_order, out.tree_nodes);
    return;
  }
  // The table of this build: at most half full (the cells' order, their
  // first-seen order, does not depend on the table's size).
  Span<VoxelScratch::Cell> cells = scratch.table_for(capacity);
  for (VoxelScratch::Cell& cell : cells) cell.key = kEmptyKey;
  SampleRun dynamic_run;
  SampleRun static_run;
  gather(depth, labels, rays, table, roi_centre_m, settings.roi_radius_m, scratch, dynamic_run, static_run);
  const FrameInputs in{depth, rays, table, settings};
  // The dynamic points first, at the fine edge: they carry the motion. They may
  // take at most half the capacity before their edge grows too (at most
  // max_coarsening times; the last edge stays even if it does not fit).
  const size_t dynamic_limit = capacity / 2;
  size_t cell_count = 0;
  float dynamic_voxel_m = settings.voxel_m;
  const bool dynamic_fits =
      add_coarsened(dynamic_run, in, dynamic_limit, scratch.fitted_step[0], cells, scratch, cell_count, dynamic_voxel_m);
  // The static points into what is left (after the dynamic cells, or the
  // limit where their pass stopped), coarsened the same way. A trial counts
  // the static cells on their own, after the dynamic ones (the two never
  // share a key).
  float static_voxel_m = settings.voxel_m;
  const bool static_fits =
      add_coarsened(static_run, in, capacity, scratch.fitted_step[1], cells, scratch, cell_count, static_voxel_m);
  out.dynamic_voxel_m = dynamic_voxel_m;
  out.truncated = !(dynamic_fits && static_fits);
  out.voxel_m = static_voxel_m;
  out.count = cell_count;
  for (size_t k = 0; k < cell_count; ++k) {
    const VoxelScratch::Cell& cell = cells[scratch.insertion_order[k]];
    const float inverse_count = 1.0f / static_cast<float>(cell.count);
    out.positions_m[k] = Vec3f(cell.sum[0], cell.sum[1], cell.sum[2]) * inverse_count;
    const Vec3f normal_sum(cell.normal_sum[0], cell.normal_sum[1], cell.normal_sum[2]);
    const float length = normal_sum.norm();
    out.normals[k] = length > 1e-6f ? Vec3f(normal_sum / length) : Vec3f::Zero();
    out.pixels[k] = cell.pixel;
    const bool dynamic = (cell.key >> 60) & 1;  // the tag of voxel_key()
    out.labels[k] = dynamic ? PixelLabel::kDynamic : PixelLabel::kStatic;
    if (dynamic) ++out.dynamic_count;
  }
  out.tree.build(out.positions_m.data(), out.count, out.tree_order, out.tree_nodes, scratch.tree_keys);
}

}  // namespace artseg::cloud
