// File names of artseg-recording/1 and artseg-result/1, in one place.
#pragma once

#include <optional>
#include <string>

namespace artseg::io {

inline constexpr const char* kManifestFile = "recording.json";
inline constexpr const char* kBackgroundDepthFile = "background_depth.png";
inline constexpr const char* kBackgroundColorFile = "background_color.png";
inline constexpr const char* kGroundTruthFile = "ground_truth.json";
inline constexpr const char* kFramesFolder = "frames";
inline constexpr const char* kResultFile = "result.json";
inline constexpr const char* kMasksFolder = "masks";
inline constexpr int kMaxFrameIndex = 999999;  // six digits
// | |direction| - 1 | accepted for a ground-truth direction (reader and writer).
inline constexpr double kUnitDirectionTolerance = 1e-3;

// The kinds of per-frame files, with their suffix ("_depth.png", ...).
enum class FrameFileKind { kDepth, kKeypoints, kPerson, kColor, kPart };
const char* frame_file_suffix(FrameFileKind kind);

// "a/b" with one slash between.
std::string join_path(const std::string& dir, const std::string& name);
// "000042" (IoError-free: the caller checks 0 <= index <= kMaxFrameIndex).
std::string frame_stem(int index);
// "<dir>/frames/000042_depth.png" etc.
std::string frame_file(const std::string& dir, int index, FrameFileKind kind);
// "<dir>/masks/000042_part.png"
std::string result_mask_file(const std::string& dir, int index);

// A file name "NNNNNN<suffix>" of that kind: its index; nullopt for any other name.
std::optional<int> parse_frame_file_name(const std::string& name, FrameFileKind kind);

}  // namespace artseg::io
