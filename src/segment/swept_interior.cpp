#include "segment/swept_interior.hpp"

#include <algorithm>
#include <cmath>

#include "cloud/depth_noise.hpp"
#include "segment/box_window.hpp"

namespace artseg::segment {

namespace {

// Whether the segment from + u * direction, u in [u_low, u_high], meets the
// box (the slab test).
bool segment_meets_box(const Eigen::Vector3f& from, const Eigen::Vector3f& direction, float u_low, float u_high,
                       const Box3f& box) {
  for (int axis = 0; axis < 3; ++axis) {
    const float d = direction[axis];
    const float low = box.low[axis] - from[axis];
    const float high = box.high[axis] - from[axis];
    if (std::abs(d) < 1e-9f) {
      if (low > 0.0f || high < 0.0f) return false;
      continue;
    }
    float enter = low / d, leave = high / d;
    if (enter > leave) std::swap(enter, leave);
    u_low = std::max(u_low, enter);
    u_high = std::min(u_high, leave);
    if (u_low > u_high) return false;
  }
  return true;
}

}  // namespace

size_t take_swept_interior(const cloud::DepthView& depth, Span<const cloud::PixelLabel> labels,
                           const cloud::RayTable& rays, const cloud::LabelSettings& range,
                           const cloud::FrameCloud& reference, Span<const uint8_t> part_flags, const Box3f& part_box,
                           const geometry::Joint& joint, const SweptInteriorSettings& settings, Span<uint8_t> mask) {
  if (!settings.enabled || joint.type != geometry::JointType::kPrismatic || reference.count == 0 ||
      !(reference.voxel_m > 0.0f)) {
    return 0;
  }
  const Eigen::Vector3f t = joint.direction.cast<float>().normalized();
  const float step_m = reference.voxel_m;
  const auto u_high = static_cast<float>(settings.max_depth_m);
  // Only pixels whose rays can see the box swept back along the line can pass segment_meets_box().
  const BoxWindow window = swept_box_window(part_box, t.cast<double>(), static_cast<double>(u_high));
  const PixelRect rect = window_rect(window, rays, depth.width, depth.height);
  size_t added = 0;
  for (int v = rect.v_begin; v < std::min(rect.v_end, depth.height); ++v) {
    for (int u = rect.u_begin; u < std::min(rect.u_end, depth.width); ++u) {
      const size_t pixel = static_cast<size_t>(v) * static_cast<size_t>(depth.width) + static_cast<size_t>(u);
      if (mask[pixel] != 0 || labels[pixel] != cloud::PixelLabel::kDynamic || !window.contains(rays.ray(pixel))) {
        continue;
      }
      const float z = cloud::depth_or_zero_m(depth.at(u, v), depth.unit_m, range);
      if (z <= 0.0f) continue;
      const auto threshold_m = static_cast<float>(
          cloud::static_threshold_m(static_cast<double>(z), range.static_min_threshold_m, range.static_sigma_factor));
      const Eigen::Vector3f x = rays.point(pixel, z);
      if (!segment_meets_box(x, t, threshold_m, u_high, part_box)) continue;
      // Walk the line toward the opening, a voxel at a time, to the first
      // reference point on it.
      for (float along_m = threshold_m; along_m <= u_high; along_m += step_m) {
        const Eigen::Vector3f p = x + along_m * t;
        if (!part_box.contains(p)) continue;
        // The reference points within a voxel of the line's sample: none, walk on.
        size_t other = 0;
        int32_t nearest = -1;
        float nearest_d2 = 0.0f;
        reference.tree.radius_search(p, step_m, [&](uint32_t index, float distance2_m2) {
          if (part_flags[index] == 0) {
            ++other;
          } else if (nearest < 0 || distance2_m2 < nearest_d2) {
            nearest = static_cast<int32_t>(index);
            nearest_d2 = distance2_m2;
          }
        });
        if (other == 0 && nearest < 0) continue;
        // The first surface met decides: the part alone (not its outline,
        // where the furniture's jamb beside it lies within the voxel), with x
        // behind it (on the side away from the camera, at the origin).
        if (other == 0) {
          const auto index = static_cast<size_t>(nearest);
          const Eigen::Vector3f& normal = reference.normals[index];
          const Eigen::Vector3f& q = reference.positions_m[index];
          const float behind_m = normal.dot(x - q);
          const float camera_side = normal.dot(-q);
          if (normal.squaredNorm() >= 0.5f && behind_m * camera_side < 0.0f && std::abs(behind_m) > threshold_m) {
            mask[pixel] = 255;
            ++added;
          }
        }
        break;
      }
    }
  }
  return added;
}

}  // namespace artseg::segment
