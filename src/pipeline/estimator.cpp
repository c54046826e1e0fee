#include "pipeline/estimator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include <Eigen/Eigenvalues>

#include "align/depth_edge.hpp"
#include "align/icp.hpp"
#include "cloud/labels.hpp"
#include "cloud/mask_bits.hpp"
#include "cloud/queries.hpp"
#include "pipeline/segment_start.hpp"
#include "segment/candidates.hpp"
#include "segment/clustering.hpp"
#include "segment/mask_state.hpp"
#include "segment/projected_fill.hpp"
#include "segment/reference_pixels.hpp"
#include "segment/vacated_growth.hpp"
#include "solve/marginal_covariance.hpp"
#include "track/person_proxy.hpp"

namespace artseg::pipeline {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

// Milliseconds since `start` on the clock.
double elapsed_ms(const Clock& clock, double start_s) { return 1e3 * (clock.now() - start_s); }

artseg_joint_type to_c_type(geometry::JointType type) {
  return type == geometry::JointType::kPrismatic ? ARTSEG_JOINT_PRISMATIC : ARTSEG_JOINT_REVOLUTE;
}

// The alternative joint of the other type, from the same hand track, for the
// depth check of an ambiguous type decision; false when none can be made.
bool alternative_joint(const fit::TrackFit& track, const Vec3* points, size_t n,
                       geometry::Joint& out) {
  if (n < 2) return false;
  if (track.joint.type == geometry::JointType::kRevolute) {
    Vec3 direction = track.line.line.direction;
    if (direction.dot(points[n - 1] - points[0]) < 0.0) direction = -direction;
    out = geometry::Joint::prismatic(direction);
    return true;
  }
  if (track.circle.status != fit::FitStatus::kOk) return false;
  const fit::Circle3& circle = track.circle.circle;
  Vec3 axis = circle.normal;
  // Right-hand rule of the motion from the first to the last point.
  if (axis.dot((points[0] - circle.centre).cross(points[n - 1] - circle.centre)) < 0.0) axis = -axis;
  out = geometry::Joint::revolute(axis, circle.centre);
  return true;
}

// 1-sigma direction and point uncertainty from the final normal equations
// (the joint's tangent first: 2 direction angles, then a revolute joint's 2
// point offsets; the states after them). 0 when they do not determine it.
void uncertainty(const solve::LmResult& lm, geometry::JointType type, artseg_result_t& r) {
  r.direction_uncertainty_deg = 0.0;
  r.point_uncertainty_m = 0.0;
  const bool revolute = type == geometry::JointType::kRevolute;
  const int joint_dim = revolute ? 4 : 2;
  solve::ParamMatrix covariance;
  if (!solve::marginal_covariance(lm.normal_matrix, lm.final_cost, lm.residual_count, joint_dim, covariance)) {
    return;
  }
  const Eigen::Matrix2d direction_block = covariance.topLeftCorner<2, 2>();
  const double direction_var = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(direction_block).eigenvalues().maxCoeff();
  r.direction_uncertainty_deg = std::sqrt(std::max(0.0, direction_var)) * kRadToDeg;
  if (revolute) {
    const Eigen::Matrix2d point_block = covariance.block<2, 2>(2, 2);
    const double point_var = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(point_block).eigenvalues().maxCoeff();
    r.point_uncertainty_m = std::sqrt(std::max(0.0, point_var));
  }
}

// True when height rows of stride elements (the last one width long) are a
// valid image: stride >= width, and the last element's offset, in bytes,
// fits size_t (a huge stride must not wrap the row offsets).
bool rows_fit(size_t stride, size_t width, size_t height, size_t element_bytes) {
  if (stride < width) return false;
  const size_t max_elements = SIZE_MAX / element_bytes;
  return height <= 1 || stride <= (max_elements - width) / (height - 1);
}

}  // namespace

size_t Estimator::arena_bytes(const EstimatorSettings& settings, const geometry::PinholeCamera& camera) {
  Arena measuring;
  Estimator probe(settings, camera, 0.001, measuring);
  // Exhausted while measuring: the byte count overflowed size_t (a 32-bit
  // size_t and a huge camera or config).
  return probe.arena_.exhausted() ? 0 : probe.arena_.high_water();
}

Estimator::Estimator(const EstimatorSettings& settings, const geometry::PinholeCamera& camera,
                     double depth_unit_m, Arena arena)
    : settings_(settings),
      camera_(camera),
      depth_unit_m_(depth_unit_m),
      arena_(arena),
      policy_(settings.max_frames),
      hand_gate_(settings.hand_jump_gate_m) {
  layout(arena_);
  if (!arena_.measuring() && !arena_.exhausted()) {
    rays_.build(camera_, ray_storage_, ray_bounds_storage_);
    depth_table_.build(depth_unit_m_, settings_.cloud.labels, depth_table_storage_);
  }
}

size_t Estimator::pixel_count() const {
  return static_cast<size_t>(camera_.width) * static_cast<size_t>(camera_.height);
}

