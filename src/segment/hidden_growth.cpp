#include "segment/hidden_growth.hpp"

#include <algorithm>
#include <cmath>

#include "cloud/depth_noise.hpp"
#include "segment/connected_growth.hpp"
#include "segment/seen_through.hpp"
#include "segment/visibility.hpp"

namespace artseg::segment {

size_t grow_mask_over_hidden(const cloud::DepthView& depth, Span<const cloud::PixelLabel> labels,
                             const cloud::RayTable& rays, const cloud::LabelSettings& range,
                             const geometry::PinholeCamera& camera, const cloud::DepthView& reference_depth,
                             const geometry::RigidMotion& T_ref_frame, const HiddenGrowSettings& settings,
                             Span<uint8_t> mask) {
  if (!settings.enabled || depth.width <= 0 || depth.height <= 0) return 0;
  const Eigen::Matrix3f rotation = T_ref_frame.rotation.cast<float>();
  const Eigen::Vector3f translation = T_ref_frame.translation.cast<float>();
  const FrameImage reference{reference_depth, {}};  // for pixel_of (no person in the reference)

  // Whether the pixel, of depth z_m, is a hidden face of the part.
  const auto qualifies = [&](size_t pixel, float z_m) {
    if (labels[pixel] != cloud::PixelLabel::kDynamic) return false;
    // Farther than the reference at its own pixel: seen through where the
    // part was (into a chest, an oven), not a face of the part, which moved
    // out of the furniture.
    if (seen_through_reference(reference_depth, pixel, z_m, range)) return false;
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
  return grow_connected(depth, range, settings.continuity_factor, settings.max_sweeps, mask, qualifies);
}

}  // namespace artseg::segment
