#include "segment/clustering.hpp"

#include <algorithm>

namespace artseg::segment {

size_t select_attached_clusters(const cloud::FrameCloud& reference, Span<const Eigen::Vector3f> hands_ref_m,
                                const ClusterSettings& settings, ClusterScratch scratch,
                                Span<uint8_t> flags) {
  const size_t n = reference.count;
  const auto tolerance = static_cast<float>(
      std::max(settings.tolerance_m, settings.tolerance_voxels * static_cast<double>(reference.voxel_m)));
  const auto attach2 = static_cast<float>(settings.attach_distance_m * settings.attach_distance_m);
  for (size_t k = 0; k < n; ++k) scratch.cluster_of[k] = -1;
  size_t kept = 0, fragments = 0;
  int32_t next_cluster = 0;
  for (size_t seed = 0; seed < n; ++seed) {
    if (flags[seed] == 0 || scratch.cluster_of[seed] >= 0) continue;
    // Breadth-first growth over candidates within the tolerance.
    const int32_t id = next_cluster++;
    size_t head = 0, tail = 0;
    scratch.queue[tail++] = static_cast<uint32_t>(seed);
    scratch.cluster_of[seed] = id;
    bool attached = false;
    while (head < tail) {
      const uint32_t current = scratch.queue[head++];
      const Eigen::Vector3f& p = reference.positions_m[current];
      for (size_t h = 0; h < hands_ref_m.size() && !attached; ++h) {
        attached = (p - hands_ref_m[h]).squaredNorm() <= attach2;
      }
      reference.tree.radius_search(p, tolerance, [&](uint32_t other, float) {
        if (flags[other] != 0 && scratch.cluster_of[other] < 0) {
          scratch.cluster_of[other] = id;
          scratch.queue[tail++] = other;
        }
      });
    }
    // queue[0, tail) holds this cluster's points.
    const bool keep = attached && tail >= settings.min_points;
    // 3: an attached fragment, kept only when no cluster is (see the header).
    const bool fragment =
        !keep && attached && settings.min_fragment_points > 0 && tail >= settings.min_fragment_points;
    const uint8_t mark = keep ? 2 : (fragment ? 3 : 0);
    for (size_t k = 0; k < tail; ++k) flags[scratch.queue[k]] = mark;
    if (keep) kept += tail;
    if (fragment) fragments += tail;
  }
  const bool use_fragments = kept == 0 && fragments >= settings.min_points;
  for (size_t k = 0; k < n; ++k) flags[k] = (flags[k] == 2 || (use_fragments && flags[k] == 3)) ? 1 : 0;
  return use_fragments ? fragments : kept;
}

}  // namespace artseg::segment
