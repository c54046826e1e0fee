// The part's pixels the sensor did not measure (ALGORITHM.md stage 5, the
// masks of every frame): a panel turned near edge-on to the camera (a lid
// lifted toward it, an oven door) returns no depth at grazing angles, yet the
// camera sees the part there. The segmented reference points, moved into the
// frame by the frame's state, T(J, m_f) (Eq. 1-3), and splatted into the
// image, predict where the part is; a pixel the prediction covers that has no
// depth (nothing measured contradicts it) is taken as the part, unless the
// person mask covers it and a pixel beside it measured something in front of
// the part (the hand and the arm stand in front of the part), or it lies on the prediction's rim next to a pixel that sees past the part
// (the sensor drops the depth at the part's silhouette too, where the room
// behind is the first hit). Pixels with depth are left to part_mask() and
// grow_mask_over_hidden().
#pragma once

#include <cstdint>

#include "cloud/frame_cloud.hpp"
#include "cloud/image_view.hpp"
#include "geometry/camera.hpp"
#include "geometry/rigid_motion.hpp"
#include "util/span.hpp"

namespace artseg::segment {

struct ProjectedFillSettings {
  bool enabled = true;
  // A reference point stands for a voxel of edge e (the cloud's voxel_m, or
  // dynamic_voxel_m for a dynamic point); at depth z it covers the pixels
  // within radius_factor * fx * e / z of its projection. 1.0: a whole voxel,
  // so that splats of points spread apart at a grazing view, or missing
  // around a hole in the segmentation, still meet; the rim rule takes back
  // what this reaches past the part's silhouette. The catalog (IoU median,
  // with the rim rule): 0.5 0.790, 0.71 0.794, 1.0 0.795, 1.4 and 2.0 lose on
  // door_far_above_azure.
  double radius_factor = 1.0;
  // Splat radius bound, pixels (a point very near the camera must not paint
  // a large disc).
  double max_radius_px = 6.0;
  // Covered pixels next to one that sees past the part are not taken (the
  // prediction's rim, 1 px; fill_unmeasured_part). Without it the catalog's
  // IoU median is 0.807 at radius 0.71 (lids and ovens gain 0.005-0.02), but
  // door_far_above_azure loses 0.005 (its free edge against the room).
  bool drop_rim = true;
  // A covered pixel within rim_keep_radius_factor * fx * e / z of a part
  // point's projection (the inner half of its splat: the voxel's own
  // footprint) is never the rim: only what the splats reach past the points
  // is dropped. At a lid's edge-on strip the splats reach no farther than
  // the part, and the rim rule dropped its true outermost pixels (lid_chest
  // take 0, frames 9 and 11: 140 and 239 of their 529 and 586 missed
  // pixels). The catalog's IoU, takes 0 / 1000: 0 (as before) lid_chest
  // 0.885 / 0.889, lid_toybox 0.893 / 0.897, oven_door_above 0.854 / 0.860,
  // oven_door_oblique 0.813 / 0.840, door_far_above 0.902 / 0.905; 0.5
  // 0.899 / 0.907, 0.903 / 0.907, 0.861 / 0.866, 0.823 / 0.851, 0.899 /
  // 0.901 (its free edge against the room), drawer_axial +0.004 / +0.005;
  // 0.7 takes 0: lids +0.002 / +0.001 more, door_far 0.897; no rim rule at
  // all: door_far 0.892.
  double rim_keep_radius_factor = 0.5;
  // A covered pixel under the person mask is taken when no pixel within
  // person_occluder_px of it (the square around it) measured a point in
  // front of the covering point by more than the static threshold: the hand
  // and the arm in front of the part are measured, while the person mask (a
  // segmenter's guess, grown twice over) also covers the part's unmeasured
  // strip beside the hand when it turns edge-on (lid_chest_above_kinect take
  // 0, frame 11: 362 of its 753 missed pixels). -1: never under the person
  // mask. The catalog's IoU, takes 0 / 1000: -1 lid_chest 0.877 / 0.886,
  // lid_toybox 0.889 / 0.892; 0 (the pixel alone) lids +0.006..0.012 but the
  // doors -0.005..-0.013 (the arm's own unmeasured silhouette); 1 lids
  // +0.002..0.008, door_far -0.001, no other scene moves; 2 lids +0.002..0.005;
  // 5 as -1.
  int person_occluder_px = 1;
};

// mask: the frame's part mask (255 = part, 0 = not), grown in place; returns
// the pixels added. depth is the frame's image (0 = no measurement), person
// its person mask (may be absent), range the labels' depth range and static
// threshold (depth_noise.hpp), T_frame_ref moves reference points into the
// frame, T(J, m_f). Only reference points with part_flags set are splatted.
// Deterministic; no allocation; cost O(part points * splat area).
size_t fill_unmeasured_part(const geometry::PinholeCamera& camera, const cloud::DepthView& depth,
                            const cloud::MaskView& person, const cloud::LabelSettings& range,
                            const cloud::FrameCloud& reference, Span<const uint8_t> part_flags,
                            const geometry::RigidMotion& T_frame_ref, const ProjectedFillSettings& settings,
                            Span<uint8_t> mask);

namespace detail {

// The fill's marks while it works (the mask holds only 0 and kPart when it is
// called): a pixel the splats cover, one on the prediction's rim, one within
// rim_keep_radius_factor of a part point's projection (never the rim).
inline constexpr uint8_t kFillPredicted = 2;
inline constexpr uint8_t kFillDropped = 3;
inline constexpr uint8_t kFillCore = 4;

// The marks' end: kFillPredicted and kFillCore become 255, kFillDropped 0,
// any other value stays; returns how many became 255.
size_t settle_fill_marks(Span<uint8_t> mask);

}  // namespace detail

}  // namespace artseg::segment