void Estimator::layout(Arena& arena) {
  const size_t pixels = pixel_count();
  const size_t capacity = settings_.max_points_per_frame;
  ray_storage_ = arena.allocate<cloud::Vec2f>(pixels);
  ray_bounds_storage_ = arena.allocate<cloud::Vec2f>(cloud::RayTable::bound_entries(camera_));
  depth_table_storage_ = arena.allocate<float>(cloud::DepthTable::kEntries);
  background_depth_ = arena.allocate<uint16_t>(pixels);
  background_block_storage_ = arena.allocate<cloud::DepthRange>(cloud::DepthBlocks::entries(camera_.width, camera_.height));
  // The background is where the part is segmented: it gets more points.
  const size_t background_capacity = settings_.background_capacity_factor * capacity;
  background_cloud_.reserve(arena, background_capacity);
  for (int s = 0; s < settings_.max_frames; ++s) {
    Slot& slot = slots_[static_cast<size_t>(s)];
    slot.depth = arena.allocate<uint16_t>(pixels);
    slot.person_bits = arena.allocate<uint8_t>((pixels + 7) / 8);
    slot.cloud.reserve(arena, capacity);
    slot.queries = arena.allocate<uint32_t>(settings_.max_queries_per_frame);
  }
  records_ = arena.allocate<FrameRecord>(settings_.max_frame_records);
  labels_ = arena.allocate<cloud::PixelLabel>(pixels);
  pixel_scratch_ = arena.allocate<uint8_t>(pixels);
  person_scratch_ = arena.allocate<uint8_t>(pixels);
  reference_part_ = arena.allocate<uint8_t>(segment::part_bit_bytes(pixels));
  reference_judged_ = arena.allocate<uint8_t>(segment::part_bit_bytes(pixels));
  voxels_.reserve(arena, background_capacity, pixels);
  fit_scratch_ = arena.allocate<unsigned char>(fit::track_fit_scratch_bytes(settings_.max_frame_records));
  fit_points_ = arena.allocate<Vec3>(settings_.max_frame_records);
  fit_states_ = arena.allocate<double>(settings_.max_frame_records);
  fit_record_ = arena.allocate<size_t>(settings_.max_frame_records);
  const size_t frames = static_cast<size_t>(settings_.max_frames);
  const size_t alignment_pairs = frames * frames * settings_.max_queries_per_frame;
  // A revolute refinement gives each point two pairs per frame (refine.hpp).
  const size_t refine_pairs =
      frames * (2 * static_cast<size_t>(settings_.config.refine_max_points) + track::kHandKeypoints);
  pairs_ = arena.allocate<align::Correspondence>(std::max(alignment_pairs, refine_pairs));
  part_flags_ = arena.allocate<uint8_t>(background_capacity);
  refine_flags_ = arena.allocate<uint8_t>(background_capacity);
  cluster_of_ = arena.allocate<int32_t>(background_capacity);
  cluster_queue_ = arena.allocate<uint32_t>(background_capacity);
}

cloud::DepthView Estimator::view_of(const uint16_t* depth, size_t stride_px) const {
  return cloud::DepthView{depth, camera_.width, camera_.height, stride_px, depth_unit_m_};
}

artseg_status Estimator::set_background(const uint16_t* depth, size_t stride_px) {
  if (!rows_fit(stride_px, static_cast<size_t>(camera_.width), static_cast<size_t>(camera_.height),
                sizeof(uint16_t))) {
    return ARTSEG_ERR_INVALID_ARGUMENT;
  }
  for (int v = 0; v < camera_.height; ++v) {
    std::memcpy(background_depth_.data() + static_cast<size_t>(v) * static_cast<size_t>(camera_.width),
                depth + static_cast<size_t>(v) * stride_px, static_cast<size_t>(camera_.width) * sizeof(uint16_t));
  }
  background_blocks_.build(view_of(background_depth_.data(), static_cast<size_t>(camera_.width)), depth_table_,
                           background_block_storage_);
  background_set_ = true;
  background_cloud_built_ = false;
  policy_ = buffer::CoveragePolicy(settings_.max_frames);
  hand_gate_.reset();
  for (Slot& slot : slots_) slot.frame_index = -1;
  hand_frames_ = 0;
  frames_pushed_ = 0;
  record_count_ = 0;
  record_stride_ = 1;
  push_timing_ = artseg_timing_t{};
  solution_ = Solution{};
  return ARTSEG_OK;
}

void Estimator::store_frame(Slot& slot, const uint16_t* depth, size_t stride_px, const uint8_t* person_mask,
                            size_t mask_stride) {
  const auto w = static_cast<size_t>(camera_.width);
  for (int v = 0; v < camera_.height; ++v) {
    std::memcpy(slot.depth.data() + static_cast<size_t>(v) * w, depth + static_cast<size_t>(v) * stride_px,
                w * sizeof(uint16_t));
  }
  slot.has_person_mask = person_mask != nullptr;
  if (person_mask == nullptr) {
    std::fill(slot.person_bits.begin(), slot.person_bits.end(), uint8_t{0});
    return;
  }
  cloud::pack_mask_bits(person_mask, mask_stride, camera_.width, camera_.height, slot.person_bits);
}

void Estimator::unpack_person(const Slot& slot, Span<uint8_t> out) const {
  cloud::unpack_mask_bits(slot.person_bits, out.first(pixel_count()));
}

void Estimator::build_cloud(const cloud::DepthView& depth, const cloud::MaskView& person,
                            const cloud::Vec3f* roi_centre, cloud::FrameCloud& out, bool labelled_without_person) {
  const cloud::DepthView background = view_of(background_depth_.data(), static_cast<size_t>(camera_.width));
  const double start = clock_.now();
  if (labelled_without_person) {
    // The cloud's samples are free until build_frame_cloud: the dilation's temp.
    const Span<uint8_t> temp(reinterpret_cast<uint8_t*>(voxels_.samples.data()), pixel_count());
    cloud::add_person_labels(person, settings_.cloud.labels, temp, pixel_scratch_, labels_);
  } else {
    cloud::label_pixels(depth, background, person, depth_table_, settings_.cloud.labels, pixel_scratch_, labels_,
                        &background_blocks_);
  }
  push_timing_.push_labels_ms += elapsed_ms(clock_, start);
  const double cloud_start = clock_.now();
  cloud::build_frame_cloud(depth, Span<const cloud::PixelLabel>(labels_.data(), labels_.size()), rays_,
                           depth_table_, roi_centre, settings_.cloud, voxels_, out);
  push_timing_.push_cloud_ms += elapsed_ms(clock_, cloud_start);
}

