// `artseg estimate RECORDING --out DIR [--ply FILE] [--overlay DIR]`: the full
// estimator on an artseg-recording/1, writing an artseg-result/1 (result.json +
// masks/), optionally the part and axis as a PLY and pictures of a few frames.
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "app/run_estimate.hpp"
#include "app/write_estimate.hpp"
#include "cli/command_registry.hpp"
#include "io/atomic_file.hpp"
#include "io/io_error.hpp"
#include "io/recording_paths.hpp"
#include "io/result.hpp"

namespace artseg::cli {
namespace {

struct Options {
  std::string recording;
  std::string out_dir;
  std::string ply_path;
  std::string overlay_dir;
  bool no_person_masks = false;
  bool no_timing = false;
  bool quiet = false;
  uint64_t seed = 0;
  bool seed_set = false;
  uint32_t threads = 1;
};

// The stable status name of a recording that cannot be read (the estimator's
// own failures use artseg_status_name()).
constexpr const char* kInvalidRecording = "invalid_recording";

// Progress on stderr: one line when a stage starts, then every 10th item and
// the last ("artseg estimate: reading frames 10/30").
class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet) {}
  void operator()(const char* stage, size_t done, size_t total) {
    if (quiet_) return;
    const bool new_stage = stage != stage_;
    if (!new_stage && done % 10 != 0 && done != total) return;
    stage_ = stage;
    std::cerr << "artseg estimate: " << stage;
    if (total > 1) std::cerr << " " << done << "/" << total;
    std::cerr << "\n";
  }

 private:
  bool quiet_;
  std::string stage_;
};

void print_summary(const Options& o, const io::EstimateResult& r) {
  std::cout << "type " << r.type << "\naxis.direction " << r.axis_direction[0] << " " << r.axis_direction[1]
            << " " << r.axis_direction[2] << "\n";
  if (r.type == "revolute") {
    std::cout << "axis.point " << r.axis_point[0] << " " << r.axis_point[1] << " " << r.axis_point[2] << "\n";
  }
  std::cout << "range " << r.range[0] << " " << r.range[1] << (r.type == "revolute" ? " rad" : " m") << "\n"
            << "frames " << r.states.size() << " (used " << r.frames_used.size() << ")\n"
            << "wrote " << io::join_path(o.out_dir, "result.json") << " and " << r.masks.size() << " masks in "
            << io::join_path(o.out_dir, "masks") << "\n";
  if (!o.ply_path.empty()) std::cout << "wrote " << o.ply_path << "\n";
  if (!o.overlay_dir.empty()) std::cout << "wrote pictures in " << o.overlay_dir << "\n";
}

int run(const Options& o) {
  auto progress = std::make_shared<Progress>(o.quiet);
  app::EstimateOptions options;
  options.use_person_masks = !o.no_person_masks;
  if (o.seed_set) options.config.seed = o.seed;
  options.threads = o.threads;
  options.progress = [progress](const char* stage, size_t done, size_t total) { (*progress)(stage, done, total); };
  try {  // fail before the long run if the output folder cannot be made
    io::make_directories(o.out_dir);
  } catch (const io::IoError& e) {
    std::cerr << "artseg estimate: error: " << e.what() << "\n";
    return kExitFailure;
  }
  app::EstimateRun run;
  try {
    run = app::run_estimate(o.recording, options);
  } catch (const io::IoError& e) {
    run = app::EstimateRun{};
    run.result.status = kInvalidRecording;
    run.result.message = e.what();
  }
  if (o.no_timing) run.result.timing_ms.clear();
  app::OutputOptions outputs;
  outputs.out_dir = o.out_dir;
  outputs.ply_path = o.ply_path;
  outputs.overlay_dir = o.overlay_dir;
  outputs.progress = options.progress;
  try {
    app::write_estimate_outputs(o.recording, run, outputs);
  } catch (const io::IoError& e) {
    std::cerr << "artseg estimate: error: " << e.what() << "\n";
    return kExitFailure;
  }
  const io::EstimateResult& r = run.result;
  if (!r.ok()) {
    std::cerr << "artseg estimate: " << r.status << ": " << r.message << "\n"
              << "artseg estimate: wrote the failure to " << io::join_path(o.out_dir, "result.json") << "\n";
    return kExitFailure;
  }
  print_summary(o, r);
  return kExitOk;
}

CommandRun setup(CLI::App& app) {
  auto options = std::make_shared<Options>();
  app.footer(
      "Writes DIR/result.json and DIR/masks/NNNNNN_part.png (artseg-result/1, see RECORDING_FORMAT.md).\n"
      "Everything is written under temporary names and renamed into place at the end (result.json\n"
      "last): a folder with result.json is complete. On failure result.json holds the status name\n"
      "and message only (\"invalid_recording\" for a recording that cannot be read), no masks,\n"
      "PLY or pictures are left, and the exit code is 1.\n"
      "--ply FILE: binary_little_endian PLY; the moving part's points (from the frame with the most\n"
      "part pixels, moved back to the reference state 0, i.e. where the part is in the background\n"
      "image) in the camera frame (x right, y down, z forward), metres, coloured (RGB of the colour\n"
      "image, else orange), then the joint axis as 200 blue points and one edge; header comments\n"
      "give the vertex ranges (part_vertices FIRST COUNT, axis_vertices FIRST COUNT).\n"
      "--overlay DIR: NNNNNN_overlay.png for up to 5 frames (first, quarters, middle, last): the part\n"
      "tinted magenta over the colour image (else the depth in grey), the axis in yellow (revolute:\n"
      "the projected line; prismatic: an arrow from the part along the opening direction), the hand\n"
      "track in cyan with this frame's hand in green.");
  app.add_option("RECORDING", options->recording, "artseg-recording/1 folder")->required();
  app.add_option("--out", options->out_dir, "output folder for result.json and masks/")->required()->type_name("DIR");
  app.add_option("--ply", options->ply_path, "also write the segmented part and the axis as a PLY file")->type_name("FILE");
  app.add_option("--overlay", options->overlay_dir, "also write pictures of a few frames into this folder")->type_name("DIR");
  app.add_flag("--no-person-masks", options->no_person_masks, "ignore the recording's person masks");
  app.add_flag("--no-timing", options->no_timing, "leave timing_ms out (byte-identical reruns)");
  app.add_flag("--quiet", options->quiet, "no progress on stderr");
  app.add_option("--threads", options->threads,
                 "threads for the estimator's nearest-neighbour searches (same output for any count)")
      ->check(CLI::Range(1u, static_cast<unsigned>(ARTSEG_MAX_TASKS)))
      ->default_val(1);
  app.add_option("--seed", options->seed, "seed of the random choices (RANSAC)")->each([options](const std::string&) {
    options->seed_set = true;
  });
  return [options] { return run(*options); };
}

const bool registered =
    register_command({"estimate", "Estimate joint, states and part masks from a recording", &setup});

}  // namespace
}  // namespace artseg::cli
