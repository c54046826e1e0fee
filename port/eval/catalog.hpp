// `artseg catalog`: every scene of the fixture catalog rendered (cached by the
// scene hash) and measured with the hand-trajectory baseline and the full
// estimator. A measuring tool: accuracy is reported, never judged.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/evaluate.hpp"

namespace artseg::eval {

// A scene's recording in the cache: <cache>/<stem>/, with <cache>/<stem>.stamp
// holding the scene hash it was rendered from.
struct CachedRecording {
  std::string scene;  // the scene file's stem
  std::string recording_dir;
  std::string hash;
  bool rendered = false;   // false: the cached render was reused
  double render_ms = 0.0;  // rendering + writing (0 when reused)
  size_t frame_count = 0;
};

std::string stamp_path(const std::string& cache_dir, const std::string& scene);

// Renders the scene into the cache unless the stamp holds its hash and the
// recording's manifest reads. The stamp is removed before and written after
// the recording, so an interrupted render is redone. seed_offset is added to
// the scene's seed: another take of the same scene (sensor noise, grip,
// detector), with its own hash. IoError for an unreadable or invalid scene
// (naming the file) or a failed write.
CachedRecording ensure_rendered(const std::string& scene_path, const std::string& cache_dir,
                                uint64_t seed_offset = 0);

// The *.json files of `dir` whose stem contains `filter`, sorted by name.
// IoError when the folder cannot be listed.
std::vector<std::string> list_scene_files(const std::string& dir, const std::string& filter);

struct CatalogOptions {
  std::string scenes_dir = "fixtures/scenes";
  std::string cache_dir = "build/catalog-cache";
  bool baseline_only = false;
  bool use_person_masks = true;
  std::string filter;
  // The full estimator's seed (config.seed) instead of the default: runs
  // with a few seeds show how much each figure moves for no real reason.
  std::optional<uint64_t> seed;
  // Added to every scene's render seed (ensure_rendered): another take of
  // each scene. Give each offset its own cache_dir, or every run re-renders.
  uint64_t render_seed_offset = 0;
  // Threads for the estimator's searches (app::EstimateOptions::threads): the
  // same table for any count, which is what a run with 2 checks.
  uint32_t threads = 1;
  std::function<void(const std::string&)> log;  // progress lines; may be empty
};

inline constexpr const char* kMethodBaseline = "hand-baseline";
inline constexpr const char* kMethodFull = "full";

struct CatalogRow {
  std::string scene;
  std::string method;
  std::optional<Evaluation> evaluation;  // nullopt: error (an I/O failure)
  std::string error;
};

struct MethodSummary {
  std::string method;
  size_t rows = 0, ok_rows = 0, type_correct = 0;
  std::optional<double> median_direction_deg, worst_direction_deg;     // ok rows
  std::optional<double> median_axis_point_m, worst_axis_point_m;       // revolute, both revolute
  std::optional<double> median_state_error_cm;                         // prismatic truth, type correct
  std::optional<double> median_state_error_deg;                        // revolute truth, type correct
  std::optional<double> median_iou;
};

struct CatalogReport {
  std::vector<CachedRecording> recordings;
  std::vector<CatalogRow> rows;
  std::vector<MethodSummary> summaries;
  double wall_ms = 0.0;
  size_t errors = 0;  // rows or scenes that could not run
  std::vector<std::string> error_messages;
};

MethodSummary summarize(const std::string& method, const std::vector<CatalogRow>& rows);

// Scene by scene: render (cached), baseline, full estimator (unless
// baseline_only). The results are also written, for `artseg eval` and a look
// at the states: <cache>/<stem>.baseline/ and <cache>/<stem>.result/.
// Failures of one scene are recorded and the next scene runs.
CatalogReport run_catalog(const CatalogOptions& options);

std::string format_catalog_text(const CatalogReport& report);
nlohmann::json catalog_json(const CatalogReport& report);

}  // namespace artseg::eval
