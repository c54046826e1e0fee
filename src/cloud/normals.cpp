#include "cloud/normals.hpp"

namespace artseg::cloud {

bool normal_at(const DepthView& depth, const RayTable& rays, const LabelSettings& range, int u,
               int v, float z_m, const NormalSettings& settings, Vec3f& normal_out) {
  const auto metres_of = [&](uint16_t count) { return depth_or_zero_m(count, depth.unit_m, range); };
  return detail::normal_from(depth, metres_of, rays, u, v, z_m, settings, normal_out);
}

bool normal_at(const DepthView& depth, const DepthTable& table, const RayTable& rays, int u, int v,
               float z_m, const NormalSettings& settings, Vec3f& normal_out) {
  const auto metres_of = [&table](uint16_t count) { return table.metres(count); };  // inlined: a template argument
  return detail::normal_from(depth, metres_of, rays, u, v, z_m, settings, normal_out);
}

}  // namespace artseg::cloud
