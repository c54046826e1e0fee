#include "io/recording_writer.hpp"

#include <cmath>
#include <filesystem>
#include <set>

#include "io/atomic_file.hpp"
#include "io/io_error.hpp"
#include "io/json_fields.hpp"
#include "io/openpose_keypoints.hpp"
#include "io/png_image.hpp"
#include "io/recording_paths.hpp"

namespace artseg::io {
namespace {

namespace fs = std::filesystem;

void require_frame_index(const std::string& dir, int index) {
  if (index < 0 || index > kMaxFrameIndex) {
    throw IoError(dir, "frame index " + std::to_string(index) + " is outside [0, 999999]");
  }
}

template <typename Image>
void require_camera_size(const std::string& dir, const std::string& what, const Image& image,
                         const CameraModel& camera) {
  if (image.width != camera.width || image.height != camera.height) {
    throw IoError(dir, what + " is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                           ", the camera is " + std::to_string(camera.width) + "x" +
                           std::to_string(camera.height));
  }
}

Json vec3_json(const std::array<double, 3>& v, const std::string& path, const std::string& what) {
  Json out = Json::array();
  for (double x : v) out.push_back(require_finite_for_writing(x, path, what));
  return out;
}

void remove_file_if_present(const std::string& path) {
  std::error_code ec;
  fs::remove(path, ec);
  if (ec) throw IoError(path, "cannot remove stale file: " + ec.message());
}

// Deletes frame files of indices not in `keep` from a previous recording in the folder.
void remove_stale_frames(const std::string& dir, const std::set<int>& keep) {
  const std::string frames_dir = join_path(dir, kFramesFolder);
  std::error_code ec;
  if (!fs::is_directory(frames_dir, ec)) return;
  constexpr FrameFileKind kKinds[] = {FrameFileKind::kDepth, FrameFileKind::kKeypoints,
                                      FrameFileKind::kPerson, FrameFileKind::kColor,
                                      FrameFileKind::kPart};
  std::vector<std::string> stale;
  for (fs::directory_iterator it(frames_dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    for (FrameFileKind kind : kKinds) {
      const std::optional<int> index = parse_frame_file_name(name, kind);
      if (index && keep.count(*index) == 0) stale.push_back(it->path().string());
    }
  }
  if (ec) throw IoError(frames_dir, "cannot list folder: " + ec.message());
  for (const std::string& path : stale) remove_file_if_present(path);
}

// Optional per-frame files that `frame` does not have, left from an older recording.
void remove_absent_optional_files(const std::string& dir, const Frame& frame) {
  if (!frame.person_mask) remove_file_if_present(frame_file(dir, frame.index, FrameFileKind::kPerson));
  if (!frame.color) remove_file_if_present(frame_file(dir, frame.index, FrameFileKind::kColor));
  if (!frame.part_mask) remove_file_if_present(frame_file(dir, frame.index, FrameFileKind::kPart));
}

// What the reader would refuse in ground_truth.json, refused before writing.
void validate_ground_truth(const std::string& dir, const GroundTruth& truth, size_t frame_count) {
  if (truth.type != "prismatic" && truth.type != "revolute") {
    throw IoError(dir, "ground truth type must be \"prismatic\" or \"revolute\", got \"" + truth.type + "\"");
  }
  if (truth.states.size() != frame_count) {
    throw IoError(dir, "ground truth has " + std::to_string(truth.states.size()) + " states for " +
                           std::to_string(frame_count) + " frames");
  }
  const std::array<double, 3>& d = truth.direction;
  const double norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!(std::fabs(norm - 1.0) <= kUnitDirectionTolerance)) {
    throw IoError(dir, "ground truth direction must be a unit vector, its norm is " + std::to_string(norm));
  }
  const std::string unit = truth.type == "prismatic" ? "m" : "rad";
  if (!truth.state_unit.empty() && truth.state_unit != unit) {
    throw IoError(dir, "ground truth states of a " + truth.type + " joint are in \"" + unit + "\", got \"" +
                           truth.state_unit + "\"");
  }
}

}  // namespace

void validate_recording(const std::string& dir, const Recording& recording) {
  const CameraModel& camera = recording.camera;
  if (camera.width <= 0 || camera.height <= 0) throw IoError(dir, "camera size must be positive");
  if (!(camera.fx > 0.0) || !(camera.fy > 0.0)) throw IoError(dir, "camera fx and fy must be positive");
  if (!(recording.depth_unit_m > 0.0)) throw IoError(dir, "depth_unit_m must be positive");
  if (recording.hand != "right" && recording.hand != "left") {
    throw IoError(dir, "hand must be \"right\" or \"left\", got \"" + recording.hand + "\"");
  }
  require_camera_size(dir, "background depth", recording.background_depth, camera);
  if (recording.background_color) require_camera_size(dir, "background colour", *recording.background_color, camera);
  int previous = -1;
  for (const Frame& frame : recording.frames) {
    require_frame_index(dir, frame.index);
    if (frame.index <= previous) {
      throw IoError(dir, "frame indices must increase strictly: " + std::to_string(frame.index) +
                             " follows " + std::to_string(previous));
    }
    previous = frame.index;
    const std::string name = "frame " + frame_stem(frame.index);
    require_camera_size(dir, name + " depth", frame.depth, camera);
    if (frame.person_mask) require_camera_size(dir, name + " person mask", *frame.person_mask, camera);
    if (frame.color) require_camera_size(dir, name + " colour", *frame.color, camera);
    if (frame.part_mask) require_camera_size(dir, name + " part mask", *frame.part_mask, camera);
  }
  if (recording.ground_truth) validate_ground_truth(dir, *recording.ground_truth, recording.frames.size());
}

std::string format_manifest(const Recording& recording) {
  const std::string where = kManifestFile;
  const CameraModel& camera = recording.camera;
  Json root;
  root["format"] = kRecordingFormat;
  Json camera_json;
  camera_json["width"] = camera.width;
  camera_json["height"] = camera.height;
  camera_json["fx"] = require_finite_for_writing(camera.fx, where, "camera.fx");
  camera_json["fy"] = require_finite_for_writing(camera.fy, where, "camera.fy");
  camera_json["cx"] = require_finite_for_writing(camera.cx, where, "camera.cx");
  camera_json["cy"] = require_finite_for_writing(camera.cy, where, "camera.cy");
  if (camera.distortion) {
    Json k = Json::array();
    for (double value : *camera.distortion) k.push_back(require_finite_for_writing(value, where, "distortion"));
    camera_json["distortion"] = k;
  }
  root["camera"] = camera_json;
  root["depth_unit_m"] = require_finite_for_writing(recording.depth_unit_m, where, "depth_unit_m");
  root["hand"] = recording.hand;
  if (recording.frame_rate_hz) {
    root["frame_rate_hz"] = require_finite_for_writing(*recording.frame_rate_hz, where, "frame_rate_hz");
  }
  if (recording.sensor) root["sensor"] = *recording.sensor;
  return root.dump(2) + "\n";
}

void write_manifest(const std::string& dir, const Recording& recording) {
  write_file_atomic(join_path(dir, kManifestFile), format_manifest(recording));
}

void write_background(const std::string& dir, const Recording& recording) {
  write_depth_png(join_path(dir, kBackgroundDepthFile), recording.background_depth);
  const std::string color_path = join_path(dir, kBackgroundColorFile);
  if (recording.background_color) {
    write_color_png(color_path, *recording.background_color);
  } else {
    remove_file_if_present(color_path);
  }
}

void write_frame(const std::string& dir, const Frame& frame) {
  require_frame_index(dir, frame.index);
  make_directories(join_path(dir, kFramesFolder));
  write_depth_png(frame_file(dir, frame.index, FrameFileKind::kDepth), frame.depth);
  const std::string keypoints_path = frame_file(dir, frame.index, FrameFileKind::kKeypoints);
  write_file_atomic(keypoints_path, format_openpose_keypoints(frame.people, keypoints_path));
  if (frame.person_mask) write_mask_png(frame_file(dir, frame.index, FrameFileKind::kPerson), *frame.person_mask);
  if (frame.color) write_color_png(frame_file(dir, frame.index, FrameFileKind::kColor), *frame.color);
  if (frame.part_mask) write_mask_png(frame_file(dir, frame.index, FrameFileKind::kPart), *frame.part_mask);
}

std::string format_ground_truth(const GroundTruth& truth) {
  const std::string where = kGroundTruthFile;
  Json root;
  root["type"] = truth.type;
  root["axis"] = {{"direction", vec3_json(truth.direction, where, "axis.direction")},
                  {"point", vec3_json(truth.point, where, "axis.point")}};
  Json states = Json::array();
  for (double state : truth.states) states.push_back(require_finite_for_writing(state, where, "state"));
  root["states"] = states;
  root["state_unit"] = truth.state_unit.empty() ? (truth.type == "prismatic" ? "m" : "rad") : truth.state_unit;
  return root.dump(2) + "\n";
}

void write_ground_truth(const std::string& dir, const GroundTruth& truth) {
  write_file_atomic(join_path(dir, kGroundTruthFile), format_ground_truth(truth));
}

void write_recording(const std::string& dir, const Recording& recording) {
  validate_recording(dir, recording);
  // Serialise the JSON parts first: a non-finite value fails before any file changes.
  const std::string manifest_text = format_manifest(recording);
  const std::string truth_text = recording.ground_truth ? format_ground_truth(*recording.ground_truth) : "";
  make_directories(dir);
  remove_file_if_present(join_path(dir, kManifestFile));  // the folder is incomplete until the end
  make_directories(join_path(dir, kFramesFolder));
  std::set<int> indices;
  for (const Frame& frame : recording.frames) indices.insert(frame.index);
  remove_stale_frames(dir, indices);
  write_background(dir, recording);
  for (const Frame& frame : recording.frames) {
    write_frame(dir, frame);
    remove_absent_optional_files(dir, frame);
  }
  const std::string truth_path = join_path(dir, kGroundTruthFile);
  if (recording.ground_truth) {
    write_file_atomic(truth_path, truth_text);
  } else {
    remove_file_if_present(truth_path);
  }
  write_file_atomic(join_path(dir, kManifestFile), manifest_text);
}

}  // namespace artseg::io