cloud::MaskView Estimator::person_proxy_of(const cloud::DepthView& depth, const track::HandObservation& hand) {
  const cloud::DepthView background = view_of(background_depth_.data(), static_cast<size_t>(camera_.width));
  // The proxy's labels and its growth are this frame's labelling (build_cloud
  // then only adds the person's): push_labels_ms counts them.
  const double start = clock_.now();
  cloud::label_pixels(depth, background, cloud::MaskView{}, depth_table_, settings_.cloud.labels, pixel_scratch_,
                      labels_, &background_blocks_);
  const track::PersonProxyInput input{depth, background,
                                      Span<const cloud::PixelLabel>(labels_.data(), labels_.size()), &rays_,
                                      &depth_table_};
  // The cloud's samples are free until build_cloud: the growth's queue.
  track::person_proxy(input, hand, settings_.person_proxy, voxels_.samples, person_scratch_);
  push_timing_.push_labels_ms += elapsed_ms(clock_, start);
  return cloud::MaskView{person_scratch_.data(), camera_.width, camera_.height, static_cast<size_t>(camera_.width)};
}

void Estimator::add_record(const FrameRecord& record) {
  if (record.frame_index % record_stride_ != 0) return;
  if (record_count_ == records_.size()) {
    // Full: keep every other record (even coverage, like the frame buffer).
    record_stride_ *= 2;
    size_t kept = 0;
    for (size_t k = 0; k < record_count_; ++k) {
      if (records_[k].frame_index % record_stride_ == 0) records_[kept++] = records_[k];
    }
    record_count_ = kept;
    if (record.frame_index % record_stride_ != 0) return;
  }
  records_[record_count_++] = record;
}

const Estimator::FrameRecord* Estimator::find_record(int64_t frame_index) const {
  const FrameRecord* begin = records_.data();
  const FrameRecord* end = records_.data() + record_count_;
  const FrameRecord* it = std::lower_bound(
      begin, end, frame_index, [](const FrameRecord& r, int64_t index) { return r.frame_index < index; });
  return (it != end && it->frame_index == frame_index) ? it : nullptr;
}

artseg_status Estimator::push_frame(const uint16_t* depth, size_t stride_px, const float* keypoints_uvc,
                                    const uint8_t* person_mask, size_t mask_stride, double /*timestamp_s*/) {
  if (!background_set_) return ARTSEG_ERR_WRONG_CALL_ORDER;
  const auto width = static_cast<size_t>(camera_.width);
  const auto height = static_cast<size_t>(camera_.height);
  if (!rows_fit(stride_px, width, height, sizeof(uint16_t)) ||
      (person_mask != nullptr && !rows_fit(mask_stride, width, height, 1))) {
    return ARTSEG_ERR_INVALID_ARGUMENT;
  }
  const double start = clock_.now();
  const cloud::DepthView view = view_of(depth, stride_px);
  const cloud::MaskView person{person_mask, camera_.width, camera_.height, mask_stride};
  const int64_t frame_index = frames_pushed_++;
  track::HandObservation hand;
  if (keypoints_uvc != nullptr) {
    hand = track::observe_hand(view, camera_, keypoints_uvc, person, settings_.hand);
    // A detector jump is no hand in this frame.
    if (hand.detected && !hand_gate_.accept(hand.centroid_m)) hand.detected = false;
  }
  FrameRecord record;
  record.frame_index = frame_index;
  record.hand_detected = hand.detected;
  record.hand_m = hand.centroid_m.cast<float>();
  add_record(record);
  if (hand.detected) {
    const cloud::Vec3f hand_m = hand.centroid_m.cast<float>();
    if (!background_cloud_built_) {
      // The part at state 0 lies around where the hand first grasps it.
      const cloud::DepthView background = view_of(background_depth_.data(), static_cast<size_t>(camera_.width));
      build_cloud(background, cloud::MaskView{}, &hand_m, background_cloud_);
      background_cloud_built_ = true;
    }
    const int slot_index = policy_.place(hand_frames_++);
    Slot& slot = slots_[static_cast<size_t>(slot_index)];
    cloud::MaskView frame_person = person;
    if (person_mask == nullptr && settings_.person_proxy.enabled) {
      // No mask: the proxy stands in for it (labels, cloud, the stored frame).
      frame_person = person_proxy_of(view, hand);
      store_frame(slot, depth, stride_px, frame_person.values, frame_person.stride);
    } else {
      store_frame(slot, depth, stride_px, person_mask, mask_stride);
    }
    slot.frame_index = frame_index;
    slot.mask_given = person_mask != nullptr;
    slot.hand = hand;
    const bool proxy = person_mask == nullptr && settings_.person_proxy.enabled;
    build_cloud(view, frame_person, &hand_m, slot.cloud, proxy);
    slot.query_count = cloud::select_queries(slot.cloud, settings_.query_voxel_m, voxels_, slot.queries);
    if (settings_.icp.depth_edge_jump_m > 0.0) {
      // The alignment's mixed-pixel rule, once per query (AlignFrame::screened_jump_m).
      slot.query_count = align::drop_mixed_depth_queries(
          &camera_, view_of(slot.depth.data(), static_cast<size_t>(camera_.width)), slot.cloud, slot.queries,
          slot.query_count, static_cast<float>(settings_.icp.depth_edge_jump_m));
    }
  }
  push_timing_.push_total_ms += elapsed_ms(clock_, start);
  return ARTSEG_OK;
}

