#include "fit/track_fit.hpp"

#include <cmath>

#include "fit/track_extent.hpp"

namespace artseg::fit {

namespace {

constexpr size_t kScratchAlign = alignof(double);

size_t first_set(const uint8_t* mask, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    if (mask[i] != 0) return i;
  }
  return 0;
}

size_t last_set(const uint8_t* mask, size_t n) {
  for (size_t i = n; i > 0; --i) {
    if (mask[i - 1] != 0) return i - 1;
  }
  return n - 1;
}

// Prismatic: the line's direction oriented from the first inlier to the last.
geometry::Joint prismatic_joint(const Vec3* points, size_t n, const LineFit& line,
                                const uint8_t* inliers) {
  const Vec3 motion = points[last_set(inliers, n)] - points[first_set(inliers, n)];
  Vec3 direction = line.line.direction;
  if (motion.dot(direction) < 0.0) direction = -direction;
  return geometry::Joint::prismatic(direction);
}

// Revolute: the circle's normal signed by the right-hand rule of the motion
// (the swept angle is positive about it), through the centre (Eq. 4).
geometry::Joint revolute_joint(const CircleFit& circle, const SweptAngle& swept) {
  Vec3 axis = circle.circle.normal;
  if (swept.signed_rad < 0.0) axis = -axis;
  return geometry::Joint::revolute(axis, circle.circle.centre);
}

}  // namespace

size_t track_fit_scratch_bytes(size_t n) {
  return n * sizeof(Vec3) + 2 * n * sizeof(double) + 4 * n + kScratchAlign;
}

TrackFitScratch make_track_fit_scratch(void* buffer, size_t n) {
  TrackFitScratch s;
  auto address = reinterpret_cast<uintptr_t>(buffer);
  address = (address + kScratchAlign - 1) & ~static_cast<uintptr_t>(kScratchAlign - 1);
  s.smooth_points = reinterpret_cast<Vec3*>(address);
  s.residuals = reinterpret_cast<double*>(s.smooth_points + n);
  auto* bytes = reinterpret_cast<uint8_t*>(s.residuals + 2 * n);
  s.not_jump = bytes;
  s.line_inliers = bytes + n;
  s.circle_inliers = bytes + 2 * n;
  s.kept = bytes + 3 * n;
  return s;
}

void initial_states(const Vec3* points, size_t n, const geometry::Joint& joint, double* states_out) {
  if (n == 0) return;
  if (joint.type == geometry::JointType::kPrismatic) {
    for (size_t i = 0; i < n; ++i) states_out[i] = (points[i] - points[0]).dot(joint.direction);
    return;
  }
  states_out[0] = 0.0;
  double unwrapped = 0.0;
  for (size_t i = 1; i < n; ++i) {
    unwrapped += signed_angle_about(joint.point, joint.direction, points[i - 1], points[i]);
    states_out[i] = unwrapped;
  }
}

artseg_status fit_track(const Vec3* points, size_t n, const artseg_config_t& config,
                        const TrackFitScratch& scratch, double* states_out, TrackFit* out) {
  *out = TrackFit{};
  if (n < 3) return ARTSEG_ERR_TOO_FEW_POINTS;
  for (size_t i = 0; i < n; ++i) {
    if (!points[i].allFinite()) return ARTSEG_ERR_NON_FINITE_INPUT;
  }
  if (!(track_extent(points, n) >= config.min_motion_m)) return ARTSEG_ERR_DEGENERATE_MOTION;

  // Outlier rejection first: drop the points that jump off the smooth track.
  size_t m = reject_jumps(points, n, config.ransac_inlier_distance_m, scratch.residuals,
                          scratch.not_jump);
  if (m < 3) {
    for (size_t i = 0; i < n; ++i) scratch.not_jump[i] = 1;
    m = n;
  }
  Vec3* smooth = scratch.smooth_points;
  for (size_t i = 0, k = 0; i < n; ++i) {
    if (scratch.not_jump[i] != 0) smooth[k++] = points[i];
  }
  out->smooth_count = m;

  const RansacSettings ransac = ransac_settings(config);
  out->line = fit_line(smooth, m, ransac, config.line_loss_scale_m, scratch.line_inliers);
  if (out->line.status != FitStatus::kOk || out->line.inlier_count < 2) {
    return ARTSEG_ERR_FIT_FAILED;
  }
  out->circle = fit_circle(smooth, m, ransac, config.circle_loss_scale_m, scratch.circle_inliers);
  if (out->circle.status == FitStatus::kOk) {
    out->swept = swept_angle(smooth, scratch.circle_inliers, m, out->circle.circle);
  }
  out->evidence = gather_type_evidence(smooth, m, out->line.line, scratch.line_inliers, out->circle,
                                       scratch.circle_inliers, out->swept, config, scratch.kept,
                                       scratch.residuals);
  out->decision = decide_type(out->evidence, config);
  out->type_confidence = out->decision.confidence;

  // The reported inliers are counted over every input point.
  if (out->decision.type == geometry::JointType::kRevolute) {
    out->joint = revolute_joint(out->circle, out->swept);
    out->inlier_count = mark_circle_inliers(points, n, out->circle.circle, ransac.inlier_distance_m,
                                            scratch.kept, &out->rms_residual_m);
  } else {
    out->joint = prismatic_joint(smooth, m, out->line, scratch.line_inliers);
    out->inlier_count = mark_line_inliers(points, n, out->line.line, ransac.inlier_distance_m,
                                          scratch.kept, &out->rms_residual_m);
  }
  if (states_out != nullptr) initial_states(points, n, out->joint, states_out);
  return ARTSEG_OK;
}

}  // namespace artseg::fit
