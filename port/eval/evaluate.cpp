#include "eval/evaluate.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "io/io_error.hpp"
#include "io/recording_reader.hpp"
#include "io/recording_paths.hpp"

namespace artseg::eval {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
constexpr double kMToCm = 100.0;

Vec3 to_vec(const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); }

// The IoU of one frame, or nullopt when its true part has < kMinPartPixelsForIou
// pixels (the rule of mean_mask_iou, applied to one frame).
std::optional<double> frame_iou(const io::MaskImage& estimated, const io::MaskImage& truth,
                                const std::string& source, int frame_index) {
  if (estimated.width != truth.width || estimated.height != truth.height) {
    throw io::IoError(source, "mask of frame " + std::to_string(frame_index) + " is " +
                                  std::to_string(estimated.width) + "x" + std::to_string(estimated.height) +
                                  ", the true part mask " + std::to_string(truth.width) + "x" +
                                  std::to_string(truth.height));
  }
  return mean_mask_iou({estimated.values}, {truth.values});
}

void check_counts(const io::EstimateResult& result, size_t frame_count, const std::string& source) {
  if (result.states.size() != frame_count) {
    throw io::IoError(source, "has " + std::to_string(result.states.size()) + " states, the recording " +
                                  std::to_string(frame_count) + " frames");
  }
  if (!result.masks.empty() && result.masks.size() != frame_count) {
    throw io::IoError(source, "has " + std::to_string(result.masks.size()) + " masks, the recording " +
                                  std::to_string(frame_count) + " frames");
  }
}

// Everything but the IoU.
Evaluation compare(const io::EstimateResult& result, const io::GroundTruth& truth, const std::string& source) {
  Evaluation e;
  e.status = result.status;
  e.message = result.message;
  e.truth_type = truth.type;
  e.state_unit = truth.state_unit;
  e.frame_count = truth.states.size();
  const auto total = result.timing_ms.find("total");
  if (total != result.timing_ms.end()) e.runtime_ms = total->second;
  if (!result.ok()) {
    e.estimate_type = "unknown";
    return e;
  }
  check_counts(result, truth.states.size(), source);
  e.estimate_type = result.type;
  const Metrics m = compare_joint(estimate_line(result), truth_line(truth));
  e.type_correct = m.type_correct;
  e.axis_direction_error_deg = m.axis_direction_error_deg;
  e.axis_point_error_m = m.axis_point_error_m;
  e.axis_line_distance_m = m.axis_line_distance_m;
  e.state_error = m.state_error;
  return e;
}

std::string fixed(const std::optional<double>& v, int digits) {
  if (!v) return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << *v;
  return s.str();
}

nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

std::optional<double> Evaluation::state_error_display() const {
  if (!state_error) return std::nullopt;
  return *state_error * (state_unit == "rad" ? kRadToDeg : kMToCm);
}

JointLine truth_line(const io::GroundTruth& truth) {
  JointLine line;
  line.type = truth.type;
  line.direction = to_vec(truth.direction);
  line.point = to_vec(truth.point);
  line.states = truth.states;
  return line;
}

JointLine estimate_line(const io::EstimateResult& result) {
  JointLine line;
  line.type = result.type;
  line.direction = to_vec(result.axis_direction);
  line.point = to_vec(result.axis_point);
  line.states = result.states;
  return line;
}

Evaluation evaluate(const io::EstimateResult& result, const io::GroundTruth& truth, const TruthMasks& truth_masks,
                    const std::string& source) {
  Evaluation e = compare(result, truth, source);
  if (!e.ok() || result.masks.empty() || truth_masks.empty()) return e;
  if (truth_masks.size() != result.masks.size()) {
    throw io::IoError(source, "has " + std::to_string(result.masks.size()) + " masks, the truth " +
                                  std::to_string(truth_masks.size()));
  }
  double sum = 0.0;
  for (size_t k = 0; k < truth_masks.size(); ++k) {
    if (!truth_masks[k]) continue;
    const std::optional<double> iou = frame_iou(result.masks[k], *truth_masks[k], source, static_cast<int>(k));
    if (!iou) continue;
    sum += *iou;
    ++e.iou_frames;
  }
  if (e.iou_frames > 0) e.mask_iou = sum / static_cast<double>(e.iou_frames);
  return e;
}

