// Per-pixel labels of a frame against the background (ALGORITHM.md stage 0):
// invalid (no depth or out of range), person (the mask, grown), static
// (|D_i - D_bg| within the depth-dependent threshold for some background
// pixel within static_search_px) or dynamic.
#pragma once

#include <cstdint>

#include "cloud/image_view.hpp"
#include "util/span.hpp"

namespace artseg::cloud {

enum class PixelLabel : uint8_t { kInvalid = 0, kPerson = 1, kStatic = 2, kDynamic = 3 };

struct LabelSettings {
  double min_depth_m = 0.3;
  double max_depth_m = 4.5;            // Kinect v2 range
  double static_min_threshold_m = 0.02;  // the authors' fixed threshold
  double static_sigma_factor = 3.0;    // ... grown to 3 sigma_z(z) at depth
  int person_grow_px = 4;              // the authors grow the person mask by ~4 px
  // A pixel is static when the background within this many pixels matches
  // it: at depth edges a time-of-flight camera's lateral jitter (~1.6 px) and
  // mixed pixels would otherwise make the static scene look like motion.
  int static_search_px = 2;
};

// The valid depth of a count, or 0 when it is no measurement or out of range.
inline float depth_or_zero_m(uint16_t count, double unit_m, const LabelSettings& s) {
  const double z = count_metres(count, unit_m);
  return (count != 0 && z >= s.min_depth_m && z <= s.max_depth_m) ? static_cast<float>(z) : 0.0f;
}

// labels_out and scratch hold width * height entries each (scratch is the
// grown person mask). The background and the frame share the frame's size.
void label_pixels(const DepthView& frame, const DepthView& background, const MaskView& person,
                  const LabelSettings& settings, Span<uint8_t> scratch,
                  Span<PixelLabel> labels_out);

class DepthTable;
class DepthBlocks;
// The same labels, bit for bit, with both images' counts converted by a table
// built for their unit_m and settings' range (the push path's form).
// background_blocks (depth_blocks.hpp), when built from this background with
// this table, lets a search window whose blocks hold no matching depth be
// skipped (the same labels again); nullptr or blocks of another size: none.
void label_pixels(const DepthView& frame, const DepthView& background, const MaskView& person,
                  const DepthTable& table, const LabelSettings& settings, Span<uint8_t> scratch,
                  Span<PixelLabel> labels_out, const DepthBlocks* background_blocks = nullptr);

// label_pixels' output with the person mask from its output without one (of
// the same frame, in labels): a labelled pixel (not invalid) under the grown
// person mask becomes kPerson, the rest stays (the same labels, bit for bit:
// the person test comes first for every pixel with a valid depth). grown
// receives the grown mask; temp and grown hold width * height entries.
void add_person_labels(const MaskView& person, const LabelSettings& settings, Span<uint8_t> temp,
                       Span<uint8_t> grown, Span<PixelLabel> labels);

// A box dilation of mask (non-zero = set) by radius_px (< 0 counts as 0), separable: out and
// temp hold width * height entries.
void dilate_mask(const MaskView& mask, int radius_px, Span<uint8_t> temp, Span<uint8_t> out);

}  // namespace artseg::cloud