void Estimator::frame_images(const align::JointEstimate& joint, Span<segment::FrameImage> images) const {
  for (int f = 1; f < joint.frame_count; ++f) {
    const Slot& slot = slots_[static_cast<size_t>(solution_.align_slot[static_cast<size_t>(f)])];
    images[static_cast<size_t>(f)].depth = view_of(slot.depth.data(), static_cast<size_t>(camera_.width));
    if (slot.has_person_mask) images[static_cast<size_t>(f)].person_bits = slot.person_bits;
  }
}

double Estimator::segment_min_state(const align::JointEstimate& joint) const {
  return joint.joint.type == geometry::JointType::kPrismatic ? settings_.segment_min_state_m
                                                             : settings_.segment_min_state_rad;
}

size_t Estimator::segment_pass(const segment::CandidateSettings& candidates, const align::JointEstimate& joint,
                               Span<const cloud::FrameCloud* const> clouds) {
  const size_t n = background_cloud_.count;
  // What each used frame saw (for the visibility test of the candidates), and
  // its hand moved back to the reference (the part is attached to the hand).
  // At most 15 frames x 22 points: on the stack.
  std::array<segment::FrameImage, align::kMaxAlignFrames> images{};
  frame_images(joint, Span<segment::FrameImage>(images.data(), images.size()));
  std::array<Eigen::Vector3f, align::kMaxAlignFrames*(track::kHandKeypoints + 1)> hands_ref_m{};
  size_t hand_count = 0;
  for (int f = 1; f < joint.frame_count; ++f) {
    const Slot& slot = slots_[static_cast<size_t>(solution_.align_slot[static_cast<size_t>(f)])];
    if (slot.hand.detected) {
      // Its centroid and its keypoints: the centroid sits in front of the
      // handle (the wrist is nearer the camera), the fingertips touch it.
      const geometry::RigidMotion back = joint.motion_b_from_a(f, 0);
      hands_ref_m[hand_count++] = back.apply(slot.hand.centroid_m).cast<float>();
      for (size_t l = 0; l < static_cast<size_t>(track::kHandKeypoints); ++l) {
        if (slot.hand.valid[l]) hands_ref_m[hand_count++] = back.apply(slot.hand.keypoints_m[l]).cast<float>();
      }
    }
  }
  const segment::Visibility visibility{&camera_, Span<const segment::FrameImage>(
                                                     images.data(), static_cast<size_t>(joint.frame_count))};
  // The clusters' queue is free until select_attached_clusters: the candidates' scratch.
  segment::find_candidates(clouds, joint, candidates, segment_min_state(joint), part_flags_.first(n), visibility,
                           cluster_queue_.first(n), parallel_);
  return segment::select_attached_clusters(
      background_cloud_, Span<const Eigen::Vector3f>(hands_ref_m.data(), hand_count), settings_.clusters,
      segment::ClusterScratch{cluster_of_, cluster_queue_}, part_flags_.first(n));
}

artseg_status Estimator::estimate(artseg_result_t& result) {
  result = artseg_result_t{};
  if (!background_set_) return ARTSEG_ERR_WRONG_CALL_ORDER;
  const double start = clock_.now();
  const artseg_status status = run_pipeline(result);
  result.timing.estimate_total_ms = elapsed_ms(clock_, start);
  result.timing.push_labels_ms = push_timing_.push_labels_ms;
  result.timing.push_cloud_ms = push_timing_.push_cloud_ms;
  result.timing.push_total_ms = push_timing_.push_total_ms;
  if (status != ARTSEG_OK) {
    const artseg_timing_t timing = result.timing;
    result = artseg_result_t{};
    result.timing = timing;
    solution_.valid = false;
  }
  return status;
}

