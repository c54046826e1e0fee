// The hand in one frame (paper SIII-A): 21 detected keypoints (u, v, confidence)
// lifted to 3D with a robust depth lookup, and the hand position h_i, their
// centroid, when enough keypoints are valid.
#pragma once

#include <array>
#include <cstdint>

#include "cloud/image_view.hpp"
#include "geometry/camera.hpp"
#include "geometry/types.hpp"

namespace artseg::track {

inline constexpr int kHandKeypoints = 21;  // OpenPose / MediaPipe order, 0 = wrist

struct HandTrackSettings {
  // A keypoint counts when its confidence is at least this.
  float min_confidence = 0.05f;
  // The hand is detected when at least this many keypoints are valid (the
  // authors require more than 10 of 21).
  int min_valid_keypoints = 11;
  // Half-width of the depth look-up window around a keypoint, px (thin
  // fingers often miss their pixel).
  int depth_window_radius_px = 3;
  // Keypoints whose depth is farther than this from the hand's median depth
  // are rejected (a finger's window fell on the wall behind it).
  double max_depth_deviation_m = 0.15;
  // Depths outside this range are no measurement for the look-up (the
  // estimator passes its valid depth range, config min/max_depth_m).
  double min_depth_m = 0.0;
  double max_depth_m = 1e9;
};

struct HandObservation {
  bool detected = false;
  int valid_count = 0;
  Vec3 centroid_m = Vec3::Zero();  // h_i, camera frame; meaningful when detected
  std::array<Vec3, kHandKeypoints> keypoints_m{};  // camera frame; meaningful where valid
  std::array<float, kHandKeypoints> confidence{};  // detector confidence; 0 where invalid
  std::array<bool, kHandKeypoints> valid{};
};

// keypoints_uvc: 63 floats, (u, v, confidence) per keypoint in depth pixels.
// NaN, infinite, negative-confidence or out-of-image keypoints are invalid.
// person_mask, when present, restricts the depth look-up to person pixels
// (where any lie in the window). No allocation.
HandObservation observe_hand(const cloud::DepthView& depth, const geometry::PinholeCamera& camera,
                             const float* keypoints_uvc, const cloud::MaskView& person_mask,
                             const HandTrackSettings& settings);

}  // namespace artseg::track
