#include "cloud/normals.hpp"

#include <cmath>

namespace artseg::cloud {
namespace {

// The 3D point at (u, v) when its depth is valid and within max_change of z_m.
bool neighbour(const DepthView& depth, const RayTable& rays, const LabelSettings& range, int u,
               int v, float z_m, float max_change_m, Vec3f& out) {
  if (!depth.contains(u, v)) return false;
  const float z = depth_or_zero_m(depth.at(u, v), depth.unit_m, range);
  if (z <= 0.0f || std::abs(z - z_m) > max_change_m) return false;
  out = rays.point(static_cast<size_t>(v) * static_cast<size_t>(depth.width) + static_cast<size_t>(u), z);
  return true;
}

// The difference along one image axis: central where both sides are valid, one-sided otherwise.
bool axis_difference(const DepthView& depth, const RayTable& rays, const LabelSettings& range,
                     int u, int v, int du, int dv, float z_m, float max_change_m,
                     const Vec3f& centre, Vec3f& out) {
  Vec3f plus = Vec3f::Zero();
  Vec3f minus = Vec3f::Zero();
  const bool has_plus = neighbour(depth, rays, range, u + du, v + dv, z_m, max_change_m, plus);
  const bool has_minus = neighbour(depth, rays, range, u - du, v - dv, z_m, max_change_m, minus);
  if (has_plus && has_minus) {
    out = plus - minus;
  } else if (has_plus) {
    out = plus - centre;
  } else if (has_minus) {
    out = centre - minus;
  } else {
    return false;
  }
  return true;
}

}  // namespace

bool normal_at(const DepthView& depth, const RayTable& rays, const LabelSettings& range, int u,
               int v, float z_m, const NormalSettings& settings, Vec3f& normal_out) {
  const float max_change_m = static_cast<float>(settings.max_depth_change_factor) * z_m;
  const Vec3f centre =
      rays.point(static_cast<size_t>(v) * static_cast<size_t>(depth.width) + static_cast<size_t>(u), z_m);
  for (int half = settings.half_window_px; half >= 1; half = half / 2) {
    Vec3f du_vec = Vec3f::Zero();
    Vec3f dv_vec = Vec3f::Zero();
    if (axis_difference(depth, rays, range, u, v, half, 0, z_m, max_change_m, centre, du_vec) &&
        axis_difference(depth, rays, range, u, v, 0, half, z_m, max_change_m, centre, dv_vec)) {
      Vec3f n = du_vec.cross(dv_vec);
      const float length = n.norm();
      if (length > 0.0f && std::isfinite(length)) {
        n /= length;
        if (n.dot(centre) > 0.0f) n = -n;  // toward the camera
        normal_out = n;
        return true;
      }
    }
    if (half == 1) break;
  }
  return false;
}

}  // namespace artseg::cloud
