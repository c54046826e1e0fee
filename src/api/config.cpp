// artseg_config_default(): the one place where the method's constants live;
// artseg_config_validate(): the one place where their ranges are checked.
#include <cmath>
#include <cstdio>

#include "artseg/artseg.h"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

// Range checks; the first failure's message names the field.
// The smallest voxel edge of the clouds and queries, m.
constexpr double kMinVoxelM = 0.001;
// The smallest scale of a robust loss, m: a micrometre, far below any depth
// camera's noise. The losses divide by its square, which for a scale below
// ~1e-154 is 0 in double (a fuzzed icp_loss_scale_m of 1e-207 gave a NaN
// alignment cost and a result with a NaN residual).
constexpr double kMinLossScaleM = 1e-6;
// The smallest C of Eq. 6, m: a frame's hand weight 1 / (C + d)^2 is at most
// 1e6, a pair's (two frames' weights) 1e12 (C is used as a float; a C that
// rounds to 0 gave an infinite weight at d = 0).
constexpr double kMinHandWeightCM = 0.001;
// The smallest static threshold, m, and sigma factor: the mask state divides
// depth differences by the threshold (a subnormal one made them infinite).
constexpr double kMinStaticThresholdM = 1e-4;
constexpr double kMinStaticSigmaFactor = 0.01;

class Checker {
 public:
  Checker(char* message, size_t message_size) : message_(message), size_(message_size) {}

  void positive(const char* field, double value, double max_value) {
    if (!failed_ && !(std::isfinite(value) && value > 0.0 && value <= max_value)) {
      fail("%s must be > 0 and <= %g (got %g)", field, max_value, value);
    }
  }
  void fraction(const char* field, double value) {
    if (!failed_ && !(std::isfinite(value) && value > 0.0 && value <= 1.0)) {
      fail("%s must be in (0, 1] (got %g)", field, value);
    }
  }
  void in_range(const char* field, double value, double min_value, double max_value) {
    if (!failed_ && !(std::isfinite(value) && value >= min_value && value <= max_value)) {
      fail("%s must be in [%g, %g] (got %g)", field, min_value, max_value, value);
    }
  }
  void count(const char* field, uint32_t value, uint32_t min_value, uint32_t max_value) {
    if (!failed_ && (value < min_value || value > max_value)) {
      fail("%s must be in [%u, %u] (got %u)", field, static_cast<unsigned>(min_value),
           static_cast<unsigned>(max_value), static_cast<unsigned>(value));
    }
  }
  void less(const char* small_field, double small, const char* large_field, double large) {
    if (!failed_ && !(small < large)) {
      fail("%s (%g) must be less than %s (%g)", small_field, small, large_field, large);
    }
  }
  // An estimate needs min_frames buffered frames, so it must be <= max_frames.
  void at_most(const char* small_field, uint32_t small, const char* large_field, uint32_t large) {
    if (!failed_ && small > large) {
      fail("%s (%u) must be at most %s (%u)", small_field, static_cast<unsigned>(small), large_field,
           static_cast<unsigned>(large));
    }
  }
  bool failed() const { return failed_; }

 private:
  template <typename... Args>
  void fail(const char* format, Args... args) {
    failed_ = true;
    if (message_ != nullptr && size_ > 0) std::snprintf(message_, size_, format, args...);
  }
  char* message_;
  size_t size_;
  bool failed_ = false;
};

}  // namespace

