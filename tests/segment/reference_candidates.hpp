// find_candidates as it was before the pruning by moved-back dynamic points
// (session 6, main 3dabc72), kept verbatim as the oracle of the fast path:
// every reference point searched in every voting frame.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "segment/candidates.hpp"

namespace artseg::test::reference {

using namespace artseg::segment;

// True when frame f of `visibility` saw the place of camera-frame point p.
inline bool in_view(const Visibility& visibility, size_t f, const Eigen::Vector3f& p, float tau_m) {
  if (visibility.camera == nullptr || f >= visibility.images.size()) return true;
  const FrameImage& image = visibility.images[f];
  ImagePixel pixel;
  if (!pixel_of(*visibility.camera, image, p, pixel) || image.person_at(pixel.index)) return false;
  const uint16_t counts = image.depth.at(pixel.u, pixel.v);
  if (counts == 0) return false;
  const double depth_m = counts * image.depth.unit_m;
  return depth_m >= static_cast<double>(p.z()) - static_cast<double>(tau_m);
}

// What one frame says of a reference point.
enum class Vote : uint8_t {
  kNone,     // it does not vote (grazing, out of view, or landed on the static scene)
  kSmall,    // a value below tau^2
  kLarge,    // a value of at least tau^2
  kUnknown,  // nothing within the first, short search: kNone or kLarge
};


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
inline size_t find_candidates_unpruned(Span<const cloud::FrameCloud* const> frames, const align::JointEstimate& estimate,
                       const CandidateSettings& settings, double min_motion, Span<uint8_t> out_flags,
                       const Visibility& visibility) {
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

  // Each frame's last neighbour found: reference points in a row lie near
  // each other, so it bounds the next search (the same answer, found sooner).
  std::array<int32_t, align::kMaxAlignFrames> hints;
  hints.fill(-1);
  // One frame's vote from a search within `radius`.
  const auto vote = [&](size_t fi, const Eigen::Vector3f& moved, const Eigen::Vector3f& moved_normal,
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

  size_t count = 0;
  for (size_t k = 0; k < reference.count; ++k) {
    out_flags[k] = 0;
    const Eigen::Vector3f& normal = reference.normals[k];
    if (normal.squaredNorm() < 0.5f) continue;  // no normal: cannot be judged
    const Eigen::Vector3f& p = reference.positions_m[k];
    size_t small = 0, large = 0, unknown = 0;
    std::array<uint8_t, align::kMaxAlignFrames> unknown_frames{};
    for (int f = 1; f < frame_count; ++f) {
      const auto fi = static_cast<size_t>(f);
      if (!votes[fi]) continue;
      const Eigen::Vector3f moved = motions.moved(fi, p);
      const Eigen::Vector3f moved_normal = motions.rotation[fi] * normal;
      if (moved.normalized().dot(moved_normal) > static_cast<float>(settings.grazing_dot)) continue;
      if (!in_view(visibility, fi, moved, tau)) continue;
      switch (vote(fi, moved, moved_normal, short_radius, short_is_full)) {
        case Vote::kSmall: ++small; break;
        case Vote::kLarge: ++large; break;
        case Vote::kUnknown: unknown_frames[unknown++] = static_cast<uint8_t>(f); break;
        case Vote::kNone: break;
      }
    }
    if (small == 0) continue;  // the median cannot be below tau^2
    const auto candidate_with = [&](size_t contributed) {
      return contributed >= min_frames && contributed / 2 < small;
    };
    // The unknown frames add between 0 and `unknown` values, all large. The
    // counts that make a candidate form the range [min_frames, 2 small - 1]:
    // the far search is needed only when that range holds some but not all of
    // the possible counts.
    const size_t fewest = small + large, most = fewest + unknown;
    bool candidate = candidate_with(fewest) && candidate_with(most);
    if (!candidate && most >= min_frames && fewest / 2 < small) {
      for (size_t u = 0; u < unknown; ++u) {
        const size_t fi = unknown_frames[u];
        const Eigen::Vector3f moved = motions.moved(fi, p);
        const Eigen::Vector3f moved_normal = motions.rotation[fi] * normal;
        // Nothing lies within tau: any value is large.
        if (vote(fi, moved, moved_normal, search, true) != Vote::kNone) ++large;
      }
      candidate = candidate_with(small + large);
    }
    if (candidate) {
      out_flags[k] = 1;
      ++count;
    }
  }
  return count;
}

}  // namespace artseg::test::reference
