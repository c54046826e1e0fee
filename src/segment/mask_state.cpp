#include "segment/mask_state.hpp"

#include <algorithm>
#include <cmath>

#include "cloud/depth_noise.hpp"
#include "segment/visibility.hpp"

namespace artseg::segment {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

double mask_state(const geometry::PinholeCamera& camera, const cloud::DepthView& depth,
                  Span<const cloud::PixelLabel> labels, const cloud::LabelSettings& range,
                  const cloud::FrameCloud& reference, Span<const uint8_t> part_flags, const geometry::Joint& joint,
                  double state, const MaskStateSettings& settings) {
  if (!settings.enabled || settings.max_points == 0 || depth.width <= 0 || depth.height <= 0) return state;
  const bool revolute = joint.type == geometry::JointType::kRevolute;
  if (!revolute && !settings.prismatic) return state;
  const size_t count = std::min(reference.count, part_flags.size());
  size_t part_points = 0;
  for (size_t k = 0; k < count; ++k) part_points += part_flags[k] != 0 ? 1u : 0u;
  if (part_points == 0) return state;
  const size_t max_points = std::min(settings.max_points, kMaxScoredPoints);
  const size_t stride = (part_points + max_points - 1) / max_points;
  const FrameImage image{depth, {}};  // where a point falls (no person bits: the labels carry them)

  // The scored points, every stride-th part point in index order, listed
  // once (at most kMaxScoredPoints: 8 KB on the stack): the scan scores them
  // about 30 times, and a pass over the reference's flags for each score
  // (the cloud is mostly not the part) cost as much as the scoring.
  uint32_t scored_index[kMaxScoredPoints];
  size_t scored_count = 0;
  for (size_t k = 0, seen = 0; k < count; ++k) {
    // (At most ceil(part_points / stride) <= max_points are taken; the bound is kept anyway.)
    if (part_flags[k] != 0 && seen++ % stride == 0 && scored_count < kMaxScoredPoints) {
      scored_index[scored_count++] = static_cast<uint32_t>(k);
    }
  }

  // The score of state m over the scored points.
  const auto score = [&](double m) {
    const geometry::RigidMotion T_frame_ref = geometry::joint_motion(joint, m);
    const Eigen::Matrix3f rotation = T_frame_ref.rotation.cast<float>();
    const Eigen::Vector3f translation = T_frame_ref.translation.cast<float>();
    double total = 0.0;
    for (size_t i = 0; i < scored_count; ++i) {
      const size_t k = scored_index[i];
      const Eigen::Vector3f p = rotation * reference.positions_m[k] + translation;
      ImagePixel pixel;
      if (!pixel_of(camera, image, p, pixel)) continue;
      const cloud::PixelLabel label = labels[pixel.index];
      if (label == cloud::PixelLabel::kInvalid || label == cloud::PixelLabel::kPerson) continue;
      // Not invalid: the labels saw a depth within range there (depth_or_zero_m > 0).
      const double z_seen_m = cloud::depth_or_zero_m(depth.at(pixel.u, pixel.v), depth.unit_m, range);
      const double z_m = static_cast<double>(p.z());
      const double threshold_m =
          cloud::static_threshold_m(z_m, range.static_min_threshold_m, range.static_sigma_factor);
      const double off = (z_seen_m - z_m) / threshold_m;
      if (std::abs(off) <= 1.0) {
        total += 1.0 - off * off;  // peaked at the surface, so a plateau of states does not tie
      } else if (off > 1.0) {
        total -= 1.0;
      }
    }
    return total;
  };

  const double to_state = revolute ? kPi / 180.0 : 1.0;
  const double half_width = (revolute ? settings.revolute_half_width_deg : settings.prismatic_half_width_m) * to_state;
  const double coarse = (revolute ? settings.revolute_coarse_step_deg : settings.prismatic_coarse_step_m) * to_state;
  const double fine = (revolute ? settings.revolute_fine_step_deg : settings.prismatic_fine_step_m) * to_state;
  if (!(coarse > 0.0) || !(fine > 0.0) || !(half_width > 0.0)) return state;

  const double reported = score(state);
  // A point adds at most 1, so no state scores above the scored points: when
  // even that would not beat the reported state by the margin, the scan could
  // not change the answer, and once a state reaches it no later one can
  // (both stops leave the result as the full scan's).
  const auto ceiling = static_cast<double>(scored_count);
  const double margin = settings.min_gain_fraction * ceiling;
  if (!(ceiling - reported > margin)) return state;
  double best_score = reported;
  double best = state;
  // Scans centre +- half at step, keeping the first best (the scan runs
  // outward from the centre, so ties go to the state nearest it).
  const auto scan = [&](double centre, double half, double step) {
    const auto steps = static_cast<int>(std::floor(half / step + 1e-9));
    for (int i = 1; i <= steps && best_score < ceiling; ++i) {
      for (int sign = -1; sign <= 1; sign += 2) {
        const double m = centre + sign * i * step;
        const double s = score(m);
        if (s > best_score) {
          best_score = s;
          best = m;
        }
      }
    }
  };
  scan(state, half_width, coarse);
  scan(best, coarse, fine);
  return best_score - reported > margin ? best : state;
}

}  // namespace artseg::segment
