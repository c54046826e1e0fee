#include "track/hand_track.hpp"

#include <algorithm>
#include <cmath>

namespace artseg::track {
namespace {

constexpr int kMaxWindowRadius = 7;
constexpr int kMaxWindowPixels = (2 * kMaxWindowRadius + 1) * (2 * kMaxWindowRadius + 1);

// Depth counts an observation may use: [low, high], 0 excluded.
struct CountRange {
  uint32_t low = 1;
  uint32_t high = 65535;
  bool contains(uint16_t count) const { return count >= low && count <= high; }
};

CountRange valid_counts(double unit_m, const HandTrackSettings& settings) {
  CountRange range;
  const double low = std::ceil(settings.min_depth_m / unit_m);
  const double high = std::floor(settings.max_depth_m / unit_m);
  range.low = static_cast<uint32_t>(std::clamp(low, 1.0, 65536.0));
  range.high = static_cast<uint32_t>(std::clamp(high, 0.0, 65535.0));
  return range;
}

// The median depth count in the window around (u, v), or 0 when none is valid.
// Person pixels are preferred when a mask is given and any lies in the window.
uint16_t window_median_count(const cloud::DepthView& depth, const cloud::MaskView& mask, int u,
                             int v, int radius, const CountRange& valid) {
  std::array<uint16_t, kMaxWindowPixels> all{};
  std::array<uint16_t, kMaxWindowPixels> person{};
  size_t all_count = 0;
  size_t person_count = 0;
  for (int dv = -radius; dv <= radius; ++dv) {
    for (int du = -radius; du <= radius; ++du) {
      const int x = u + du;
      const int y = v + dv;
      if (!depth.contains(x, y)) continue;
      const uint16_t count = depth.at(x, y);
      if (!valid.contains(count)) continue;  // no measurement, or outside the sensor's range
      all[all_count++] = count;
      if (mask.present() && mask.at(x, y)) person[person_count++] = count;
    }
  }
  std::array<uint16_t, kMaxWindowPixels>& chosen = person_count > 0 ? person : all;
  const size_t n = person_count > 0 ? person_count : all_count;
  if (n == 0) return 0;
  const auto middle = chosen.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(chosen.begin(), middle, chosen.begin() + static_cast<std::ptrdiff_t>(n));
  return *middle;
}

bool keypoint_usable(float u, float v, float confidence, const cloud::DepthView& depth,
                     float min_confidence) {
  if (!std::isfinite(u) || !std::isfinite(v) || !std::isfinite(confidence)) return false;
  if (confidence < min_confidence || confidence <= 0.0f) return false;
  return u >= 0.0f && v >= 0.0f && u <= static_cast<float>(depth.width - 1) &&
         v <= static_cast<float>(depth.height - 1);
}

}  // namespace

HandObservation observe_hand(const cloud::DepthView& depth, const geometry::PinholeCamera& camera,
                             const float* keypoints_uvc, const cloud::MaskView& person_mask,
                             const HandTrackSettings& settings) {
  HandObservation hand;
  if (keypoints_uvc == nullptr || depth.counts == nullptr) return hand;
  const int radius = std::clamp(settings.depth_window_radius_px, 0, kMaxWindowRadius);
  const CountRange valid = valid_counts(depth.unit_m, settings);

  std::array<double, kHandKeypoints> depth_m{};
  std::array<double, kHandKeypoints> sorted_depths{};
  size_t with_depth = 0;
  for (int k = 0; k < kHandKeypoints; ++k) {
    const auto index = static_cast<size_t>(k);
    const float u = keypoints_uvc[3 * index];
    const float v = keypoints_uvc[3 * index + 1];
    const float confidence = keypoints_uvc[3 * index + 2];
    if (!keypoint_usable(u, v, confidence, depth, settings.min_confidence)) continue;
    const uint16_t count = window_median_count(depth, person_mask, static_cast<int>(std::lround(u)),
                                               static_cast<int>(std::lround(v)), radius, valid);
    if (count == 0) continue;
    depth_m[index] = cloud::count_metres(count, depth.unit_m);
    hand.confidence[index] = confidence;
    hand.valid[index] = true;
    sorted_depths[with_depth++] = depth_m[index];
  }
  if (with_depth == 0) return hand;

  // Reject keypoints far from the hand's median depth.
  const auto middle = sorted_depths.begin() + static_cast<std::ptrdiff_t>(with_depth / 2);
  std::nth_element(sorted_depths.begin(), middle,
                   sorted_depths.begin() + static_cast<std::ptrdiff_t>(with_depth));
  const double median_m = *middle;

  Vec3 sum = Vec3::Zero();
  for (int k = 0; k < kHandKeypoints; ++k) {
    const auto index = static_cast<size_t>(k);
    if (!hand.valid[index]) continue;
    if (std::abs(depth_m[index] - median_m) > settings.max_depth_deviation_m) {
      hand.valid[index] = false;
      hand.confidence[index] = 0.0f;
      continue;
    }
    hand.keypoints_m[index] = camera.back_project(keypoints_uvc[3 * index],
                                                  keypoints_uvc[3 * index + 1], depth_m[index]);
    sum += hand.keypoints_m[index];
    ++hand.valid_count;
  }
  if (hand.valid_count >= settings.min_valid_keypoints && hand.valid_count > 0) {
    hand.detected = true;
    hand.centroid_m = sum / static_cast<double>(hand.valid_count);
  }
  return hand;
}

}  // namespace artseg::track
