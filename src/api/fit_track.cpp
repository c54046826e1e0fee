// artseg_fit_track(): the C boundary of the trajectory fit (src/fit). Checks
// the arguments, allocates the fit's scratch, catches every exception.
#include <cstring>
#include <exception>
#include <new>
#include <vector>

#include "artseg/artseg.h"
#include "fit/track_fit.hpp"

namespace {

artseg_joint_type to_c(artseg::geometry::JointType type) {
  return type == artseg::geometry::JointType::kRevolute ? ARTSEG_JOINT_REVOLUTE
                                                        : ARTSEG_JOINT_PRISMATIC;
}

void fill_result(const artseg::fit::TrackFit& fit, artseg_track_fit_t* result) {
  result->type = to_c(fit.joint.type);
  result->type_confidence = fit.type_confidence;
  const bool revolute = fit.joint.type == artseg::geometry::JointType::kRevolute;
  const artseg::Vec3& point = revolute ? fit.joint.point : fit.line.line.point;
  for (int k = 0; k < 3; ++k) {
    result->axis_direction[k] = fit.joint.direction(k);
    result->axis_point[k] = point(k);
  }
  result->radius_m = revolute ? fit.circle.circle.radius_m : 0.0;
  result->swept_angle_rad = fit.swept.max_abs_rad;
  result->inlier_count = fit.inlier_count;
  result->rms_residual_m = fit.rms_residual_m;
}

artseg_status fit_track_impl(const artseg_config_t& config, const double* points_xyz,
                             size_t point_count, double* states_out, artseg_track_fit_t* result) {
  std::vector<artseg::Vec3> points(point_count);
  for (size_t i = 0; i < point_count; ++i) {
    points[i] = artseg::Vec3(points_xyz[3 * i], points_xyz[3 * i + 1], points_xyz[3 * i + 2]);
  }
  std::vector<unsigned char> scratch_bytes(artseg::fit::track_fit_scratch_bytes(point_count));
  const artseg::fit::TrackFitScratch scratch =
      artseg::fit::make_track_fit_scratch(scratch_bytes.data(), point_count);
  std::vector<double> states(point_count);
  artseg::fit::TrackFit fit;
  const artseg_status status =
      artseg::fit::fit_track(points.data(), point_count, config, scratch, states.data(), &fit);
  if (status != ARTSEG_OK) return status;
  fill_result(fit, result);
  if (states_out != nullptr && point_count > 0) {
    std::memcpy(states_out, states.data(), point_count * sizeof(double));
  }
  return ARTSEG_OK;
}

}  // namespace

extern "C" artseg_status artseg_fit_track(const artseg_config_t* config, const double* points_xyz,
                                          size_t point_count, double* states_out,
                                          artseg_track_fit_t* result) {
  if (result == nullptr) return ARTSEG_ERR_NULL_ARGUMENT;
  std::memset(result, 0, sizeof *result);
  result->type = ARTSEG_JOINT_UNKNOWN;
  if (points_xyz == nullptr && point_count > 0) return ARTSEG_ERR_NULL_ARGUMENT;
  artseg_config_t defaults;
  if (config == nullptr) {
    artseg_config_default(&defaults);
    config = &defaults;
  }
  if (artseg_config_validate(config, nullptr, 0) != ARTSEG_OK) return ARTSEG_ERR_INVALID_CONFIG;
  if (point_count < 3) return ARTSEG_ERR_TOO_FEW_POINTS;
  try {
    const artseg_status status = fit_track_impl(*config, points_xyz, point_count, states_out, result);
    if (status != ARTSEG_OK) {
      std::memset(result, 0, sizeof *result);
      result->type = ARTSEG_JOINT_UNKNOWN;
    }
    return status;
  } catch (const std::bad_alloc&) {
    std::memset(result, 0, sizeof *result);
    result->type = ARTSEG_JOINT_UNKNOWN;
    return ARTSEG_ERR_OUT_OF_MEMORY;
  } catch (...) {
    std::memset(result, 0, sizeof *result);
    result->type = ARTSEG_JOINT_UNKNOWN;
    return ARTSEG_ERR_INTERNAL;
  }
}
