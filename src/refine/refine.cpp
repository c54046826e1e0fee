#include "refine/refine.hpp"

#include "align/alignment_problem.hpp"

namespace artseg::refine {
namespace {

// The geometric pairs of Eq. 8: segmented reference point -> each frame.
size_t geometric_pairs(Span<const cloud::FrameCloud* const> frames, Span<const uint8_t> part_flags,
                       const align::JointEstimate& estimate, double gate_m, bool point_to_plane,
                       Span<align::Correspondence> out, bool* truncated) {
  const cloud::FrameCloud& reference = *frames[0];
  size_t segmented = 0;
  for (size_t k = 0; k < reference.count; ++k) segmented += part_flags[k] != 0 ? 1u : 0u;
  if (segmented == 0) return 0;
  const float weight = 1.0f / static_cast<float>(segmented);  // the 1/n of Eq. 10
  size_t count = 0;
  for (size_t f = 1; f < frames.size(); ++f) {
    if (frames[f] == nullptr || frames[f]->count == 0) continue;
    const geometry::RigidMotion motion = estimate.motion_b_from_a(0, static_cast<int>(f));
    const Eigen::Matrix3f rotation = motion.rotation.cast<float>();
    const Eigen::Vector3f translation = motion.translation.cast<float>();
    for (size_t k = 0; k < reference.count; ++k) {
      if (part_flags[k] == 0) continue;
      const Eigen::Vector3f& p = reference.positions_m[k];
      const cloud::Neighbor nn = frames[f]->tree.nearest(rotation * p + translation, static_cast<float>(gate_m));
      if (!nn.found()) continue;
      if (count == out.size()) {
        *truncated = true;
        return count;
      }
      align::Correspondence& c = out[count++];
      c.p_a_m = p;
      c.q_b_m = frames[f]->positions_m[static_cast<size_t>(nn.index)];
      c.normal_b = point_to_plane ? frames[f]->normals[static_cast<size_t>(nn.index)]
                                  : Eigen::Vector3f::Zero();
      c.weight = weight;
      c.frame_a = 0;
      c.frame_b = static_cast<uint8_t>(f);
      c.loss_group = 0;
    }
  }
  return count;
}

}  // namespace

size_t hand_pairs(Span<const FrameHand> hands, double lambda, Span<align::Correspondence> out) {
  int anchor = -1;
  for (size_t f = 1; f < hands.size(); ++f) {
    if (hands[f].detected) {
      anchor = static_cast<int>(f);
      break;
    }
  }
  if (anchor < 0) return 0;
  const FrameHand& h0 = hands[static_cast<size_t>(anchor)];
  size_t count = 0;
  for (size_t f = 1; f < hands.size(); ++f) {
    if (static_cast<int>(f) == anchor || !hands[f].detected) continue;
    for (int l = 0; l < track::kHandKeypoints; ++l) {
      const auto li = static_cast<size_t>(l);
      const float alpha = h0.confidence[li] * hands[f].confidence[li];
      if (alpha <= 0.0f) continue;
      if (count == out.size()) return count;
      // Eq. 9: keypoint l of frame f moved to the anchor's state meets the anchor's.
      align::Correspondence& c = out[count++];
      c.p_a_m = hands[f].keypoints_m[li];
      c.q_b_m = h0.keypoints_m[li];
      c.weight = static_cast<float>(lambda) * alpha;
      c.frame_a = static_cast<uint8_t>(f);
      c.frame_b = static_cast<uint8_t>(anchor);
      c.loss_group = 1;
    }
  }
  return count;
}

align::IcpReport refine_joint(Span<const cloud::FrameCloud* const> frames, Span<const uint8_t> part_flags,
                              Span<const FrameHand> hands, const RefineSettings& settings,
                              align::JointEstimate& estimate, Span<align::Correspondence> pair_buffer) {
  align::IcpReport report;
  const solve::RobustLoss losses[2] = {solve::RobustLoss::cauchy(settings.geo_loss_scale_m),
                                       solve::RobustLoss::cauchy(settings.hand_loss_scale_m)};
  solve::LmOptions options;
  options.termination.max_iterations = settings.lm_iterations;
  options.termination.relative_cost_tolerance = 1e-9;
  align::IcpSchedule gates;
  gates.outer_iterations = settings.iterations;
  gates.gate_start_m = settings.gate_start_m;
  gates.gate_end_m = settings.gate_end_m;
  // The hand pairs do not depend on the estimate: made once, at the front.
  const size_t hand_count = hand_pairs(hands, settings.lambda, pair_buffer);
  Span<align::Correspondence> geometric(pair_buffer.data() + hand_count, pair_buffer.size() - hand_count);
  for (int iteration = 0; iteration < settings.iterations; ++iteration) {
    bool truncated = false;
    const size_t geo_count = geometric_pairs(frames, part_flags, estimate,
                                             align::gate_at(gates, iteration),
                                             settings.point_to_plane, geometric, &truncated);
    report.pairs_truncated = report.pairs_truncated || truncated;
    report.pair_count = hand_count + geo_count;
    ++report.outer_iterations;
    if (report.pair_count == 0) break;
    const align::AlignmentProblem problem(
        Span<const align::Correspondence>(pair_buffer.data(), report.pair_count), losses,
        estimate.frame_count, estimate.joint.type);
    report.last = solve::solve_levenberg_marquardt(problem, estimate, options);
    report.lm_iterations += report.last.iterations;
    report.final_cost = report.last.final_cost;
  }
  return report;
}

}  // namespace artseg::refine
