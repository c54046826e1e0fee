#include "segment/projected_fill.hpp"

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "cloud/depth_noise.hpp"

namespace artseg::segment {
namespace {

// Mask values while filling (projected_fill.hpp): all end as 255 or 0.
constexpr uint8_t kPart = 255;
constexpr uint8_t kPredicted = detail::kFillPredicted;
constexpr uint8_t kDropped = detail::kFillDropped;
constexpr uint8_t kCore = detail::kFillCore;

}  // namespace

// Sixteen bytes at a time with SSE2 (the same bytes and count as the byte
// loop after it, which ends the span).
size_t detail::settle_fill_marks(Span<uint8_t> mask) {
  size_t added = 0;
  size_t k = 0;
#if defined(__SSE2__)
  const __m128i predicted = _mm_set1_epi8(static_cast<char>(kPredicted));
  const __m128i core = _mm_set1_epi8(static_cast<char>(kCore));
  const __m128i dropped = _mm_set1_epi8(static_cast<char>(kDropped));
  const __m128i part = _mm_set1_epi8(static_cast<char>(kPart));
  for (; k + 16 <= mask.size(); k += 16) {
    auto* at = reinterpret_cast<__m128i*>(mask.data() + k);
    const __m128i m = _mm_loadu_si128(at);
    const __m128i to_part = _mm_or_si128(_mm_cmpeq_epi8(m, predicted), _mm_cmpeq_epi8(m, core));
    const __m128i to_zero = _mm_cmpeq_epi8(m, dropped);
    const int part_bits = _mm_movemask_epi8(to_part);
    if ((part_bits | _mm_movemask_epi8(to_zero)) == 0) continue;  // nothing marked here (most of the image)
    const __m128i kept = _mm_andnot_si128(_mm_or_si128(to_part, to_zero), m);
    _mm_storeu_si128(at, _mm_or_si128(kept, _mm_and_si128(to_part, part)));
    for (int bits = part_bits; bits != 0; bits &= bits - 1) ++added;
  }
#endif
  for (; k < mask.size(); ++k) {
    if (mask[k] == kPredicted || mask[k] == kCore) {
      mask[k] = kPart;
      ++added;
    } else if (mask[k] == kDropped) {
      mask[k] = 0;
    }
  }
  return added;
}

size_t fill_unmeasured_part(const geometry::PinholeCamera& camera, const cloud::DepthView& depth,
                            const cloud::MaskView& person, const cloud::LabelSettings& range,
                            const cloud::FrameCloud& reference, Span<const uint8_t> part_flags,
                            const geometry::RigidMotion& T_frame_ref, const ProjectedFillSettings& settings,
                            Span<uint8_t> mask) {
  if (!settings.enabled || depth.width <= 0 || depth.height <= 0) return 0;
  const Eigen::Matrix3f rotation = T_frame_ref.rotation.cast<float>();
  const Eigen::Vector3f translation = T_frame_ref.translation.cast<float>();
  const int w = depth.width, h = depth.height;
  const auto width = static_cast<size_t>(w);
  const double focal_px = std::max(camera.fx, camera.fy);
  // Calls visit(u, v, pixel, z_m, core) for every pixel of every part
  // point's splat: the pixels whose centres lie within the splat radius of
  // the point's projection (the nearest pixel always: a far point still
  // covers the pixel it falls in); z_m is the point's depth in the frame,
  // core whether the pixel lies within rim_keep_radius_factor's radius too.
  const auto for_each_splat_pixel = [&](const auto& visit) {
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
      const double reach = std::max(radius_px, 0.5);
      const double u_low = std::ceil(centre.x() - reach), u_high = std::floor(centre.x() + reach);
      const double v_low = std::ceil(centre.y() - reach), v_high = std::floor(centre.y() + reach);
      if (u_high < 0.0 || v_high < 0.0 || u_low >= w || v_low >= h) continue;
      const int u0 = static_cast<int>(std::max(u_low, 0.0));
      const int u1 = static_cast<int>(std::min(u_high, static_cast<double>(w - 1)));
      const int v0 = static_cast<int>(std::max(v_low, 0.0));
      const int v1 = static_cast<int>(std::min(v_high, static_cast<double>(h - 1)));
      const double reach2 = reach * reach;
      const double core_px =
          std::min(radius_px, settings.rim_keep_radius_factor * focal_px * edge_m / static_cast<double>(p.z()));
      const double core2 = core_px * core_px;
      for (int v = v0; v <= v1; ++v) {
        const double dv = static_cast<double>(v) - centre.y();
        for (int u = u0; u <= u1; ++u) {
          const double du = static_cast<double>(u) - centre.x();
          if (du * du + dv * dv > reach2) continue;
          visit(u, v, static_cast<size_t>(v) * width + static_cast<size_t>(u), p.z(), du * du + dv * dv <= core2);
        }
      }
    }
  };
  // Whether a pixel within person_occluder_px of (u, v) measured a point in
  // front of depth z_m by more than the static threshold (an occluder).
  const auto occluder_beside = [&](int u, int v, float z_m) {
    const int r = settings.person_occluder_px;
    if (r < 0) return true;
    const auto threshold_m =
        static_cast<float>(cloud::static_threshold_m(z_m, range.static_min_threshold_m, range.static_sigma_factor));
    for (int nv = std::max(v - r, 0); nv <= std::min(v + r, h - 1); ++nv) {
      for (int nu = std::max(u - r, 0); nu <= std::min(u + r, w - 1); ++nu) {
        const float z_seen_m = cloud::depth_or_zero_m(depth.at(nu, nv), depth.unit_m, range);
        if (z_seen_m > 0.0f && z_seen_m < z_m - threshold_m) return true;
      }
    }
    return false;
  };
  // Pass 1: the covered pixels without depth (none, or beyond the labels'
  // range: depth_or_zero_m, as the rim pass and the labels read it), not
  // under the person mask beside an occluder.
  for_each_splat_pixel([&](int u, int v, size_t pixel, float z_m, bool core) {
    if ((mask[pixel] != 0 && mask[pixel] != kPredicted) ||
        cloud::depth_or_zero_m(depth.at(u, v), depth.unit_m, range) > 0.0f) {
      return;
    }
    if (mask[pixel] == kPredicted && !core) return;
    if (person.present() && person.at(u, v) && occluder_beside(u, v, z_m)) return;
    mask[pixel] = core ? kCore : kPredicted;
  });
  // Pass 2, the rim: a covered pixel next to (4-neighbourhood) one neither on
  // the part nor covered that sees past the part (no depth, or depth beyond
  // the covering point's by more than the static threshold) is dropped. Splats
  // reach past the part's outermost points, and the sensor drops the depth
  // at the part's silhouette: there the room seen past the part's edge would
  // be taken. A neighbour measured on the predicted surface (a part pixel the
  // mask missed) or in front of it (an occluder) does not make a rim.
  if (settings.drop_rim) {
    for_each_splat_pixel([&](int u, int v, size_t pixel, float z_m, bool) {
      if (mask[pixel] != kPredicted) return;
      const auto threshold_m = static_cast<float>(
          cloud::static_threshold_m(z_m, range.static_min_threshold_m, range.static_sigma_factor));
      const auto sees_past = [&](int nu, int nv) {
        if (nu < 0 || nv < 0 || nu >= w || nv >= h) return false;
        if (mask[static_cast<size_t>(nv) * width + static_cast<size_t>(nu)] != 0) return false;
        const float z_seen_m = cloud::depth_or_zero_m(depth.at(nu, nv), depth.unit_m, range);
        return z_seen_m <= 0.0f || z_seen_m > z_m + threshold_m;
      };
      if (sees_past(u - 1, v) || sees_past(u + 1, v) || sees_past(u, v - 1) || sees_past(u, v + 1)) {
        mask[pixel] = kDropped;
      }
    });
  }
  return detail::settle_fill_marks(mask.first(width * static_cast<size_t>(h)));
}

}  // namespace artseg::segment
