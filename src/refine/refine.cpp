#include "refine/refine.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "align/alignment_problem.hpp"
#include "util/gather_shares.hpp"

namespace artseg::refine {
namespace {

// The surface frame f measured at the pixel of camera-frame point p: false
// outside the image, under the person or where the pixel has no depth.
bool measured_at(const segment::Visibility& views, size_t f, const Eigen::Vector3f& p, Eigen::Vector3f& measured) {
  segment::ImagePixel pixel;
  double depth_m = 0.0;
  if (!segment::measured_depth_at(*views.camera, views.images[f], p, pixel, depth_m)) return false;
  measured = views.camera->back_project(pixel.u, pixel.v, depth_m).cast<float>();
  return true;
}

struct PairSink {
  Span<align::Correspondence> out;
  size_t count = 0;
  bool* truncated = nullptr;
  // false when full
  bool add(const Eigen::Vector3f& p, const Eigen::Vector3f& q, const Eigen::Vector3f& normal, float weight,
           size_t frame) {
    if (count == out.size()) {
      *truncated = true;
      return false;
    }
    align::Correspondence& c = out[count++];
    c.p_a_m = p;
    c.q_b_m = q;
    c.normal_b = normal;
    c.weight = weight;
    c.frame_a = 0;
    c.frame_b = static_cast<uint8_t>(frame);
    c.loss_group = 0;
    return true;
  }
};

// The geometric pairs of Eq. 8: segmented reference point -> each frame
// (with views and a revolute joint: checked, and with its projective pair; see refine.hpp).
size_t geometric_pairs(Span<const cloud::FrameCloud* const> frames, Span<const uint8_t> part_flags,
                       const align::JointEstimate& estimate, double gate_m, const RefineSettings& settings,
                       const segment::Visibility& views, Span<align::Correspondence> out, bool* truncated,
                       const ParallelFor& parallel) {
  const cloud::FrameCloud& reference = *frames[0];
  size_t segmented = 0;
  for (size_t k = 0; k < reference.count; ++k) segmented += part_flags[k] != 0 ? 1u : 0u;
  if (segmented == 0) return 0;
  const float weight = 1.0f / static_cast<float>(segmented);  // the 1/n of Eq. 10
  const bool checked = views.camera != nullptr && estimate.joint.type == geometry::JointType::kRevolute;
  const auto gate = static_cast<float>(gate_m);
  const auto facing_dot = static_cast<float>(settings.facing_dot);
  const auto occlusion = static_cast<float>(settings.occlusion_m);
  const bool point_to_plane = settings.point_to_plane;
  // Frame f's pairs into sink: false when it filled up. (What the loop reads
  // is copied in first: through the closure the compiler reloaded it after
  // every pair written, +4 % instructions in the refinement.)
  const auto frame_pairs = [&](size_t f, PairSink& sink) {
    const Span<const uint8_t> flags = part_flags;
    const float gate_m_f = gate, facing = facing_dot, occlusion_m_f = occlusion, w = weight;
    const bool p2p = point_to_plane;
    const cloud::FrameCloud& target = *frames[f];
    const bool frame_checked = checked && f < views.images.size();
    const geometry::RigidMotion motion = estimate.motion_b_from_a(0, static_cast<int>(f));
    const Eigen::Matrix3f rotation = motion.rotation.cast<float>();
    const Eigen::Vector3f translation = motion.translation.cast<float>();
    for (size_t k = 0; k < reference.count; ++k) {
      if (flags[k] == 0) continue;
      const Eigen::Vector3f& p = reference.positions_m[k];
      const Eigen::Vector3f moved = rotation * p + translation;
      if (frame_checked) {
        const Eigen::Vector3f moved_normal = rotation * reference.normals[k];
        // Turned away (or no normal): its counterpart is not in this frame.
        if (moved.normalized().dot(moved_normal) > facing) continue;
        Eigen::Vector3f measured;
        if (!measured_at(views, f, moved, measured)) continue;
        const bool hidden = measured.z() < moved.z() - occlusion_m_f;  // behind something nearer
        if (std::abs(moved_normal.dot(moved - measured)) <= gate_m_f &&
            !sink.add(p, measured, p2p ? moved_normal : Eigen::Vector3f::Zero(), w, f)) {
          return false;
        }
        if (hidden) continue;
      }
      const cloud::Neighbor nn = target.tree.nearest(moved, gate_m_f);
      if (!nn.found()) continue;
      const auto index = static_cast<size_t>(nn.index);
      if (!sink.add(p, target.positions_m[index], p2p ? target.normals[index] : Eigen::Vector3f::Zero(), w, f)) {
        return false;
      }
    }
    return true;
  };
  const auto serial = [&]() {
    PairSink sink{out, 0, truncated};
    for (size_t f = 1; f < frames.size(); ++f) {
      if (frames[f] == nullptr || frames[f]->count == 0) continue;
      if (!frame_pairs(f, sink)) return sink.count;
    }
    return sink.count;
  };
  // With a parallel-for: the frames dealt out to tasks, each frame into its own
  // share of out (at most two pairs per segmented point: its bound, when out
  // holds every frame's), then moved together in frame order: the serial
  // pairs. Without room for the bounds the serial loop runs.
  const size_t per_frame = checked ? 2 * segmented : segmented;
  std::array<size_t, align::kMaxAlignFrames> frame_of{};
  size_t jobs = 0;
  bool listed = true;  // false: more frames than an alignment holds (not called so)
  for (size_t f = 1; f < frames.size() && listed; ++f) {
    if (frames[f] == nullptr || frames[f]->count == 0) continue;
    if (jobs == frame_of.size()) listed = false;
    else frame_of[jobs++] = f;
  }
  const auto tasks = static_cast<uint32_t>(std::min<size_t>(parallel.tasks(), jobs));
  if (!listed || tasks <= 1 || per_frame * jobs > out.size()) return serial();
  std::array<size_t, align::kMaxAlignFrames> offsets{};  // frame j's share of out, and its pairs there
  std::array<size_t, align::kMaxAlignFrames> counts{};
  for (size_t j = 0; j < jobs; ++j) offsets[j] = per_frame * j;
  // Task t takes frames t, t + tasks, ...: a frame's cost follows its state
  // (how much of the part faces the camera), which grows along the stream.
  auto task = [&](uint32_t t) {
    for (size_t j = t; j < jobs; j += tasks) {
      bool cut = false;
      PairSink sink{Span<align::Correspondence>(out.data() + offsets[j], per_frame), 0, &cut};
      frame_pairs(frame_of[j], sink);  // a share holds its bound: never full
      counts[j] = sink.count;
    }
  };
  parallel.for_each(tasks, task);
  return gather_shares(out, Span<const size_t>(offsets.data(), jobs), Span<const size_t>(counts.data(), jobs));
}

}  // namespace

Eigen::Vector3d face_normal(const cloud::FrameCloud& reference, Span<const uint8_t> part_flags,
                            const Eigen::Vector3d& side, double trim_dot) {
  const auto turned = [&](size_t k) {
    const Eigen::Vector3d normal = reference.normals[k].cast<double>();
    return normal.dot(side) < 0.0 ? Eigen::Vector3d(-normal) : normal;
  };
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < reference.count; ++k) {
    if (part_flags[k] != 0) mean += turned(k);
  }
  if (mean.norm() <= 0.0) return side;
  mean.normalize();
  Eigen::Vector3d trimmed = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < reference.count; ++k) {
    if (part_flags[k] == 0) continue;
    const Eigen::Vector3d normal = turned(k);
    if (normal.dot(mean) >= trim_dot) trimmed += normal;
  }
  return trimmed.norm() > 0.0 ? Eigen::Vector3d(trimmed.normalized()) : mean;
}

