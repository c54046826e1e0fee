// Region selection (paper SIII-C.2): Euclidean clustering of the candidates and
// the clusters attached to the hand (the object is connected to the hand).
#pragma once

#include <cstdint>

#include "cloud/frame_cloud.hpp"
#include "util/span.hpp"

namespace artseg::segment {

struct ClusterSettings {
  double tolerance_m = 0.015;      // the authors' 1.5 cm ...
  double tolerance_voxels = 1.6;   // ... but never below 1.6 voxel edges of the cloud
  size_t min_points = 30;          // smaller clusters are noise
  double attach_distance_m = 0.10;  // a cluster within 10 cm of the hand belongs to it
  // When no attached cluster has min_points, the attached clusters of at
  // least this many points are kept if together they have min_points: a thin
  // part the hand cuts in two where it covers it in every frame (a shallow
  // drawer's front, ~110 points, split at its handle). 0: never.
  size_t min_fragment_points = 10;
};

struct ClusterScratch {
  Span<int32_t> cluster_of;  // per reference point
  Span<uint32_t> queue;
};

// Keeps, among the points with flags[k] == 1, those in clusters of at least
// min_points that come within attach_distance of one of hands_ref_m (the hand
// points of each used frame moved back to the reference: one frame's hand, or
// its state, may be off; the part is attached to the hand in all of them).
// When no such cluster has min_points, the attached clusters of at least
// min_fragment_points are kept instead, if together they have min_points (a
// deviation from the paper, see ClusterSettings). flags is rewritten to 1 for
// kept points, 0 otherwise. Returns the kept count.
size_t select_attached_clusters(const cloud::FrameCloud& reference, Span<const Eigen::Vector3f> hands_ref_m,
                                const ClusterSettings& settings, ClusterScratch scratch,
                                Span<uint8_t> flags);

}  // namespace artseg::segment