extern "C" void artseg_config_default(artseg_config_t* config) {
  if (config == nullptr) return;
  *config = artseg_config_t{};
  config->seed = 0x5eed0a27u;
  // ALGORITHM.md stage 2 (authors' values unless noted).
  config->ransac_iterations = 50;
  config->ransac_inlier_distance_m = 0.05;
  config->ransac_stop_inlier_fraction = 0.9;
  config->circle_loss_scale_m = 0.01;
  config->line_loss_scale_m = 0.01;
  config->revolute_min_swept_angle_rad = 30.0 * kDegToRad;  // paper SIII-A
  config->revolute_max_radius_m = 1.5;  // beyond any real door, lid or oven door
  config->revolute_min_radius_m = 0.03;
  config->min_motion_m = 0.02;
  // ALGORITHM.md stages 0-7.
  config->max_frames = 15;  // paper SIV
  config->max_points_per_frame = 12000;
  config->max_queries_per_frame = 256;
  config->max_frame_records = 4096;
  config->cloud_voxel_m = 0.015;
  config->query_voxel_m = 0.05;  // authors
  config->roi_radius_m = 1.2;
  config->min_depth_m = 0.3;
  config->max_depth_m = 4.5;  // Kinect v2 range
  config->static_min_threshold_m = 0.02;  // authors
  config->static_sigma_factor = 3.0;
  config->person_grow_px = 4;  // authors
  config->normal_half_window_px = 5;  // authors: 10 px window
  config->normal_max_depth_change = 0.1;  // authors
  config->keypoint_min_confidence = 0.05;
  config->hand_min_keypoints = 11;  // authors: more than 10 of 21
  config->hand_depth_window_px = 3;
  config->hand_weight_c_m = 0.2;  // paper, Eq. 6
  config->icp_iterations = 10;  // authors
  config->icp_gate_start_m = 0.5;
  config->icp_gate_end_m = 0.05;
  config->icp_local_iterations = 7;
  config->icp_loss_scale_m = 0.03;
  config->lm_iterations = 10;
  config->icp_lm_cost_tolerance = 1e-9;
  config->point_to_plane = 1;
  config->segment_tau_first_m = 0.05;  // paper SIII-C
  config->segment_tau_m = 0.03;
  config->segment_grazing_dot = -0.25;  // authors (~75 degrees)
  config->segment_normal_dot = 0.92;   // authors (~23 degrees)
  config->cluster_tolerance_m = 0.015;  // authors
  config->cluster_min_points = 30;
  config->cluster_attach_m = 0.15;  // authors: 0.10 (see artseg.h)
  config->refine_rounds = 2;  // paper SII-A
  config->refine_lambda = 0.0;  // paper: 0.01 (Eq. 10); off, see artseg.h
  config->refine_gate_start_m = 0.04;  // authors
  config->refine_gate_end_m = 0.01;
  config->refine_iterations = 10;
  config->refine_max_points = 1500;
  config->hand_loss_scale_m = 0.05;
  config->type_depth_check_max_confidence = 0.999;  // see artseg.h
  config->type_revolute_cost_ratio = 0.9;
  config->hand_jump_gate_m = 0.3;
  config->min_frames = 3;
  // Type decision (ours, tuned on simulated tracks; see tests/fit/test_type_decision.cpp).
  config->revolute_bow_scale_m = 0.0015;
  config->revolute_min_log_odds = 5.0;
}

