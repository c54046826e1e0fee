// Where the segmentation (stage 5) starts when the aligned joint finds no
// part: from the joint the alignment started from (the hand track's).
//
// Without person masks the arm's points take part in the alignment and, near
// the hand (Eq. 6 weights), pull every state off by about the same amount
// (measured on take 0, --no-person-masks: the local iterations moved the first
// used frame, at rest, from the hand track's 0 to +10-13 cm on the drawers and
// +12-22 deg on the doors and lids). Moved that far, the part lands off its
// own surface and no candidate cluster reaches the hand. The hand track's
// joint is coarser (~2-10 deg) but keeps the part's motion; segmented from it,
// the refinement pairs only the part's points, not the arm's.
#pragma once

#include <cstddef>

#include "align/joint_estimate.hpp"

namespace artseg::pipeline {

// Runs segment(joint) (returns the kept count); when it keeps nothing and
// start_over is set, joint becomes start and segment runs on it once more.
// Returns the kept count of the last run.
template <typename Segment>
size_t segment_or_start_over(align::JointEstimate& joint, const align::JointEstimate& start, bool start_over,
                             Segment&& segment) {
  const size_t kept = segment(joint);
  if (kept > 0 || !start_over) return kept;
  joint = start;
  return segment(joint);
}

}  // namespace artseg::pipeline
