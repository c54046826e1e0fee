#include "align/depth_edge.hpp"

#include <cmath>
#include <cstdint>

#include "cloud/point_pixel.hpp"

namespace artseg::align {

bool mixed_depth_pixel(const geometry::PinholeCamera* camera, const cloud::DepthView& depth, const Eigen::Vector3f& p,
                   float jump_m) {
  if (camera == nullptr || depth.counts == nullptr) return false;
  cloud::PointPixel pixel;
  if (!cloud::pixel_of_point(*camera, depth, p, pixel)) return false;
  const uint16_t own = depth.at(pixel.u, pixel.v);
  if (own == 0) return false;
  // The depths as every stage reads them (count_metres; reference_verdict's
  // depth_or_zero_m is the same conversion), without the labels' range gate:
  // a neighbour beyond the range is still a surface the sensor measured.
  const double own_m = cloud::count_metres(own, depth.unit_m);
  const int du[4] = {-1, 1, 0, 0};
  const int dv[4] = {0, 0, -1, 1};
  int measured = 0;
  for (int k = 0; k < 4; ++k) {
    const int u = pixel.u + du[k], v = pixel.v + dv[k];
    if (!depth.contains(u, v)) continue;
    const uint16_t other = depth.at(u, v);
    if (other == 0) continue;
    ++measured;
    // A neighbour on the same surface: the pixel is not a mixed one.
    if (std::abs(cloud::count_metres(other, depth.unit_m) - own_m) <= static_cast<double>(jump_m)) return false;
  }
  return measured > 0;
}

size_t drop_mixed_depth_queries(const geometry::PinholeCamera* camera, const cloud::DepthView& depth,
                                const cloud::FrameCloud& cloud, Span<uint32_t> queries, size_t count, float jump_m) {
  size_t kept = 0;
  for (size_t slot = 0; slot < count && slot < queries.size(); ++slot) {
    const uint32_t index = queries[slot];
    if (mixed_depth_pixel(camera, depth, cloud.positions_m[index], jump_m)) continue;
    queries[kept++] = index;
  }
  return kept;
}

}  // namespace artseg::align
