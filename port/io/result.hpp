// artseg-result/1: what `artseg estimate` writes (shared/design/RECORDING_FORMAT.md).
//   <out>/result.json
//   <out>/masks/NNNNNN_part.png   one per input frame: 8-bit, 255 = moving part
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "io/recording.hpp"
#include "io/staged_output.hpp"

namespace artseg::io {

struct EstimateUncertainty {
  double direction_deg = 0.0;  // angular standard deviation of the axis direction
  double point_m = 0.0;        // standard deviation of the axis point
};

struct EstimateResult {
  std::string status = "ok";  // artseg_status_name(); "ok" or a stable error name
  std::string message;        // a human sentence; required when status != "ok"
  std::string type = "unknown";  // "prismatic" | "revolute" (required when ok)
  std::array<double, 3> axis_direction{};
  std::array<double, 3> axis_point{};
  std::vector<double> states;  // one per input frame, in index order (m or rad)
  std::array<double, 2> range{};  // [min, max] of the states
  std::vector<int> frames_used;   // file indices of the frames the estimate used
  EstimateUncertainty uncertainty;
  std::map<std::string, double> timing_ms;  // "total" and per-stage times
  // Added member "frame_indices": the input frames' file indices, parallel to
  // states and masks (the mask file names use them).
  std::vector<int> frame_indices;
  // Empty, or one per frame_indices entry. Written as 255 where non-zero.
  std::vector<MaskImage> masks;

  bool ok() const { return status == "ok"; }
};

// result.json's text. IoError (naming `source`) for a non-finite number, an ok
// result without a joint type, or states/frame_indices/masks of different lengths.
std::string format_result_json(const EstimateResult& result, const std::string& source);
// Parses result.json's text (masks are not read). IoError naming `source`.
EstimateResult parse_result_json(const std::string& text, const std::string& source);

// Stages <dir>/result.json and <dir>/masks/ in `output` (masks first, result.json
// last, so commit() renames result.json last): a folder without result.json is
// incomplete, a folder with one is complete. Any previous result.json is removed
// at once; an earlier run's masks/ are replaced (or removed, for a result
// without masks) at commit. IoError naming the path.
void stage_result(const std::string& dir, const EstimateResult& result, StagedOutput& output);
// stage_result + commit.
void write_result(const std::string& dir, const EstimateResult& result);
// Reads result.json and its masks. When result.json has no frame_indices, the
// masks found in masks/ are read in index order (and frame_indices filled from
// them). IoError for missing/malformed files or masks that do not match.
EstimateResult read_result(const std::string& dir);

}  // namespace artseg::io
