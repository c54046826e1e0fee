#include "pipeline/settings.hpp"

namespace artseg::pipeline {

EstimatorSettings make_settings(const artseg_config_t& c) {
  EstimatorSettings s;
  s.config = c;
  s.cloud.voxel_m = static_cast<float>(c.cloud_voxel_m);
  s.cloud.roi_radius_m = static_cast<float>(c.roi_radius_m);
  s.cloud.normals.half_window_px = static_cast<int>(c.normal_half_window_px);
  s.cloud.normals.max_depth_change_factor = c.normal_max_depth_change;
  s.cloud.labels.min_depth_m = c.min_depth_m;
  s.cloud.labels.max_depth_m = c.max_depth_m;
  s.cloud.labels.static_min_threshold_m = c.static_min_threshold_m;
  s.cloud.labels.static_sigma_factor = c.static_sigma_factor;
  s.cloud.labels.person_grow_px = static_cast<int>(c.person_grow_px);

  s.hand.min_confidence = static_cast<float>(c.keypoint_min_confidence);
  s.hand.min_valid_keypoints = static_cast<int>(c.hand_min_keypoints);
  s.hand.depth_window_radius_px = static_cast<int>(c.hand_depth_window_px);
  s.hand.min_depth_m = c.min_depth_m;
  s.hand.max_depth_m = c.max_depth_m;

  s.icp.outer_iterations = static_cast<int>(c.icp_iterations);
  s.icp.gate_start_m = c.icp_gate_start_m;
  s.icp.gate_end_m = c.icp_gate_end_m;
  s.icp.local_iterations = static_cast<int>(c.icp_local_iterations);
  s.icp.loss_scale_m = c.icp_loss_scale_m;
  s.icp.hand_weight_c_m = c.hand_weight_c_m;
  s.icp.lm_iterations = static_cast<int>(c.lm_iterations);
  s.icp.lm_cost_tolerance = c.icp_lm_cost_tolerance;
  s.icp.point_to_plane = c.point_to_plane != 0;

  s.candidates.tau_m = c.segment_tau_m;
  s.candidates.grazing_dot = c.segment_grazing_dot;
  s.candidates.normal_agree_dot = c.segment_normal_dot;
  s.candidates_first = s.candidates;
  s.candidates_first.tau_m = c.segment_tau_first_m;
  s.axis_band.normal_agree_dot = c.segment_normal_dot;
  s.consistent.grazing_dot = c.segment_grazing_dot;
  s.clusters.tolerance_m = c.cluster_tolerance_m;
  s.clusters.min_points = c.cluster_min_points;
  s.clusters.attach_distance_m = c.cluster_attach_m;

  s.refine.iterations = static_cast<int>(c.refine_iterations);
  s.refine.gate_start_m = c.refine_gate_start_m;
  s.refine.gate_end_m = c.refine_gate_end_m;
  s.refine.lambda = c.refine_lambda;
  s.refine.geo_loss_scale_m = c.icp_loss_scale_m;
  s.refine.hand_loss_scale_m = c.hand_loss_scale_m;
  s.refine.lm_iterations = static_cast<int>(c.lm_iterations);
  s.refine.point_to_plane = c.point_to_plane != 0;
  s.refine_rounds = static_cast<int>(c.refine_rounds);

  s.max_frames = static_cast<int>(c.max_frames);
  s.max_points_per_frame = c.max_points_per_frame;
  s.max_queries_per_frame = c.max_queries_per_frame;
  s.max_frame_records = c.max_frame_records;
  s.query_voxel_m = static_cast<float>(c.query_voxel_m);
  s.type_check.max_confidence = c.type_depth_check_max_confidence;
  s.type_revolute_cost_ratio = c.type_revolute_cost_ratio;
  s.hand_jump_gate_m = c.hand_jump_gate_m;
  s.revolute_min_radius_m = c.revolute_min_radius_m;
  s.revolute_max_radius_m = c.revolute_max_radius_m;
  s.min_frames = static_cast<int>(c.min_frames);
  return s;
}

}  // namespace artseg::pipeline
