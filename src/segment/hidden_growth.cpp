#include "segment/hidden_growth.hpp"

#include <algorithm>
#include <cmath>

#include "cloud/depth_noise.hpp"
#include "segment/visibility.hpp"

namespace artseg::segment {
namespace {

// Mask values while growing: kChecked marks a pixel found not to qualify (it
// is cleared to 0 at the end), so each pixel is judged at most once.
constexpr uint8_t kPart = 255;
constexpr uint8_t kChecked = 1;

}  // namespace

size_t grow_mask_over_hidden(const cloud::DepthView& depth, Span<const cloud::PixelLabel> labels,
                             const cloud::RayTable& rays, const cloud::LabelSettings& range,
                             const geometry::PinholeCamera& camera, const cloud::DepthView& reference_depth,
                             const geometry::RigidMotion& T_ref_frame, const HiddenGrowSettings& settings,
                             Span<uint8_t> mask) {
  if (!settings.enabled || depth.width <= 0 || depth.height <= 0) return 0;
  const Eigen::Matrix3f rotation = T_ref_frame.rotation.cast<float>();
  const Eigen::Vector3f translation = T_ref_frame.translation.cast<float>();
  const auto width = static_cast<size_t>(depth.width);
  const auto continuity = static_cast<float>(settings.continuity_factor);
  const FrameImage reference{reference_depth, {}};  // for pixel_of (no person in the reference)

  const auto depth_at = [&](int u, int v) { return cloud::depth_or_zero_m(depth.at(u, v), depth.unit_m, range); };
  // Whether the pixel, of depth z_m, is a hidden face of the part.
  const auto qualifies = [&](size_t pixel, float z_m) {
    if (labels[pixel] != cloud::PixelLabel::kDynamic) return false;
    // Farther than the reference at its own pixel: seen through where the
    // part was (into a chest, an oven), not a face of the part, which moved
    // out of the furniture.
    const float behind_m = cloud::depth_or_zero_m(
        reference_depth.at(static_cast<int>(pixel % width), static_cast<int>(pixel / width)), reference_depth.unit_m,
        range);
    if (behind_m > 0.0f &&
        static_cast<double>(z_m - behind_m) >
            cloud::static_threshold_m(behind_m, range.static_min_threshold_m, range.static_sigma_factor)) {
      return false;
    }
    const Eigen::Vector3f x_ref = rotation * rays.point(pixel, z_m) + translation;
    ImagePixel seen_at;
    if (!pixel_of(camera, reference, x_ref, seen_at)) return false;
    const float seen_m = cloud::depth_or_zero_m(reference_depth.at(seen_at.u, seen_at.v), reference_depth.unit_m, range);
    if (seen_m <= 0.0f) return false;
    const double z_ref = static_cast<double>(x_ref.z());
    const double threshold_m = cloud::static_threshold_m(z_ref, range.static_min_threshold_m, range.static_sigma_factor);
    // Behind what the reference saw, or on it (where a face leaves the part's
    // seen surface, at its edge): not in front of it.
    return z_ref >= static_cast<double>(seen_m) - threshold_m;
  };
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
  for (int sweep = 0; sweep < settings.max_sweeps && last_row >= 0; ++sweep) {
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
