#include "refine/face_prior.hpp"

#include <algorithm>
#include <cmath>

namespace artseg::refine {
namespace {

// The mean of the part's unit normals, over those within min_dot of `around`
// (all of them when around is zero); its length over the count.
Eigen::Vector3d mean_normal(const cloud::FrameCloud& reference, Span<const uint8_t> flags,
                            const Eigen::Vector3d& around, double min_dot, double& resultant) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  size_t count = 0;
  for (size_t k = 0; k < reference.count; ++k) {
    if (flags[k] == 0 || reference.normals[k].squaredNorm() < 0.5f) continue;
    const Eigen::Vector3d n = reference.normals[k].cast<double>();
    if (!around.isZero() && n.dot(around) < min_dot) continue;
    sum += n;
    ++count;
  }
  resultant = count > 0 ? sum.norm() / static_cast<double>(count) : 0.0;
  return count > 0 && sum.norm() > 0.0 ? Eigen::Vector3d(sum.normalized()) : Eigen::Vector3d::Zero();
}

}  // namespace

FacePriorOutcome apply_face_prior(const cloud::FrameCloud& reference, Span<const uint8_t> flags,
                                  const FacePriorSettings& settings, align::JointEstimate& estimate) {
  FacePriorOutcome outcome;
  if (!settings.enabled || estimate.joint.type != geometry::JointType::kPrismatic) return outcome;
  double resultant = 0.0;
  const Eigen::Vector3d first = mean_normal(reference, flags, Eigen::Vector3d::Zero(), 0.0, resultant);
  if (first.isZero()) return outcome;
  const Eigen::Vector3d face = mean_normal(reference, flags, first, settings.trim_dot, resultant);
  if (face.isZero() || resultant < settings.min_resultant) return outcome;
  const double c = face.dot(estimate.joint.direction);
  outcome.angle_rad = std::acos(std::min(1.0, std::abs(c)));
  if (outcome.angle_rad > settings.max_angle_rad) return outcome;
  estimate.joint.direction = c >= 0.0 ? face : Eigen::Vector3d(-face);
  // The state along the new direction that best matches each translation.
  for (int f = 1; f < estimate.frame_count; ++f) estimate.states_m_or_rad[static_cast<size_t>(f)] *= std::abs(c);
  outcome.applied = true;
  return outcome;
}

}  // namespace artseg::refine
