#include "align/icp.hpp"

#include <cmath>
#include <cstdlib>

#include "align/alignment_problem.hpp"
#include "align/depth_edge.hpp"
#include "cloud/point_pixel.hpp"

namespace artseg::align {
namespace {

// True when p (in frame `to`'s coordinates) lies behind the surface the frame
// measured at p's pixel by more than margin_m; false outside the image or
// where the pixel has no depth (nothing says it was hidden).
bool hidden_in(const AlignFrame& to, const Eigen::Vector3f& p, float margin_m) {
  if (to.camera == nullptr || to.depth.counts == nullptr) return false;
  cloud::PointPixel pixel;
  double depth_m = 0.0;
  if (!cloud::measured_depth_of_point(*to.camera, to.depth, p, pixel, depth_m)) return false;
  return static_cast<float>(depth_m) < p.z() - margin_m;
}

}  // namespace

double gate_at(const IcpSchedule& schedule, int iteration) {
  if (schedule.outer_iterations <= 1) return schedule.gate_end_m;
  const double t = static_cast<double>(iteration) / static_cast<double>(schedule.outer_iterations - 1);
  return schedule.gate_start_m + t * (schedule.gate_end_m - schedule.gate_start_m);
}

size_t associate(Span<const AlignFrame> frames, const JointEstimate& estimate, bool all_pairs,
                 double gate_m, float hand_c_m, bool point_to_plane, Span<Correspondence> out,
                 bool* truncated, const JointEstimate* visibility_estimate, double hidden_margin_m,
                 double depth_edge_jump_m) {
  const auto margin = static_cast<float>(hidden_margin_m);
  const auto edge_jump = static_cast<float>(depth_edge_jump_m);
  size_t count = 0;
  const int frame_count = static_cast<int>(frames.size());
  for (int a = 1; a < frame_count; ++a) {
    const AlignFrame& from = frames[static_cast<size_t>(a)];
    if (from.cloud == nullptr) continue;
    const bool test_mixed = edge_jump > 0.0f && from.screened_jump_m != edge_jump;
    for (int b = 0; b < frame_count; ++b) {
      if (b == a) continue;
      if (!all_pairs && b != 0 && std::abs(b - a) != 1) continue;
      const AlignFrame& to = frames[static_cast<size_t>(b)];
      if (to.cloud == nullptr || to.cloud->count == 0) continue;
      const geometry::RigidMotion motion = estimate.motion_b_from_a(a, b);
      const Eigen::Matrix3f rotation = motion.rotation.cast<float>();
      const Eigen::Vector3f translation = motion.translation.cast<float>();
      const bool check = visibility_estimate != nullptr && to.camera != nullptr && to.depth.counts != nullptr;
      const geometry::RigidMotion seen = check ? visibility_estimate->motion_b_from_a(a, b) : motion;
      const Eigen::Matrix3f seen_rotation = seen.rotation.cast<float>();
      const Eigen::Vector3f seen_translation = seen.translation.cast<float>();
      // A hint for the k-d search (the same nearest neighbour, found sooner):
      // the last pair's target (queries in a row lie near each other).
      int32_t hint = -1;
      for (size_t slot = 0; slot < from.queries.size(); ++slot) {
        const uint32_t index = from.queries[slot];
        const Eigen::Vector3f& p = from.cloud->positions_m[index];
        if (test_mixed && mixed_depth_pixel(from.camera, from.depth, p, edge_jump)) continue;
        if (check && hidden_in(to, seen_rotation * p + seen_translation, margin)) continue;
        const Eigen::Vector3f moved = rotation * p + translation;
        const cloud::Neighbor nn = to.cloud->tree.nearest(moved, static_cast<float>(gate_m), hint);
        if (!nn.found()) continue;
        hint = nn.index;
        if (count == out.size()) {
          if (truncated != nullptr) *truncated = true;
          return count;
        }
        const Eigen::Vector3f& q = to.cloud->positions_m[static_cast<size_t>(nn.index)];
        Correspondence& c = out[count++];
        c.p_a_m = p;
        c.q_b_m = q;
        c.normal_b = point_to_plane ? to.cloud->normals[static_cast<size_t>(nn.index)]
                                    : Eigen::Vector3f::Zero();
        c.weight = hand_distance_weight(p, from.hand_detected, from.hand_m, hand_c_m) *
                   hand_distance_weight(q, to.hand_detected, to.hand_m, hand_c_m);
        c.frame_a = static_cast<uint8_t>(a);
        c.frame_b = static_cast<uint8_t>(b);
        c.loss_group = 0;
      }
    }
  }
  return count;
}

IcpReport align_frames(Span<const AlignFrame> frames, JointEstimate& estimate,
                       const IcpSchedule& schedule, Span<Correspondence> pair_buffer) {
  IcpReport report;
  const JointEstimate start = estimate;
  continue_alignment(frames, estimate, schedule, pair_buffer, 0, schedule.outer_iterations, report, &start);
  return report;
}

void continue_alignment(Span<const AlignFrame> frames, JointEstimate& estimate, const IcpSchedule& schedule,
                        Span<Correspondence> pair_buffer, int first, int end, IcpReport& report,
                        const JointEstimate* visibility_estimate) {
  const solve::RobustLoss losses[2] = {solve::RobustLoss::cauchy(schedule.loss_scale_m),
                                       solve::RobustLoss::cauchy(schedule.loss_scale_m)};
  solve::LmOptions options;
  options.termination.max_iterations = schedule.lm_iterations;
  options.termination.relative_cost_tolerance = schedule.lm_cost_tolerance;
  for (int iteration = first; iteration < end && !report.ran_out_of_pairs; ++iteration) {
    // Only the schedule's last iteration leaves its normal equations to the
    // caller (the uncertainty): the others' pairs are made anew.
    options.final_linearization = iteration == schedule.outer_iterations - 1;
    const bool all_pairs = iteration >= schedule.local_iterations;
    bool truncated = false;
    const size_t count = associate(frames, estimate, all_pairs, gate_at(schedule, iteration),
                                   static_cast<float>(schedule.hand_weight_c_m),
                                   schedule.point_to_plane, pair_buffer, &truncated, visibility_estimate,
                                   schedule.hidden_margin_m, schedule.depth_edge_jump_m);
    report.pairs_truncated = report.pairs_truncated || truncated;
    report.pair_count = count;
    ++report.outer_iterations;
    if (count == 0) {
      report.ran_out_of_pairs = true;
      break;
    }
    const AlignmentProblem problem(Span<const Correspondence>(pair_buffer.data(), count), losses,
                                   estimate.frame_count, estimate.joint.type);
    report.last = solve::solve_levenberg_marquardt(problem, estimate, options);
    report.lm_iterations += report.last.iterations;
    report.final_cost = report.last.final_cost;
  }
}

}  // namespace artseg::align
