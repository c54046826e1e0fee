// A frame's pixel that shows what lies behind the part's place in the
// reference (into a chest, an oven, what an opened lid uncovers): the mask
// growth rules leave it out of the part, which moved out of the furniture.
#pragma once

#include <cstddef>

#include "cloud/depth_noise.hpp"
#include "cloud/image_view.hpp"
#include "cloud/labels.hpp"

namespace artseg::segment {

// True when depth z_m at `pixel` (row-major index in the reference's image) is
// farther than the reference measured at that pixel by more than the static
// threshold there; false where the reference has no depth.
inline bool seen_through_reference(const cloud::DepthView& reference_depth, size_t pixel, float z_m,
                                   const cloud::LabelSettings& range) {
  const auto width = static_cast<size_t>(reference_depth.width);
  const float behind_m = cloud::depth_or_zero_m(
      reference_depth.at(static_cast<int>(pixel % width), static_cast<int>(pixel / width)), reference_depth.unit_m,
      range);
  return behind_m > 0.0f &&
         static_cast<double>(z_m - behind_m) >
             cloud::static_threshold_m(behind_m, range.static_min_threshold_m, range.static_sigma_factor);
}

}  // namespace artseg::segment
