#include "segment/candidates.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace artseg::segment {
namespace {

// True when frame f of `visibility` saw the place of camera-frame point p.
bool in_view(const Visibility& visibility, size_t f, const Eigen::Vector3f& p, float tau_m) {
  if (visibility.camera == nullptr || f >= visibility.images.size()) return true;
  const FrameImage& image = visibility.images[f];
  ImagePixel pixel;
  double depth_m = 0.0;
  if (!measured_depth_at(*visibility.camera, image, p, pixel, depth_m)) return false;
  return depth_m >= static_cast<double>(p.z()) - static_cast<double>(tau_m);
}

// What one frame says of a reference point.
enum class Vote : uint8_t {
  kNone,     // it does not vote (grazing, out of view, or landed on the static scene)
  kSmall,    // a value below tau^2
  kLarge,    // a value of at least tau^2
  kUnknown,  // nothing within the first, short search: kNone or kLarge
};

// Sets bit f of possible[k] for every reference point k that frame f might
// give a small value (cleared first), from the other side: a small value needs
// a dynamic point q of frame f whose squared distance to the moved point is
// below tau^2 (the normal penalty only adds), and the motion keeps distances,
// so p lies within tau of q moved back, R^T (q - t). Each voting frame's
// dynamic points are moved back and searched in the reference's tree within
// tau plus a margin far above the float rounding of either way of moving
// (about 1e-6 of the coordinates' size, against the margin's 1e-5 and 0.1 mm):
// a point without a bit cannot be a candidate.
void mark_possible_small(const cloud::FrameCloud& reference, Span<const cloud::FrameCloud* const> frames,
                         const FrameMotions& motions, const std::array<bool, align::kMaxAlignFrames>& votes,
                         int frame_count, float tau_m, Span<uint32_t> possible) {
  static_assert(align::kMaxAlignFrames <= 32, "one bit per frame in a uint32_t");
  for (size_t k = 0; k < reference.count; ++k) possible[k] = 0;
  for (int f = 1; f < frame_count; ++f) {
    const auto fi = static_cast<size_t>(f);
    if (!votes[fi]) continue;
    const cloud::FrameCloud& target = *frames[fi];
    const Eigen::Matrix3f back_rotation = motions.rotation[fi].transpose();
    const Eigen::Vector3f& t = motions.translation[fi];
    const float t_size_m = t.cwiseAbs().maxCoeff();
    const uint32_t bit = 1u << f;
    for (size_t j = 0; j < target.count; ++j) {
      if (target.labels[j] != cloud::PixelLabel::kDynamic) continue;
      const Eigen::Vector3f& q = target.positions_m[j];
      const float scale_m = q.cwiseAbs().maxCoeff() + t_size_m;
      const float radius_m = tau_m * 1.001f + 1e-4f + 1e-5f * scale_m;
      reference.tree.radius_search(back_rotation * (q - t), radius_m,
                                   [&](uint32_t index, float) { possible[index] |= bit; });
    }
  }
}

}  // namespace

