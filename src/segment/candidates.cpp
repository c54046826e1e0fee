#include "segment/candidates.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace artseg::segment {
namespace {

// True when frame f of `visibility` saw the place of camera-frame point p.
bool in_view(const Visibility& visibility, size_t f, const Eigen::Vector3f& p, float tau_m) {
  if (visibility.camera == nullptr || f >= visibility.images.size()) return true;
  if (!(p.z() > 0.0f)) return false;
  const Eigen::Vector2d px = visibility.camera->project(p.cast<double>());
  const FrameImage& image = visibility.images[f];
  const double u = std::floor(px.x() + 0.5), v = std::floor(px.y() + 0.5);
  if (!(u >= 0.0 && v >= 0.0 && u < image.depth.width && v < image.depth.height)) return false;
  const int ui = static_cast<int>(u), vi = static_cast<int>(v);
  const size_t k = static_cast<size_t>(vi) * static_cast<size_t>(image.depth.width) + static_cast<size_t>(ui);
  if (!image.person_bits.empty() && ((image.person_bits[k / 8] >> (k % 8)) & 1u) != 0) return false;
  const uint16_t counts = image.depth.at(ui, vi);
  if (counts == 0) return false;
  const double depth_m = counts * image.depth.unit_m;
  return depth_m >= static_cast<double>(p.z()) - static_cast<double>(tau_m);
}

}  // namespace

size_t find_candidates(Span<const cloud::FrameCloud* const> frames, const align::JointEstimate& estimate,
                       const CandidateSettings& settings, double min_motion, Span<uint8_t> out_flags,
                       const Visibility& visibility) {
  const cloud::FrameCloud& reference = *frames[0];
  const int frame_count = static_cast<int>(frames.size());
  // Motions from the reference into each frame, once.
  std::array<Eigen::Matrix3f, align::kMaxAlignFrames> rotation;
  std::array<Eigen::Vector3f, align::kMaxAlignFrames> translation;
  std::array<bool, align::kMaxAlignFrames> votes{};
  for (int f = 1; f < frame_count && f < align::kMaxAlignFrames; ++f) {
    const auto motion = estimate.motion_b_from_a(0, f);
    rotation[static_cast<size_t>(f)] = motion.rotation.cast<float>();
    translation[static_cast<size_t>(f)] = motion.translation.cast<float>();
    votes[static_cast<size_t>(f)] =
        frames[static_cast<size_t>(f)] != nullptr &&
        std::abs(estimate.states_m_or_rad[static_cast<size_t>(f)]) > min_motion;
  }
  const auto search = static_cast<float>(settings.search_radius_m);
  const auto tau2 = static_cast<float>(settings.tau_m * settings.tau_m);
  size_t count = 0;
  std::array<float, align::kMaxAlignFrames> values{};
  for (size_t k = 0; k < reference.count; ++k) {
    out_flags[k] = 0;
    const Eigen::Vector3f& normal = reference.normals[k];
    if (normal.squaredNorm() < 0.5f) continue;  // no normal: cannot be judged
    const Eigen::Vector3f& p = reference.positions_m[k];
    size_t contributed = 0;
    for (int f = 1; f < frame_count; ++f) {
      const auto fi = static_cast<size_t>(f);
      if (!votes[fi]) continue;
      const Eigen::Vector3f moved = rotation[fi] * p + translation[fi];
      const Eigen::Vector3f moved_normal = rotation[fi] * normal;
      const Eigen::Vector3f ray = moved.normalized();
      if (ray.dot(moved_normal) > static_cast<float>(settings.grazing_dot)) continue;
      if (!in_view(visibility, fi, moved, static_cast<float>(settings.tau_m))) continue;
      const cloud::FrameCloud& target = *frames[fi];
      const cloud::Neighbor nn = target.tree.nearest(moved, search);
      float value = search * search;
      if (nn.found()) {
        // Landing on the unchanged background says nothing about motion: a
        // surface the motion maps onto itself (a floor under a chair's
        // rotation, a cabinet side along a drawer's pull) would pass.
        if (target.labels[static_cast<size_t>(nn.index)] != cloud::PixelLabel::kDynamic) continue;
        value = nn.squared_distance_m2;
        const Eigen::Vector3f& n2 = target.normals[static_cast<size_t>(nn.index)];
        if (n2.dot(moved_normal) <= static_cast<float>(settings.normal_agree_dot)) {
          value += static_cast<float>(settings.normal_penalty_m2);
        }
      }
      values[contributed++] = value;
    }
    if (static_cast<int>(contributed) < settings.min_frames) continue;
    const auto middle = values.begin() + static_cast<std::ptrdiff_t>(contributed / 2);
    std::nth_element(values.begin(), middle, values.begin() + static_cast<std::ptrdiff_t>(contributed));
    if (*middle < tau2) {
      out_flags[k] = 1;
      ++count;
    }
  }
  return count;
}

}  // namespace artseg::segment
