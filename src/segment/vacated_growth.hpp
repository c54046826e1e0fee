// Growing the segmented part over the surface it left (ALGORITHM.md stage 5):
// the candidate test needs a frame that sees the *moved* point squarely, so a
// part surface that turns away from the camera as it moves (a lid's top, a
// door's face seen edge-on) or that only few frames judge stays unsegmented.
// Such a point still leaves its place: where the part moved well clear of it,
// the frame sees something *farther* at its pixel (the inside of the chest,
// the room behind the door). The static scene keeps its depth; a surface the
// motion maps onto itself (a symmetric seat, a wall along a sliding door) keeps
// it too and is not taken; something nearer (the part swung in front, the
// person) says nothing.
#pragma once

#include <cstdint>

#include "align/joint_estimate.hpp"
#include "cloud/frame_cloud.hpp"
#include "cloud/labels.hpp"
#include "segment/candidates.hpp"
#include "segment/clustering.hpp"
#include "util/span.hpp"

namespace artseg::segment {

struct GrowSettings {
  bool enabled = true;
  // A frame judges a point only when the motion took the point at least this far.
  double min_shift_m = 0.06;
  // The point is vacated in a frame when the depth at its pixel is farther than
  // the point by more than the static threshold (labels: max(2 cm, 3 sigma_z));
  // it stays when some pixel within search_px matches it within that threshold.
  int search_px = 2;
  // Taken when at least this many frames saw it vacated and more saw it vacated
  // than saw it stay.
  int min_vacated_frames = 2;
};

// Adds to `flags` (1 = part) the reference points connected to the part
// (within the clustering tolerance) that the used frames saw vacated; returns
// how many were added. frames/estimate/visibility as for find_candidates
// (visibility.camera must be set: without images nothing is added). Frames
// whose state is within min_motion of 0 do not judge. scratch.queue holds one
// entry per reference point; scratch.cluster_of is used as the per-point
// decision cache. No allocation.
size_t grow_over_vacated(const cloud::FrameCloud& reference, const align::JointEstimate& estimate,
                         const Visibility& visibility, const cloud::LabelSettings& labels,
                         const ClusterSettings& clusters, const GrowSettings& settings, double min_motion,
                         ClusterScratch scratch, Span<uint8_t> flags);

}  // namespace artseg::segment
