// Surface normals from the organised depth image: the cross product of the
// horizontal and vertical 3D differences over a window (the authors smooth
// over 10 px and skip depth jumps larger than 0.1 z), turned toward the camera.
#pragma once

#include "cloud/image_view.hpp"
#include "cloud/labels.hpp"
#include "cloud/ray_table.hpp"

namespace artseg::cloud {

struct NormalSettings {
  int half_window_px = 5;                // the authors' 10 px smoothing window
  double max_depth_change_factor = 0.1;  // a neighbour farther than 0.1 z is across an edge
};

// The unit normal at pixel (u, v) with depth z_m > 0, or false where the
// neighbourhood has no valid depth on both axes (then the window is halved
// once before giving up).
bool normal_at(const DepthView& depth, const RayTable& rays, const LabelSettings& range, int u,
               int v, float z_m, const NormalSettings& settings, Vec3f& normal_out);

}  // namespace artseg::cloud
