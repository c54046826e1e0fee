// A recording on disk -> the estimator (C API) -> an artseg-result/1 in memory.
// Frames are read one at a time; the mask stage gets the frames the estimator
// no longer buffers from what was decoded when they were pushed (HeldFrames,
// within held_frame_bytes), and reads again only those beyond that budget, so
// memory stays bounded however long the recording is.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>

#include "artseg/artseg.h"
#include "io/result.hpp"

namespace artseg::app {

struct EstimateOptions {
  artseg_config_t config{};        // artseg_config_default() unless changed
  bool use_person_masks = true;    // false: ignore the recording's person masks
  bool compute_masks = true;       // false: states only (no masks in the result)
  // The most the decoded frames kept for the mask stage may take (depth and
  // person-mask bits): 16 MiB holds 36 Kinect v2 frames (461 KB each), 21 Azure ones.
  size_t held_frame_bytes = size_t{16} << 20;
  // Threads for the estimator's nearest-neighbour searches (artseg_set_parallel_for
  // through a threads::ThreadPool); 1: the calling thread only. Same output for any count.
  uint32_t threads = 1;
  // Progress: called with a stage name and (done, total) counts: "reading
  // background", "reading frames" (k of N read), "estimating", "computing masks".
  std::function<void(const char* stage, size_t done, size_t total)> progress;
  EstimateOptions() { artseg_config_default(&config); }
};

struct EstimateRun {
  io::EstimateResult result;  // status "ok" or the failure's stable name + message
  artseg_result_t c_result{};  // the C API's result (valid when ok)
  double wall_ms = 0.0;        // reading + estimating + masks
  // The hand track for pictures: per frame (index order) the centroid, in
  // pixels, of the chosen hand's keypoints at or above the config's minimum
  // confidence; nullopt where the hand was not detected.
  std::vector<std::optional<std::array<double, 2>>> hand_track_px;
};

// IoError for unreadable or malformed recordings (before anything is
// estimated); estimator failures come back as a result with a status.
EstimateRun run_estimate(const std::string& recording_dir, const EstimateOptions& options);

}  // namespace artseg::app
