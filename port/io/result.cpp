#include "io/result.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "cloud/mask_bits.hpp"
#include "io/atomic_file.hpp"
#include "io/io_error.hpp"
#include "io/json_fields.hpp"
#include "io/png_image.hpp"
#include "io/recording_paths.hpp"
#include "io/staged_output.hpp"

namespace artseg::io {
namespace {

namespace fs = std::filesystem;

constexpr uint8_t kMaskOn = 255;

Json finite_array(const double* values, size_t count, const std::string& source, const std::string& what) {
  Json out = Json::array();
  for (size_t k = 0; k < count; ++k) out.push_back(require_finite_for_writing(values[k], source, what));
  return out;
}

void check_lengths(const EstimateResult& result, const std::string& source) {
  if (!result.frame_indices.empty() && result.ok() && result.states.size() != result.frame_indices.size()) {
    throw IoError(source, "result has " + std::to_string(result.states.size()) + " states for " +
                              std::to_string(result.frame_indices.size()) + " frame indices");
  }
  if (!result.masks.empty() && result.masks.size() != result.frame_indices.size()) {
    throw IoError(source, "result has " + std::to_string(result.masks.size()) + " masks for " +
                              std::to_string(result.frame_indices.size()) + " frame indices");
  }
  for (size_t k = 0; k < result.masks.size(); ++k) {
    const MaskImage& mask = result.masks[k];
    const size_t expected = static_cast<size_t>(std::max(mask.width, 0)) * static_cast<size_t>(std::max(mask.height, 0));
    if (mask.width <= 0 || mask.height <= 0 || mask.values.size() != expected) {
      throw IoError(source, "mask of frame " + frame_stem(result.frame_indices[k]) + " is " +
                                std::to_string(mask.width) + "x" + std::to_string(mask.height) +
                                " but its buffer holds " + std::to_string(mask.values.size()) + " values");
    }
  }
  std::set<int> seen;
  for (int index : result.frame_indices) {
    if (index < 0 || index > kMaxFrameIndex) throw IoError(source, "frame index " + std::to_string(index) + " is outside [0, 999999]");
    if (!seen.insert(index).second) throw IoError(source, "frame index " + std::to_string(index) + " appears twice");
  }
}

std::vector<int> scan_masks(const std::string& masks_dir) {
  std::vector<int> indices;
  std::error_code ec;
  if (!fs::is_directory(masks_dir, ec)) return indices;
  for (fs::directory_iterator it(masks_dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    if (const std::optional<int> index = parse_frame_file_name(it->path().filename().string(), FrameFileKind::kPart)) {
      indices.push_back(*index);
    }
  }
  if (ec) throw IoError(masks_dir, "cannot list folder: " + ec.message());
  std::sort(indices.begin(), indices.end());
  return indices;
}

MaskImage binarised(const MaskImage& mask) {
  MaskImage out = mask;
  cloud::set_nonzero_to(out.values.data(), out.values.data(), out.values.size(), kMaskOn);
  return out;
}

void remove_all_or_throw(const std::string& path) {
  std::error_code ec;
  fs::remove_all(path, ec);
  if (ec) throw IoError(path, "cannot remove: " + ec.message());
}

}  // namespace

std::string format_result_json(const EstimateResult& result, const std::string& source) {
  check_lengths(result, source);
  if (result.status.empty()) throw IoError(source, "result status is empty");
  Json root;
  root["format"] = kResultFormat;
  root["status"] = result.status;
  if (!result.message.empty() || !result.ok()) {
    root["message"] = result.message.empty() ? result.status : result.message;
  }
  if (result.ok()) {
    if (result.type != "prismatic" && result.type != "revolute") {
      throw IoError(source, "an ok result needs type \"prismatic\" or \"revolute\", got \"" + result.type + "\"");
    }
    root["type"] = result.type;
    root["axis"] = {{"direction", finite_array(result.axis_direction.data(), 3, source, "axis.direction")},
                    {"point", finite_array(result.axis_point.data(), 3, source, "axis.point")}};
    root["states"] = finite_array(result.states.data(), result.states.size(), source, "state");
    root["range"] = finite_array(result.range.data(), 2, source, "range");
    root["frames_used"] = result.frames_used;
    root["uncertainty"] = {
        {"direction_deg", require_finite_for_writing(result.uncertainty.direction_deg, source, "uncertainty")},
        {"point_m", require_finite_for_writing(result.uncertainty.point_m, source, "uncertainty")}};
  }
  Json timing = Json::object();
  for (const auto& [name, ms] : result.timing_ms) timing[name] = require_finite_for_writing(ms, source, "timing");
  root["timing_ms"] = timing;
  root["frame_indices"] = result.frame_indices;
  return root.dump(2) + "\n";
}

EstimateResult parse_result_json(const std::string& text, const std::string& source) {
  const Json root = parse_json_text(text, source);
  const JsonPlace top{source, ""};
  require_object(root, top);
  const Json* format = find_member(root, "format", top);
  if (format == nullptr) top.member("format").fail(std::string("missing format version (expected \"") + kResultFormat + "\")");
  const std::string format_value = as_string(*format, top.member("format"));
  if (format_value != kResultFormat) {
    top.member("format").fail("unsupported format version \"" + format_value + "\", expected \"" + kResultFormat + "\"");
  }
  EstimateResult result;
  result.status = get_string(root, "status", top);
  result.message = get_optional_string(root, "message", top).value_or("");
  if (!result.ok() && result.message.empty()) top.member("message").fail("missing: a failed result must say why");
  if (result.ok()) {
    result.type = get_string(root, "type", top);
    if (result.type != "prismatic" && result.type != "revolute") {
      top.member("type").fail("must be \"prismatic\" or \"revolute\", got \"" + result.type + "\"");
    }
    const Json& axis = require_member(root, "axis", top);
    const JsonPlace axis_place = top.member("axis");
    result.axis_direction = as_vec3(require_member(axis, "direction", axis_place), axis_place.member("direction"));
    result.axis_point = as_vec3(require_member(axis, "point", axis_place), axis_place.member("point"));
    result.states = as_number_array(require_member(root, "states", top), top.member("states"));
    const std::vector<double> range = as_number_array(require_member(root, "range", top), top.member("range"));
    if (range.size() != 2) top.member("range").fail("expected 2 numbers, got " + std::to_string(range.size()));
    result.range = {range[0], range[1]};
    result.frames_used = as_int_array(require_member(root, "frames_used", top), top.member("frames_used"));
    if (const Json* uncertainty = find_member(root, "uncertainty", top)) {
      const JsonPlace place = top.member("uncertainty");
      result.uncertainty.direction_deg = get_number(*uncertainty, "direction_deg", place);
      result.uncertainty.point_m = get_number(*uncertainty, "point_m", place);
    }
  }
  if (const Json* timing = find_member(root, "timing_ms", top)) {
    const JsonPlace place = top.member("timing_ms");
    require_object(*timing, place);
    for (const auto& [name, value] : timing->items()) result.timing_ms[name] = as_finite_number(value, place.member(name));
  }
  if (const Json* indices = find_member(root, "frame_indices", top)) {
    result.frame_indices = as_int_array(*indices, top.member("frame_indices"));
    if (result.ok() && result.states.size() != result.frame_indices.size()) {
      top.member("frame_indices").fail("has " + std::to_string(result.frame_indices.size()) +
                                       " entries, states has " + std::to_string(result.states.size()));
    }
  }
  return result;
}

void stage_result(const std::string& dir, const EstimateResult& result, StagedOutput& output) {
  const std::string json_path = join_path(dir, kResultFile);
  const std::string text = format_result_json(result, json_path);  // fails before any file changes
  make_directories(dir);
  remove_all_or_throw(json_path);  // from here on the folder reads as incomplete
  const std::string masks_dir = join_path(dir, kMasksFolder);
  if (result.masks.empty()) {
    output.stage_removal(masks_dir);  // no stale masks of an earlier run
  } else {
    const std::string staging = output.stage_folder(masks_dir);
    for (size_t k = 0; k < result.masks.size(); ++k) {
      write_mask_png(join_path(staging, frame_stem(result.frame_indices[k]) + frame_file_suffix(FrameFileKind::kPart)),
                     binarised(result.masks[k]));
    }
  }
  write_file_atomic(output.stage_file(json_path), text);  // staged last: renamed last
}

void write_result(const std::string& dir, const EstimateResult& result) {
  StagedOutput output;
  stage_result(dir, result, output);
  output.commit();
}

EstimateResult read_result(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw IoError(dir, "result folder does not exist");
  const std::string json_path = join_path(dir, kResultFile);
  if (!fs::exists(json_path, ec)) throw IoError(json_path, "missing: the result is absent or incomplete");
  EstimateResult result = parse_result_json(read_file_text(json_path), json_path);
  const std::string masks_dir = join_path(dir, kMasksFolder);
  const std::vector<int> on_disk = scan_masks(masks_dir);
  if (on_disk.empty()) return result;
  if (result.frame_indices.empty()) {
    result.frame_indices = on_disk;
    if (result.ok() && result.states.size() != on_disk.size()) {
      throw IoError(masks_dir, "holds " + std::to_string(on_disk.size()) + " masks, the result has " +
                                   std::to_string(result.states.size()) + " states");
    }
  }
  result.masks.reserve(result.frame_indices.size());
  for (int index : result.frame_indices) {
    const std::string path = result_mask_file(dir, index);
    if (!fs::exists(path, ec)) throw IoError(path, "mask is missing");
    result.masks.push_back(read_mask_png(path));
  }
  return result;
}

}  // namespace artseg::io
