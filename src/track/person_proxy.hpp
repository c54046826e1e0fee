// A person mask for a frame pushed without one (issue #4), from the depth,
// the background labels and the hand keypoints: the arm and body are what
// moves in front of the background behind the wrist, away from the fingers.
//
//   seeds:  dynamic pixels nearer than the background, inside a capsule along
//           the forearm (from the wrist, keypoint 0, away from the centroid
//           of the finger keypoints 1-20);
//   growth: 4-neighbours that are dynamic and depth-continuous, within a reach
//           of the wrist, never into the keep-out zone of the hand (a ball
//           around each finger keypoint and the fingers' half of a ball
//           around the wrist), so the growth cannot cross the grip into the part.
// Without the mask the arm's points take part in the alignment and, being
// near the hand (Eq. 6 weights), outweigh the part.
#pragma once

#include <cstdint>

#include "cloud/depth_table.hpp"
#include "cloud/frame_cloud.hpp"
#include "cloud/image_view.hpp"
#include "cloud/labels.hpp"
#include "cloud/ray_table.hpp"
#include "track/hand_track.hpp"
#include "util/span.hpp"

namespace artseg::track {

struct PersonProxySettings {
  bool enabled = false;
  // The seed capsule: along the forearm axis from seed_start_m to
  // seed_length_m behind the wrist, this radius around it.
  double seed_start_m = 0.03;
  double seed_length_m = 0.30;
  double seed_radius_m = 0.12;
  // Growth: the largest depth step between 4-neighbours on the person.
  double max_step_m = 0.02;
  // ... and no pixel farther than this from the wrist (the whole body, not the room).
  double max_reach_m = 1.5;
  // The keep-out zone: this near a finger keypoint (1-20) ...
  double finger_keep_out_m = 0.03;
  // ... or within this of the wrist on the fingers' side of the plane through
  // the wrist normal to the forearm axis.
  double hand_keep_out_m = 0.25;
};

struct PersonProxyInput {
  cloud::DepthView depth;       // the frame
  cloud::DepthView background;  // the background, same size
  Span<const cloud::PixelLabel> labels;  // the frame's labels without a person mask
  const cloud::RayTable* rays = nullptr;
  const cloud::DepthTable* table = nullptr;  // counts -> metres of both images
};

// Writes mask_out (width * height, stride width): 1 = person, 0 = not; queue
// holds width * height entries. Returns the person pixel count (0 and an
// empty mask when the wrist or every finger keypoint is invalid). No allocation.
size_t person_proxy(const PersonProxyInput& in, const HandObservation& hand, const PersonProxySettings& settings,
                    Span<cloud::VoxelScratch::Sample> queue, Span<uint8_t> mask_out);

}  // namespace artseg::track