artseg_status Estimator::run_pipeline(artseg_result_t& result) {
  // The used frames, in time order.
  std::array<int, buffer::kMaxSlots> used{};
  int used_count = 0;
  for (int s = 0; s < settings_.max_frames; ++s) {
    if (slots_[static_cast<size_t>(s)].frame_index >= 0) used[static_cast<size_t>(used_count++)] = s;
  }
  std::sort(used.begin(), used.begin() + used_count, [this](int a, int b) {
    return slots_[static_cast<size_t>(a)].frame_index < slots_[static_cast<size_t>(b)].frame_index;
  });
  if (frames_pushed_ < settings_.min_frames) return ARTSEG_ERR_TOO_FEW_FRAMES;
  if (used_count < settings_.min_frames) return ARTSEG_ERR_NO_HAND;

  // Stage 2: type and initial joint from the hand track (every recorded hand).
  double stage_start = clock_.now();
  size_t n_hand = 0;
  for (size_t k = 0; k < record_count_; ++k) {
    if (!records_[k].hand_detected) continue;
    fit_points_[n_hand] = records_[k].hand_m.cast<double>();
    fit_record_[n_hand] = k;
    ++n_hand;
  }
  if (static_cast<int>(n_hand) < settings_.min_frames) return ARTSEG_ERR_NO_HAND;
  const fit::TrackFitScratch scratch = fit::make_track_fit_scratch(fit_scratch_.data(), n_hand);
  fit::TrackFit track;
  const artseg_status fit_status =
      fit::fit_track(fit_points_.data(), n_hand, settings_.config, scratch, fit_states_.data(), &track);
  if (fit_status != ARTSEG_OK) return fit_status;
  result.timing.initial_fit_ms = elapsed_ms(clock_, stage_start);

  // Alignment frames: 0 = the background (reference), then the used frames.
  std::array<align::AlignFrame, align::kMaxAlignFrames> frames{};
  std::array<const cloud::FrameCloud*, align::kMaxAlignFrames> clouds{};
  frames[0].cloud = &background_cloud_;
  frames[0].camera = &camera_;
  frames[0].depth = view_of(background_depth_.data(), static_cast<size_t>(camera_.width));
  clouds[0] = &background_cloud_;
  const int frame_count = used_count + 1;
  for (int f = 1; f < frame_count; ++f) {
    const Slot& slot = slots_[static_cast<size_t>(used[static_cast<size_t>(f - 1)])];
    align::AlignFrame& frame = frames[static_cast<size_t>(f)];
    frame.cloud = &slot.cloud;
    frame.camera = &camera_;
    frame.depth = view_of(slot.depth.data(), static_cast<size_t>(camera_.width));
    frame.queries = Span<const uint32_t>(slot.queries.data(), slot.query_count);
    // Screened at push_frame (under the same settings), or the rule is off.
    frame.screened_jump_m = static_cast<float>(settings_.icp.depth_edge_jump_m);
    frame.hand_detected = slot.hand.detected;
    frame.hand_m = slot.hand.centroid_m.cast<float>();
    clouds[static_cast<size_t>(f)] = &slot.cloud;
    solution_.align_slot[static_cast<size_t>(f)] = used[static_cast<size_t>(f - 1)];
  }
  // Initial states of the used frames: the fitted state of their hand.
  const auto initial_estimate = [&](const geometry::Joint& joint, const double* states) {
    align::JointEstimate e;
    e.joint = joint;
    e.frame_count = frame_count;
    for (int f = 1; f < frame_count; ++f) {
      const Slot& slot = slots_[static_cast<size_t>(used[static_cast<size_t>(f - 1)])];
      for (size_t p = 0; p < n_hand; ++p) {
        if (records_[fit_record_[p]].frame_index == slot.frame_index) {
          e.states_m_or_rad[static_cast<size_t>(f)] = states[p];
          break;
        }
      }
    }
    return e;
  };

  // Stage 4: constrained ICP; an ambiguous type is decided by the depth.
  stage_start = clock_.now();
  const Span<const align::AlignFrame> frame_span(frames.data(), static_cast<size_t>(frame_count));
  align::JointEstimate joint = initial_estimate(track.joint, fit_states_.data());
  // The pairs' visibility is judged under the hand track's joint (see IcpSchedule).
  const align::JointEstimate hand_joint = joint;
  align::JointEstimate other_start;
  // The local iterations (and so the type decision) check the pairs of either
  // joint; the all-pairs iterations only those of a prismatic one. Measured
  // over four takes of the catalog: checked all through, a revolute joint's
  // states ended 5-9 deg off on two takes (oven_door_above, lid_toybox);
  // checked for a prismatic joint only, the type decision lost
  // oven_door_above (no segmentation) on two takes.
  const auto seen_under = [](const align::JointEstimate& start) {
    return start.joint.type == geometry::JointType::kPrismatic ? &start : nullptr;
  };
  const align::JointEstimate* pairs_seen_under = seen_under(hand_joint);
  // What the winning joint's alignment started from (the segmentation may start over from it).
  const align::JointEstimate* alignment_start = &hand_joint;
  // An ambiguous type is decided once both joints are through the schedule's
  // local iterations (pairs with the reference and adjacent frames); only the
  // winner goes on to the all-pairs iterations, which cost the most.
  const int outer = settings_.icp.outer_iterations;
  const int decide_at =
      settings_.icp.local_iterations > 0 ? std::min(settings_.icp.local_iterations, outer) : outer;
  align::IcpReport report;
  align::continue_alignment(frame_span, joint, settings_.icp, pairs_, 0, decide_at, report, &hand_joint, parallel_);
  result.type_confidence = track.type_confidence;
  bool every_frame_masked = true;
  for (int f = 0; f < used_count; ++f) {
    every_frame_masked = every_frame_masked && slots_[static_cast<size_t>(used[static_cast<size_t>(f)])].mask_given;
  }
  geometry::Joint other;
  if (depth_checks_type(track.joint.type, track.type_confidence, every_frame_masked, settings_.type_check) &&
      alternative_joint(track, fit_points_.data(), n_hand, other)) {
    // fit_states_ is free scratch now: reuse it for the other joint's states.
    fit::initial_states(fit_points_.data(), n_hand, other, fit_states_.data());
    align::JointEstimate other_joint = initial_estimate(other, fit_states_.data());
    other_start = other_joint;
    align::IcpReport other_report;
    align::continue_alignment(frame_span, other_joint, settings_.icp, pairs_, 0, decide_at, other_report,
                              &other_start, parallel_);
    const auto mean_cost = [](const align::IcpReport& r) {
      return r.pair_count > 0 ? r.final_cost / static_cast<double>(r.pair_count) : 1e300;
    };
    result.iterations += static_cast<uint32_t>(other_report.lm_iterations);
    // Revolute can mimic prismatic with a far axis: it wins only when its
    // radius is that of real furniture and it explains the depth clearly better.
    const Eigen::Vector3d hand0 = frames[1].hand_m.cast<double>();
    const auto plausible = [&](const align::JointEstimate& e) {
      if (e.joint.type != geometry::JointType::kRevolute) return true;
      const Eigen::Vector3d offset = hand0 - e.joint.point;
      const double radius = (offset - offset.dot(e.joint.direction) * e.joint.direction).norm();
      return radius >= settings_.revolute_min_radius_m && radius <= settings_.revolute_max_radius_m;
    };
    const bool other_is_revolute = other_joint.joint.type == geometry::JointType::kRevolute;
    const align::JointEstimate& revolute = other_is_revolute ? other_joint : joint;
    const align::IcpReport& revolute_report = other_is_revolute ? other_report : report;
    const align::IcpReport& prismatic_report = other_is_revolute ? report : other_report;
    const bool revolute_wins = plausible(revolute) && revolute_report.pair_count > 0 &&
                               mean_cost(revolute_report) <
                                   settings_.type_revolute_cost_ratio * mean_cost(prismatic_report);
    if (revolute_wins == other_is_revolute) {
      joint = other_joint;
      report = other_report;
      pairs_seen_under = seen_under(other_start);
      alignment_start = &other_start;
      result.type_confidence = 0.5 + 0.5 * (1.0 - track.type_confidence);  // overruled
    }
  }
  align::continue_alignment(frame_span, joint, settings_.icp, pairs_, decide_at, outer, report, pairs_seen_under, parallel_);
  result.iterations += static_cast<uint32_t>(report.lm_iterations);
  result.timing.alignment_ms = elapsed_ms(clock_, stage_start);
  if (report.pair_count == 0) return ARTSEG_ERR_NOT_CONVERGED;

  // Stage 5: segmentation, then stage 6: two refinement rounds.
  const Span<const cloud::FrameCloud* const> cloud_span(clouds.data(), static_cast<size_t>(frame_count));
  stage_start = clock_.now();
  size_t segmented = segment_or_start_over(
      joint, *alignment_start, settings_.segment_start_over,
      [&](const align::JointEstimate& e) { return segment_pass(settings_.candidates_first, e, cloud_span); });
  result.timing.segmentation_ms += elapsed_ms(clock_, stage_start);
  std::array<refine::FrameHand, align::kMaxAlignFrames> hands{};
  for (int f = 1; f < frame_count; ++f) {
    const Slot& slot = slots_[static_cast<size_t>(used[static_cast<size_t>(f - 1)])];
    refine::FrameHand& h = hands[static_cast<size_t>(f)];
    h.detected = slot.hand.detected;
    for (int l = 0; l < track::kHandKeypoints; ++l) {
      const auto li = static_cast<size_t>(l);
      h.keypoints_m[li] = slot.hand.keypoints_m[li].cast<float>();
      h.confidence[li] = slot.hand.valid[li] ? slot.hand.confidence[li] : 0.0f;
    }
  }
  solve::LmResult last_lm = report.last;
  for (int round = 0; round < settings_.refine_rounds && segmented > 0; ++round) {
    stage_start = clock_.now();
    // At most refine_max_points segmented points, evenly thinned.
    const size_t n = background_cloud_.count;
    const size_t stride = (segmented + settings_.config.refine_max_points - 1) / settings_.config.refine_max_points;
    size_t seen = 0;
    for (size_t k = 0; k < n; ++k) {
      refine_flags_[k] = (part_flags_[k] != 0 && (seen++ % std::max<size_t>(stride, 1)) == 0) ? 1 : 0;
    }
    // What each frame measured: the revolute refinement checks and pairs with it.
    std::array<segment::FrameImage, align::kMaxAlignFrames> images{};
    frame_images(joint, Span<segment::FrameImage>(images.data(), images.size()));
    const segment::Visibility views{&camera_,
                                    Span<const segment::FrameImage>(images.data(), static_cast<size_t>(frame_count))};
    const align::IcpReport refined = refine::refine_joint(
        cloud_span, Span<const uint8_t>(refine_flags_.data(), n),
        Span<const refine::FrameHand>(hands.data(), static_cast<size_t>(frame_count)), settings_.refine, joint,
        pairs_, views, parallel_);
    result.iterations += static_cast<uint32_t>(refined.lm_iterations);
    if (refined.pair_count > 0) {
      last_lm = refined.last;
      report = refined;
    }
    result.timing.refinement_ms += elapsed_ms(clock_, stage_start);
    stage_start = clock_.now();
    segmented = segment_pass(settings_.candidates, joint, cloud_span);
    result.timing.segmentation_ms += elapsed_ms(clock_, stage_start);
  }
  if (segmented == 0) return ARTSEG_ERR_NO_SEGMENTATION;
  {
    // The part's surface that turned away from the camera: grown over what it left.
    stage_start = clock_.now();
    std::array<segment::FrameImage, align::kMaxAlignFrames> images{};
    frame_images(joint, Span<segment::FrameImage>(images.data(), images.size()));
    const segment::Visibility visibility{&camera_, Span<const segment::FrameImage>(
                                                       images.data(), static_cast<size_t>(frame_count))};
    segmented += segment::grow_over_vacated(background_cloud_, joint, visibility, settings_.cloud.labels,
                                            settings_.clusters, settings_.grow, segment_min_state(joint),
                                            segment::ClusterScratch{cluster_of_, cluster_queue_},
                                            part_flags_.first(background_cloud_.count));
    segmented += segment::grow_along_axis(background_cloud_, joint, settings_.clusters, settings_.axis_band,
                                          segment::ClusterScratch{cluster_of_, cluster_queue_},
                                          part_flags_.first(background_cloud_.count));
    segmented += segment::grow_consistent_with_motion(
        cloud_span, joint, visibility, settings_.cloud.labels, settings_.clusters, settings_.consistent,
        segment_min_state(joint), segment::ClusterScratch{cluster_of_, cluster_queue_},
        part_flags_.first(background_cloud_.count));
    result.timing.segmentation_ms += elapsed_ms(clock_, stage_start);
  }

  // Stage 7: the result.
  const geometry::Joint& j = joint.joint;
  result.type = to_c_type(j.type);
  for (int a = 0; a < 3; ++a) {
    result.axis_direction[a] = j.direction[a];
    result.axis_point[a] = j.type == geometry::JointType::kRevolute ? j.point[a] : 0.0;
  }
  result.residual_m = report.pair_count > 0
                          ? std::sqrt(2.0 * report.final_cost / static_cast<double>(report.pair_count))
                          : 0.0;
  uncertainty(last_lm, j.type, result);
  // No result from a non-finite cost, axis or state (a numerical failure the
  // config's ranges do not rule out): the alignment did not converge.
  bool finite = std::isfinite(result.residual_m) && std::isfinite(result.direction_uncertainty_deg) &&
                std::isfinite(result.point_uncertainty_m) && std::isfinite(result.type_confidence);
  for (int a = 0; a < 3; ++a) finite = finite && std::isfinite(result.axis_direction[a]) && std::isfinite(result.axis_point[a]);
  for (int f = 1; f < joint.frame_count; ++f) finite = finite && std::isfinite(joint.states_m_or_rad[static_cast<size_t>(f)]);
  if (!finite) return ARTSEG_ERR_NOT_CONVERGED;
  result.frames_used = static_cast<uint32_t>(used_count);
  for (int f = 0; f < used_count; ++f) {
    result.frames_used_index[f] = slots_[static_cast<size_t>(used[static_cast<size_t>(f)])].frame_index;
  }
  result.segmented_points = segmented;
  solution_.valid = true;
  solution_.joint = joint;
  solution_.part_box = segment::part_bounds(background_cloud_, part_flags_.first(background_cloud_.count),
                                            static_cast<float>(settings_.candidates.tau_m));
  {
    // The part at the background's own pixels, on the used frames' evidence
    // (the segmentation's last step: its time is the segmentation's).
    stage_start = clock_.now();
    std::array<segment::FrameImage, align::kMaxAlignFrames> images{};
    frame_images(joint, Span<segment::FrameImage>(images.data(), images.size()));
    const segment::Visibility visibility{&camera_, Span<const segment::FrameImage>(
                                                       images.data(), static_cast<size_t>(frame_count))};
    segment::reference_part_pixels(view_of(background_depth_.data(), static_cast<size_t>(camera_.width)), rays_,
                                   settings_.cloud.labels, background_cloud_,
                                   part_flags_.first(background_cloud_.count), solution_.part_box,
                                   static_cast<float>(settings_.candidates.tau_m), settings_.part_mask, joint,
                                   visibility, segment_min_state(joint), reference_part_,
                                   reference_judged_);
    result.timing.segmentation_ms += elapsed_ms(clock_, stage_start);
  }
  fill_states(joint);
  // The range of the states of the pushed frames (fill_states gave each one).
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (size_t k = 0; k < record_count_; ++k) {
    if (!records_[k].state_valid) continue;
    low = std::min(low, records_[k].state);
    high = std::max(high, records_[k].state);
  }
  if (!(low <= high)) low = high = 0.0;
  result.range[0] = low;
  result.range[1] = high;
  return ARTSEG_OK;
}

