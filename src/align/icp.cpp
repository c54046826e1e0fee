#include "align/icp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "align/alignment_problem.hpp"
#include "align/depth_edge.hpp"
#include "cloud/point_pixel.hpp"
#include "util/gather_shares.hpp"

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

namespace {

// What every pair job reads (associate's arguments, as the jobs use them).
struct PairInputs {
  Span<const AlignFrame> frames;
  const JointEstimate* estimate = nullptr;
  const JointEstimate* visibility_estimate = nullptr;
  float gate_m = 0.0f;
  float hand_c_m = 0.0f;
  float margin_m = 0.0f;
  float edge_jump_m = 0.0f;
  bool point_to_plane = false;
};

// One (from, to) frame pair: from's queries paired into to's cloud.
struct PairJob {
  int a = 0;
  int b = 0;
  size_t queries = 0;
};

// Appends job's pairs to out[count, out.size()); false (count = out.size())
// when out filled up and another pair was found.
bool pair_job(const PairInputs& in, const PairJob& job, Span<Correspondence> out, size_t& count) {
  const AlignFrame& from = in.frames[static_cast<size_t>(job.a)];
  const AlignFrame& to = in.frames[static_cast<size_t>(job.b)];
  const int a = job.a, b = job.b;
  // Read in the loop: copied here, so that the pairs written do not make the
  // compiler read them again.
  const float gate_m = in.gate_m, hand_c_m = in.hand_c_m, margin_m = in.margin_m, edge_jump_m = in.edge_jump_m;
  const bool point_to_plane = in.point_to_plane;
  const bool test_mixed = edge_jump_m > 0.0f && from.screened_jump_m != edge_jump_m;
  const geometry::RigidMotion motion = in.estimate->motion_b_from_a(a, b);
  const Eigen::Matrix3f rotation = motion.rotation.cast<float>();
  const Eigen::Vector3f translation = motion.translation.cast<float>();
  const bool check = in.visibility_estimate != nullptr && to.camera != nullptr && to.depth.counts != nullptr;
  const geometry::RigidMotion seen = check ? in.visibility_estimate->motion_b_from_a(a, b) : motion;
  const Eigen::Matrix3f seen_rotation = seen.rotation.cast<float>();
  const Eigen::Vector3f seen_translation = seen.translation.cast<float>();
  // A hint for the k-d search (the same nearest neighbour, found sooner):
  // the last pair's target (queries in a row lie near each other).
  int32_t hint = -1;
  for (size_t slot = 0; slot < from.queries.size(); ++slot) {
    const uint32_t index = from.queries[slot];
    const Eigen::Vector3f& p = from.cloud->positions_m[index];
    if (test_mixed && mixed_depth_pixel(from.camera, from.depth, p, edge_jump_m)) continue;
    if (check && hidden_in(to, seen_rotation * p + seen_translation, margin_m)) continue;
    const Eigen::Vector3f moved = rotation * p + translation;
    const cloud::Neighbor nn = to.cloud->tree.nearest(moved, gate_m, hint);
    if (!nn.found()) continue;
    hint = nn.index;
    if (count == out.size()) return false;
    const Eigen::Vector3f& q = to.cloud->positions_m[static_cast<size_t>(nn.index)];
    Correspondence& c = out[count++];
    c.p_a_m = p;
    c.q_b_m = q;
    c.normal_b = point_to_plane ? to.cloud->normals[static_cast<size_t>(nn.index)] : Eigen::Vector3f::Zero();
    c.weight = hand_distance_weight(p, from.hand_detected, from.hand_m, hand_c_m) *
               hand_distance_weight(q, to.hand_detected, to.hand_m, hand_c_m);
    c.frame_a = static_cast<uint8_t>(a);
    c.frame_b = static_cast<uint8_t>(b);
    c.loss_group = 0;
  }
  return true;
}

// Runs jobs [first, end) in order into out from 0: the count written; *full
// when out filled up and another pair was found.
size_t pair_jobs(const PairInputs& in, const PairJob* jobs, size_t first, size_t end, Span<Correspondence> out,
                 bool* full) {
  size_t count = 0;
  for (size_t j = first; j < end; ++j) {
    if (!pair_job(in, jobs[j], out, count)) {
      *full = true;
      return count;
    }
  }
  return count;
}

// Jobs of an alignment: each of its frames but the reference to each other.
constexpr size_t kMaxPairJobs = static_cast<size_t>((kMaxAlignFrames - 1) * (kMaxAlignFrames - 1));

}  // namespace

