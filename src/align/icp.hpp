// Constrained multi-frame ICP (paper SIII-B): alternately pair points by
// nearest neighbour under the current joint estimate and solve Eq. 7 with
// Levenberg-Marquardt, following the authors' schedule (ALGORITHM.md stage 4).
#pragma once

#include <cstddef>

#include "align/correspondence.hpp"
#include "align/joint_estimate.hpp"
#include "cloud/frame_cloud.hpp"
#include "solve/levenberg_marquardt.hpp"
#include "util/span.hpp"

namespace artseg::align {

// One frame as the alignment sees it. Frame 0 is the reference (its queries
// are not used: the reference only receives pairs).
struct AlignFrame {
  const cloud::FrameCloud* cloud = nullptr;  // pair targets, in this frame's coordinates
  Span<const uint32_t> queries;              // indices into cloud->positions_m
  bool hand_detected = false;
  Eigen::Vector3f hand_m = Eigen::Vector3f::Zero();  // h_i, this frame's coordinates
};

struct IcpSchedule {
  int outer_iterations = 10;     // the authors' 10
  double gate_start_m = 0.5;     // correspondence gate, shrinking linearly ...
  double gate_end_m = 0.05;      // ... to this at the last iteration
  int local_iterations = 7;      // first 7: pairs with the reference and adjacent frames only
  double loss_scale_m = 0.03;    // Cauchy scale
  double hand_weight_c_m = 0.2;  // C of Eq. 6
  int lm_iterations = 10;        // LM iterations per outer iteration
  double lm_cost_tolerance = 1e-9;  // an LM run ends once a step lowers the cost by at most this fraction
  bool point_to_plane = false;   // the paper's point-to-point by default (see correspondence.hpp)
  // The all-pairs iterations pair every k-th query of a frame only (each
  // frame then has 14 targets instead of about 3; 1 = every query). Measured
  // at 2 (session 8, both takes of the catalog): direction median 0.68 -> 0.59
  // / 0.42 -> 0.31 deg and oven_door_oblique's axis 7.5 -> 1.2 / 11.6 -> 2.5 cm,
  // but sliding_door's state 0.96 -> 3.07 cm (take0), drawer_axial 4.0 -> 4.9 /
  // 2.1 -> 3.5 deg and the prismatic state median 0.16 -> 0.25 cm (take1000):
  // not taken.
  int all_pairs_query_stride = 1;
};

struct IcpReport {
  int outer_iterations = 0;
  int lm_iterations = 0;       // summed over outer iterations
  size_t pair_count = 0;       // pairs in the last outer iteration
  bool pairs_truncated = false;  // the pair buffer filled up in some iteration
  double final_cost = 0.0;
  solve::LmResult last;        // the last LM run (its normal matrix, for the uncertainty, is at
                               // the solution after the schedule's last iteration only)
  bool ran_out_of_pairs = false;  // an outer iteration found no pairs: the schedule ended there
};

// Eq. 6: the weight of a point at distance d from the detected hand.
inline float hand_distance_weight(const Eigen::Vector3f& p, bool hand_detected,
                                  const Eigen::Vector3f& hand_m, float c_m) {
  if (!hand_detected) return 1.0f;
  const float w = 1.0f / (c_m + (p - hand_m).norm());
  return w * w;
}

// The gate of outer iteration `iteration` of `count` (linear from start to end).
double gate_at(const IcpSchedule& schedule, int iteration);

// Pairs every query of frames 1..N with its nearest neighbour in the target
// frames (the reference and adjacent frames, or all frames) within gate_m.
// Returns the number written to out; *truncated is set when out filled up.
// With point_to_plane, pairs whose target has a normal use it. Only every
// query_stride-th query of a frame is paired.
size_t associate(Span<const AlignFrame> frames, const JointEstimate& estimate, bool all_pairs,
                 double gate_m, float hand_c_m, bool point_to_plane, Span<Correspondence> out,
                 bool* truncated, size_t query_stride = 1);

// Runs the schedule from the estimate in place. pair_buffer bounds the pairs.
IcpReport align_frames(Span<const AlignFrame> frames, JointEstimate& estimate,
                       const IcpSchedule& schedule, Span<Correspondence> pair_buffer);

// Runs outer iterations [first, end) of the schedule, continuing `report`
// (nothing once it ran out of pairs). Running [0, k) then [k, n) gives what
// align_frames gives for n iterations.
void continue_alignment(Span<const AlignFrame> frames, JointEstimate& estimate, const IcpSchedule& schedule,
                        Span<Correspondence> pair_buffer, int first, int end, IcpReport& report);

}  // namespace artseg::align
