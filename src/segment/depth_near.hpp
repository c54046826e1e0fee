// What a frame measured around the pixel a point falls on: the surface test
// that the growth over vacated places and the growth consistent with the
// motion share (ALGORITHM.md stage 5).
#pragma once

#include <cmath>

#include "cloud/image_view.hpp"
#include "cloud/labels.hpp"
#include "segment/visibility.hpp"

namespace artseg::segment {

enum class DepthNear {
  kNone,       // nothing measured near it, or something in front of it: no say
  kOnSurface,  // a pixel within search_px measured a depth within threshold_m of z_m
  kBeyond,     // not on a surface, and the centre pixel measured farther than z_m + threshold_m
};

// The window's verdict and, in the same pass, whether the centre pixel
// itself measured the surface (a point on a surface beside its own pixel
// only lies at the outline of what it landed near).
struct DepthNearAt {
  DepthNear near = DepthNear::kNone;
  bool centre_on_surface = false;
};

inline DepthNearAt depth_near_at(const cloud::DepthView& depth, const ImagePixel& pixel, double z_m,
                                 double threshold_m, const cloud::LabelSettings& labels, int search_px) {
  DepthNearAt result;
  bool beyond = false;
  for (int dv = -search_px; dv <= search_px; ++dv) {
    for (int du = -search_px; du <= search_px; ++du) {
      if (!depth.contains(pixel.u + du, pixel.v + dv)) continue;
      const float depth_m = cloud::depth_or_zero_m(depth.at(pixel.u + du, pixel.v + dv), depth.unit_m, labels);
      if (depth_m <= 0.0f) continue;
      const double difference_m = static_cast<double>(depth_m) - z_m;
      const bool centre = du == 0 && dv == 0;
      if (std::abs(difference_m) <= threshold_m) {
        result.near = DepthNear::kOnSurface;
        if (centre) result.centre_on_surface = true;
      } else if (centre) {
        beyond = difference_m > threshold_m;
      }
      // On the surface, with the centre already read: nothing later changes the answer.
      const bool centre_read = dv > 0 || (dv == 0 && du >= 0);
      if (result.near == DepthNear::kOnSurface && centre_read) return result;
    }
  }
  if (result.near != DepthNear::kOnSurface && beyond) result.near = DepthNear::kBeyond;
  return result;
}

inline DepthNear depth_near(const cloud::DepthView& depth, const ImagePixel& pixel, double z_m, double threshold_m,
                            const cloud::LabelSettings& labels, int search_px) {
  return depth_near_at(depth, pixel, z_m, threshold_m, labels, search_px).near;
}

}  // namespace artseg::segment
