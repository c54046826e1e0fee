// Whether the depth alignment may check (and so overrule) the hand track's
// joint type (ALGORITHM.md stage 4: both types through the local iterations,
// the lower mean cost wins, revolute by a margin).
//
// On frames pushed without the caller's person mask (issue #4) the depth may
// not type a joint prismatic against the hand track. There the person's arm
// lies in the cloud next to the hand, where Eq. 6 weights the pairs most, and
// it does not turn with the part: it follows the hand about as a translation
// would, so the arm supplies evidence for a prismatic joint whatever the part
// does. Evidence for a revolute joint it does not supply, so a prismatic track
// is still checked (a revolute joint must then explain the depth clearly
// better despite the arm). Measured on the catalog without person masks
// (takes 0 and 1000): every revolute track the check overruled was a revolute
// part typed wrong (door_right_hinge_oblique_azure, lid_chest_above_kinect:
// mean cost ratios revolute / prismatic 0.97 and 1.14, against 0.34-0.85 with
// masks); test_soak's door, pushed without masks and without a person, needs
// the check of its early prismatic tracks (5 of 20 estimates).
#pragma once

#include "geometry/joint.hpp"

namespace artseg::pipeline {

struct TypeCheckSettings {
  double max_confidence = 1.0;  // the check runs up to this hand-track type confidence
  // ... and, when false, a revolute track only if every used frame had a person mask.
  bool revolute_without_person_masks = false;
};

// track_type, track_confidence: the hand track's type and its confidence in [0.5, 1];
// every_frame_masked: each frame the alignment uses came with a person mask
// from the caller (a mask the estimator made itself, the person proxy, is not one).
bool depth_checks_type(geometry::JointType track_type, double track_confidence, bool every_frame_masked,
                       const TypeCheckSettings& settings);

}  // namespace artseg::pipeline
