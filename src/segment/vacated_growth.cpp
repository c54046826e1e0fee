#include "segment/vacated_growth.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "cloud/depth_noise.hpp"
#include "segment/depth_near.hpp"

namespace artseg::segment {
namespace {

enum Decision : int32_t { kUnknown = -1, kRejected = 0, kTaken = 1 };

enum class Seen { kNoVote, kStayed, kVacated };

// What frame image `image` saw at the pixel of reference point p (camera frame).
Seen seen_at(const geometry::PinholeCamera& camera, const FrameImage& image, const Eigen::Vector3f& p,
             const cloud::LabelSettings& labels, int search_px) {
  ImagePixel pixel;
  if (!pixel_of(camera, image, p, pixel)) return Seen::kNoVote;
  if (image.person_at(pixel.index)) return Seen::kNoVote;  // the person stands there
  const double z_m = static_cast<double>(p.z());
  const double threshold_m =
      cloud::static_threshold_m(z_m, labels.static_min_threshold_m, labels.static_sigma_factor);
  switch (depth_near(image.depth, pixel, z_m, threshold_m, labels, search_px)) {
    case DepthNear::kOnSurface: return Seen::kStayed;   // the surface is still there
    case DepthNear::kBeyond: return Seen::kVacated;
    case DepthNear::kNone: break;                        // nearer: something in front, no say
  }
  return Seen::kNoVote;
}

}  // namespace

size_t grow_over_vacated(const cloud::FrameCloud& reference, const align::JointEstimate& estimate,
                         const Visibility& visibility, const cloud::LabelSettings& labels,
                         const ClusterSettings& clusters, const GrowSettings& settings, double min_motion,
                         ClusterScratch scratch, Span<uint8_t> flags) {
  const size_t n = reference.count;
  if (!settings.enabled || visibility.camera == nullptr || n == 0) return 0;
  const int frame_count = std::min<int>(estimate.frame_count, static_cast<int>(visibility.images.size()));
  const FrameMotions motions(estimate, frame_count);
  std::array<bool, align::kMaxAlignFrames> judges{};
  for (int f = 1; f < frame_count && f < align::kMaxAlignFrames; ++f) {
    const auto fi = static_cast<size_t>(f);
    judges[fi] = visibility.images[fi].depth.counts != nullptr &&
                 std::abs(estimate.states_m_or_rad[fi]) > min_motion;
  }
  const auto min_shift2 = static_cast<float>(settings.min_shift_m * settings.min_shift_m);
  const auto decide = [&](size_t k) {
    const Eigen::Vector3f& p = reference.positions_m[k];
    int vacated = 0, stayed = 0;
    for (int f = 1; f < frame_count; ++f) {
      const auto fi = static_cast<size_t>(f);
      if (!judges[fi]) continue;
      if ((motions.moved(fi, p) - p).squaredNorm() < min_shift2) continue;
      const Seen seen = seen_at(*visibility.camera, visibility.images[fi], p, labels, settings.search_px);
      if (seen == Seen::kVacated) ++vacated;
      if (seen == Seen::kStayed) ++stayed;
    }
    return vacated >= settings.min_vacated_frames && vacated > stayed ? kTaken : kRejected;
  };

  const auto tolerance = static_cast<float>(
      std::max(clusters.tolerance_m, clusters.tolerance_voxels * static_cast<double>(reference.voxel_m)));
  size_t head = 0, tail = 0;
  for (size_t k = 0; k < n; ++k) {
    scratch.cluster_of[k] = flags[k] != 0 ? kTaken : kUnknown;
    if (flags[k] != 0) scratch.queue[tail++] = static_cast<uint32_t>(k);
  }
  size_t added = 0;
  while (head < tail) {
    const Eigen::Vector3f& p = reference.positions_m[scratch.queue[head++]];
    reference.tree.radius_search(p, tolerance, [&](uint32_t other, float) {
      if (scratch.cluster_of[other] != kUnknown) return;
      scratch.cluster_of[other] = decide(other);
      if (scratch.cluster_of[other] == kTaken) {
        flags[other] = 1;
        scratch.queue[tail++] = other;
        ++added;
      }
    });
  }
  return added;
}

}  // namespace artseg::segment
