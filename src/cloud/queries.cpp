#include "cloud/queries.hpp"

#include "cloud/voxel_key.hpp"

namespace artseg::cloud {

size_t select_queries(const FrameCloud& cloud, float voxel_m, VoxelScratch& scratch,
                      Span<uint32_t> out) {
  for (VoxelScratch::Cell& cell : scratch.cells) cell.key = kEmptyKey;
  const size_t mask = scratch.cells.size() - 1;
  const float inverse_voxel = 1.0f / voxel_m;
  size_t cells = 0;
  for (size_t k = 0; k < cloud.count && cells < scratch.insertion_order.size(); ++k) {
    if (cloud.labels[k] != PixelLabel::kDynamic) continue;
    const int64_t key = voxel_key(cloud.positions_m[k], inverse_voxel);
    size_t slot = static_cast<size_t>(hash_key(key)) & mask;
    while (scratch.cells[slot].key != kEmptyKey && scratch.cells[slot].key != key) {
      slot = (slot + 1) & mask;
    }
    if (scratch.cells[slot].key == key) continue;
    scratch.cells[slot].key = key;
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