size_t weak_direction_pairs(const cloud::FrameCloud& reference, Span<const uint8_t> part_flags,
                            const align::JointEstimate& estimate, const RefineSettings& settings,
                            Span<align::Correspondence> out) {
  const double weight = settings.weak_direction_weight;
  if (estimate.joint.type != geometry::JointType::kPrismatic || weight <= 0.0) return 0;
  const Eigen::Vector3d d = estimate.joint.direction.normalized();
  // The information the segmented faces give on the direction across d: the
  // mean outer product of their normals' components across d.
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  size_t n = 0;
  for (size_t k = 0; k < reference.count; ++k) {
    if (part_flags[k] == 0) continue;
    const Eigen::Vector3d normal = reference.normals[k].cast<double>();
    const Eigen::Vector3d across = normal - normal.dot(d) * d;
    information += across * across.transpose();
    centroid += reference.positions_m[k].cast<double>();
    ++n;
  }
  if (n == 0) return 0;
  information /= static_cast<double>(n);
  centroid /= static_cast<double>(n);
  // The direction the held axes hold: a face pushed along its normal, seen
  // obliquely, moves along that normal; anything else where the estimate has
  // it (see RefineSettings). The faces' normal only when the rule is on.
  Eigen::Vector3d held = d;
  if (settings.face_normal_min_dot <= 1.0) {
    const Eigen::Vector3d face = face_normal(reference, part_flags, d, settings.face_normal_trim_dot);
    const Eigen::Vector3d ray = centroid.normalized();  // camera frame: from the camera to the faces
    if (face.dot(d) >= settings.face_normal_min_dot && std::abs(ray.dot(face)) <= settings.face_normal_max_view_dot) {
      held = face;
    }
  }
  const Eigen::Matrix3d projector = Eigen::Matrix3d::Identity() - d * d.transpose();
  // Its eigenvectors: d itself (eigenvalue 0, skipped) and two across it.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(projector * information * projector);
  size_t count = 0;
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();  // the held axis before this one
  for (int e = 0; e < 3; ++e) {
    Eigen::Vector3d axis = eigen.eigenvectors().col(e);
    if (std::abs(axis.dot(d)) > 0.5 || eigen.eigenvalues()(e) >= settings.weak_direction_information) continue;
    // Across the held direction (the same when that is d): an axis with a
    // component along it would tie the frame's state to its starting value
    // (the pair's target is s_f held at the starting s_f).
    axis -= axis.dot(held) * held + axis.dot(previous) * previous;
    axis.normalize();
    previous = axis;
    // A weak axis: the motion along it is held (residual s_f axis . (d' - held)
    // for the direction d' being solved).
    for (int f = 1; f < estimate.frame_count; ++f) {
      if (count == out.size()) return count;
      align::Correspondence& c = out[count++];
      c.p_a_m = centroid.cast<float>();
      c.q_b_m = (centroid + estimate.states_m_or_rad[static_cast<size_t>(f)] * held).cast<float>();
      c.normal_b = axis.cast<float>();
      c.weight = static_cast<float>(weight);
      c.frame_a = 0;
      c.frame_b = static_cast<uint8_t>(f);
      c.loss_group = 0;
    }
  }
  return count;
}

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
                              align::JointEstimate& estimate, Span<align::Correspondence> pair_buffer,
                              const segment::Visibility& views, const ParallelFor& parallel) {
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
  // The hand pairs and the held axes do not depend on the estimate: made once, at the front.
  size_t hand_count = hand_pairs(hands, settings.lambda, pair_buffer);
  if (settings.lambda <= 0.0) {  // without the hand term nothing else measures the weak axes
    hand_count += weak_direction_pairs(*frames[0], part_flags, estimate, settings,
                                       Span<align::Correspondence>(pair_buffer.data() + hand_count,
                                                                   pair_buffer.size() - hand_count));
  }
  Span<align::Correspondence> geometric(pair_buffer.data() + hand_count, pair_buffer.size() - hand_count);
  for (int iteration = 0; iteration < settings.iterations; ++iteration) {
    bool truncated = false;
    const size_t geo_count = geometric_pairs(frames, part_flags, estimate, align::gate_at(gates, iteration),
                                             settings, views, geometric, &truncated, parallel);
    report.pairs_truncated = report.pairs_truncated || truncated;
    report.pair_count = hand_count + geo_count;
    ++report.outer_iterations;
    if (report.pair_count == 0) break;
    const align::AlignmentProblem problem(
        Span<const align::Correspondence>(pair_buffer.data(), report.pair_count), losses,
        estimate.frame_count, estimate.joint.type);
    // Only the last iteration's normal equations are wanted (the uncertainty).
    options.final_linearization = iteration == settings.iterations - 1;
    report.last = solve::solve_levenberg_marquardt(problem, estimate, options);
    report.lm_iterations += report.last.iterations;
    report.final_cost = report.last.final_cost;
  }
  return report;
}

}  // namespace artseg::refine
