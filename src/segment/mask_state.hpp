// The state a frame's part mask is drawn at (ALGORITHM.md stage 5, the masks
// of every frame). The reported state of a frame that was not buffered is
// interpolated in time, and a buffered one carries the refinement's error; at
// 60 cm from a lid's hinge 5 degrees move its far edge 5 cm, and part_mask()
// (within tau of the reference part) loses it. The segmented reference
// points, moved into the frame by T(J, m) (Eqs. 1-3) and projected, are
// scored against the frame's depth: 1 - (dz / threshold)^2 for a point
// within the static threshold of the measured surface (dz its depth's
// difference; peaked, so that the states a threshold wide do not tie), -1 for a point behind a pixel measured
// farther (the camera sees past where it would be), 0 for a point hidden (in
// front of it something nearer: the hand) or without depth. The mask's state
// is the best-scoring one of a coarse-to-fine scan around the reported state,
// kept only when it beats the reported one by a clear margin.
#pragma once

#include <cstdint>

#include "cloud/frame_cloud.hpp"
#include "cloud/image_view.hpp"
#include "geometry/camera.hpp"
#include "geometry/joint.hpp"
#include "util/span.hpp"

namespace artseg::segment {

// The most points mask_state scores, whatever MaskStateSettings::max_points
// says (their indices are listed on the stack).
inline constexpr size_t kMaxScoredPoints = 2048;

struct MaskStateSettings {
  bool enabled = true;
  // Also for prismatic joints. Off: on the catalog the sliding door gains
  // 0.007 IoU, but drawer_far_oblique_kinect loses 0.05 and
  // drawer_shallow_desk_kinect 0.03 (their segmented parts reach the cabinet
  // face, whose points score at the reported state's neighbours too).
  bool prismatic = false;
  // Scan half-widths and steps: revolute in degrees, prismatic in metres.
  // The coarse scan covers the errors seen on the catalog (up to 10 degrees
  // on lid_chest_above_kinect's interpolated frames), the fine one the coarse step.
  double revolute_half_width_deg = 12.0;
  double revolute_coarse_step_deg = 2.0;
  double revolute_fine_step_deg = 0.25;
  double prismatic_half_width_m = 0.06;
  double prismatic_coarse_step_m = 0.01;
  double prismatic_fine_step_m = 0.00125;
  // Scored points, at most (an even stride over the part's points; the
  // catalog scores the same with 600 as with 1500, at 40 % of the cost);
  // never more than kMaxScoredPoints.
  size_t max_points = 600;
  // The scan's best replaces the reported state only when its score exceeds
  // the reported state's by this fraction of the scored points. The catalog
  // (IoU median): 0.03 0.819, 0.05 0.818, 0.1 0.816 (lid_chest_above_kinect
  // 0.832, 0.831, 0.822); below that the scan would follow the depth noise.
  double min_gain_fraction = 0.05;
};

// Returns the state to draw the frame's mask at: `state` itself, or a better
// one. labels are the frame's label_pixels() output (person and invalid
// pixels score 0). Deterministic; no allocation.
double mask_state(const geometry::PinholeCamera& camera, const cloud::DepthView& depth,
                  Span<const cloud::PixelLabel> labels, const cloud::LabelSettings& range,
                  const cloud::FrameCloud& reference, Span<const uint8_t> part_flags, const geometry::Joint& joint,
                  double state, const MaskStateSettings& settings);

}  // namespace artseg::segment
