// A drawer slides along its front's normal (ALGORITHM.md stage 6, ours): the
// front of a pulled drawer constrains the pull only along its own normal; the
// components in its plane come from the front's edges, the sides and the hand,
// and the alignment's cost is nearly flat along them (the catalog's drawers
// end 3-8 degrees off). A drawer's slides are square to its front, so when the
// estimated direction lies within max_angle of the segmented part's face
// normal, the direction becomes that normal (signed along the opening) and the
// states their projection onto it. A sliding door, which moves in its face's
// plane, is far from the limit and left alone.
//
// Renders have fronts exactly square to their slides; a real drawer's front is
// square to about a degree, which this step then carries into the direction.
#pragma once

#include <cstdint>

#include "align/joint_estimate.hpp"
#include "cloud/frame_cloud.hpp"
#include "util/span.hpp"

namespace artseg::refine {

struct FacePriorSettings {
  bool enabled = true;
  double max_angle_rad = 0.785398163397448;  // 45 degrees: a drawer, not a sliding panel
  // The face: the mean of the part's unit normals, then again over the normals
  // within trim_dot of it (the handle, the edges and the sides left out); a
  // part is one face when that mean is at least min_resultant long.
  double trim_dot = 0.966;  // 15 degrees
  double min_resultant = 0.9;
};

struct FacePriorOutcome {
  bool applied = false;
  double angle_rad = 0.0;  // between the estimated direction and the face normal
};

// For a prismatic estimate with a one-face part (flags: 1 = part among the
// reference points), sets the direction to the face normal and scales each
// state by the cosine of the angle between them. Otherwise leaves it.
FacePriorOutcome apply_face_prior(const cloud::FrameCloud& reference, Span<const uint8_t> flags,
                                  const FacePriorSettings& settings, align::JointEstimate& estimate);

}  // namespace artseg::refine