void Estimator::fill_states(const align::JointEstimate& joint) {
  // Buffered frames: their aligned state.
  for (size_t k = 0; k < record_count_; ++k) {
    FrameRecord& record = records_[k];
    record.state_valid = false;
    for (int f = 1; f < joint.frame_count; ++f) {
      const Slot& slot = slots_[static_cast<size_t>(solution_.align_slot[static_cast<size_t>(f)])];
      if (slot.frame_index == record.frame_index) {
        record.state = joint.states_m_or_rad[static_cast<size_t>(f)];
        record.state_valid = true;
      }
    }
  }
  // Outside the buffered span (none after the newest frame, which is always
  // buffered, unless its hand was lost): the nearest buffered state plus the
  // state that maps the nearest buffered hand onto the frame's hand.
  const auto from_hand = [&](const FrameRecord& anchor, FrameRecord& record) {
    record.state = anchor.state;
    if (anchor.hand_detected && record.hand_detected) {
      const Vec3 pair[2] = {anchor.hand_m.cast<double>(), record.hand_m.cast<double>()};
      double states[2] = {0.0, 0.0};
      fit::initial_states(pair, 2, joint.joint, states);
      record.state += states[1];
    }
    record.state_valid = true;
  };
  // Between two buffered frames: interpolated in time. The hand alone is a
  // poor measure of the state (keypoints hidden behind the handle take the
  // part's depth, the wrist the arm's), the motion between buffered frames is smooth.
  size_t previous = record_count_;  // the last buffered record seen
  for (size_t k = 0; k < record_count_; ++k) {
    if (!records_[k].state_valid) continue;
    if (previous == record_count_) {
      for (size_t i = 0; i < k; ++i) from_hand(records_[k], records_[i]);
    } else {
      const FrameRecord& a = records_[previous];
      const FrameRecord& b = records_[k];
      const auto span = static_cast<double>(b.frame_index - a.frame_index);
      for (size_t i = previous + 1; i < k; ++i) {
        const double t = static_cast<double>(records_[i].frame_index - a.frame_index) / span;
        records_[i].state = (1.0 - t) * a.state + t * b.state;
        records_[i].state_valid = true;
      }
    }
    previous = k;
  }
  if (previous == record_count_) return;  // nothing buffered: cannot happen after a solution
  for (size_t i = previous + 1; i < record_count_; ++i) from_hand(records_[previous], records_[i]);
}

