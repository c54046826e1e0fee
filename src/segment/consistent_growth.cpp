#include "segment/consistent_growth.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "cloud/depth_noise.hpp"
#include "segment/depth_near.hpp"

namespace artseg::segment {
namespace {

// Per reference point: kTaken once in the part; the others are what decide()
// found (kNearAxis: no frame moved it far enough to judge it; kUnjudged: the
// frames moved it but fewer than min_landed_frames saw it, none against it).
enum Decision : int32_t { kUnknown = -1, kRejected = 0, kTaken = 1, kConsistent = 2, kNearAxis = 3, kUnjudged = 4 };

enum class Landing { kNoVote, kLanded, kMissed };

// What one frame says of the moved point `moved` (camera frame of the frame)
// with normal `moved_normal`.
Landing landing_in(const geometry::PinholeCamera& camera, const FrameImage& image, const cloud::FrameCloud& cloud,
                   const Eigen::Vector3f& moved, const Eigen::Vector3f& moved_normal,
                   const cloud::LabelSettings& labels, const ConsistentGrowSettings& settings, bool own_pixel,
                   int32_t& hint) {
  ImagePixel pixel;
  if (!pixel_of(camera, image, moved, pixel)) return Landing::kNoVote;
  if (image.person_at(pixel.index)) return Landing::kNoVote;  // the person stands there
  const double z_m = static_cast<double>(moved.z());
  const double threshold_m =
      cloud::static_threshold_m(z_m, labels.static_min_threshold_m, labels.static_sigma_factor);
  const DepthNearAt seen = depth_near_at(image.depth, pixel, z_m, threshold_m, labels, settings.search_px);
  const DepthNear near = seen.near;
  if (near == DepthNear::kBeyond) return Landing::kMissed;
  if (near == DepthNear::kNone) return Landing::kNoVote;  // nearer: in front of it, no say
  // On a surface beside its own pixel only: at the outline of what it landed
  // near, neither for nor against (prismatic_own_pixel).
  if (own_pixel && !seen.centre_on_surface) {
    return Landing::kNoVote;
  }
  // On the surface: is it the same surface (its normal)?
  const auto radius_m = static_cast<float>(std::max(threshold_m, static_cast<double>(cloud.voxel_m)));
  const cloud::Neighbor nn = cloud.tree.nearest(moved, radius_m, hint);
  if (!nn.found()) return Landing::kNoVote;
  hint = nn.index;
  const Eigen::Vector3f& normal = cloud.normals[static_cast<size_t>(nn.index)];
  if (normal.squaredNorm() < 0.5f) return Landing::kNoVote;
  return normal.dot(moved_normal) >= static_cast<float>(settings.normal_agree_dot) ? Landing::kLanded
                                                                                  : Landing::kMissed;
}

}  // namespace

size_t grow_consistent_with_motion(Span<const cloud::FrameCloud* const> frames, const align::JointEstimate& estimate,
                                   const Visibility& visibility, const cloud::LabelSettings& labels,
                                   const ClusterSettings& clusters, const ConsistentGrowSettings& settings,
                                   double min_motion, ClusterScratch scratch, Span<uint8_t> flags) {
  if (!settings.enabled || visibility.camera == nullptr || frames.empty() || frames[0] == nullptr) return 0;
  // A sliding part: only its faces that face the motion (the header's last part).
  const bool prismatic = estimate.joint.type == geometry::JointType::kPrismatic;
  if (prismatic && !settings.prismatic_faces) return 0;
  const cloud::FrameCloud& reference = *frames[0];
  const size_t n = reference.count;
  if (n == 0) return 0;
  const int frame_count = std::min({estimate.frame_count, static_cast<int>(visibility.images.size()),
                                    static_cast<int>(frames.size()), align::kMaxAlignFrames});
  const FrameMotions motions(estimate, frame_count);
  std::array<bool, align::kMaxAlignFrames> judges{};
  int judge_count = 0;
  for (int f = 1; f < frame_count; ++f) {
    const auto fi = static_cast<size_t>(f);
    judges[fi] = frames[fi] != nullptr && visibility.images[fi].depth.counts != nullptr &&
                 std::abs(estimate.states_m_or_rad[fi]) > min_motion;
    judge_count += judges[fi] ? 1 : 0;
  }
  if (judge_count < settings.min_landed_frames) return 0;  // the motion cannot tell anything
  const Eigen::Vector3f axis_point = estimate.joint.point.cast<float>();
  const Eigen::Vector3f axis_direction = estimate.joint.direction.cast<float>();
  // The part's extent along the axis, and how much of it lies at the axis.
  float along_low = 1e30f, along_high = -1e30f;
  size_t part_count = 0, at_axis = 0;
  const auto hinge_radius = static_cast<float>(settings.hinge_radius_m);
  for (size_t k = 0; k < n; ++k) {
    if (flags[k] == 0) continue;
    const Eigen::Vector3f d = reference.positions_m[k] - axis_point;
    const float along = d.dot(axis_direction);
    along_low = std::min(along_low, along);
    along_high = std::max(along_high, along);
    if ((d - along * axis_direction).norm() < hinge_radius) ++at_axis;
    ++part_count;
  }
  if (part_count == 0) return 0;  // no part to grow from
  // A hinged part: only its rim, one ring of connected points the frames judge.
  const bool hinged =
      !prismatic && static_cast<double>(at_axis) >= settings.hinged_min_fraction * static_cast<double>(part_count);
  if (hinged && !settings.hinged_rim) return 0;
  const auto max_axial = static_cast<float>(settings.max_axial_m);
  const auto column_radius = static_cast<float>(settings.column_max_radius_m);
  const auto column_dot = static_cast<float>(settings.column_dot);
  const auto min_shift2 = static_cast<float>(settings.min_shift_m * settings.min_shift_m);
  const auto grazing = static_cast<float>(settings.grazing_dot);
  const auto facing = static_cast<float>(settings.prismatic_facing_dot);
  const bool own_pixel = prismatic && settings.prismatic_own_pixel;
  std::array<int32_t, align::kMaxAlignFrames> hints;
  hints.fill(-1);

  const auto decide = [&](size_t k) {
    const Eigen::Vector3f& p = reference.positions_m[k];
    const Eigen::Vector3f& normal = reference.normals[k];
    if (normal.squaredNorm() < 0.5f) return kRejected;  // cannot be judged
    // A sliding part's face along the motion (a drawer's top, a sliding
    // door's face) and the static surfaces it slides along land on
    // themselves whatever they are: only faces that face the motion judge.
    if (prismatic && std::abs(normal.dot(axis_direction)) < facing) return kRejected;
    const Eigen::Vector3f d = p - axis_point;
    const float along = d.dot(axis_direction);
    if (!prismatic) {
      if (along < along_low - max_axial || along > along_high + max_axial) return kRejected;
      const Eigen::Vector3f radial = d - along * axis_direction;
      const float radius = radial.norm();
      if (radius < column_radius && std::abs(normal.dot(radial)) >= column_dot * radius) return kRejected;
    }
    int landed = 0, missed = 0, shifted = 0;
    for (int f = 1; f < frame_count; ++f) {
      const auto fi = static_cast<size_t>(f);
      if (!judges[fi]) continue;
      const Eigen::Vector3f moved = motions.moved(fi, p);
      if ((moved - p).squaredNorm() < min_shift2) continue;
      ++shifted;
      const Eigen::Vector3f moved_normal = motions.rotation[fi] * normal;
      if (moved.normalized().dot(moved_normal) > grazing) continue;
      switch (landing_in(*visibility.camera, visibility.images[fi], *frames[fi], moved, moved_normal, labels,
                         settings, own_pixel, hints[fi])) {
        case Landing::kLanded: ++landed; break;
        case Landing::kMissed: ++missed; break;
        case Landing::kNoVote: break;
      }
    }
    if (shifted == 0) return prismatic ? kRejected : kNearAxis;
    // A face the turn takes away from the camera (a seat's side) is seen by no
    // frame that moved it: no evidence either way.
    // (A sliding part's unseen neighbours are not taken: the cabinet face
    // beside a drawer front, hidden by the hand, continues the front's plane.)
    if (!prismatic && settings.continue_unjudged && missed == 0 && landed < settings.min_landed_frames) {
      return kUnjudged;
    }
    const bool consistent =
        landed >= settings.min_landed_frames &&
        static_cast<double>(missed) <= settings.max_missed_fraction * static_cast<double>(landed + missed);
    return consistent ? kConsistent : kRejected;
  };

  const auto tolerance = static_cast<float>(
      std::max(clusters.tolerance_m, clusters.tolerance_voxels * static_cast<double>(reference.voxel_m)));
  const float tolerance2 = tolerance * tolerance;
  const float reach = (hinged || prismatic) ? tolerance : std::max(tolerance, static_cast<float>(settings.gap_m));
  size_t head = 0, tail = 0;
  for (size_t k = 0; k < n; ++k) {
    scratch.cluster_of[k] = flags[k] != 0 ? kTaken : kUnknown;
    if (flags[k] != 0) scratch.queue[tail++] = static_cast<uint32_t>(k);
  }
  const auto agree = static_cast<float>(settings.normal_agree_dot);
  size_t added = 0;
  while (head < tail) {
    const uint32_t from = scratch.queue[head++];
    reference.tree.radius_search(reference.positions_m[from], reach, [&](uint32_t other, float distance2_m2) {
      int32_t& state = scratch.cluster_of[other];
      if (state == kTaken || state == kRejected) return;
      const bool connected = distance2_m2 <= tolerance2;
      // Across a gap only a point the frames judged (an armrest on posts too
      // thin to join it to the seat), never one at the axis.
      if (!connected && (state == kNearAxis || state == kUnjudged)) return;
      if (state == kUnknown) state = decide(other);
      // A point at the axis, or one the frames did not see, which no frame
      // could judge, continues the surface of the part point that reached it
      // (the middle of a seat, its side turned away).
      const bool take = state == kConsistent ||
                        (!hinged && connected && (state == kNearAxis || state == kUnjudged) &&
                         reference.normals[other].dot(reference.normals[from]) >= agree);
      if (!take) return;
      state = kTaken;
      flags[other] = 1;
      if (!hinged) scratch.queue[tail++] = other;  // a hinged part's rim does not grow on
      ++added;
    });
  }
  return added;
}

}  // namespace artseg::segment
