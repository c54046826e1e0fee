#include "segment/surface_growth.hpp"

#include <cmath>

#include "cloud/depth_noise.hpp"
#include "segment/connected_growth.hpp"
#include "segment/seen_through.hpp"

namespace artseg::segment {

size_t grow_mask_over_surface(const cloud::DepthView& depth, Span<const cloud::PixelLabel> labels,
                              const cloud::RayTable& rays, const cloud::LabelSettings& range,
                              const cloud::FrameCloud& reference, Span<const uint8_t> part_flags,
                              const Box3f& part_box, const geometry::RigidMotion& T_ref_frame, float tau_m,
                              const PartMaskSettings& part_mask, const SurfaceGrowSettings& settings,
                              Span<uint8_t> mask, const cloud::DepthView& reference_depth) {
  if (!settings.enabled || depth.width <= 0 || depth.height <= 0 || reference.count == 0) return 0;
  const Eigen::Matrix3f rotation = T_ref_frame.rotation.cast<float>();
  const Eigen::Vector3f translation = T_ref_frame.translation.cast<float>();
  const auto vote_radius_m = static_cast<float>(part_mask.vote_radius_factor * static_cast<double>(reference.voxel_m));
  const auto qualifies = [&](size_t pixel, float z_m) {
    const cloud::PixelLabel label = labels[pixel];
    if (label != cloud::PixelLabel::kStatic && label != cloud::PixelLabel::kDynamic) return false;
    // Farther than the reference at its own pixel: seen through where the
    // part was (what an opened lid uncovers), not the part.
    if (label == cloud::PixelLabel::kDynamic && seen_through_reference(reference_depth, pixel, z_m, range)) {
      return false;
    }
    const Eigen::Vector3f x = rays.point(pixel, z_m);
    const Eigen::Vector3f x_ref = rotation * x + translation;
    if (!part_box.contains(x_ref)) return false;
    const cloud::Neighbor moved = reference.tree.nearest(x_ref, tau_m);
    if (!moved.found()) return false;
    const auto index = static_cast<size_t>(moved.index);
    const Eigen::Vector3f& normal = reference.normals[index];
    if (normal.squaredNorm() < 0.5f) return false;
    const double off_surface_m = std::abs(normal.dot(x_ref - reference.positions_m[index]));
    if (off_surface_m > cloud::static_threshold_m(z_m, range.static_min_threshold_m, range.static_sigma_factor)) {
      return false;
    }
    if (label == cloud::PixelLabel::kDynamic) return true;  // the static scene does not explain it
    const cloud::Neighbor still = reference.tree.nearest(x, tau_m);
    return still.found() && on_part(reference, part_flags, x, still, vote_radius_m);
  };
  return grow_connected(depth, range, settings.continuity_factor, settings.max_sweeps, mask, qualifies);
}

}  // namespace artseg::segment