artseg_status Estimator::frame_state(size_t frame_index, double& state) const {
  if (!solution_.valid) return ARTSEG_ERR_WRONG_CALL_ORDER;
  if (frame_index >= static_cast<size_t>(frames_pushed_)) return ARTSEG_ERR_INVALID_ARGUMENT;
  const FrameRecord* record = find_record(static_cast<int64_t>(frame_index));
  if (record == nullptr) return ARTSEG_ERR_FRAME_NOT_BUFFERED;
  state = record->state;
  return ARTSEG_OK;
}

artseg_status Estimator::frame_mask(size_t frame_index, uint8_t* mask_out, size_t mask_stride) {
  if (!solution_.valid) return ARTSEG_ERR_WRONG_CALL_ORDER;
  if (frame_index >= static_cast<size_t>(frames_pushed_) ||
      !rows_fit(mask_stride, static_cast<size_t>(camera_.width), static_cast<size_t>(camera_.height), 1)) {
    return ARTSEG_ERR_INVALID_ARGUMENT;
  }
  for (const Slot& slot : slots_) {
    if (slot.frame_index != static_cast<int64_t>(frame_index)) continue;
    double state = 0.0;
    const artseg_status status = frame_state(frame_index, state);
    if (status != ARTSEG_OK) return status;
    unpack_person(slot, person_scratch_);
    return mask_from_depth(slot.depth.data(), static_cast<size_t>(camera_.width),
                           slot.has_person_mask ? person_scratch_.data() : nullptr,
                           static_cast<size_t>(camera_.width), state, mask_out, mask_stride);
  }
  return ARTSEG_ERR_FRAME_NOT_BUFFERED;
}

