#include "cloud/normals.hpp"

namespace artseg::cloud {

bool normal_at(const DepthView& depth, const RayTable& rays, const LabelSettings& range, int u,
               int v, float z_m, const NormalSettings& settings, Vec3f& normal_out) {
  const auto depth_at = [&](int x, int y) { return depth_or_zero_m(depth.at(x, y), depth.unit_m, range); };
  return detail::normal_from(depth_at, depth.width, depth.height, rays, u, v, z_m, settings, normal_out);
}

bool normal_at(const DepthView& depth, const DepthTable& table, const RayTable& rays, int u, int v,
               float z_m, const NormalSettings& settings, Vec3f& normal_out) {
  const auto depth_at = [&](int x, int y) { return table.metres(depth.at(x, y)); };  // inlined: a template argument
  return detail::normal_from(depth_at, depth.width, depth.height, rays, u, v, z_m, settings, normal_out);
}

}  // namespace artseg::cloud
