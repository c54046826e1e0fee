// A pulled drawer's inside seen through the opening its front left in the
// furniture (ALGORITHM.md stage 5, the masks of every frame). A prismatic part
// that slides out along its front's normal carries its box behind the front:
// the box's floor, inner sides and back are seen through the opening, farther
// than the reference (the closed front) at their own pixels, and moved back by
// the frame's state they lie inside the closed furniture where the reference
// saw nothing. part_mask() cannot place them, and grow_mask_over_hidden()
// leaves pixels seen through the reference out (what an opened lid uncovers
// is static). What singles out the drawer's inside is where its point lies:
// in the volume the reference part sweeps when it is pushed back into the
// furniture, behind the part's surface. The line from the frame's point along
// the opening direction t (Eq. 1) meets the reference part from behind, within
// the depth of a drawer box. A sliding door's neighbouring face (its line runs
// in the door's plane), the cabinet face beside a drawer and the floor in
// front of it (their lines lead away from the front) and the room behind the
// furniture (farther than a box's depth) are not taken. Revolute parts are
// left alone: what a lid or a door uncovers behind its closed place is the
// static furniture's inside.
#pragma once

#include <cstdint>

#include "cloud/frame_cloud.hpp"
#include "cloud/image_view.hpp"
#include "cloud/labels.hpp"
#include "cloud/ray_table.hpp"
#include "geometry/joint.hpp"
#include "segment/part_mask.hpp"
#include "util/span.hpp"

namespace artseg::segment {

struct SweptInteriorSettings {
  bool enabled = true;
  // The deepest a point may lie behind the reference part along t, m: a
  // kitchen cabinet's standard depth (60 cm), the longest drawer box it holds.
  double max_depth_m = 0.6;
};

// mask: the frame's part mask (255 = part, 0 = not); its dynamic pixels whose
// point x satisfies the rule are set to 255: walking x + u t from u = the
// static threshold at x's depth up to max_depth_m a voxel_m at a time, the
// first sample with reference points within voxel_m has only part points
// there (not the part's outline: the furniture's jamb beside a flush front
// lies within a voxel of it; the unit test's drawer: 6 jamb pixels taken
// without this), and x lies behind the nearest one's tangent plane by more
// than the static threshold, on the side away from the camera. joint
// is the estimated joint (nothing is taken unless prismatic); part_box bounds
// the reference part. Returns the pixels added. Deterministic; no allocation.
size_t take_swept_interior(const cloud::DepthView& depth, Span<const cloud::PixelLabel> labels,
                           const cloud::RayTable& rays, const cloud::LabelSettings& range,
                           const cloud::FrameCloud& reference, Span<const uint8_t> part_flags, const Box3f& part_box,
                           const geometry::Joint& joint, const SweptInteriorSettings& settings, Span<uint8_t> mask);

}  // namespace artseg::segment