size_t associate(Span<const AlignFrame> frames, const JointEstimate& estimate, bool all_pairs,
                 double gate_m, float hand_c_m, bool point_to_plane, Span<Correspondence> out,
                 bool* truncated, const JointEstimate* visibility_estimate, double hidden_margin_m,
                 double depth_edge_jump_m, const ParallelFor& parallel, bool* gathered) {
  if (gathered != nullptr) *gathered = false;
  PairInputs in;
  in.frames = frames;
  in.estimate = &estimate;
  in.visibility_estimate = visibility_estimate;
  in.gate_m = static_cast<float>(gate_m);
  in.hand_c_m = hand_c_m;
  in.margin_m = static_cast<float>(hidden_margin_m);
  in.edge_jump_m = static_cast<float>(depth_edge_jump_m);
  in.point_to_plane = point_to_plane;

  // The jobs in the serial order: from frame a = 1, 2, ... to every b (all
  // pairs) or to the reference and a's neighbours.
  const auto for_each_job = [&](auto&& visit) {
    const int frame_count = static_cast<int>(frames.size());
    for (int a = 1; a < frame_count; ++a) {
      const AlignFrame& from = frames[static_cast<size_t>(a)];
      if (from.cloud == nullptr) continue;
      for (int b = 0; b < frame_count; ++b) {
        if (b == a) continue;
        if (!all_pairs && b != 0 && std::abs(b - a) != 1) continue;
        const AlignFrame& to = frames[static_cast<size_t>(b)];
        if (to.cloud == nullptr || to.cloud->count == 0) continue;
        if (!visit(PairJob{a, b, from.queries.size()})) return;
      }
    }
  };
  const auto serial = [&]() {
    size_t count = 0;
    for_each_job([&](const PairJob& job) {
      if (pair_job(in, job, out, count)) return true;
      if (truncated != nullptr) *truncated = true;
      return false;
    });
    return count;
  };
  if (parallel.tasks() <= 1 || out.empty()) return serial();

  PairJob jobs[kMaxPairJobs];
  size_t job_count = 0, total_queries = 0;
  bool listed = true;
  for_each_job([&](const PairJob& job) {
    if (job_count == kMaxPairJobs) return listed = false;  // more frames than an estimator holds
    jobs[job_count++] = job;
    total_queries += job.queries;
    return true;
  });
  const uint32_t tasks = static_cast<uint32_t>(std::min<size_t>(parallel.tasks(), job_count));
  if (listed && tasks > 1 && total_queries > 0) {
    // Contiguous runs of jobs with about equal query counts, each writing into
    // its own share of out (its query count, an upper bound of its pairs, when
    // out holds them all; else out shared in proportion), then moved together
    // in the serial order: the pairs of the serial loop, whatever the tasks.
    struct Run {
      size_t first = 0, end = 0;  // jobs
      size_t share = 0;           // room from offsets[t]
      bool full = false;
    };
    Run runs[ARTSEG_MAX_TASKS];
    size_t offsets[ARTSEG_MAX_TASKS] = {};  // run t's share of out, and the pairs it wrote there
    size_t counts[ARTSEG_MAX_TASKS] = {};
    size_t job = 0, queries_before = 0;
    for (uint32_t t = 0; t < tasks; ++t) {
      Run& run = runs[t];
      run.first = job;
      const size_t target = total_queries * (t + 1) / tasks;
      while (job < job_count && (t + 1 == tasks || queries_before + jobs[job].queries <= target || job == run.first)) {
        queries_before += jobs[job].queries;
        ++job;
      }
      run.end = job;
    }
    const bool room_for_all = total_queries <= out.size();
    size_t queries_so_far = 0;
    for (uint32_t t = 0; t < tasks; ++t) {
      Run& run = runs[t];
      size_t queries = 0;
      for (size_t j = run.first; j < run.end; ++j) queries += jobs[j].queries;
      const size_t next = queries_so_far + queries;
      offsets[t] = room_for_all ? queries_so_far : static_cast<size_t>(
          static_cast<double>(out.size()) * static_cast<double>(queries_so_far) / static_cast<double>(total_queries));
      const size_t next_offset = room_for_all ? next : static_cast<size_t>(
          static_cast<double>(out.size()) * static_cast<double>(next) / static_cast<double>(total_queries));
      run.share = (t + 1 == tasks && !room_for_all ? out.size() : std::min(next_offset, out.size())) - offsets[t];
      queries_so_far = next;
    }
    auto task = [&](uint32_t t) {
      Run& run = runs[t];
      counts[t] = pair_jobs(in, jobs, run.first, run.end, Span<Correspondence>(out.data() + offsets[t], run.share),
                            &run.full);
    };
    parallel.for_each(tasks, task);
    bool any_full = false;
    for (uint32_t t = 0; t < tasks; ++t) any_full = any_full || runs[t].full;
    if (!any_full) {
      if (gathered != nullptr) *gathered = true;
      return gather_shares(out, Span<const size_t>(offsets, tasks), Span<const size_t>(counts, tasks));
    }
    // A share filled up: the serial loop decides what fits (and the truncation).
  }
  return serial();
}

IcpReport align_frames(Span<const AlignFrame> frames, JointEstimate& estimate,
                       const IcpSchedule& schedule, Span<Correspondence> pair_buffer, const ParallelFor& parallel) {
  IcpReport report;
  const JointEstimate start = estimate;
  continue_alignment(frames, estimate, schedule, pair_buffer, 0, schedule.outer_iterations, report, &start, parallel);
  return report;
}

void continue_alignment(Span<const AlignFrame> frames, JointEstimate& estimate, const IcpSchedule& schedule,
                        Span<Correspondence> pair_buffer, int first, int end, IcpReport& report,
                        const JointEstimate* visibility_estimate, const ParallelFor& parallel) {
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
                                   schedule.hidden_margin_m, schedule.depth_edge_jump_m, parallel);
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
