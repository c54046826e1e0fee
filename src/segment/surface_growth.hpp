// Growing a frame's part mask over the part's seen surface the segmentation
// left out (ALGORITHM.md stage 5, the masks of every frame): a sliding door's
// strip beside the hand is always near the person mask, so its reference
// points never gather the two frames a candidate needs, yet in every frame it
// is continuous with the door and moves with it. A pixel is taken when it is
// depth-continuous (tightly: less than the step at a door's edge) with a part
// pixel, its point moved back by the frame's state lies within tau of the
// reference and on its surface (within the static threshold along the
// nearest point's normal) inside the part's box, and the static scene does
// not explain it:
// - a static pixel's point left where it is lies on the part too
//   (part_mask.hpp's vote): the door slid over where the segmented door was.
//   The cabinet face beside a door, or a drawer's at rest, is explained by
//   the non-part points; a part at rest gains nothing (its strip is its own
//   reference place);
// - a dynamic pixel is not farther than the reference at its own pixel (as
//   in grow_mask_over_hidden: farther, it sees through where the part was).
//   Without that test the growth leaked from lid_toybox_oblique_azure's
//   opened lid into the box's front face it uncovered (IoU 0.854 -> 0.814).
// Person and invalid pixels are not taken.
#pragma once

#include <cstdint>

#include "cloud/frame_cloud.hpp"
#include "cloud/image_view.hpp"
#include "cloud/labels.hpp"
#include "cloud/ray_table.hpp"
#include "geometry/rigid_motion.hpp"
#include "segment/part_mask.hpp"
#include "util/span.hpp"

namespace artseg::segment {

struct SurfaceGrowSettings {
  bool enabled = true;
  // Continuous neighbours differ in depth by at most this fraction of it
  // (0.005: 1.35 cm at 2.7 m, under the sliding door's 2.5 cm step to the
  // cabinet face). The catalog's IoU median with static pixels only: 0.005
  // and 0.008 0.856 (sliding door 0.844 -> 0.935, no scene loses); with the
  // dynamic ones too 0.859 (drawers +0.004..0.023, no scene loses); 0.008
  // 0.860 (+0.001..0.007 on 11 scenes), kept below the door's step instead.
  double continuity_factor = 0.005;
  int max_sweeps = 8;
};

// mask: the frame's part mask (255 = part), grown in place; returns the
// pixels added. labels are the frame's label_pixels() output, T_ref_frame
// moves its points back to the reference, T(J, -m), whose depth image is
// reference_depth. Deterministic; no allocation.
size_t grow_mask_over_surface(const cloud::DepthView& depth, Span<const cloud::PixelLabel> labels,
                              const cloud::RayTable& rays, const cloud::LabelSettings& range,
                              const cloud::FrameCloud& reference, Span<const uint8_t> part_flags,
                              const Box3f& part_box, const geometry::RigidMotion& T_ref_frame, float tau_m,
                              const PartMaskSettings& part_mask, const SurfaceGrowSettings& settings,
                              Span<uint8_t> mask, const cloud::DepthView& reference_depth);

}  // namespace artseg::segment
