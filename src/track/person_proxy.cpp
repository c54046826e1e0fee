#include "track/person_proxy.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace artseg::track {
namespace {

constexpr uint8_t kUnseen = 0;
constexpr uint8_t kPerson = 1;
constexpr uint8_t kRejected = 2;  // looked at: keep-out or out of reach

constexpr int kWrist = 0;

// The hand's geometry in the camera frame, single precision like the cloud.
struct ArmFrame {
  Eigen::Vector3f wrist_m;
  Eigen::Vector3f arm_axis;  // unit, from the fingers toward the elbow
  std::array<Eigen::Vector3f, kHandKeypoints> fingers_m{};
  size_t finger_count = 0;
};

// The forearm axis points from the fingers' centroid through the wrist (the
// centroid of 20 noisy keypoints, not one MCP: a far hand spans ~20 px and
// each keypoint errs by a few).
bool arm_frame(const HandObservation& hand, ArmFrame& out) {
  if (!hand.valid[kWrist]) return false;
  Vec3 sum = Vec3::Zero();
  for (size_t l = 1; l < static_cast<size_t>(kHandKeypoints); ++l) {
    if (!hand.valid[l]) continue;
    out.fingers_m[out.finger_count++] = hand.keypoints_m[l].cast<float>();
    sum += hand.keypoints_m[l];
  }
  if (out.finger_count == 0) return false;
  const Vec3 axis = hand.keypoints_m[kWrist] - sum / static_cast<double>(out.finger_count);
  if (axis.norm() < 1e-3) return false;
  out.wrist_m = hand.keypoints_m[kWrist].cast<float>();
  out.arm_axis = axis.normalized().cast<float>();
  return true;
}

bool kept_out(const Eigen::Vector3f& p, const ArmFrame& arm, const PersonProxySettings& s) {
  const Eigen::Vector3f d = p - arm.wrist_m;
  const float distance = d.norm();
  if (distance > static_cast<float>(s.max_reach_m)) return true;
  if (d.dot(arm.arm_axis) < 0.0f && distance < static_cast<float>(s.hand_keep_out_m)) return true;
  const auto finger2 = static_cast<float>(s.finger_keep_out_m * s.finger_keep_out_m);
  for (size_t l = 0; l < arm.finger_count; ++l) {
    if ((p - arm.fingers_m[l]).squaredNorm() < finger2) return true;
  }
  return false;
}

bool in_seed_capsule(const Eigen::Vector3f& p, const ArmFrame& arm, const PersonProxySettings& s) {
  const Eigen::Vector3f d = p - arm.wrist_m;
  const float along = d.dot(arm.arm_axis);
  if (along < static_cast<float>(s.seed_start_m) || along > static_cast<float>(s.seed_length_m)) return false;
  return (d - along * arm.arm_axis).squaredNorm() <= static_cast<float>(s.seed_radius_m * s.seed_radius_m);
}

}  // namespace

size_t person_proxy(const PersonProxyInput& in, const HandObservation& hand, const PersonProxySettings& settings,
                    Span<cloud::VoxelScratch::Sample> queue, Span<uint8_t> mask_out) {
  const int w = in.depth.width;
  const int h = in.depth.height;
  std::fill(mask_out.begin(), mask_out.end(), kUnseen);
  ArmFrame arm;
  if (!arm_frame(hand, arm)) return 0;
  const auto index = [w](int u, int v) { return static_cast<size_t>(v) * static_cast<size_t>(w) + static_cast<size_t>(u); };
  const auto depth_m = [&](int u, int v) { return in.table->metres(in.depth.at(u, v)); };
  size_t head = 0;
  size_t tail = 0;
  // Seeds.
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const size_t k = index(u, v);
      if (in.labels[k] != cloud::PixelLabel::kDynamic) continue;
      const float z = depth_m(u, v);
      const float z_bg = in.table->metres(in.background.at(u, v));
      if (z_bg > 0.0f && z >= z_bg) continue;  // behind the background: the part moved away, not the person
      const Eigen::Vector3f p = in.rays->point(k, z);
      if (!in_seed_capsule(p, arm, settings) || kept_out(p, arm, settings)) continue;
      mask_out[k] = kPerson;
      queue[tail++] = cloud::VoxelScratch::Sample{static_cast<uint16_t>(u), static_cast<uint16_t>(v)};
    }
  }
  // Growth over depth-continuous dynamic 4-neighbours (breadth first).
  const auto max_step = static_cast<float>(settings.max_step_m);
  constexpr int kDu[4] = {1, -1, 0, 0};
  constexpr int kDv[4] = {0, 0, 1, -1};
  while (head < tail) {
    const cloud::VoxelScratch::Sample s = queue[head++];
    const float z = depth_m(s.u, s.v);
    for (int n = 0; n < 4; ++n) {
      const int u = s.u + kDu[n];
      const int v = s.v + kDv[n];
      if (u < 0 || v < 0 || u >= w || v >= h) continue;
      const size_t k = index(u, v);
      if (mask_out[k] != kUnseen || in.labels[k] != cloud::PixelLabel::kDynamic) continue;
      const float z_n = depth_m(u, v);
      if (std::abs(z_n - z) > max_step) continue;  // a depth edge: may be reached from elsewhere
      if (kept_out(in.rays->point(k, z_n), arm, settings)) {
        mask_out[k] = kRejected;
        continue;
      }
      mask_out[k] = kPerson;
      queue[tail++] = cloud::VoxelScratch::Sample{static_cast<uint16_t>(u), static_cast<uint16_t>(v)};
    }
  }
  for (uint8_t& m : mask_out) m = m == kPerson ? 1 : 0;
  return tail;
}

}  // namespace artseg::track