artseg_status Estimator::mask_from_depth(const uint16_t* depth, size_t stride_px, const uint8_t* person_mask,
                                         size_t mask_stride, double state, uint8_t* mask_out, size_t out_stride) {
  if (!solution_.valid) return ARTSEG_ERR_WRONG_CALL_ORDER;
  const auto width = static_cast<size_t>(camera_.width);
  const auto height = static_cast<size_t>(camera_.height);
  if (!rows_fit(stride_px, width, height, sizeof(uint16_t)) || !rows_fit(out_stride, width, height, 1) ||
      (person_mask != nullptr && !rows_fit(mask_stride, width, height, 1))) {
    return ARTSEG_ERR_INVALID_ARGUMENT;
  }
  const cloud::DepthView view = view_of(depth, stride_px);
  const cloud::DepthView background = view_of(background_depth_.data(), static_cast<size_t>(camera_.width));
  cloud::label_pixels(view, background, cloud::MaskView{person_mask, camera_.width, camera_.height, mask_stride},
                      depth_table_, settings_.cloud.labels, pixel_scratch_, labels_, &background_blocks_);
  // The state the mask is drawn at: the reported one, or one the frame's
  // depth agrees with clearly better (mask_state.hpp).
  const Span<const cloud::PixelLabel> labels(labels_.data(), labels_.size());
  const Span<const uint8_t> part_flags = part_flags_.first(background_cloud_.count);
  const double mask_at = segment::mask_state(camera_, view, labels, settings_.cloud.labels, background_cloud_,
                                             part_flags, solution_.joint.joint, state, settings_.mask_state);
  const geometry::RigidMotion T_ref_frame = geometry::joint_motion(solution_.joint.joint, -mask_at);
  // The mask is computed densely into pixel_scratch_, then copied with the caller's stride.
  const segment::ReferencePixels reference_pixels{&camera_, background, reference_part_, reference_judged_};
  segment::part_mask(view, depth_table_, Span<const cloud::PixelLabel>(labels_.data(), labels_.size()), rays_,
                     settings_.cloud.labels, background_cloud_, part_flags_.first(background_cloud_.count),
                     solution_.part_box, T_ref_frame, static_cast<float>(settings_.candidates.tau_m),
                     settings_.part_mask, pixel_scratch_, &reference_pixels);
  segment::take_swept_interior(view, labels, rays_, settings_.cloud.labels, background_cloud_, part_flags,
                               solution_.part_box, solution_.joint.joint, settings_.swept_interior, pixel_scratch_);
  segment::grow_mask_over_surface(view, labels, rays_, settings_.cloud.labels, background_cloud_, part_flags,
                                  solution_.part_box, T_ref_frame, static_cast<float>(settings_.candidates.tau_m),
                                  settings_.part_mask, settings_.surface_growth, pixel_scratch_, background);
  segment::grow_mask_over_hidden(view, Span<const cloud::PixelLabel>(labels_.data(), labels_.size()), rays_,
                                 settings_.cloud.labels, camera_, background, T_ref_frame, settings_.hidden_growth,
                                 pixel_scratch_);
  const cloud::MaskView person{person_mask, camera_.width, camera_.height, mask_stride};
  segment::fill_unmeasured_part(camera_, view, person, settings_.cloud.labels, background_cloud_, part_flags,
                                T_ref_frame.inverse(), settings_.projected_fill, pixel_scratch_);
  const auto w = static_cast<size_t>(camera_.width);
  for (int v = 0; v < camera_.height; ++v) {
    std::memcpy(mask_out + static_cast<size_t>(v) * out_stride, pixel_scratch_.data() + static_cast<size_t>(v) * w, w);
  }
  return ARTSEG_OK;
}

}  // namespace artseg::pipeline
