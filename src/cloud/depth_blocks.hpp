// The range of valid depths in each block of an image (the background's), so
// that label_pixels can rule out a pixel's search window without reading it.
//
// A pixel that is not static at its centre searches the background within
// static_search_px for a depth within its threshold: (2r + 1)^2 reads, for
// every pixel of the moving part in every frame. When every valid background
// depth of the blocks the window touches lies farther than the threshold on
// one side, none of the window's can match and the pixel is dynamic.
#pragma once

#include <cstddef>

#include "cloud/depth_table.hpp"
#include "cloud/image_view.hpp"
#include "util/span.hpp"

namespace artseg::cloud {

// Valid depths in [low_m, high_m]; low_m > high_m when there are none.
struct DepthRange {
  float low_m;
  float high_m;

  // False only when no depth in the range is within bound_m of z_m by the
  // labels' test (|z - d| <= bound_m, the difference rounded to float): for
  // d >= low > z the rounded d - z is at least the rounded low - z
  // (rounding is monotone), and the magnitude of the rounded z - d is the
  // rounded d - z (round to nearest is symmetric); the same on the high side.
  // A NaN bound gives true (the caller's own test decides).
  bool may_hold(float z_m, float bound_m) const {
    if (low_m > high_m) return false;
    if (low_m > z_m && low_m - z_m > bound_m) return false;
    if (high_m < z_m && z_m - high_m > bound_m) return false;
    return true;
  }
};

class DepthBlocks {
 public:
  static constexpr int kBlockPx = 8;

  // Blocks of an image of this size (0 for an image without pixels).
  static size_t entries(int width, int height);

  // The ranges of depth's metres (table.metres of each count, valid when
  // > 0) in storage (entries(depth.width, depth.height) ranges; kept).
  void build(const DepthView& depth, const DepthTable& table, Span<DepthRange> storage);

  // Whether the blocks were built for an image of this size.
  bool covers(int width, int height) const {
    return width == width_ && height == height_ && !ranges_.empty();
  }

  // The valid depths of the pixels [x0, x1] x [y0, y1] (inside the image,
  // x0 <= x1, y0 <= y1) lie in the returned range: the union of the ranges
  // of the blocks they touch.
  DepthRange range_of(int x0, int y0, int x1, int y1) const {
    DepthRange out = ranges_[index(x0 / kBlockPx, y0 / kBlockPx)];
    for (int by = y0 / kBlockPx; by <= y1 / kBlockPx; ++by) {
      for (int bx = x0 / kBlockPx; bx <= x1 / kBlockPx; ++bx) {
        const DepthRange& r = ranges_[index(bx, by)];
        out.low_m = r.low_m < out.low_m ? r.low_m : out.low_m;
        out.high_m = r.high_m > out.high_m ? r.high_m : out.high_m;
      }
    }
    return out;
  }

 private:
  size_t index(int bx, int by) const {
    return static_cast<size_t>(by) * static_cast<size_t>(blocks_x_) + static_cast<size_t>(bx);
  }
  Span<DepthRange> ranges_;
  int width_ = 0, height_ = 0, blocks_x_ = 0;
};

}  // namespace artseg::cloud
