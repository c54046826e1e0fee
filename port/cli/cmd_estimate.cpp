// `artseg estimate RECORDING --out DIR`: the full estimator on an
// artseg-recording/1, writing an artseg-result/1 (result.json + masks/).
#include <iostream>

#include <CLI/CLI.hpp>

#include "app/run_estimate.hpp"
#include "cli/command_registry.hpp"
#include "io/io_error.hpp"
#include "io/result.hpp"

namespace artseg::cli {
namespace {

struct Options {
  std::string recording;
  std::string out_dir;
  bool no_person_masks = false;
  bool no_timing = false;
  bool quiet = false;
  uint64_t seed = 0;
  bool seed_set = false;
};

int run(const Options& o) {
  app::EstimateOptions options;
  options.use_person_masks = !o.no_person_masks;
  if (o.seed_set) options.config.seed = o.seed;
  const char* last_stage = "";
  if (!o.quiet) {
    options.progress = [&last_stage](const char* stage, size_t done, size_t total) {
      // One line per stage and every 10th frame, so long runs show progress.
      if (std::string(stage) != last_stage || done % 10 == 0) {
        std::cerr << "artseg estimate: " << stage << " " << done << "/" << total << "\n";
        last_stage = stage;
      }
    };
  }
  app::EstimateRun result;
  try {
    result = app::run_estimate(o.recording, options);
  } catch (const io::IoError& e) {
    std::cerr << "artseg estimate: error: " << e.what() << "\n";
    return kExitFailure;
  }
  if (o.no_timing) result.result.timing_ms.clear();
  try {
    io::write_result(o.out_dir, result.result);
  } catch (const io::IoError& e) {
    std::cerr << "artseg estimate: error: " << e.what() << "\n";
    return kExitFailure;
  }
  const io::EstimateResult& r = result.result;
  if (!r.ok()) {
    std::cerr << "artseg estimate: " << r.status << ": " << r.message << "\n";
    return kExitFailure;
  }
  std::cout << "type " << r.type << "\naxis.direction " << r.axis_direction[0] << " " << r.axis_direction[1]
            << " " << r.axis_direction[2] << "\n";
  if (r.type == "revolute") {
    std::cout << "axis.point " << r.axis_point[0] << " " << r.axis_point[1] << " " << r.axis_point[2] << "\n";
  }
  std::cout << "range " << r.range[0] << " " << r.range[1] << (r.type == "revolute" ? " rad" : " m") << "\n"
            << "frames " << r.states.size() << " (used " << r.frames_used.size() << ")\n"
            << "wrote " << o.out_dir << "/result.json and " << r.masks.size() << " masks\n";
  return kExitOk;
}

CommandRun setup(CLI::App& app) {
  auto options = std::make_shared<Options>();
  app.add_option("RECORDING", options->recording, "artseg-recording/1 folder")->required();
  app.add_option("--out", options->out_dir, "output folder for result.json and masks/")->required();
  app.add_flag("--no-person-masks", options->no_person_masks, "ignore the recording's person masks");
  app.add_flag("--no-timing", options->no_timing, "leave timing_ms out (byte-identical reruns)");
  app.add_flag("--quiet", options->quiet, "no progress on stderr");
  app.add_option("--seed", options->seed, "seed of the random choices (RANSAC)")->each([options](const std::string&) {
    options->seed_set = true;
  });
  return [options] { return run(*options); };
}

const bool registered =
    register_command({"estimate", "Estimate joint, states and part masks from a recording", &setup});

}  // namespace
}  // namespace artseg::cli
