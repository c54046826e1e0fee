#include "eval/hand_baseline.hpp"

#include <algorithm>
#include <chrono>
#include <vector>

#include "artseg/artseg.h"
#include "cloud/image_view.hpp"
#include "geometry/camera.hpp"
#include "io/openpose_keypoints.hpp"
#include "io/pinhole_camera.hpp"
#include "io/recording_reader.hpp"
#include "track/hand_track.hpp"

namespace artseg::eval {

io::EstimateResult run_hand_baseline(const std::string& dir, const HandBaselineOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const io::RecordingManifest manifest = io::read_manifest(dir);
  const geometry::PinholeCamera camera = io::pinhole_camera(manifest.camera);
  const track::HandTrackSettings settings;
  const size_t frame_count = manifest.frame_indices.size();

  std::vector<double> points_xyz;       // the detected centroids, in time order
  std::vector<size_t> point_of_frame;   // frame k -> its point, or frame_count when none
  for (size_t k = 0; k < frame_count; ++k) {
    point_of_frame.push_back(frame_count);
    const io::Frame frame = io::read_frame(dir, manifest, manifest.frame_indices[k]);
    const io::HandKeypoints* hand = io::choose_hand(frame, manifest.hand);
    if (hand == nullptr) continue;
    cloud::DepthView depth;
    depth.counts = frame.depth.counts.data();
    depth.width = frame.depth.width;
    depth.height = frame.depth.height;
    depth.stride = static_cast<size_t>(frame.depth.width);
    depth.unit_m = manifest.depth_unit_m;
    cloud::MaskView person;
    if (options.use_person_masks && frame.person_mask) {
      person.values = frame.person_mask->values.data();
      person.width = frame.person_mask->width;
      person.height = frame.person_mask->height;
      person.stride = static_cast<size_t>(frame.person_mask->width);
    }
    const track::HandObservation observation = track::observe_hand(depth, camera, hand->uvc.data(), person, settings);
    if (!observation.detected) continue;
    point_of_frame[k] = points_xyz.size() / 3;
    for (Eigen::Index a = 0; a < 3; ++a) points_xyz.push_back(observation.centroid_m[a]);
  }

  io::EstimateResult result;
  result.frame_indices = manifest.frame_indices;
  const size_t point_count = points_xyz.size() / 3;
  std::vector<double> point_states(point_count, 0.0);
  artseg_config_t config;
  artseg_config_default(&config);
  artseg_track_fit_t fit{};
  const artseg_status status =
      artseg_fit_track(&config, points_xyz.data(), point_count, point_states.data(), &fit);
  const auto stop = std::chrono::steady_clock::now();
  result.timing_ms["total"] = std::chrono::duration<double, std::milli>(stop - start).count();
  if (status != ARTSEG_OK) {
    result.status = artseg_status_name(status);
    result.message = std::string(artseg_status_string(status)) + ": hand trajectory of " +
                     std::to_string(point_count) + " points";
    result.frame_indices.clear();
    return result;
  }
  result.status = "ok";
  result.type = artseg_joint_type_name(fit.type);
  for (size_t a = 0; a < 3; ++a) {
    result.axis_direction[a] = fit.axis_direction[a];
    result.axis_point[a] = fit.axis_point[a];
  }
  double state = 0.0;
  for (size_t k = 0; k < frame_count; ++k) {
    if (point_of_frame[k] < point_count) {
      state = point_states[point_of_frame[k]];
      result.frames_used.push_back(manifest.frame_indices[k]);
    }
    result.states.push_back(state);
  }
  result.range = {result.states.front(), result.states.front()};
  for (const double s : result.states) {
    result.range[0] = std::min(result.range[0], s);
    result.range[1] = std::max(result.range[1], s);
  }
  return result;
}

}  // namespace artseg::eval
