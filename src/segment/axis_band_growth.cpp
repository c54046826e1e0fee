#include "segment/axis_band_growth.hpp"

#include <algorithm>

#include "segment/visibility.hpp"

namespace artseg::segment {
namespace {

// The part of p - point perpendicular to the unit axis `direction`.
Eigen::Vector3f off_axis(const Eigen::Vector3f& p, const Eigen::Vector3f& point, const Eigen::Vector3f& direction) {
  const Eigen::Vector3f d = p - point;
  return d - d.dot(direction) * direction;
}

}  // namespace

size_t grow_along_axis(const cloud::FrameCloud& reference, const align::JointEstimate& estimate,
                       const ClusterSettings& clusters, const AxisBandSettings& settings, ClusterScratch scratch,
                       Span<uint8_t> flags) {
  const size_t n = reference.count;
  if (!settings.enabled || n == 0 || estimate.joint.type != geometry::JointType::kRevolute) return 0;
  const Eigen::Vector3f axis_point = estimate.joint.point.cast<float>();
  const Eigen::Vector3f axis_direction = estimate.joint.direction.cast<float>();
  // The part's side of the axis (the mean unit direction away from it) and
  // its extent along the axis.
  Eigen::Vector3f side = Eigen::Vector3f::Zero();
  float along_low = 1e30f, along_high = -1e30f;
  size_t part_count = 0;
  for (size_t k = 0; k < n; ++k) {
    if (flags[k] == 0) continue;
    const float along = (reference.positions_m[k] - axis_point).dot(axis_direction);
    along_low = std::min(along_low, along);
    along_high = std::max(along_high, along);
    const Eigen::Vector3f r = off_axis(reference.positions_m[k], axis_point, axis_direction);
    const float length = r.norm();
    if (length > 1e-6f) side += r / length;
    ++part_count;
  }
  if (part_count == 0 || side.norm() < static_cast<float>(settings.min_one_sided) * static_cast<float>(part_count)) {
    return 0;
  }
  side.normalize();

  const int frame_count = std::min(estimate.frame_count, align::kMaxAlignFrames);
  const FrameMotions motions(estimate, frame_count);
  const auto max_shift2 = static_cast<float>(settings.max_shift_m * settings.max_shift_m);
  const auto agree = static_cast<float>(settings.normal_agree_dot);
  // Whether point k may join from part point `from` (the normal test depends
  // on `from`, so a point is judged again from every part neighbour).
  const auto joins = [&](size_t k, size_t from) {
    const Eigen::Vector3f& p = reference.positions_m[k];
    const Eigen::Vector3f& normal = reference.normals[k];
    if (normal.squaredNorm() < 0.5f || normal.dot(reference.normals[from]) < agree) return false;
    if (off_axis(p, axis_point, axis_direction).dot(side) <= 0.0f) return false;
    const float along = (p - axis_point).dot(axis_direction);
    if (along < along_low || along > along_high) return false;
    for (int f = 1; f < frame_count; ++f) {
      if ((motions.moved(static_cast<size_t>(f), p) - p).squaredNorm() > max_shift2) return false;
    }
    return true;
  };

  const auto tolerance = static_cast<float>(
      std::max(clusters.tolerance_m, clusters.tolerance_voxels * static_cast<double>(reference.voxel_m)));
  size_t head = 0, tail = 0;
  for (size_t k = 0; k < n; ++k) {
    scratch.cluster_of[k] = flags[k] != 0 ? 1 : 0;
    if (flags[k] != 0) scratch.queue[tail++] = static_cast<uint32_t>(k);
  }
  size_t added = 0;
  while (head < tail) {
    const uint32_t from = scratch.queue[head++];
    reference.tree.radius_search(reference.positions_m[from], tolerance, [&](uint32_t other, float) {
      if (scratch.cluster_of[other] != 0 || !joins(other, from)) return;
      scratch.cluster_of[other] = 1;
      flags[other] = 1;
      scratch.queue[tail++] = other;
      ++added;
    });
  }
  return added;
}

}  // namespace artseg::segment
