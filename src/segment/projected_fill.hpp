// The part's pixels the sensor did not measure (ALGORITHM.md stage 5, the
// masks of every frame): a panel turned near edge-on to the camera (a lid
// lifted toward it, an oven door) returns no depth at grazing angles, yet the
// camera sees the part there. The segmented reference points, moved into the
// frame by the frame's state, T(J, m_f) (Eq. 1-3), and splatted into the
// image, predict where the part is; a pixel the prediction covers that has no
// depth (nothing measured contradicts it) is taken as the part, unless the
// person mask covers it (the hand and the arm stand in front of the part).
// Pixels with depth are left to part_mask() and grow_mask_over_hidden().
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
  // within radius_factor * fx * e / z of its projection. 0.5: half the voxel,
  // the points' spacing seen face-on, so neighbouring splats meet and a splat
  // reaches about half a voxel past the part's outermost points.
  double radius_factor = 0.5;
  // Splat radius bounds, pixels (a point very near the camera must not paint
  // a large disc; a far one still paints its own pixel).
  double max_radius_px = 6.0;
};

// mask: the frame's part mask (255 = part, 0 = not), grown in place; returns
// the pixels added. depth is the frame's image (0 = no measurement), person
// its person mask (may be absent), T_frame_ref moves reference points into the
// frame, T(J, m_f). Only reference points with part_flags set are splatted.
// Deterministic; no allocation; cost O(part points * splat area).
size_t fill_unmeasured_part(const geometry::PinholeCamera& camera, const cloud::DepthView& depth,
                            const cloud::MaskView& person, const cloud::FrameCloud& reference,
                            Span<const uint8_t> part_flags, const geometry::RigidMotion& T_frame_ref,
                            const ProjectedFillSettings& settings, Span<uint8_t> mask);

}  // namespace artseg::segment