Evaluation evaluate_recording(const std::string& dir, const io::EstimateResult& result, const std::string& source,
                              bool with_masks) {
  const io::RecordingManifest manifest = io::read_manifest(dir);
  const std::optional<io::GroundTruth> truth = io::read_ground_truth(dir, manifest);
  if (!truth) {
    throw io::IoError(io::join_path(dir, "ground_truth.json"), "missing: the recording has no ground truth");
  }
  Evaluation e = compare(result, *truth, source);
  if (!e.ok() || !with_masks || result.masks.empty()) return e;
  if (!result.frame_indices.empty() && result.frame_indices != manifest.frame_indices) {
    throw io::IoError(source, "frame_indices differ from the recording's frames");
  }
  // Frame by frame, so memory stays bounded on long recordings.
  double sum = 0.0;
  for (size_t k = 0; k < manifest.frames.size(); ++k) {
    if (!manifest.frames[k].has_part_mask) continue;
    const io::Frame frame = io::read_frame(dir, manifest, manifest.frame_indices[k]);
    if (!frame.part_mask) continue;
    const std::optional<double> iou = frame_iou(result.masks[k], *frame.part_mask, source, frame.index);
    if (!iou) continue;
    sum += *iou;
    ++e.iou_frames;
  }
  if (e.iou_frames > 0) e.mask_iou = sum / static_cast<double>(e.iou_frames);
  return e;
}

Evaluation evaluate_result_dir(const std::string& recording_dir, const std::string& result_dir) {
  const io::EstimateResult result = io::read_result(result_dir);
  return evaluate_recording(recording_dir, result, io::join_path(result_dir, "result.json"));
}

std::string format_evaluation_text(const Evaluation& e) {
  std::ostringstream s;
  s << "status                " << e.status << (e.message.empty() ? "" : " (" + e.message + ")") << "\n"
    << "type                  " << e.estimate_type << " (truth " << e.truth_type << ") "
    << (e.type_correct ? "correct" : "INCORRECT") << "\n"
    << "axis direction error  " << fixed(e.axis_direction_error_deg, 2) << " deg\n";
  if (e.truth_type == "revolute") {
    s << "axis position error   " << fixed(e.axis_point_error_m, 4) << " m\n"
      << "line-to-line distance " << fixed(e.axis_line_distance_m, 4) << " m\n";
  }
  s << "mean state error      " << fixed(e.state_error, 4) << " " << e.state_unit;
  if (e.state_unit == "rad") s << " (" << fixed(e.state_error_display(), 2) << " deg)";
  s << "\n"
    << "mean part-mask IoU    " << fixed(e.mask_iou, 3) << " (" << e.iou_frames << " of " << e.frame_count
    << " frames with >= " << kMinPartPixelsForIou << " true part px)\n"
    << "runtime               " << fixed(e.runtime_ms, 1) << " ms\n";
  return s.str();
}

nlohmann::json evaluation_json(const Evaluation& e) {
  nlohmann::json j;
  j["status"] = e.status;
  if (!e.message.empty()) j["message"] = e.message;
  j["truth_type"] = e.truth_type;
  j["estimate_type"] = e.estimate_type;
  j["type_correct"] = e.type_correct;
  j["axis_direction_error_deg"] = optional_json(e.axis_direction_error_deg);
  j["axis_point_error_m"] = optional_json(e.axis_point_error_m);
  j["axis_line_distance_m"] = optional_json(e.axis_line_distance_m);
  j["state_error"] = optional_json(e.state_error);
  j["state_unit"] = e.state_unit;
  if (e.state_unit == "rad") j["state_error_deg"] = optional_json(e.state_error_display());
  j["mask_iou"] = optional_json(e.mask_iou);
  j["iou_frames"] = e.iou_frames;
  j["frame_count"] = e.frame_count;
  j["runtime_ms"] = optional_json(e.runtime_ms);
  return j;
}

}  // namespace artseg::eval
