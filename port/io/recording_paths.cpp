#include "io/recording_paths.hpp"

#include <cstdio>

namespace artseg::io {

const char* frame_file_suffix(FrameFileKind kind) {
  switch (kind) {
    case FrameFileKind::kDepth: return "_depth.png";
    case FrameFileKind::kKeypoints: return "_keypoints.json";
    case FrameFileKind::kPerson: return "_person.png";
    case FrameFileKind::kColor: return "_color.png";
    case FrameFileKind::kPart: return "_part.png";
  }
  return "";
}

std::string join_path(const std::string& dir, const std::string& name) {
  if (dir.empty()) return name;
  if (dir.back() == '/') return dir + name;
  return dir + "/" + name;
}

std::string frame_stem(int index) {
  char stem[16];
  std::snprintf(stem, sizeof stem, "%06d", index);
  return stem;
}

std::string frame_file(const std::string& dir, int index, FrameFileKind kind) {
  return join_path(join_path(dir, kFramesFolder), frame_stem(index) + frame_file_suffix(kind));
}

std::string result_mask_file(const std::string& dir, int index) {
  return join_path(join_path(dir, kMasksFolder), frame_stem(index) + "_part.png");
}

std::optional<int> parse_frame_file_name(const std::string& name, FrameFileKind kind) {
  const std::string suffix = frame_file_suffix(kind);
  constexpr size_t kDigits = 6;
  if (name.size() != kDigits + suffix.size()) return std::nullopt;
  if (name.compare(kDigits, std::string::npos, suffix) != 0) return std::nullopt;
  int index = 0;
  for (size_t k = 0; k < kDigits; ++k) {
    const char c = name[k];
    if (c < '0' || c > '9') return std::nullopt;
    index = index * 10 + (c - '0');
  }
  return index;
}

}  // namespace artseg::io