extern "C" artseg_status artseg_config_validate(const artseg_config_t* config, char* message,
                                                size_t message_size) {
  if (message != nullptr && message_size > 0) message[0] = '\0';
  if (config == nullptr) {
    if (message != nullptr && message_size > 0) std::snprintf(message, message_size, "config is NULL");
    return ARTSEG_ERR_NULL_ARGUMENT;
  }
  Checker check(message, message_size);
  check.count("ransac_iterations", config->ransac_iterations, 1, 100000);
  check.positive("ransac_inlier_distance_m", config->ransac_inlier_distance_m, 10.0);
  check.fraction("ransac_stop_inlier_fraction", config->ransac_stop_inlier_fraction);
  check.in_range("circle_loss_scale_m", config->circle_loss_scale_m, kMinLossScaleM, 10.0);
  check.in_range("line_loss_scale_m", config->line_loss_scale_m, kMinLossScaleM, 10.0);
  check.positive("revolute_min_swept_angle_rad", config->revolute_min_swept_angle_rad, kPi);
  check.positive("revolute_max_radius_m", config->revolute_max_radius_m, 100.0);
  check.positive("revolute_min_radius_m", config->revolute_min_radius_m, 100.0);
  check.less("revolute_min_radius_m", config->revolute_min_radius_m, "revolute_max_radius_m",
             config->revolute_max_radius_m);
  check.positive("min_motion_m", config->min_motion_m, 100.0);
  check.count("max_frames", config->max_frames, 2, 15);
  check.count("max_points_per_frame", config->max_points_per_frame, 100, 1000000);
  check.count("max_queries_per_frame", config->max_queries_per_frame, 8, 100000);
  check.count("max_frame_records", config->max_frame_records, 16, 10000000);
  // At least 1 mm (a depth camera's resolution): a smaller edge overflowed
  // the voxel keys' float-to-integer conversion (1e-300 is 0 as a float).
  check.in_range("cloud_voxel_m", config->cloud_voxel_m, kMinVoxelM, 1.0);
  check.in_range("query_voxel_m", config->query_voxel_m, kMinVoxelM, 1.0);
  check.positive("roi_radius_m", config->roi_radius_m, 100.0);
  check.positive("min_depth_m", config->min_depth_m, 100.0);
  check.positive("max_depth_m", config->max_depth_m, 100.0);
  check.less("min_depth_m", config->min_depth_m, "max_depth_m", config->max_depth_m);
  check.in_range("static_min_threshold_m", config->static_min_threshold_m, kMinStaticThresholdM, 1.0);
  check.in_range("static_sigma_factor", config->static_sigma_factor, kMinStaticSigmaFactor, 100.0);
  check.count("person_grow_px", config->person_grow_px, 0, 64);
  check.count("normal_half_window_px", config->normal_half_window_px, 1, 64);
  check.positive("normal_max_depth_change", config->normal_max_depth_change, 10.0);
  check.fraction("keypoint_min_confidence", config->keypoint_min_confidence);
  check.count("hand_min_keypoints", config->hand_min_keypoints, 1, 21);
  check.count("hand_depth_window_px", config->hand_depth_window_px, 0, 7);
  check.in_range("hand_weight_c_m", config->hand_weight_c_m, kMinHandWeightCM, 100.0);
  check.count("icp_iterations", config->icp_iterations, 1, 1000);
  check.positive("icp_gate_start_m", config->icp_gate_start_m, 100.0);
  check.positive("icp_gate_end_m", config->icp_gate_end_m, 100.0);
  check.count("icp_local_iterations", config->icp_local_iterations, 0, 1000);
  check.in_range("icp_loss_scale_m", config->icp_loss_scale_m, kMinLossScaleM, 10.0);
  check.count("lm_iterations", config->lm_iterations, 1, 1000);
  check.in_range("icp_lm_cost_tolerance", config->icp_lm_cost_tolerance, 0.0, 0.5);
  check.count("point_to_plane", config->point_to_plane, 0, 1);
  check.positive("segment_tau_first_m", config->segment_tau_first_m, 10.0);
  check.positive("segment_tau_m", config->segment_tau_m, 10.0);
  check.in_range("segment_grazing_dot", config->segment_grazing_dot, -1.0, 1.0);
  check.in_range("segment_normal_dot", config->segment_normal_dot, -1.0, 1.0);
  check.positive("cluster_tolerance_m", config->cluster_tolerance_m, 10.0);
  check.count("cluster_min_points", config->cluster_min_points, 1, 1000000);
  check.positive("cluster_attach_m", config->cluster_attach_m, 10.0);
  check.count("refine_rounds", config->refine_rounds, 0, 10);
  check.in_range("refine_lambda", config->refine_lambda, 0.0, 1e6);
  check.positive("refine_gate_start_m", config->refine_gate_start_m, 10.0);
  check.positive("refine_gate_end_m", config->refine_gate_end_m, 10.0);
  check.count("refine_iterations", config->refine_iterations, 1, 1000);
  check.count("refine_max_points", config->refine_max_points, 10, 1000000);
  check.in_range("hand_loss_scale_m", config->hand_loss_scale_m, kMinLossScaleM, 10.0);
  check.in_range("type_depth_check_max_confidence", config->type_depth_check_max_confidence, 0.5, 1.0);
  check.in_range("type_revolute_cost_ratio", config->type_revolute_cost_ratio, 0.01, 10.0);
  check.positive("hand_jump_gate_m", config->hand_jump_gate_m, 100.0);
  check.count("min_frames", config->min_frames, 2, 15);
  check.at_most("min_frames", config->min_frames, "max_frames", config->max_frames);
  check.in_range("revolute_bow_scale_m", config->revolute_bow_scale_m, kMinLossScaleM, 10.0);
  check.in_range("revolute_min_log_odds", config->revolute_min_log_odds, 0.0, 100.0);
  return check.failed() ? ARTSEG_ERR_INVALID_CONFIG : ARTSEG_OK;
}
