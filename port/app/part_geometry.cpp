#include "app/part_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace artseg::app {

geometry::Joint joint_of(const io::EstimateResult& result) {
  const Vec3 direction(result.axis_direction[0], result.axis_direction[1], result.axis_direction[2]);
  if (result.type == "revolute") {
    return geometry::Joint::revolute(direction.normalized(),
                                     Vec3(result.axis_point[0], result.axis_point[1], result.axis_point[2]));
  }
  return geometry::Joint::prismatic(direction.normalized());
}

namespace {

// Calls f(u, v, point_m) for every mask pixel with a depth.
template <typename F>
void for_each_masked_point(const geometry::PinholeCamera& camera, double depth_unit_m, const io::DepthImage& depth,
                           const io::MaskImage& mask, F&& f) {
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const size_t k = static_cast<size_t>(v) * static_cast<size_t>(depth.width) + static_cast<size_t>(u);
      if (mask.values[k] == 0 || depth.counts[k] == 0) continue;
      f(k, camera.back_project(u, v, depth.counts[k] * depth_unit_m));
    }
  }
}

}  // namespace

std::vector<Vec3> masked_points(const geometry::PinholeCamera& camera, double depth_unit_m,
                                const io::DepthImage& depth, const io::MaskImage& mask) {
  std::vector<Vec3> points;
  for_each_masked_point(camera, depth_unit_m, depth, mask, [&](size_t, const Vec3& p) { points.push_back(p); });
  return points;
}

PartPoints part_points_at_reference(const geometry::PinholeCamera& camera, double depth_unit_m,
                                    const io::DepthImage& depth, const io::MaskImage& mask,
                                    const io::ColorImage* color, const geometry::Joint& joint, double state) {
  // y = T(J, m) x maps the reference pose x to frame pose y; x = T^-1 y.
  const geometry::RigidMotion T_reference_frame = geometry::joint_motion(joint, state).inverse();
  PartPoints out;
  for_each_masked_point(camera, depth_unit_m, depth, mask, [&](size_t k, const Vec3& p_frame_m) {
    out.points_m.push_back(T_reference_frame.apply(p_frame_m));
    if (color != nullptr) {
      out.rgb.push_back({color->rgb[3 * k], color->rgb[3 * k + 1], color->rgb[3 * k + 2]});
    } else {
      out.rgb.push_back(kPartRgb);
    }
  });
  return out;
}

std::optional<Vec3> centroid(const std::vector<Vec3>& points_m) {
  if (points_m.empty()) return std::nullopt;
  Vec3 sum = Vec3::Zero();
  for (const Vec3& p : points_m) sum += p;
  return sum / static_cast<double>(points_m.size());
}

std::optional<AxisSegment> axis_segment(const geometry::Joint& joint, const std::vector<Vec3>& part_points_m,
                                        const std::array<double, 2>& range) {
  const std::optional<Vec3> c = centroid(part_points_m);
  if (!c) return std::nullopt;
  const Vec3 n = joint.direction.normalized();
  AxisSegment segment;
  if (joint.type == geometry::JointType::kPrismatic) {
    const double length_m = std::max(kMinAxisLength_m, range[1] - range[0]);
    segment.from_m = *c;
    segment.to_m = *c + length_m * n;
    return segment;
  }
  // The axis point nearest the centroid, and the part's extent along the axis.
  const Vec3 foot = joint.point + n.dot(*c - joint.point) * n;
  double extent_m = 0.0;
  for (const Vec3& p : part_points_m) extent_m = std::max(extent_m, std::abs(n.dot(p - foot)));
  const double half_m = std::max(0.5 * kMinAxisLength_m, extent_m + kAxisMargin_m);
  segment.from_m = foot - half_m * n;
  segment.to_m = foot + half_m * n;
  return segment;
}

}  // namespace artseg::app
