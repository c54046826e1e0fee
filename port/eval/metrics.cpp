#include "eval/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace artseg::eval {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

}  // namespace

double line_angle_deg(const Vec3& a, const Vec3& b) {
  const Vec3 ua = a.normalized();
  const Vec3 ub = b.normalized();
  // atan2 of |a x b| and |a . b| is accurate near 0 and 90 degrees alike.
  return std::atan2(ua.cross(ub).norm(), std::abs(ua.dot(ub))) * kRadToDeg;
}

double point_to_line_distance_m(const Vec3& p, const Vec3& line_point, const Vec3& line_direction) {
  const Vec3 u = line_direction.normalized();
  const Vec3 offset = p - line_point;
  return (offset - offset.dot(u) * u).norm();
}

double line_to_line_distance_m(const Vec3& point_a, const Vec3& direction_a, const Vec3& point_b,
                               const Vec3& direction_b) {
  const Vec3 ua = direction_a.normalized();
  const Vec3 ub = direction_b.normalized();
  const Vec3 normal = ua.cross(ub);
  const double sin_angle = normal.norm();
  const double parallel_distance = point_to_line_distance_m(point_b, point_a, ua);
  if (sin_angle < 1e-9) return parallel_distance;
  const double skew_distance = std::abs((point_b - point_a).dot(normal / sin_angle));
  // Nearly parallel lines: the skew formula divides by a tiny sine; the two
  // agree where both are accurate, and the skew distance never exceeds the other.
  return std::min(skew_distance, parallel_distance);
}

std::optional<double> mean_state_error(const JointLine& estimate, const JointLine& truth) {
  if (estimate.states.size() != truth.states.size() || truth.states.empty()) return std::nullopt;
  const double sign = estimate.direction.dot(truth.direction) < 0.0 ? -1.0 : 1.0;
  double sum = 0.0;
  for (size_t k = 0; k < truth.states.size(); ++k) {
    sum += std::abs(sign * estimate.states[k] - truth.states[k]);
  }
  return sum / static_cast<double>(truth.states.size());
}

std::optional<double> mask_iou(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  if (a.size() != b.size()) return std::nullopt;
  size_t intersection = 0;
  size_t union_count = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    const bool in_a = a[k] != 0;
    const bool in_b = b[k] != 0;
    intersection += (in_a && in_b) ? 1u : 0u;
    union_count += (in_a || in_b) ? 1u : 0u;
  }
  if (union_count == 0) return std::nullopt;
  return static_cast<double>(intersection) / static_cast<double>(union_count);
}

std::optional<double> mean_mask_iou(const std::vector<std::vector<uint8_t>>& estimated,
                                    const std::vector<std::vector<uint8_t>>& truth) {
  double sum = 0.0;
  size_t frames = 0;
  for (size_t k = 0; k < truth.size() && k < estimated.size(); ++k) {
    const auto true_pixels = static_cast<size_t>(
        std::count_if(truth[k].begin(), truth[k].end(), [](uint8_t v) { return v != 0; }));
    if (true_pixels < kMinPartPixelsForIou) continue;
    const std::optional<double> iou = mask_iou(estimated[k], truth[k]);
    sum += iou.value_or(0.0);
    ++frames;
  }
  if (frames == 0) return std::nullopt;
  return sum / static_cast<double>(frames);
}

Metrics compare_joint(const JointLine& estimate, const JointLine& truth) {
  Metrics metrics;
  metrics.type_correct = estimate.type == truth.type;
  metrics.axis_direction_error_deg = line_angle_deg(estimate.direction, truth.direction);
  if (truth.type == "revolute" && estimate.type == "revolute") {
    metrics.axis_point_error_m =
        point_to_line_distance_m(truth.point, estimate.point, estimate.direction);
    metrics.axis_line_distance_m =
        line_to_line_distance_m(estimate.point, estimate.direction, truth.point, truth.direction);
  }
  if (metrics.type_correct) metrics.state_error = mean_state_error(estimate, truth);
  return metrics;
}

}  // namespace artseg::eval
