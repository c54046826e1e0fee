// `artseg catalog`: render every scene of the fixture catalog (cached by scene
// hash) and measure the hand-trajectory baseline and the full estimator on it
// (eval/catalog.hpp). Exit 0 when everything ran, whatever the accuracy.
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "artseg/artseg.h"
#include "cli/command_registry.hpp"
#include "eval/catalog.hpp"
#include "io/atomic_file.hpp"
#include "io/io_error.hpp"

namespace artseg::cli {
namespace {

struct CatalogCliOptions {
  eval::CatalogOptions catalog;
  std::string json_path;
  bool no_person_masks = false;
  bool quiet = false;
};

int run_catalog(CatalogCliOptions& o) {
  o.catalog.use_person_masks = !o.no_person_masks;
  if (!o.quiet) o.catalog.log = [](const std::string& line) { std::cerr << "artseg catalog: " << line << "\n"; };
  eval::CatalogReport report;
  try {
    report = eval::run_catalog(o.catalog);
  } catch (const io::IoError& e) {
    std::cerr << "artseg catalog: error: " << e.what() << "\n";
    return kExitFailure;
  }
  std::cout << eval::format_catalog_text(report);
  if (!o.json_path.empty()) {
    try {
      io::write_file_atomic(o.json_path, eval::catalog_json(report).dump(2) + "\n");
    } catch (const io::IoError& e) {
      std::cerr << "artseg catalog: error: " << e.what() << "\n";
      return kExitFailure;
    }
  }
  return report.errors == 0 ? kExitOk : kExitFailure;
}

CommandRun setup(CLI::App& app) {
  auto options = std::make_shared<CatalogCliOptions>();
  app.add_option("--scenes", options->catalog.scenes_dir, "folder of scene JSON files")
      ->capture_default_str();
  app.add_option("--cache", options->catalog.cache_dir, "rendered recordings, keyed by scene hash")
      ->capture_default_str();
  app.add_option("--json", options->json_path, "also write the table and summaries as JSON to this file");
  app.add_flag("--baseline-only", options->catalog.baseline_only, "only the hand-trajectory baseline");
  app.add_flag("--no-person-masks", options->no_person_masks, "ignore the recordings' person masks");
  app.add_option("--filter", options->catalog.filter, "only scenes whose file name contains this");
  app.add_option("--seed", options->catalog.seed,
                 "the full estimator's seed (RANSAC) instead of the default; a few seeds show the figures' spread");
  app.add_option("--render-seed-offset", options->catalog.render_seed_offset,
                 "added to every scene's render seed: another take of each scene (give it its own --cache)");
  app.add_option("--threads", options->catalog.threads,
                 "threads for the estimator's nearest-neighbour searches (the same table for any count)")
      ->check(CLI::Range(1u, static_cast<unsigned>(ARTSEG_MAX_TASKS)));
  app.add_flag("--quiet", options->quiet, "no progress on stderr");
  return [options] { return run_catalog(*options); };
}

const bool registered = register_command(
    {"catalog", "Render the scene catalog and measure the baseline and the estimator on it", &setup});

}  // namespace
}  // namespace artseg::cli
