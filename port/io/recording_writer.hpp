// Writing an artseg-recording/1 folder (shared/design/RECORDING_FORMAT.md).
// Every file is written atomically (temporary name + rename). write_recording()
// writes recording.json last, so a folder whose writing was interrupted has no
// manifest and every reader refuses it. Throws IoError naming the file.
#pragma once

#include <string>

#include "io/recording.hpp"

namespace artseg::io {

// Checks the recording against the format before anything is written: images
// the size of the camera, frame indices strictly increasing in [0, 999999],
// ground-truth states one per frame, hand "right"/"left". IoError naming `dir`.
void validate_recording(const std::string& dir, const Recording& recording);

// The whole recording. An existing recording in `dir` is replaced: its
// manifest is removed first and frame files of frames not in `recording` are deleted.
void write_recording(const std::string& dir, const Recording& recording);

// Parts (write_recording calls these). `dir` is the recording folder.
void write_manifest(const std::string& dir, const Recording& recording);
std::string format_manifest(const Recording& recording);
void write_background(const std::string& dir, const Recording& recording);
// frames/NNNNNN_depth.png, _keypoints.json and the optional images present in `frame`
// (frames/ is created if missing).
void write_frame(const std::string& dir, const Frame& frame);
void write_ground_truth(const std::string& dir, const GroundTruth& truth);
std::string format_ground_truth(const GroundTruth& truth);

}  // namespace artseg::io
