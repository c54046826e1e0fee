#include "segment/projected_fill.hpp"

#include <algorithm>
#include <cmath>

namespace artseg::segment {

size_t fill_unmeasured_part(const geometry::PinholeCamera& camera, const cloud::DepthView& depth,
                            const cloud::MaskView& person, const cloud::FrameCloud& reference,
                            Span<const uint8_t> part_flags, const geometry::RigidMotion& T_frame_ref,
                            const ProjectedFillSettings& settings, Span<uint8_t> mask) {
  if (!settings.enabled || depth.width <= 0 || depth.height <= 0) return 0;
  const Eigen::Matrix3f rotation = T_frame_ref.rotation.cast<float>();
  const Eigen::Vector3f translation = T_frame_ref.translation.cast<float>();
  const auto width = static_cast<size_t>(depth.width);
  const double focal_px = std::max(camera.fx, camera.fy);
  size_t added = 0;
  for (size_t k = 0; k < reference.count && k < part_flags.size(); ++k) {
    if (part_flags[k] == 0) continue;
    const Eigen::Vector3f p = rotation * reference.positions_m[k] + translation;
    if (!(p.z() > 0.0f)) continue;
    const double edge_m =
        reference.labels[k] == cloud::PixelLabel::kDynamic ? reference.dynamic_voxel_m : reference.voxel_m;
    const double radius_px =
        std::min(settings.max_radius_px, settings.radius_factor * focal_px * edge_m / static_cast<double>(p.z()));
    const Eigen::Vector2d centre = camera.project(p.cast<double>());
    if (!std::isfinite(centre.x()) || !std::isfinite(centre.y())) continue;
    // The pixels whose centres lie within radius_px of the projection (the
    // nearest pixel always: a far point still covers the pixel it falls in).
    const double reach = std::max(radius_px, 0.5);
    const double u_low = std::ceil(centre.x() - reach), u_high = std::floor(centre.x() + reach);
    const double v_low = std::ceil(centre.y() - reach), v_high = std::floor(centre.y() + reach);
    if (u_high < 0.0 || v_high < 0.0 || u_low >= depth.width || v_low >= depth.height) continue;
    const int u0 = static_cast<int>(std::max(u_low, 0.0));
    const int u1 = static_cast<int>(std::min(u_high, static_cast<double>(depth.width - 1)));
    const int v0 = static_cast<int>(std::max(v_low, 0.0));
    const int v1 = static_cast<int>(std::min(v_high, static_cast<double>(depth.height - 1)));
    const double reach2 = reach * reach;
    for (int v = v0; v <= v1; ++v) {
      const double dv = static_cast<double>(v) - centre.y();
      for (int u = u0; u <= u1; ++u) {
        const double du = static_cast<double>(u) - centre.x();
        if (du * du + dv * dv > reach2) continue;
        const size_t pixel = static_cast<size_t>(v) * width + static_cast<size_t>(u);
        if (mask[pixel] != 0 || depth.at(u, v) != 0) continue;
        if (person.present() && person.at(u, v)) continue;
        mask[pixel] = 255;
        ++added;
      }
    }
  }
  return added;
}

}  // namespace artseg::segment
