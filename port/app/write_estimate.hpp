// Everything `artseg estimate` writes, staged and committed together
// (io::StagedOutput), so that a failure part-way leaves nothing under a final name:
//   <out>/result.json, <out>/masks/NNNNNN_part.png    (artseg-result/1)
//   <ply>                                             --ply FILE (app/part_ply.hpp)
//   <overlay>/NNNNNN_overlay.png                      --overlay DIR (app/overlay.hpp)
#pragma once

#include <functional>
#include <string>

#include "app/run_estimate.hpp"

namespace artseg::app {

inline constexpr const char* kOverlaySuffix = "_overlay.png";

struct OutputOptions {
  std::string out_dir;
  std::string ply_path;     // empty: no PLY
  std::string overlay_dir;  // empty: no pictures
  // Called with "writing ply", "writing overlays" (k of N), "writing masks".
  std::function<void(const char* stage, size_t done, size_t total)> progress;
};

// An ok result: the PLY (from the frame with the most part pixels, its points
// moved back to the reference state), the pictures of overlay_positions(), then
// the masks and result.json (renamed last). A failed result: result.json with
// its status and message only. Either way, an earlier run's masks, PLY (at
// ply_path) and NNNNNN_overlay.png pictures (in overlay_dir) not written now are
// removed. IoError naming the file; on IoError nothing new is left in place.
void write_estimate_outputs(const std::string& recording_dir, const EstimateRun& run, const OutputOptions& options);

}  // namespace artseg::app
