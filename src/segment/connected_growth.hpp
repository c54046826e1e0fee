// Growing a frame's part mask over pixels depth-continuous with it (ALGORITHM.md
// stage 5, the masks of every frame): raster sweeps, forward then backward,
// take a pixel next to a part pixel (left or above in the sweep's direction)
// whose depth differs from that neighbour's by at most continuity_factor of
// its own and which `qualifies`. Each pixel is judged once. Shared by
// grow_mask_over_hidden() and grow_mask_over_surface().
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "cloud/image_view.hpp"
#include "cloud/labels.hpp"
#include "util/span.hpp"

namespace artseg::segment {

// A part pixel's mask value (the growth's input and output: 255 or 0).
inline constexpr uint8_t kMaskPart = 255;
// Pixels a raster sweep skips at once when no part pixel is near them.
inline constexpr int kSkipBlock = 8;

// Whether any of count mask bytes from p is kMaskPart (255), eight at a
// time: a byte is 255 exactly when its complement is 0 (the zero-byte test).
inline bool any_part_in(const uint8_t* p, size_t count) {
  static_assert(kMaskPart == 255, "the zero-byte test finds 255 bytes");
  constexpr uint64_t kOnes = 0x0101010101010101ULL;
  constexpr uint64_t kHighs = 0x8080808080808080ULL;
  size_t k = 0;
  for (; k + 8 <= count; k += 8) {
    uint64_t word = 0;
    std::memcpy(&word, p + k, 8);
    const uint64_t complement = ~word;
    if (((complement - kOnes) & ~complement & kHighs) != 0) return true;
  }
  for (; k < count; ++k) {
    if (p[k] == kMaskPart) return true;
  }
  return false;
}

// mask: 255 = part, 0 = not, grown in place; returns the pixels added.
// qualifies(pixel, z_m) judges a continuous candidate. Deterministic; no allocation.
template <typename Qualifies>
size_t grow_connected(const cloud::DepthView& depth, const cloud::LabelSettings& range, double continuity_factor,
                      int max_sweeps, Span<uint8_t> mask, const Qualifies& qualifies) {
  // Mask values while growing: kChecked marks a pixel found not to qualify (it
  // is cleared to 0 at the end), so each pixel is judged at most once.
  constexpr uint8_t kPart = kMaskPart;
  constexpr uint8_t kChecked = 1;
  const auto width = static_cast<size_t>(depth.width);
  const auto continuity = static_cast<float>(continuity_factor);
  const auto depth_at = [&](int u, int v) { return cloud::depth_or_zero_m(depth.at(u, v), depth.unit_m, range); };
  // Takes (u, v) when it is continuous with a part neighbour and qualifies.
  const auto try_take = [&](int u, int v, int nu, int nv) {
    const size_t pixel = static_cast<size_t>(v) * width + static_cast<size_t>(u);
    if (mask[pixel] != 0 || !depth.contains(nu, nv)) return false;
    const size_t neighbour = static_cast<size_t>(nv) * width + static_cast<size_t>(nu);
    if (mask[neighbour] != kPart) return false;
    const float z = depth_at(u, v);
    const float z_neighbour = depth_at(nu, nv);
    if (z <= 0.0f || z_neighbour <= 0.0f || std::abs(z - z_neighbour) > continuity * z) return false;
    mask[pixel] = qualifies(pixel, z) ? kPart : kChecked;
    return mask[pixel] == kPart;
  };

  // The rows holding part pixels. A forward sweep takes a pixel only next to
  // a part pixel on its left or above, so it starts at the first such row and
  // ends past the last one once a row stays without part pixels; the backward
  // sweep likewise upward. The rows it skips could take nothing.
  uint8_t* const cells = mask.data();
  const int width_px = depth.width;
  int first_row = depth.height, last_row = -1;
  for (int v = 0; v < depth.height; ++v) {
    if (any_part_in(cells + static_cast<size_t>(v) * width, width)) {
      first_row = std::min(first_row, v);
      last_row = v;
    }
  }
  size_t added = 0;
  for (int sweep = 0; sweep < max_sweeps && last_row >= 0; ++sweep) {
    size_t added_now = 0;
    const bool forward = sweep % 2 == 0;
    const int step = forward ? 1 : -1;
    int new_first = depth.height, new_last = -1;
    bool previous_has_part = false;
    for (int v = forward ? first_row : last_row; v >= 0 && v < depth.height; v += step) {
      const bool inside = v >= first_row && v <= last_row;
      if (!inside && !previous_has_part) break;
      const uint8_t* const row = cells + static_cast<size_t>(v) * width;
      const int v_before = v - step;  // the row the sweep came from
      const uint8_t* const before =
          (v_before >= 0 && v_before < depth.height) ? cells + static_cast<size_t>(v_before) * width : nullptr;
      bool has_part = false;
      for (int i = 0; i < width_px;) {
        const int u = forward ? i : width_px - 1 - i;
        // A block of kSkipBlock pixels in sweep order, none with a part pixel
        // before it in the row (left, forward) or in the row swept before: none
        // can be taken (each one's earlier neighbour in the row is in the
        // block or before it and stays off the part). Same result, fewer reads.
        if (i >= 1 && i + kSkipBlock <= width_px) {
          const int block_low = forward ? u : u - (kSkipBlock - 1);  // leftmost pixel of the block
          const int beside_low = forward ? u - 1 : u - (kSkipBlock - 2);  // the pixels just before each
          if ((before == nullptr || !any_part_in(before + block_low, kSkipBlock)) &&
              !any_part_in(row + beside_low, kSkipBlock)) {
            // The block's last pixel in sweep order is not among those checked.
            has_part = has_part || row[forward ? u + kSkipBlock - 1 : u - (kSkipBlock - 1)] == kPart;
            i += kSkipBlock;
            continue;
          }
        }
        if (try_take(u, v, u - step, v) || try_take(u, v, u, v - step)) ++added_now;
        has_part = has_part || row[u] == kPart;
        ++i;
      }
      if (has_part) {
        new_first = std::min(new_first, v);
        new_last = std::max(new_last, v);
      }
      previous_has_part = has_part;
    }
    first_row = std::min(first_row, new_first);
    last_row = std::max(last_row, new_last);
    added += added_now;
    if (added_now == 0 && sweep > 0) break;
  }
  for (size_t k = 0; k < width * static_cast<size_t>(depth.height); ++k) {
    if (mask[k] == kChecked) mask[k] = 0;
  }
  return added;
}

}  // namespace artseg::segment
