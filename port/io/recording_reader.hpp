// Reading an artseg-recording/1 folder (shared/design/RECORDING_FORMAT.md).
// Streaming: read_manifest() checks the folder and lists the frames without
// reading any image; read_frame() reads one frame, so memory stays bounded on
// long recordings. Every function throws IoError naming the file and the problem;
// nothing half-read is ever returned.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/recording.hpp"

namespace artseg::io {

// Which files a frame has besides its required depth and keypoints.
struct FrameFiles {
  int index = 0;
  bool has_person_mask = false;
  bool has_color = false;
  bool has_part_mask = false;
};

// recording.json plus what the folder holds.
struct RecordingManifest {
  CameraModel camera;
  double depth_unit_m = 0.001;
  std::string hand = "right";  // "right" | "left"
  std::optional<double> frame_rate_hz;
  std::optional<std::string> sensor;
  std::vector<int> frame_indices;  // sorted ascending, one per frame in frames/
  std::vector<FrameFiles> frames;  // parallel to frame_indices
  bool has_background_color = false;
  bool has_ground_truth = false;
};

// Reads recording.json and lists frames/. IoError for a missing folder or
// manifest, a wrong or missing "format", missing/mistyped members, an invalid
// camera, no frames, or a frame without its depth or keypoint file.
RecordingManifest read_manifest(const std::string& dir);
// The manifest members only, from the text of a recording.json (no folder scan).
RecordingManifest parse_manifest_text(const std::string& text, const std::string& source);

DepthImage read_background_depth(const std::string& dir, const RecordingManifest& manifest);
std::optional<ColorImage> read_background_color(const std::string& dir,
                                                const RecordingManifest& manifest);
// Which of a frame's optional images read_frame() reads (the depth image and the
// keypoints always): the estimate needs neither the colour nor the ground truth,
// and a colour PNG takes longer to decode than the depth.
struct FrameParts {
  bool person_mask = true;
  bool color = true;
  bool part_mask = true;
};
// One frame by its file index (which must be in manifest.frame_indices); the
// optional images left out of `parts` stay nullopt and are not opened.
Frame read_frame(const std::string& dir, const RecordingManifest& manifest, int index, const FrameParts& parts = {});
// nullopt if the recording has no ground_truth.json; its states must be one per frame.
std::optional<GroundTruth> read_ground_truth(const std::string& dir, const RecordingManifest& manifest);
GroundTruth parse_ground_truth_text(const std::string& text, const std::string& source,
                                    size_t frame_count);

// Everything at once (all frames in memory).
Recording read_recording(const std::string& dir);

}  // namespace artseg::io
