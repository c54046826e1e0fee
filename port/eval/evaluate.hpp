// One result against its recording's ground truth (the issue "Recordings",
// evaluator): reads ground_truth.json and the part masks, and turns the
// arithmetic of metrics.hpp into one Evaluation that `artseg eval`, `artseg
// catalog` and the tests share.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/metrics.hpp"
#include "io/recording.hpp"
#include "io/result.hpp"

namespace artseg::eval {

// Everything a table row reports. A result whose status is not "ok" is a
// failed row: type_correct false, no other figure.
struct Evaluation {
  std::string status;   // the result's status ("ok" or a stable error name)
  std::string message;  // the result's message (failures)
  std::string truth_type;
  std::string estimate_type;  // "unknown" for a failed result
  std::string state_unit;     // the truth's: "m" | "rad"
  bool type_correct = false;
  std::optional<double> axis_direction_error_deg;
  std::optional<double> axis_point_error_m;    // revolute truth and estimate
  std::optional<double> axis_line_distance_m;  // revolute truth and estimate
  std::optional<double> state_error;           // mean |error|, in state_unit
  std::optional<double> mask_iou;              // mean over frames with >= 50 true part px
  size_t iou_frames = 0;                       // the frames that mean is over
  std::optional<double> runtime_ms;            // result timing_ms["total"]
  size_t frame_count = 0;

  bool ok() const { return status == "ok"; }
  // state_error in degrees (revolute) or centimetres (prismatic).
  std::optional<double> state_error_display() const;
};

JointLine truth_line(const io::GroundTruth& truth);
JointLine estimate_line(const io::EstimateResult& result);

// Per-frame true part masks, parallel to the truth's states (nullopt: the
// frame has no part mask file).
using TruthMasks = std::vector<std::optional<io::MaskImage>>;

// The pure comparison. truth_masks may be empty (no IoU). IoError naming
// `result_source` when an ok result does not fit the truth: a state count or
// mask count different from the frame count, or a mask of another size.
Evaluation evaluate(const io::EstimateResult& result, const io::GroundTruth& truth, const TruthMasks& truth_masks,
                    const std::string& result_source);

// Reads the recording's ground truth (IoError naming ground_truth.json when
// there is none) and, frame by frame, its part masks, and evaluates `result`.
// with_masks false: no IoU (the masks are not read).
Evaluation evaluate_recording(const std::string& recording_dir, const io::EstimateResult& result,
                              const std::string& result_source, bool with_masks = true);
// read_result(result_dir) then evaluate_recording.
Evaluation evaluate_result_dir(const std::string& recording_dir, const std::string& result_dir);

std::string format_evaluation_text(const Evaluation& evaluation);
nlohmann::json evaluation_json(const Evaluation& evaluation);

}  // namespace artseg::eval
