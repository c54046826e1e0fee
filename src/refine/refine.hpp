// Refinement with the hand soft constraint (paper SIII-D, Eqs. 8-10):
// minimise (1/n) c_geo + lambda c_hand, where c_geo pairs the segmented
// reference points with each used frame (unit weights) and c_hand ties the 21
// hand keypoints of every frame to those of the anchor frame (the first frame
// with a detected hand), weighted by the product of their confidences.
#pragma once

#include <array>

#include "align/correspondence.hpp"
#include "align/icp.hpp"
#include "align/joint_estimate.hpp"
#include "cloud/frame_cloud.hpp"
#include "track/hand_track.hpp"
#include "util/span.hpp"

namespace artseg::refine {

struct RefineSettings {
  int iterations = 10;            // the authors' 10
  double gate_start_m = 0.04;     // gate 4 cm shrinking to 1 cm
  double gate_end_m = 0.01;
  double lambda = 0.01;           // Eq. 10
  double geo_loss_scale_m = 0.03;  // Cauchy, as in the alignment
  double hand_loss_scale_m = 0.05;  // keypoints are noisy and the grip drifts
  int lm_iterations = 10;
  bool point_to_plane = false;  // see align/correspondence.hpp
};

// The hand of one alignment frame (frame 0, the background, has none).
struct FrameHand {
  bool detected = false;
  std::array<Eigen::Vector3f, track::kHandKeypoints> keypoints_m{};
  std::array<float, track::kHandKeypoints> confidence{};  // 0 = not valid
};

// Appends the hand pairs (loss group 1) to out; returns how many.
size_t hand_pairs(Span<const FrameHand> hands, double lambda, Span<align::Correspondence> out);

// frames[0] is the reference cloud whose points with part_flags[k] != 0 are
// the segmentation. Refines the estimate in place; pair_buffer bounds the pairs.
align::IcpReport refine_joint(Span<const cloud::FrameCloud* const> frames, Span<const uint8_t> part_flags,
                              Span<const FrameHand> hands, const RefineSettings& settings,
                              align::JointEstimate& estimate, Span<align::Correspondence> pair_buffer);

}  // namespace artseg::refine
