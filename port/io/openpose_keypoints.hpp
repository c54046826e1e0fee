// OpenPose `--write_json` keypoint files (one per frame): the hands of every
// person in the image. Only hand_left_keypoints_2d / hand_right_keypoints_2d
// are read; every other member (pose, face, 3D arrays, ids) is ignored.
#pragma once

#include <string>
#include <vector>

#include "io/recording.hpp"

namespace artseg::io {

inline constexpr const char* kOpenPoseHandLeftKey = "hand_left_keypoints_2d";
inline constexpr const char* kOpenPoseHandRightKey = "hand_right_keypoints_2d";
inline constexpr size_t kHandKeypointValues = 3 * static_cast<size_t>(kHandKeypointCount);  // 63

// Parses the text of one keypoint file; `source` names it in errors.
// - "people" must be an array (it may be empty: nobody detected);
// - a hand array that is absent, null or empty ([] is what OpenPose writes when
//   hand detection is off) is nullopt; an all-zero array is kept (confidence 0 =
//   not detected);
// - otherwise it must hold exactly 63 finite numbers (x, y, confidence) x 21.
// IoError naming the source, the person and the member otherwise.
std::vector<PersonKeypoints> parse_openpose_keypoints(const std::string& text,
                                                      const std::string& source);
std::vector<PersonKeypoints> read_openpose_keypoints(const std::string& path);

// The text OpenPose would write for these people (version 1.3; an absent hand is []).
// IoError naming `source` for a NaN or infinite value (JSON cannot hold it).
std::string format_openpose_keypoints(const std::vector<PersonKeypoints>& people,
                                      const std::string& source = "keypoints");

// The chosen hand ("right" | "left") of the person whose hand has the highest
// summed confidence; nullptr if no person has that hand with confidence > 0.
// The pointer is into `people` / `frame`. std::invalid_argument for another hand name.
const HandKeypoints* choose_hand(const std::vector<PersonKeypoints>& people, const std::string& hand);
const HandKeypoints* choose_hand(const Frame& frame, const std::string& hand);

}  // namespace artseg::io
