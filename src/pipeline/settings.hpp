// The stage settings of one estimator, derived once from artseg_config_t.
#pragma once

#include "align/icp.hpp"
#include "pipeline/type_check.hpp"
#include "artseg/artseg.h"
#include "cloud/frame_cloud.hpp"
#include "refine/refine.hpp"
#include "segment/axis_band_growth.hpp"
#include "segment/candidates.hpp"
#include "segment/clustering.hpp"
#include "segment/consistent_growth.hpp"
#include "segment/hidden_growth.hpp"
#include "segment/mask_state.hpp"
#include "segment/part_mask.hpp"
#include "segment/projected_fill.hpp"
#include "segment/surface_growth.hpp"
#include "segment/swept_interior.hpp"
#include "segment/vacated_growth.hpp"
#include "track/hand_track.hpp"
#include "track/person_proxy.hpp"

namespace artseg::pipeline {

struct EstimatorSettings {
  artseg_config_t config{};  // the validated source of everything below
  cloud::CloudSettings cloud;
  track::HandTrackSettings hand;
  track::PersonProxySettings person_proxy;  // a frame pushed without a person mask gets this one
  align::IcpSchedule icp;
  segment::CandidateSettings candidates_first;  // tau of the first pass
  segment::CandidateSettings candidates;        // tau of the later passes
  segment::ClusterSettings clusters;
  segment::GrowSettings grow;  // after the last pass, for the masks
  segment::AxisBandSettings axis_band;  // after it: a hinged part's strip along its axis
  segment::ConsistentGrowSettings consistent;  // after it: a turning part's surface that lands on itself
  segment::PartMaskSettings part_mask;  // each frame's mask: the points that lie on the part, moved back
  segment::SweptInteriorSettings swept_interior;  // ... over a pulled drawer's inside, seen through its opening
  segment::SurfaceGrowSettings surface_growth;  // ... over its seen surface the segmentation left out
  segment::HiddenGrowSettings hidden_growth;  // each frame's mask over the faces the reference never saw
  segment::MaskStateSettings mask_state;  // the state each frame's mask is drawn at
  segment::ProjectedFillSettings projected_fill;  // ... and over its pixels without depth the moved part covers
  refine::RefineSettings refine;
  int refine_rounds = 2;
  int max_frames = 15;
  size_t max_points_per_frame = 12000;
  size_t background_capacity_factor = 2;  // the background cloud holds this many times more
  size_t max_queries_per_frame = 256;
  size_t max_frame_records = 4096;
  float query_voxel_m = 0.05f;
  TypeCheckSettings type_check;  // when the depth checks the hand track's type (see type_check.hpp)
  double type_revolute_cost_ratio = 0.9;
  double hand_jump_gate_m = 0.3;
  double revolute_min_radius_m = 0.03;
  double revolute_max_radius_m = 1.5;
  int min_frames = 3;
  // Frames that moved less than this from the reference do not vote in the
  // segmentation (they cannot tell the part from the static scene).
  double segment_min_state_m = 0.01;
  double segment_min_state_rad = 0.035;  // 2 degrees
  // When the aligned joint segments nothing, segment from the hand track's
  // joint instead (see segment_start.hpp; measured without person masks:
  // take 0 8 -> 13 of 15 scenes solved, take 1000 10 -> 15).
  bool segment_start_over = true;
};

// config must have passed artseg_config_validate.
EstimatorSettings make_settings(const artseg_config_t& config);

}  // namespace artseg::pipeline
