#include "segment/part_mask.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "cloud/depth_noise.hpp"
#include "segment/box_window.hpp"
#include "segment/reference_pixels.hpp"

namespace artseg::segment {

bool on_part(const cloud::FrameCloud& reference, Span<const uint8_t> part_flags, const Eigen::Vector3f& x_ref,
             const cloud::Neighbor& nearest, float vote_radius_m) {
  if (part_flags[static_cast<size_t>(nearest.index)] != 0) return true;
  if (!(vote_radius_m > 0.0f)) return false;
  size_t part = 0, other = 0;
  reference.tree.radius_search(x_ref, vote_radius_m, [&](uint32_t index, float) {
    if (part_flags[index] != 0) {
      ++part;
    } else {
      ++other;
    }
  });
  return part > other;
}

Box3f part_bounds(const cloud::FrameCloud& reference, Span<const uint8_t> part_flags, float margin_m) {
  Box3f box;
  for (size_t k = 0; k < reference.count; ++k) {
    if (part_flags[k] == 0) continue;
    box.low = box.low.cwiseMin(reference.positions_m[k]);
    box.high = box.high.cwiseMax(reference.positions_m[k]);
  }
  box.low.array() -= margin_m;
  box.high.array() += margin_m;
  return box;
}

namespace {

// The one implementation of both forms: metres_of(count) is the valid depth
// of a depth count in metres, or 0 (depth_or_zero_m, or its table).
template <typename MetresOf>
size_t part_mask_with(const cloud::DepthView& depth, const MetresOf& metres_of, Span<const cloud::PixelLabel> labels,
                      const cloud::RayTable& rays, const cloud::LabelSettings& range,
                      const cloud::FrameCloud& reference, Span<const uint8_t> part_flags, const Box3f& part_box,
                      const geometry::RigidMotion& T_ref_frame, float tau_m, const PartMaskSettings& settings,
                      Span<uint8_t> mask_out, const ReferencePixels* pixels) {
  if (depth.width <= 0 || depth.height <= 0) return 0;  // no pixels (nor a size to fill)
  const ReferencePixels none;
  const ReferencePixels& seen = (pixels != nullptr && settings.reference_pixels) ? *pixels : none;
  const auto vote_radius_m = static_cast<float>(settings.vote_radius_factor * static_cast<double>(reference.voxel_m));
  const Eigen::Matrix3f rotation = T_ref_frame.rotation.cast<float>();
  const Eigen::Vector3f translation = T_ref_frame.translation.cast<float>();
  // Only pixels whose rays can see the box can pass part_box.contains() below.
  const BoxWindow window = box_window(part_box, T_ref_frame);
  const PixelRect rect = window_rect(window, rays, depth.width, depth.height);  // the window's rows and columns
  const size_t image_pixels = static_cast<size_t>(depth.width) * static_cast<size_t>(depth.height);
  std::fill(mask_out.begin(), mask_out.begin() + static_cast<std::ptrdiff_t>(image_pixels), uint8_t{0});
  size_t count = 0;
  for (int v = rect.v_begin; v < std::min(rect.v_end, depth.height); ++v) {
    for (int u = rect.u_begin; u < std::min(rect.u_end, depth.width); ++u) {
      const size_t pixel = static_cast<size_t>(v) * static_cast<size_t>(depth.width) + static_cast<size_t>(u);
      const cloud::PixelLabel label = labels[pixel];
      if (label == cloud::PixelLabel::kInvalid || !window.contains(rays.ray(pixel))) continue;
      const float z = metres_of(depth.at(u, v));
      if (z <= 0.0f) continue;
      const Eigen::Vector3f x = rays.point(pixel, z);
      const Eigen::Vector3f x_ref = rotation * x + translation;
      if (!part_box.contains(x_ref)) continue;
      const cloud::Neighbor moved = reference.tree.nearest(x_ref, tau_m);
      if (!moved.found()) continue;
      // A reference pixel that saw x_ref on the part adds it; one judged off
      // (or not judged) leaves it to the voxels (reference_pixels.hpp).
      const PixelVerdict verdict = reference_verdict(seen, range, x_ref);
      if (verdict != PixelVerdict::kPart && !on_part(reference, part_flags, x_ref, moved, vote_radius_m)) continue;
      if (label == cloud::PixelLabel::kPerson) {
        // The person mask is a segmenter's guess, grown twice over (by the
        // segmenter and by the labels). The depth says where the person
        // really is: a pixel whose point lies on the part's surface, moved to
        // this frame, sees the part; the hand and the arm stand in front of it.
        const auto index = static_cast<size_t>(moved.index);
        const Eigen::Vector3f& normal = reference.normals[index];
        if (normal.squaredNorm() < 0.5f) continue;
        const double off_surface_m = std::abs(normal.dot(x_ref - reference.positions_m[index]));
        if (off_surface_m > cloud::static_threshold_m(z, range.static_min_threshold_m, range.static_sigma_factor)) {
          continue;
        }
      }
      if (label == cloud::PixelLabel::kStatic) {
        const cloud::Neighbor still = reference.tree.nearest(x, tau_m);
        if (still.found() && still.squared_distance_m2 < moved.squared_distance_m2) {
          const PixelVerdict still_verdict = reference_verdict(seen, range, x);
          const bool off_part = still_verdict == PixelVerdict::kUnknown
                                    ? !on_part(reference, part_flags, x, still, vote_radius_m)
                                    : still_verdict == PixelVerdict::kOther;
          if (off_part) continue;  // the static scene explains it better
        }
      }
      mask_out[pixel] = 255;
      ++count;
    }
  }
  return count;
}

}  // namespace

size_t part_mask(const cloud::DepthView& depth, Span<const cloud::PixelLabel> labels,
                 const cloud::RayTable& rays, const cloud::LabelSettings& range,
                 const cloud::FrameCloud& reference, Span<const uint8_t> part_flags,
                 const Box3f& part_box, const geometry::RigidMotion& T_ref_frame, float tau_m,
                 const PartMaskSettings& settings, Span<uint8_t> mask_out, const ReferencePixels* pixels) {
  const auto metres_of = [&](uint16_t count) { return cloud::depth_or_zero_m(count, depth.unit_m, range); };
  return part_mask_with(depth, metres_of, labels, rays, range, reference, part_flags, part_box, T_ref_frame, tau_m,
                        settings, mask_out, pixels);
}

size_t part_mask(const cloud::DepthView& depth, const cloud::DepthTable& table, Span<const cloud::PixelLabel> labels,
                 const cloud::RayTable& rays, const cloud::LabelSettings& range,
                 const cloud::FrameCloud& reference, Span<const uint8_t> part_flags,
                 const Box3f& part_box, const geometry::RigidMotion& T_ref_frame, float tau_m,
                 const PartMaskSettings& settings, Span<uint8_t> mask_out, const ReferencePixels* pixels) {
  const auto metres_of = [&table](uint16_t count) { return table.metres(count); };
  return part_mask_with(depth, metres_of, labels, rays, range, reference, part_flags, part_box, T_ref_frame, tau_m,
                        settings, mask_out, pixels);
}

}  // namespace artseg::segment