// The paper's rule, per point: every voting frame gives a value (the squared
// distance to the nearest neighbour within search_radius_m, plus a penalty
// where the normals disagree; search_radius_m^2 when there is none) or no
// vote (its nearest neighbour is static); the point is a candidate when at
// least min_frames frames gave a value and their median is below tau^2.
//
// Only whether each value is below tau^2 matters, so the frames are first
// searched within just over tau: a neighbour found there is the nearest within
// search_radius_m as well; a frame with none gives either no vote or a large
// value, which the far search settles, only for the points where it can change
// the answer. With `small` values below tau^2 among `contributed`, the median
// (index contributed / 2 after sorting) is below tau^2 exactly when
// contributed / 2 < small.
//
// With scratch, the points no frame can give a small value are skipped
// unsearched (see mark_possible_small): the same flags, fewer searches.
size_t find_candidates(Span<const cloud::FrameCloud* const> frames, const align::JointEstimate& estimate,
                       const CandidateSettings& settings, double min_motion, Span<uint8_t> out_flags,
                       const Visibility& visibility, Span<uint32_t> scratch, const ParallelFor& parallel) {
  const cloud::FrameCloud& reference = *frames[0];
  const int frame_count = std::min(static_cast<int>(frames.size()), align::kMaxAlignFrames);
  const FrameMotions motions(estimate, frame_count);
  std::array<bool, align::kMaxAlignFrames> votes{};
  for (int f = 1; f < frame_count; ++f) {
    const auto fi = static_cast<size_t>(f);
    votes[fi] = frames[fi] != nullptr && std::abs(estimate.states_m_or_rad[fi]) > min_motion;
  }
  const auto search = static_cast<float>(settings.search_radius_m);
  const auto tau = static_cast<float>(settings.tau_m);
  const auto tau2 = static_cast<float>(settings.tau_m * settings.tau_m);
  // Just over tau, so that a neighbour not found within it is at least tau away
  // whatever the float rounding of tau^2.
  const float short_radius = std::min(search, tau * 1.001f);
  const bool short_is_full = short_radius >= search;
  const auto min_frames = static_cast<size_t>(std::max(settings.min_frames, 1));
  // The bound needs a small value to mean a dynamic neighbour nearer than
  // tau: not so when nothing found counts as small (a search radius under
  // tau) or a negative penalty lowers the value.
  const bool prune = scratch.size() >= reference.count && !(search * search < tau2) &&
                     !(settings.normal_penalty_m2 < 0.0);
  if (prune) mark_possible_small(reference, frames, motions, votes, frame_count, tau, scratch);

  // Each frame's last neighbour found (per range of points, below):
  // reference points in a row lie near each other, so it bounds the next
  // search (the same answer, found sooner).
  using Hints = std::array<int32_t, align::kMaxAlignFrames>;
  // One frame's vote from a search within `radius`.
  const auto vote = [&](Hints& hints, size_t fi, const Eigen::Vector3f& moved, const Eigen::Vector3f& moved_normal,
                        float radius, bool full) {
    const cloud::FrameCloud& target = *frames[fi];
    const cloud::Neighbor nn = target.tree.nearest(moved, radius, hints[fi]);
    if (nn.found()) hints[fi] = nn.index;
    if (!nn.found()) {
      if (!full) return Vote::kUnknown;
      return search * search < tau2 ? Vote::kSmall : Vote::kLarge;
    }
    // Landing on the unchanged background says nothing about motion: a
    // surface the motion maps onto itself (a floor under a chair's rotation,
    // a cabinet side along a drawer's pull) would pass.
    const auto index = static_cast<size_t>(nn.index);
    if (target.labels[index] != cloud::PixelLabel::kDynamic) return Vote::kNone;
    float value = nn.squared_distance_m2;
    if (target.normals[index].dot(moved_normal) <= static_cast<float>(settings.normal_agree_dot)) {
      value += static_cast<float>(settings.normal_penalty_m2);
    }
    return value < tau2 ? Vote::kSmall : Vote::kLarge;
  };

  uint32_t voting = 0;  // bit f: frame f votes
  for (int f = 1; f < frame_count; ++f) voting |= votes[static_cast<size_t>(f)] ? 1u << f : 0u;
  const auto candidate_with = [&](size_t contributed, size_t small) {
    return contributed >= min_frames && contributed / 2 < small;
  };
  // The points [first, end): their flags, and how many are candidates. Each
  // point's flag depends on that point only, so ranges may run in any order.
  const auto judge_points = [&](size_t first, size_t end) {
    Hints hints;
    hints.fill(-1);
    size_t count = 0;
    for (size_t k = first; k < end; ++k) {
      out_flags[k] = 0;
      // The frames that may give a small value (all without the pruning).
      const uint32_t possible = prune ? scratch[k] & voting : voting;
      if (possible == 0) continue;  // no frame can give a small value
      const Eigen::Vector3f& normal = reference.normals[k];
      if (normal.squaredNorm() < 0.5f) continue;  // no normal: cannot be judged
      const Eigen::Vector3f& p = reference.positions_m[k];
      size_t small = 0, large = 0, unknown = 0;
      std::array<uint8_t, align::kMaxAlignFrames> unknown_frames{};
      const auto judge = [&](size_t fi) {
        const Eigen::Vector3f moved = motions.moved(fi, p);
        const Eigen::Vector3f moved_normal = motions.rotation[fi] * normal;
        if (moved.normalized().dot(moved_normal) > static_cast<float>(settings.grazing_dot)) return;
        if (!in_view(visibility, fi, moved, tau)) return;
        switch (vote(hints, fi, moved, moved_normal, short_radius, short_is_full)) {
          case Vote::kSmall: ++small; break;
          case Vote::kLarge: ++large; break;
          case Vote::kUnknown: unknown_frames[unknown++] = static_cast<uint8_t>(fi); break;
          case Vote::kNone: break;
        }
      };
      for (int f = 1; f < frame_count; ++f) {
        if ((possible >> f) & 1u) judge(static_cast<size_t>(f));
      }
      if (small == 0) continue;  // the median cannot be below tau^2
      // The other voting frames add no small value, only large ones or none:
      // once every count they can lead to gives the same answer, they need no
      // search.
      uint32_t rest = voting & ~possible;
      size_t rest_count = 0;
      for (uint32_t r = rest; r != 0; r &= r - 1) ++rest_count;
      int decided = -1;  // -1: not yet, else the answer
      for (int f = 1; f < frame_count && rest != 0; ++f) {
        if (((rest >> f) & 1u) == 0) continue;
        const size_t fewest = small + large;
        if (!(fewest / 2 < small)) {
          decided = 0;
          break;
        }
        if (candidate_with(fewest, small) && candidate_with(fewest + unknown + rest_count, small)) {
          decided = 1;
          break;
        }
        judge(static_cast<size_t>(f));
        rest &= ~(1u << f);
        --rest_count;
      }
      // The unknown frames add between 0 and `unknown` values, all large. The
      // counts that make a candidate form the range [min_frames, 2 small - 1]:
      // the far search is needed only when that range holds some but not all of
      // the possible counts.
      const size_t fewest = small + large, most = fewest + unknown;
      bool candidate = decided >= 0 ? decided == 1 : candidate_with(fewest, small) && candidate_with(most, small);
      if (decided < 0 && !candidate && most >= min_frames && fewest / 2 < small) {
        for (size_t u = 0; u < unknown; ++u) {
          const size_t fi = unknown_frames[u];
          const Eigen::Vector3f moved = motions.moved(fi, p);
          const Eigen::Vector3f moved_normal = motions.rotation[fi] * normal;
          // Nothing lies within tau: any value is large.
          if (vote(hints, fi, moved, moved_normal, search, true) != Vote::kNone) ++large;
        }
        candidate = candidate_with(small + large, small);
      }
      if (candidate) {
        out_flags[k] = 1;
        ++count;
      }
    }
    return count;
  };

  // With a parallel-for: blocks of points dealt out to tasks in turn (the part's
  // points, the costly ones, lie together; the flags are the same whoever
  // judges them, and the counts add up in any order).
  const size_t worth = reference.count / kMinPointsPerTask;  // tasks worth making
  const auto tasks = static_cast<uint32_t>(std::max<size_t>(1, std::min<size_t>(parallel.tasks(), worth)));
  if (tasks <= 1) return judge_points(0, reference.count);
  std::array<size_t, ARTSEG_MAX_TASKS> counts{};
  auto task = [&](uint32_t t) {
    for (size_t first = kPointsPerBlock * t; first < reference.count; first += kPointsPerBlock * tasks) {
      counts[t] += judge_points(first, std::min(reference.count, first + kPointsPerBlock));
    }
  };
  parallel.for_each(tasks, task);
  size_t count = 0;
  for (uint32_t t = 0; t < tasks; ++t) count += counts[t];
  return count;
}

}  // namespace artseg::segment
