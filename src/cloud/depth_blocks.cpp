#include "cloud/depth_blocks.hpp"

#include <limits>

namespace artseg::cloud {
namespace {

int blocks_along(int pixels) { return (pixels + DepthBlocks::kBlockPx - 1) / DepthBlocks::kBlockPx; }

}  // namespace

size_t DepthBlocks::entries(int width, int height) {
  if (width <= 0 || height <= 0) return 0;
  return static_cast<size_t>(blocks_along(width)) * static_cast<size_t>(blocks_along(height));
}

void DepthBlocks::build(const DepthView& depth, const DepthTable& table, Span<DepthRange> storage) {
  const size_t count = entries(depth.width, depth.height);
  if (count == 0 || storage.size() < count) {  // not sized for this image: no blocks
    ranges_ = Span<DepthRange>();
    width_ = height_ = blocks_x_ = 0;
    return;
  }
  ranges_ = storage.first(count);
  width_ = depth.width;
  height_ = depth.height;
  blocks_x_ = blocks_along(depth.width);
  const float none_low = std::numeric_limits<float>::infinity();
  for (DepthRange& r : ranges_) r = DepthRange{none_low, -none_low};
  for (int v = 0; v < depth.height; ++v) {
    const uint16_t* row = depth.counts + static_cast<size_t>(v) * depth.stride;
    for (int u = 0; u < depth.width; ++u) {
      const float z = table.metres(row[u]);
      if (!(z > 0.0f)) continue;
      DepthRange& r = ranges_[index(u / kBlockPx, v / kBlockPx)];
      r.low_m = z < r.low_m ? z : r.low_m;
      r.high_m = z > r.high_m ? z : r.high_m;
    }
  }
}

}  // namespace artseg::cloud
