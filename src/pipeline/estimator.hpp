// The pipeline (ALGORITHM.md stages 0-7): wires the stages and owns all their
// memory, carved from one arena at construction. Nothing is allocated after.
//
//   set_background -> push_frame (labels, cloud, queries, hand; buffered by
//   the coverage policy) ... -> estimate (hand-track fit, constrained ICP,
//   segmentation, refinement x2, states) -> frame_state / frame_mask.
#pragma once

#include <array>
#include <cstdint>

#include "artseg/artseg.h"
#include "align/joint_estimate.hpp"
#include "buffer/coverage_policy.hpp"
#include "cloud/depth_blocks.hpp"
#include "cloud/depth_table.hpp"
#include "cloud/frame_cloud.hpp"
#include "cloud/ray_table.hpp"
#include "fit/track_fit.hpp"
#include "geometry/camera.hpp"
#include "pipeline/settings.hpp"
#include "refine/refine.hpp"
#include "segment/part_mask.hpp"
#include "track/hand_gate.hpp"
#include "track/hand_track.hpp"
#include "util/arena.hpp"
#include "util/parallel_for.hpp"

namespace artseg::pipeline {

// A caller-supplied clock (seconds from any origin), or none.
struct Clock {
  double (*now_s)(void* user) = nullptr;
  void* user = nullptr;
  double now() const { return now_s != nullptr ? now_s(user) : 0.0; }
};

class Estimator {
 public:
  // Bytes the arena must hold for these settings and camera.
  static size_t arena_bytes(const EstimatorSettings& settings, const geometry::PinholeCamera& camera);

  // arena must hold arena_bytes(settings, camera); the estimator keeps it.
  Estimator(const EstimatorSettings& settings, const geometry::PinholeCamera& camera,
            double depth_unit_m, Arena arena);

  void set_clock(Clock clock) { clock_ = clock; }
  // The platform's parallel-for for the searches of the alignment, the
  // candidates and the refinement (each gives what it gives serially).
  void set_parallel_for(ParallelFor parallel) { parallel_ = parallel; }

  artseg_status set_background(const uint16_t* depth, size_t stride_px);
  artseg_status push_frame(const uint16_t* depth, size_t stride_px, const float* keypoints_uvc,
                           const uint8_t* person_mask, size_t mask_stride, double timestamp_s);
  artseg_status estimate(artseg_result_t& result);

  size_t frame_count() const { return static_cast<size_t>(frames_pushed_); }
  artseg_status frame_state(size_t frame_index, double& state) const;
  artseg_status frame_mask(size_t frame_index, uint8_t* mask_out, size_t mask_stride);
  artseg_status mask_from_depth(const uint16_t* depth, size_t stride_px, const uint8_t* person_mask,
                                size_t mask_stride, double state, uint8_t* mask_out, size_t out_stride);

 private:
  struct Slot {
    Span<uint16_t> depth;       // width * height, stride = width
    Span<uint8_t> person_bits;  // one bit per pixel
    bool has_person_mask = false;
    bool mask_given = false;  // the caller pushed the frame with a person mask (not the proxy)
    cloud::FrameCloud cloud;
    Span<uint32_t> queries;
    size_t query_count = 0;
    track::HandObservation hand;
    int64_t frame_index = -1;
  };
  struct FrameRecord {
    int64_t frame_index = 0;
    Eigen::Vector3f hand_m = Eigen::Vector3f::Zero();
    bool hand_detected = false;
    double state = 0.0;        // from the last estimate
    bool state_valid = false;
  };
  struct Solution {  // the last successful estimate
    bool valid = false;
    align::JointEstimate joint;
    std::array<int, buffer::kMaxSlots + 1> align_slot{};  // alignment frame -> slot (index 0 unused)
    segment::Box3f part_box;
  };

  void layout(Arena& arena);
  size_t pixel_count() const;
  cloud::DepthView view_of(const uint16_t* depth, size_t stride_px) const;
  void store_frame(Slot& slot, const uint16_t* depth, size_t stride_px, const uint8_t* person_mask,
                   size_t mask_stride);
  void unpack_person(const Slot& slot, Span<uint8_t> out) const;
  // labelled_without_person: labels_ holds this frame's labels without a
  // person mask already (person_proxy_of's), so only the person's are added.
  void build_cloud(const cloud::DepthView& depth, const cloud::MaskView& person, const cloud::Vec3f* roi_centre,
                   cloud::FrameCloud& out, bool labelled_without_person = false);
  // The person proxy of a frame pushed without a mask, in person_scratch_
  // (valid until the next push or mask call).
  cloud::MaskView person_proxy_of(const cloud::DepthView& depth, const track::HandObservation& hand);
  void add_record(const FrameRecord& record);
  const FrameRecord* find_record(int64_t frame_index) const;
  artseg_status run_pipeline(artseg_result_t& result);
  size_t segment_pass(const segment::CandidateSettings& candidates, const align::JointEstimate& joint,
                      Span<const cloud::FrameCloud* const> clouds);
  // What each used frame saw (images[0], the reference, is left empty).
  void frame_images(const align::JointEstimate& joint, Span<segment::FrameImage> images) const;
  double segment_min_state(const align::JointEstimate& joint) const;
  void fill_states(const align::JointEstimate& joint);

  EstimatorSettings settings_;
  ParallelFor parallel_;  // none until set_parallel_for: every stage serial
  geometry::PinholeCamera camera_;
  double depth_unit_m_ = 0.001;
  Arena arena_;
  Clock clock_;

  Span<cloud::Vec2f> ray_storage_;
  Span<cloud::Vec2f> ray_bounds_storage_;
  cloud::RayTable rays_;
  Span<float> depth_table_storage_;
  cloud::DepthTable depth_table_;  // count -> metres of depth_unit_m_ and settings_.cloud.labels
  // Background.
  Span<uint16_t> background_depth_;
  // The background's depth range per block: label_pixels' window searches.
  Span<cloud::DepthRange> background_block_storage_;
  cloud::DepthBlocks background_blocks_;
  cloud::FrameCloud background_cloud_;
  bool background_set_ = false;
  bool background_cloud_built_ = false;
  // Buffered frames.
  std::array<Slot, buffer::kMaxSlots> slots_{};
  buffer::CoveragePolicy policy_;
  track::HandGate hand_gate_;
  int64_t hand_frames_ = 0;
  int64_t frames_pushed_ = 0;
  // Per-frame records (thinned by halving when full).
  Span<FrameRecord> records_;
  size_t record_count_ = 0;
  int64_t record_stride_ = 1;
  // Scratch shared by the stages.
  Span<cloud::PixelLabel> labels_;
  Span<uint8_t> pixel_scratch_;
  Span<uint8_t> person_scratch_;
  Span<uint8_t> reference_part_;  // the background's pixels on the part, a bit each (reference_pixels.hpp), per estimate
  Span<uint8_t> reference_judged_;  // ... and those judged at all (part or off), a bit each
  cloud::VoxelScratch voxels_;
  Span<unsigned char> fit_scratch_;
  Span<Vec3> fit_points_;
  Span<double> fit_states_;
  Span<size_t> fit_record_;  // fit point -> record index
  Span<align::Correspondence> pairs_;
  Span<uint8_t> part_flags_;
  Span<uint8_t> refine_flags_;
  Span<int32_t> cluster_of_;
  Span<uint32_t> cluster_queue_;
  artseg_timing_t push_timing_{};
  Solution solution_;
};

}  // namespace artseg::pipeline
