// Growing a hinged part over the band along its axis (ALGORITHM.md stage 5):
// a revolute part's points near the axis barely move, so no frame sees them
// change (their pixels stay within the static threshold) and the candidate
// test has nothing to judge them by: a door's strip along its hinge, a lid's
// back edge. They are the same surface as the part next to them, on the same
// side of the axis. Taken: a reference point connected to the part (within
// the clustering tolerance) whose normal agrees with the part point that
// reached it, that lies on the part's side of the axis, and that no used frame
// moved farther than max_shift_m (beyond it, motion would have shown it).
//
// Only a one-sided part is grown: one whose points lie around one direction
// away from the axis (a door, a lid, an oven door). A swivel seat surrounds its
// axis, and the static base it turns on lies on every side of it.
#pragma once

#include <cstdint>

#include "align/joint_estimate.hpp"
#include "cloud/frame_cloud.hpp"
#include "segment/clustering.hpp"
#include "util/span.hpp"

namespace artseg::segment {

struct AxisBandSettings {
  bool enabled = true;
  double max_shift_m = 0.08;       // a used frame moved the point at most this far
  double normal_agree_dot = 0.92;  // as the candidate test (~23 degrees)
  // One-sided: the mean of the part points' unit directions away from the
  // axis is at least this long.
  double min_one_sided = 0.8;
};

// Adds to `flags` (1 = part) the reference points of the band and returns how
// many were added; nothing for a prismatic joint or a part that is not
// one-sided. scratch.queue holds one entry per reference point; scratch.cluster_of
// marks the taken points. No allocation.
size_t grow_along_axis(const cloud::FrameCloud& reference, const align::JointEstimate& estimate,
                       const ClusterSettings& clusters, const AxisBandSettings& settings, ClusterScratch scratch,
                       Span<uint8_t> flags);

}  // namespace artseg::segment
