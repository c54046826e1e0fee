#include "cloud/queries.hpp"

#include <algorithm>

#include "cloud/voxel_key.hpp"

namespace artseg::cloud {

size_t select_queries(const FrameCloud& cloud, float voxel_m, VoxelScratch& scratch,
                      Span<uint32_t> out) {
  // At most one cell per dynamic point, capped by insertion_order.
  Span<VoxelScratch::Cell> table = scratch.table_for(std::min(cloud.count, scratch.insertion_order.size()));
  for (VoxelScratch::Cell& cell : table) cell.key = kEmptyKey;
  const size_t mask = table.size() - 1;
  const float inverse_voxel = 1.0f / voxel_m;
  size_t cells = 0;
  for (size_t k = 0; k < cloud.count && cells < scratch.insertion_order.size(); ++k) {
    if (cloud.labels[k] != PixelLabel::kDynamic) continue;
    const int64_t key = voxel_key(cloud.positions_m[k], inverse_voxel);
    size_t slot = static_cast<size_t>(hash_key(key)) & mask;
    while (table[slot].key != kEmptyKey && table[slot].key != key) {
      slot = (slot + 1) & mask;
    }
    if (table[slot].key == key) continue;
    table[slot].key = key;
    scratch.insertion_order[cells++] = static_cast<uint32_t>(k);  // the point, not the cell
  }
  if (cells <= out.size()) {
    for (size_t k = 0; k < cells; ++k) out[k] = scratch.insertion_order[k];
    return cells;
  }
  for (size_t k = 0; k < out.size(); ++k) {
    out[k] = scratch.insertion_order[k * cells / out.size()];
  }
  return out.size();
}

}  // namespace artseg::cloud
