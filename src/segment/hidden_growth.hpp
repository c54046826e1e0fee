// Growing a frame's part mask over the part's faces the reference never saw
// (ALGORITHM.md stage 5, the masks of every frame): a drawer pulled out shows
// its sides, its top and its inside, a door swung open its edge. Moved back to
// the reference, their points lie inside the closed furniture, where no
// reference point is, so part_mask() cannot place them. They are taken when
// they are dynamic, depth-continuous in the image with pixels already on the
// part, and their point, moved back, is not in front of what the reference
// saw at its pixel (behind it, or on it within the static threshold where a
// face leaves the part's seen surface at its edge). The room seen past an
// opened door is continuous with nothing on the part; the person stands in
// front of the reference surface. A pixel farther than the reference at its
// own pixel looks through where the part was (into a chest or an oven, whose
// inside meets the opened panel at the hinge) and is not taken.
#pragma once

#include <cstdint>

#include "cloud/image_view.hpp"
#include "cloud/labels.hpp"
#include "cloud/ray_table.hpp"
#include "geometry/camera.hpp"
#include "geometry/rigid_motion.hpp"
#include "util/span.hpp"

namespace artseg::segment {

struct HiddenGrowSettings {
  bool enabled = true;
  // Neighbouring pixels are continuous when their depths differ by at most
  // this fraction of the depth (0.03: 5 cm at 1.7 m, where a drawer's side
  // seen 15 degrees off its plane steps about 4 cm per pixel of the 192 x 144
  // test camera; the catalog: 0.02 took less of the drawers' sides, 0.05 leaked
  // from lids and oven doors into what lies behind them).
  double continuity_factor = 0.03;
  // Raster sweeps (forward, then backward) over the image, at most.
  int max_sweeps = 8;
};

// mask: the frame's part mask from part_mask() (255 = part, 0 = not), grown
// in place; returns the pixels added. labels are the frame's label_pixels()
// output, T_ref_frame moves its points back to the reference, whose depth
// image is reference_depth. Deterministic; no allocation.
size_t grow_mask_over_hidden(const cloud::DepthView& depth, Span<const cloud::PixelLabel> labels,
                             const cloud::RayTable& rays, const cloud::LabelSettings& range,
                             const geometry::PinholeCamera& camera, const cloud::DepthView& reference_depth,
                             const geometry::RigidMotion& T_ref_frame, const HiddenGrowSettings& settings,
                             Span<uint8_t> mask);

}  // namespace artseg::segment
