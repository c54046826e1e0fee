// `artseg eval RECORDING RESULT_DIR [--json]`: the accuracy of an
// artseg-result/1 against the recording's ground truth (eval/evaluate.hpp).
#include <exception>
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/command_registry.hpp"
#include "eval/evaluate.hpp"
#include "io/io_error.hpp"

namespace artseg::cli {
namespace {

struct EvalOptions {
  std::string recording;
  std::string result_dir;
  bool json = false;
};

int run_eval(const EvalOptions& o) {
  eval::Evaluation evaluation;
  try {
    evaluation = eval::evaluate_result_dir(o.recording, o.result_dir);
  } catch (const io::IoError& e) {
    std::cerr << "artseg eval: error: " << e.what() << "\n";
    return kExitFailure;
  }
  if (o.json) {
    std::cout << eval::evaluation_json(evaluation).dump(2) << "\n";
  } else {
    std::cout << eval::format_evaluation_text(evaluation);
  }
  return kExitOk;
}

CommandRun setup(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  app.add_option("RECORDING", options->recording, "artseg-recording/1 folder with ground_truth.json")->required();
  app.add_option("RESULT_DIR", options->result_dir, "artseg-result/1 folder (result.json + masks/)")->required();
  app.add_flag("--json", options->json, "print the metrics as JSON");
  return [options] { return run_eval(*options); };
}

const bool registered =
    register_command({"eval", "Accuracy of an estimate against the recording's ground truth", &setup});

}  // namespace
}  // namespace artseg::cli
