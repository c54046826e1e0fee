// Constrained multi-frame ICP (paper SIII-B): alternately pair points by
// nearest neighbour under the current joint estimate and solve Eq. 7 with
// Levenberg-Marquardt, following the authors' schedule (ALGORITHM.md stage 4).
#pragma once

#include <cstddef>

#include "align/correspondence.hpp"
#include "align/joint_estimate.hpp"
#include "cloud/frame_cloud.hpp"
#include "cloud/image_view.hpp"
#include "geometry/camera.hpp"
#include "solve/levenberg_marquardt.hpp"
#include "util/parallel_for.hpp"
#include "util/span.hpp"

namespace artseg::align {

// One frame as the alignment sees it. Frame 0 is the reference (its queries
// are not used: the reference only receives pairs).
struct AlignFrame {
  const cloud::FrameCloud* cloud = nullptr;  // pair targets, in this frame's coordinates
  Span<const uint32_t> queries;              // indices into cloud->positions_m
  bool hand_detected = false;
  Eigen::Vector3f hand_m = Eigen::Vector3f::Zero();  // h_i, this frame's coordinates
  // What this frame measured, for the visibility check of the pairs made with
  // it as target (see IcpSchedule::hidden_margin_m) and the mixed-pixel test
  // of its own queries (IcpSchedule::depth_edge_jump_m); camera == nullptr or
  // depth.counts == nullptr: neither.
  const geometry::PinholeCamera* camera = nullptr;
  cloud::DepthView depth;
  // The jump (m) under which the queries on mixed depth pixels were dropped
  // already (drop_mixed_depth_queries), 0 if they were not: association does
  // not test them under the same jump, and tests the ones kept under another
  // (the dropped ones stay dropped: screening only removes queries).
  float screened_jump_m = 0.0f;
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
  // Visibility of the pairs (a deviation from the paper): a query moved into a
  // target frame that measured depth pairs only where it is not hidden there,
  // behind the surface measured at its pixel by more than this. A hidden point
  // has no counterpart in that frame (the sides of a pulled drawer moved back
  // inside the cabinet, static points moved with the part behind the surface
  // that was in front of them); its nearest neighbour lies on the surface in
  // front, and those pairs tilt a drawer's direction by 10-40 degrees in the
  // local iterations. The check is made under a fixed estimate (the one the
  // alignment started from, the hand track's), not the one being solved: under
  // the solved one, pushing points behind a surface would drop their pairs, a
  // way out of the cost (measured: every state of a drawer drifted by +0.35 m).
  double hidden_margin_m = 0.03;
  // Queries on a mixed depth pixel of their own frame make no pair (a
  // deviation from the paper, see depth_edge.hpp): no measured 4-neighbour
  // lies within this depth of the pixel's. 5 cm is the step between
  // neighbouring pixels of a surface seen at about 85 degrees from its normal
  // at 2.5 m (Azure, 504 px focal length). 0: off. Measured over four takes
  // (session 11; takes 0/1000/2000/3000, with the refinement's face-normal
  // hold on): oven_door_above's direction 0.26/0.50/6.52/3.63 -> 0.34/0.11/
  // 0.16/0.11 deg and its states 1.12/1.36/6.33/4.75 -> 1.33/1.03/1.51/0.74
  // deg; the catalog's direction worst 2.21/2.01/6.52/3.63 -> 1.93/1.25/2.38/
  // 0.87 deg. The cost: lid_chest's states 1.05/1.20/1.84/0.90 -> 2.50/2.52/
  // 0.50/1.45 deg, oven_door_oblique's IoU -0.02 on take 1000. Without the
  // face-normal hold the rule tilted drawer_shallow_desk (3.70 -> 9.42 deg on
  // take 0): the two belong together.
  double depth_edge_jump_m = 0.05;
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
// With point_to_plane, pairs whose target has a normal use it. With a
// visibility estimate, a query that this estimate moves behind the target
// frame's measured surface by more than hidden_margin_m makes no pair there.
// With depth_edge_jump_m > 0, a query on a mixed depth pixel of its own
// frame (mixed_depth_pixel) makes no pair (tested here unless the frame's
// screened_jump_m says they were screened under this jump before).
// With a parallel-for, runs of (from, to) frame pairs are searched as tasks,
// each into its own part of out, and the pairs gathered in the serial order:
// the count, out[0, count) and *truncated are what the serial loop gives, bit
// for bit (past count out may hold leftovers). *gathered (when given) tells
// whether the tasks' pairs were used (false: serial, or a share filled up and
// the serial loop ran).
size_t associate(Span<const AlignFrame> frames, const JointEstimate& estimate, bool all_pairs,
                 double gate_m, float hand_c_m, bool point_to_plane, Span<Correspondence> out,
                 bool* truncated, const JointEstimate* visibility_estimate = nullptr,
                 double hidden_margin_m = 0.0, double depth_edge_jump_m = 0.0,
                 const ParallelFor& parallel = ParallelFor{}, bool* gathered = nullptr);

// Runs the schedule from the estimate in place. pair_buffer bounds the pairs.
// The visibility of the pairs is judged under the estimate it starts from.
// parallel: the platform's parallel-for for the association (none: serial);
// the pairs, and so the estimate, are the same either way (associate).
IcpReport align_frames(Span<const AlignFrame> frames, JointEstimate& estimate,
                       const IcpSchedule& schedule, Span<Correspondence> pair_buffer,
                       const ParallelFor& parallel = ParallelFor{});

// Runs outer iterations [first, end) of the schedule, continuing `report`
// (nothing once it ran out of pairs), the visibility of the pairs judged under
// visibility_estimate (nullptr: no check). Running [0, k) then [k, n) gives
// what align_frames gives for n iterations, given the estimate it started from.
void continue_alignment(Span<const AlignFrame> frames, JointEstimate& estimate, const IcpSchedule& schedule,
                        Span<Correspondence> pair_buffer, int first, int end, IcpReport& report,
                        const JointEstimate* visibility_estimate, const ParallelFor& parallel = ParallelFor{});

}  // namespace artseg::align
