#include "io/recording_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "io/atomic_file.hpp"
#include "io/io_error.hpp"
#include "io/json_fields.hpp"
#include "io/openpose_keypoints.hpp"
#include "io/png_image.hpp"
#include "io/recording_paths.hpp"

namespace artseg::io {
namespace {

namespace fs = std::filesystem;

bool is_file(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

void require_format(const Json& root, const char* expected, const JsonPlace& top) {
  const Json* format = find_member(root, "format", top);
  if (format == nullptr) top.member("format").fail(std::string("missing format version (expected \"") + expected + "\")");
  const std::string value = as_string(*format, top.member("format"));
  if (value != expected) {
    top.member("format").fail("unsupported format version \"" + value + "\", expected \"" + expected + "\"");
  }
}

CameraModel parse_camera(const Json& root, const JsonPlace& top) {
  const Json& camera_json = require_member(root, "camera", top);
  const JsonPlace place = top.member("camera");
  require_object(camera_json, place);
  CameraModel camera;
  camera.width = get_int(camera_json, "width", place);
  camera.height = get_int(camera_json, "height", place);
  if (camera.width <= 0 || camera.height <= 0) place.fail("width and height must be positive");
  camera.fx = get_number(camera_json, "fx", place);
  camera.fy = get_number(camera_json, "fy", place);
  camera.cx = get_number(camera_json, "cx", place);
  camera.cy = get_number(camera_json, "cy", place);
  if (camera.fx <= 0.0 || camera.fy <= 0.0) place.fail("fx and fy must be positive");
  if (const Json* distortion = find_member(camera_json, "distortion", place);
      distortion != nullptr && !distortion->is_null()) {
    const std::vector<double> k = as_number_array(*distortion, place.member("distortion"));
    if (k.size() != 5) {
      place.member("distortion").fail("expected 5 numbers (k1 k2 p1 p2 k3), got " + std::to_string(k.size()));
    }
    camera.distortion = std::array<double, 5>{k[0], k[1], k[2], k[3], k[4]};
  }
  return camera;
}

// frames/: index -> which files it has, for every file name of the format.
std::map<int, std::array<bool, 5>> scan_frames(const std::string& frames_dir) {
  std::map<int, std::array<bool, 5>> found;
  std::error_code ec;
  fs::directory_iterator it(frames_dir, ec);
  if (ec) throw IoError(frames_dir, "cannot list folder: " + ec.message());
  constexpr FrameFileKind kKinds[] = {FrameFileKind::kDepth, FrameFileKind::kKeypoints,
                                      FrameFileKind::kPerson, FrameFileKind::kColor,
                                      FrameFileKind::kPart};
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    for (size_t k = 0; k < 5; ++k) {
      if (const std::optional<int> index = parse_frame_file_name(name, kKinds[k])) {
        found[*index][k] = true;
      }
    }
  }
  if (ec) throw IoError(frames_dir, "cannot list folder: " + ec.message());
  return found;
}

template <typename Image>
Image checked_size(Image image, const std::string& path, const CameraModel& camera) {
  require_image_size(path, image.width, image.height, camera.width, camera.height);
  return image;
}

}  // namespace

RecordingManifest parse_manifest_text(const std::string& text, const std::string& source) {
  const Json root = parse_json_text(text, source);
  const JsonPlace top{source, ""};
  require_object(root, top);
  require_format(root, kRecordingFormat, top);
  RecordingManifest manifest;
  manifest.camera = parse_camera(root, top);
  manifest.depth_unit_m = get_number(root, "depth_unit_m", top);
  if (manifest.depth_unit_m <= 0.0) top.member("depth_unit_m").fail("must be positive");
  manifest.hand = get_string(root, "hand", top);
  if (manifest.hand != "right" && manifest.hand != "left") {
    top.member("hand").fail("must be \"right\" or \"left\", got \"" + manifest.hand + "\"");
  }
  manifest.frame_rate_hz = get_optional_number(root, "frame_rate_hz", top);
  if (manifest.frame_rate_hz && *manifest.frame_rate_hz <= 0.0) top.member("frame_rate_hz").fail("must be positive");
  manifest.sensor = get_optional_string(root, "sensor", top);
  return manifest;
}

RecordingManifest read_manifest(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw IoError(dir, "recording folder does not exist");
  const std::string manifest_path = join_path(dir, kManifestFile);
  if (!fs::exists(manifest_path, ec)) {
    throw IoError(manifest_path, "missing manifest: not an artseg-recording/1 folder");
  }
  RecordingManifest manifest = parse_manifest_text(read_file_text(manifest_path), manifest_path);

  const std::string background = join_path(dir, kBackgroundDepthFile);
  if (!is_file(background)) throw IoError(background, "missing required background depth image");
  manifest.has_background_color = is_file(join_path(dir, kBackgroundColorFile));
  manifest.has_ground_truth = is_file(join_path(dir, kGroundTruthFile));

  const std::string frames_dir = join_path(dir, kFramesFolder);
  if (!fs::is_directory(frames_dir, ec)) throw IoError(frames_dir, "missing frames folder");
  for (const auto& [index, has] : scan_frames(frames_dir)) {
    if (!has[0]) throw IoError(frame_file(dir, index, FrameFileKind::kDepth), "frame has no depth file");
    if (!has[1]) throw IoError(frame_file(dir, index, FrameFileKind::kKeypoints), "frame has no keypoint file");
    manifest.frame_indices.push_back(index);
    manifest.frames.push_back(FrameFiles{index, has[2], has[3], has[4]});
  }
  if (manifest.frame_indices.empty()) throw IoError(frames_dir, "holds no frames (no NNNNNN_depth.png)");
  return manifest;
}

DepthImage read_background_depth(const std::string& dir, const RecordingManifest& manifest) {
  const std::string path = join_path(dir, kBackgroundDepthFile);
  return checked_size(read_depth_png(path), path, manifest.camera);
}

std::optional<ColorImage> read_background_color(const std::string& dir,
                                                const RecordingManifest& manifest) {
  if (!manifest.has_background_color) return std::nullopt;
  const std::string path = join_path(dir, kBackgroundColorFile);
  return checked_size(read_color_png(path), path, manifest.camera);
}

Frame read_frame(const std::string& dir, const RecordingManifest& manifest, int index, const FrameParts& parts) {
  const auto it = std::lower_bound(manifest.frame_indices.begin(), manifest.frame_indices.end(), index);
  if (it == manifest.frame_indices.end() || *it != index) {
    throw IoError(frame_file(dir, index, FrameFileKind::kDepth), "frame is not in the recording");
  }
  const FrameFiles& files = manifest.frames[static_cast<size_t>(it - manifest.frame_indices.begin())];
  Frame frame;
  frame.index = index;
  const std::string depth_path = frame_file(dir, index, FrameFileKind::kDepth);
  frame.depth = checked_size(read_depth_png(depth_path), depth_path, manifest.camera);
  const std::string keypoints_path = frame_file(dir, index, FrameFileKind::kKeypoints);
  if (!is_file(keypoints_path)) throw IoError(keypoints_path, "keypoint file is missing");
  frame.people = read_openpose_keypoints(keypoints_path);
  if (files.has_person_mask && parts.person_mask) {
    const std::string path = frame_file(dir, index, FrameFileKind::kPerson);
    frame.person_mask = checked_size(read_mask_png(path), path, manifest.camera);
  }
  if (files.has_color && parts.color) {
    const std::string path = frame_file(dir, index, FrameFileKind::kColor);
    frame.color = checked_size(read_color_png(path), path, manifest.camera);
  }
  if (files.has_part_mask && parts.part_mask) {
    const std::string path = frame_file(dir, index, FrameFileKind::kPart);
    frame.part_mask = checked_size(read_mask_png(path), path, manifest.camera);
  }
  return frame;
}

GroundTruth parse_ground_truth_text(const std::string& text, const std::string& source,
                                    size_t frame_count) {
  const Json root = parse_json_text(text, source);
  const JsonPlace top{source, ""};
  require_object(root, top);
  GroundTruth truth;
  truth.type = get_string(root, "type", top);
  if (truth.type != "prismatic" && truth.type != "revolute") {
    top.member("type").fail("must be \"prismatic\" or \"revolute\", got \"" + truth.type + "\"");
  }
  const Json& axis = require_member(root, "axis", top);
  const JsonPlace axis_place = top.member("axis");
  truth.direction = as_vec3(require_member(axis, "direction", axis_place), axis_place.member("direction"));
  truth.point = as_vec3(require_member(axis, "point", axis_place), axis_place.member("point"));
  const double norm = std::sqrt(truth.direction[0] * truth.direction[0] +
                                truth.direction[1] * truth.direction[1] +
                                truth.direction[2] * truth.direction[2]);
  if (std::fabs(norm - 1.0) > kUnitDirectionTolerance) {
    axis_place.member("direction").fail("must be a unit vector, its norm is " + std::to_string(norm));
  }
  truth.states = as_number_array(require_member(root, "states", top), top.member("states"));
  if (truth.states.size() != frame_count) {
    top.member("states").fail("has " + std::to_string(truth.states.size()) +
                              " entries, the recording has " + std::to_string(frame_count) + " frames");
  }
  const std::string expected_unit = truth.type == "prismatic" ? "m" : "rad";
  truth.state_unit = get_optional_string(root, "state_unit", top).value_or(expected_unit);
  if (truth.state_unit != expected_unit) {
    top.member("state_unit").fail("a " + truth.type + " joint's states are in \"" + expected_unit +
                                  "\", got \"" + truth.state_unit + "\"");
  }
  return truth;
}

std::optional<GroundTruth> read_ground_truth(const std::string& dir, const RecordingManifest& manifest) {
  if (!manifest.has_ground_truth) return std::nullopt;
  const std::string path = join_path(dir, kGroundTruthFile);
  return parse_ground_truth_text(read_file_text(path), path, manifest.frame_indices.size());
}

Recording read_recording(const std::string& dir) {
  const RecordingManifest manifest = read_manifest(dir);
  Recording recording;
  recording.camera = manifest.camera;
  recording.depth_unit_m = manifest.depth_unit_m;
  recording.hand = manifest.hand;
  recording.frame_rate_hz = manifest.frame_rate_hz;
  recording.sensor = manifest.sensor;
  recording.background_depth = read_background_depth(dir, manifest);
  recording.background_color = read_background_color(dir, manifest);
  recording.frames.reserve(manifest.frame_indices.size());
  for (int index : manifest.frame_indices) recording.frames.push_back(read_frame(dir, manifest, index));
  recording.ground_truth = read_ground_truth(dir, manifest);
  return recording;
}

}  // namespace artseg::io
