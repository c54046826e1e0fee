// The segmented part at the reference's own pixels (issue #4, the part's rim).
// The reference is a voxel cloud (1.5 cm voxels, 3-4 px at 1.5 m), so the
// part's outline is known only to a voxel, and a voxel that straddles the
// outline (a lid's front face above the chest's, both in one plane) carries
// one flag for both. The reference depth image is kept, and each of its
// pixels near the part is judged once per estimate on its own evidence, as
// the segmentation judges a point (ALGORITHM.md stage 5): in a used frame
// whose state is at least min_state, the pixel's point moved by the frame's
// motion T(J, m_f) (Eqs. 1-3) lands on what the frame measured (the part took
// it along), or the frame measured it where it was (it stayed). A pixel is
// part when more frames say moved than stayed, off the part when more say
// stayed; a frame saying both (a surface moving within itself) or neither
// (hidden, under the person) says nothing, and without evidence the
// voxels decide (on_part). A frame's moved-back point is then taken when the
// reference pixel it projects to is part and the reference's depth there
// agrees with it; otherwise the voxels decide as before (a pixel judged off
// does not remove what the voxels take: measured, that cost the sliding door
// and swivel_chair_kinect; see PartMaskSettings::reference_pixels for the one
// place where it does). Pixels never judged (outside the part's box, or with
// no reference point within tau) read as unknown, not off: a judged bit a
// pixel says which were judged.
#pragma once

#include <cstdint>

#include "align/joint_estimate.hpp"
#include "cloud/frame_cloud.hpp"
#include "cloud/labels.hpp"
#include "cloud/ray_table.hpp"
#include "geometry/camera.hpp"
#include "segment/part_mask.hpp"
#include "segment/visibility.hpp"
#include "util/span.hpp"

namespace artseg::segment {

// The reference image with its per-pixel part mask.
struct ReferencePixels {
  const geometry::PinholeCamera* camera = nullptr;  // null: none kept
  cloud::DepthView depth;                           // the reference's depth image
  Span<const uint8_t> part;                         // one bit a pixel (part_bit)
  Span<const uint8_t> judged;                       // ... the pixels judged (part or off)
};

// The bytes of a per-pixel bit mask of `pixels` pixels, and its bits (v * width + u).
inline size_t part_bit_bytes(size_t pixels) { return (pixels + 7) / 8; }
// A pixel beyond the mask's bits reads as not set.
inline bool part_bit(Span<const uint8_t> bits, size_t pixel) {
  if (pixel / 8 >= bits.size()) return false;
  return ((static_cast<unsigned>(bits[pixel / 8]) >> (pixel % 8)) & 1u) != 0;
}

// Sets the bit of every pixel of the reference's depth image on the part in
// part_out, and of every pixel judged (part or off) in judged_out (each
// part_bit_bytes(width * height) bytes, one bit a pixel, the estimator's arena
// holds them for all the frames' masks) and returns the part's pixel count.
// Only pixels whose point lies in part_box and has a reference point within
// tau_m are judged. visibility holds the used frames (images[0], the reference,
// unused), joint their states; without a camera the voxels decide alone.
// With settings.reference_pixels false, or a part_out or judged_out too small
// for the image, no pixel is set (and 0 returned).
size_t reference_part_pixels(const cloud::DepthView& depth, const cloud::RayTable& rays,
                             const cloud::LabelSettings& range, const cloud::FrameCloud& reference,
                             Span<const uint8_t> part_flags, const Box3f& part_box, float tau_m,
                             const PartMaskSettings& settings, const align::JointEstimate& joint,
                             const Visibility& visibility, double min_state, Span<uint8_t> part_out,
                             Span<uint8_t> judged_out);

enum class PixelVerdict : uint8_t { kUnknown, kPart, kOther };

// The verdict of the reference pixel x_ref (a point in the reference camera's
// frame) projects to: unknown outside the image, where the reference has no
// depth, where its depth differs from x_ref's by more than the static
// threshold (the reference saw another surface there), or where the pixel
// was not judged (ReferencePixels::judged).
PixelVerdict reference_verdict(const ReferencePixels& pixels, const cloud::LabelSettings& range,
                               const Eigen::Vector3f& x_ref);

}  // namespace artseg::segment
