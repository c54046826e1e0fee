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

#include "cloud/image_view.hpp"
#include "cloud/labels.hpp"
#include "util/span.hpp"

namespace artseg::segment {

// mask: 255 = part, 0 = not, grown in place; returns the pixels added.
// qualifies(pixel, z_m) judges a continuous candidate. Deterministic; no allocation.
template <typename Qualifies>
size_t grow_connected(const cloud::DepthView& depth, const cloud::LabelSettings& range, double continuity_factor,
                      int max_sweeps, Span<uint8_t> mask, const Qualifies& qualifies) {
  // Mask values while growing: kChecked marks a pixel found not to qualify (it
  // is cleared to 0 at the end), so each pixel is judged at most once.
  constexpr uint8_t kPart = 255;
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
  int first_row = depth.height, last_row = -1;
  for (int v = 0; v < depth.height; ++v) {
    for (size_t k = static_cast<size_t>(v) * width; k < static_cast<size_t>(v + 1) * width; ++k) {
      if (mask[k] == kPart) {
        first_row = std::min(first_row, v);
        last_row = v;
        break;
      }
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
      bool has_part = false;
      for (int i = 0; i < depth.width; ++i) {
        const int u = forward ? i : depth.width - 1 - i;
        if (try_take(u, v, u - step, v) || try_take(u, v, u, v - step)) ++added_now;
        has_part = has_part || mask[static_cast<size_t>(v) * width + static_cast<size_t>(u)] == kPart;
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
