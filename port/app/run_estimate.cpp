#include "app/run_estimate.hpp"

#include <memory>
#include <optional>

#include "app/estimator_memory.hpp"
#include "app/held_frames.hpp"
#include "app/posix_clock.hpp"
#include "io/io_error.hpp"
#include "io/openpose_keypoints.hpp"
#include "io/pinhole_camera.hpp"
#include "io/recording_reader.hpp"
#include "threads/thread_pool.hpp"

namespace artseg::app {
namespace {

struct EstimatorDeleter {
  void operator()(artseg_estimator* e) const { artseg_destroy(e); }
};
using EstimatorPtr = std::unique_ptr<artseg_estimator, EstimatorDeleter>;

// The largest max_frame_records artseg_config_validate accepts.
constexpr size_t kMaxFrameRecords = 10000000;

io::EstimateResult failure(artseg_status status, const std::string& detail) {
  io::EstimateResult r;
  r.status = artseg_status_name(status);
  r.message = std::string(artseg_status_string(status)) + (detail.empty() ? "" : ": " + detail);
  return r;
}

std::optional<std::array<double, 2>> keypoint_centroid_px(const io::HandKeypoints* hand, double min_confidence) {
  if (hand == nullptr) return std::nullopt;
  double sum_u = 0.0, sum_v = 0.0;
  int count = 0;
  for (size_t k = 0; k < hand->uvc.size(); k += 3) {
    if (!(hand->uvc[k + 2] > 0.0f) || hand->uvc[k + 2] < min_confidence) continue;
    sum_u += hand->uvc[k];
    sum_v += hand->uvc[k + 1];
    ++count;
  }
  if (count == 0) return std::nullopt;
  return std::array<double, 2>{sum_u / count, sum_v / count};
}

void report(const EstimateOptions& options, const char* stage, size_t done, size_t total) {
  if (options.progress) options.progress(stage, done, total);
}

}  // namespace

EstimateRun run_estimate(const std::string& dir, const EstimateOptions& options) {
  EstimateRun run;
  // What the estimator takes of a frame: depth, keypoints and (unless left out) the person mask.
  io::FrameParts parts;
  parts.person_mask = options.use_person_masks;
  parts.color = false;
  parts.part_mask = false;
  const double start_s = monotonic_seconds(nullptr);
  const io::RecordingManifest manifest = io::read_manifest(dir);
  const artseg_camera_t camera = io::c_camera(manifest.camera, manifest.depth_unit_m);
  // The frame count is known up front: a record for every frame, so that
  // every frame gets its own state (a longer stream than max_frame_records
  // would have its records thinned, and thinned-out frames no state).
  artseg_config_t config = options.config;
  const size_t frame_total = manifest.frame_indices.size();
  if (config.max_frame_records < frame_total && frame_total <= kMaxFrameRecords) {
    config.max_frame_records = static_cast<uint32_t>(frame_total);
  }
  // Made before the estimator, so that it outlives it.
  std::unique_ptr<threads::ThreadPool> pool;
  if (options.threads > 1) pool = std::make_unique<threads::ThreadPool>(options.threads);
  // The estimator's memory (made before it, so that it outlives it).
  const EstimatorMemory memory(artseg_memory_required(&config, &camera));
  artseg_estimator* raw = nullptr;
  const artseg_status created = artseg_create(&config, &camera, memory.data(), memory.size(), &raw);
  if (created != ARTSEG_OK) {
    run.result = failure(created, "creating the estimator for this camera and config");
    return run;
  }
  EstimatorPtr estimator(raw);
  artseg_set_clock(estimator.get(), &monotonic_seconds, nullptr);
  if (pool != nullptr) {
    const artseg_status set =
        artseg_set_parallel_for(estimator.get(), &threads::ThreadPool::parallel_for, pool.get(), pool->threads());
    if (set != ARTSEG_OK) {
      run.result = failure(set, "setting the thread pool");
      return run;
    }
  }

  report(options, "reading background", 1, 1);
  const io::DepthImage background = io::read_background_depth(dir, manifest);
  artseg_status status =
      artseg_set_background(estimator.get(), background.counts.data(), static_cast<size_t>(background.width));
  if (status != ARTSEG_OK) {
    run.result = failure(status, "background_depth.png");
    return run;
  }
  const size_t frame_count = manifest.frame_indices.size();
  run.hand_track_px.reserve(frame_count);
  HeldFrames held(options.compute_masks ? frame_count : 0, options.held_frame_bytes, background.width,
                  background.height, options.use_person_masks);
  for (size_t k = 0; k < frame_count; ++k) {
    const io::Frame frame = io::read_frame(dir, manifest, manifest.frame_indices[k], parts);
    report(options, "reading frames", k + 1, frame_count);
    const io::HandKeypoints* hand = io::choose_hand(frame, manifest.hand);
    run.hand_track_px.push_back(keypoint_centroid_px(hand, options.config.keypoint_min_confidence));
    const bool with_mask = options.use_person_masks && frame.person_mask.has_value();
    status = artseg_push_frame(estimator.get(), frame.depth.counts.data(), static_cast<size_t>(frame.depth.width),
                               hand != nullptr ? hand->uvc.data() : nullptr,
                               with_mask ? frame.person_mask->values.data() : nullptr,
                               with_mask ? static_cast<size_t>(frame.person_mask->width) : 0,
                               static_cast<double>(k));
    if (status != ARTSEG_OK) {
      run.result = failure(status, "frame " + std::to_string(manifest.frame_indices[k]));
      return run;
    }
    if (options.compute_masks) held.hold(k, frame.depth, with_mask ? &*frame.person_mask : nullptr);
  }
  report(options, "estimating", 1, 1);
  status = artseg_estimate(estimator.get(), &run.c_result);
  if (status != ARTSEG_OK) {
    run.result = failure(status, "");
    run.wall_ms = 1e3 * (monotonic_seconds(nullptr) - start_s);
    return run;
  }
  io::EstimateResult& r = run.result;
  const artseg_result_t& c = run.c_result;
  r.status = "ok";
  r.type = artseg_joint_type_name(c.type);
  for (size_t a = 0; a < 3; ++a) {
    r.axis_direction[a] = c.axis_direction[a];
    r.axis_point[a] = c.axis_point[a];
  }
  r.range = {c.range[0], c.range[1]};
  for (uint32_t f = 0; f < c.frames_used; ++f) {
    r.frames_used.push_back(manifest.frame_indices[static_cast<size_t>(c.frames_used_index[f])]);
  }
  r.uncertainty.direction_deg = c.direction_uncertainty_deg;
  r.uncertainty.point_m = c.point_uncertainty_m;
  r.frame_indices = manifest.frame_indices;
  for (size_t k = 0; k < frame_count; ++k) {
    double state = 0.0;
    status = artseg_frame_state(estimator.get(), k, &state);
    if (status != ARTSEG_OK) {  // never a made-up state
      run.result = failure(status, "state of frame " + std::to_string(manifest.frame_indices[k]));
      return run;
    }
    r.states.push_back(state);
  }
  if (options.compute_masks) {
    const auto w = static_cast<size_t>(camera.width);
    std::vector<uint8_t> person_values;
    for (size_t k = 0; k < frame_count; ++k) {
      report(options, "computing masks", k + 1, frame_count);
      io::MaskImage mask;
      mask.width = static_cast<int>(camera.width);
      mask.height = static_cast<int>(camera.height);
      mask.values.assign(w * camera.height, 0);
      status = artseg_frame_mask(estimator.get(), k, mask.values.data(), w);
      if (status == ARTSEG_ERR_FRAME_NOT_BUFFERED) {
        // Hand the frame in again: as decoded when it was pushed if it is
        // held, else (beyond the budget) read from its files again.
        std::optional<io::Frame> read_again;
        const uint16_t* depth = nullptr;
        const uint8_t* person = nullptr;
        if (held.held(k)) {
          depth = held.depth_counts(k);
          if (held.has_person_mask(k)) {
            held.person_mask(k, person_values);
            person = person_values.data();
          }
        } else {
          read_again = io::read_frame(dir, manifest, manifest.frame_indices[k], parts);
          depth = read_again->depth.counts.data();
          if (options.use_person_masks && read_again->person_mask.has_value()) {
            person = read_again->person_mask->values.data();
          }
        }
        status = artseg_mask_from_depth(estimator.get(), depth, w, person, w, r.states[k], mask.values.data(), w);
      }
      held.release(k);
      if (status != ARTSEG_OK) {
        run.result = failure(status, "mask of frame " + std::to_string(manifest.frame_indices[k]));
        return run;
      }
      r.masks.push_back(std::move(mask));
    }
  }
  run.wall_ms = 1e3 * (monotonic_seconds(nullptr) - start_s);
  r.timing_ms["total"] = run.wall_ms;
  r.timing_ms["push"] = c.timing.push_total_ms;
  r.timing_ms["push_labels"] = c.timing.push_labels_ms;
  r.timing_ms["push_cloud"] = c.timing.push_cloud_ms;
  r.timing_ms["estimate"] = c.timing.estimate_total_ms;
  r.timing_ms["initial_fit"] = c.timing.initial_fit_ms;
  r.timing_ms["alignment"] = c.timing.alignment_ms;
  r.timing_ms["segmentation"] = c.timing.segmentation_ms;
  r.timing_ms["refinement"] = c.timing.refinement_ms;
  return run;
}

}  // namespace artseg::app
