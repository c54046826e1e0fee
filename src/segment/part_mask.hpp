// The moving part's pixels in any frame (ALGORITHM.md stage 5, last point): a
// pixel is on the part when its point, moved back to the reference by the
// frame's state, lies on the segmented part (its nearest reference point is
// on the part, or most of those within a vote radius are), unless the pixel is static and
// its point, left where it is, lies on the non-part scene (explained by the
// static scene). A pixel under the person mask is on the part only when its
// point, moved back, lies on the part's surface within the static threshold
// (the segmenter's mask is grown, the labels grow it again; the hand and arm
// stand in front of the surface).
#pragma once

#include <cstdint>

#include "cloud/depth_table.hpp"
#include "cloud/frame_cloud.hpp"
#include "geometry/rigid_motion.hpp"
#include "util/span.hpp"

namespace artseg::segment {

struct Box3f {
  Eigen::Vector3f low = Eigen::Vector3f::Constant(1e30f);
  Eigen::Vector3f high = Eigen::Vector3f::Constant(-1e30f);
  bool contains(const Eigen::Vector3f& p) const {
    return (p.array() >= low.array()).all() && (p.array() <= high.array()).all();
  }
};

struct PartMaskSettings {
  // A point whose nearest reference point is not on the part is still taken
  // when most reference points within vote_radius_factor * voxel_m of it are:
  // the segmentation leaves single voxels out inside the part (a sliding
  // door's face, whose points land on the door again in every frame, scatters
  // holes a voxel wide). 0: the nearest point's flag alone. The catalog's
  // IoU median: 0 0.819, 1.5 0.843, 2.2 0.844, 3.0 0.844 (every scene gains).
  double vote_radius_factor = 2.0;
  // The reference's own pixels carry the part flags, each judged on the
  // frames' evidence (reference_pixels.hpp). A frame's moved-back point that
  // projects to a reference pixel on the part, where the depths agree, is
  // taken; one on a pixel judged off (or never judged) is left to the voxels,
  // except that for a static-labelled pixel whose own point is nearer the
  // reference, a reference pixel judged off says the static scene explains
  // it (one never judged leaves that to the voxels too). false: the voxels
  // alone.
  bool reference_pixels = true;
  // A frame judges a reference pixel only where it moves the pixel's point by
  // more than this many depth agreements (the static threshold at the point's
  // depth): a point moved less stays within what the frame measured both
  // where it was and where it went, and the frame cannot tell (a lid's points
  // near its hinge).
  double min_move_agreements = 2.0;
};

struct ReferencePixels;

// Whether the reference surface around x_ref is the part: the flag of its
// nearest reference point (found) when set, else the vote of the points
// within vote_radius_m (more on the part than off it).
bool on_part(const cloud::FrameCloud& reference, Span<const uint8_t> part_flags, const Eigen::Vector3f& x_ref,
             const cloud::Neighbor& nearest, float vote_radius_m);

// The bounding box of the reference points with part_flags set, grown by margin_m.
Box3f part_bounds(const cloud::FrameCloud& reference, Span<const uint8_t> part_flags, float margin_m);

// Writes 255 (part) or 0 for every pixel of the frame to mask_out (width *
// height entries) and returns the part's pixel count. labels are the frame's
// label_pixels() output; T_ref_frame moves the frame's points back to the
// reference, T(J, -m_frame) (a rigid motion: box_window.hpp). pixels (may be null): the reference's per-pixel
// part mask, which judges a moved-back point where it sees that point.
size_t part_mask(const cloud::DepthView& depth, Span<const cloud::PixelLabel> labels,
                 const cloud::RayTable& rays, const cloud::LabelSettings& range,
                 const cloud::FrameCloud& reference, Span<const uint8_t> part_flags,
                 const Box3f& part_box, const geometry::RigidMotion& T_ref_frame, float tau_m,
                 const PartMaskSettings& settings, Span<uint8_t> mask_out,
                 const ReferencePixels* pixels = nullptr);

// The same mask, bit for bit, with the counts converted by a table built for
// depth.unit_m and range (the estimator's form: one float read per pixel).
size_t part_mask(const cloud::DepthView& depth, const cloud::DepthTable& table, Span<const cloud::PixelLabel> labels,
                 const cloud::RayTable& rays, const cloud::LabelSettings& range,
                 const cloud::FrameCloud& reference, Span<const uint8_t> part_flags,
                 const Box3f& part_box, const geometry::RigidMotion& T_ref_frame, float tau_m,
                 const PartMaskSettings& settings, Span<uint8_t> mask_out,
                 const ReferencePixels* pixels = nullptr);

}  // namespace artseg::segment
