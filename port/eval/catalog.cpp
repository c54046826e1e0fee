#include "eval/catalog.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "app/run_estimate.hpp"
#include "eval/hand_baseline.hpp"
#include "io/atomic_file.hpp"
#include "io/io_error.hpp"
#include "io/recording_paths.hpp"
#include "io/recording_reader.hpp"
#include "io/recording_writer.hpp"
#include "render/render.hpp"
#include "render/scene_json.hpp"

namespace artseg::eval {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::string stem_of(const std::string& path) { return std::filesystem::path(path).stem().string(); }

std::string trimmed(const std::string& text) {
  const size_t end = text.find_last_not_of(" \t\r\n");
  return end == std::string::npos ? "" : text.substr(0, end + 1);
}

bool cache_valid(const std::string& stamp, const std::string& hash, const std::string& recording_dir) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(stamp, ec)) return false;
  try {
    if (trimmed(io::read_file_text(stamp)) != hash) return false;
    io::read_manifest(recording_dir);
  } catch (const io::IoError&) {
    return false;
  }
  return true;
}

std::optional<double> median(std::vector<double> v) {
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::optional<double> worst(const std::vector<double>& v) {
  if (v.empty()) return std::nullopt;
  return *std::max_element(v.begin(), v.end());
}

std::string fixed(const std::optional<double>& v, int digits) {
  if (!v) return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << *v;
  return s.str();
}

std::string state_cell(const Evaluation& e) {
  const std::optional<double> v = e.state_error_display();
  if (!v) return "-";
  return fixed(v, 2) + (e.state_unit == "rad" ? " deg" : " cm");
}

nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

void log(const CatalogOptions& options, const std::string& line) {
  if (options.log) options.log(line);
}

CatalogRow run_method(const std::string& method, const CachedRecording& recording, const CatalogOptions& options) {
  CatalogRow row;
  row.scene = recording.scene;
  row.method = method;
  try {
    if (method == kMethodBaseline) {
      HandBaselineOptions baseline;
      baseline.use_person_masks = options.use_person_masks;
      const io::EstimateResult result = run_hand_baseline(recording.recording_dir, baseline);
      io::write_result(io::join_path(options.cache_dir, recording.scene + ".baseline"), result);
      row.evaluation = evaluate_recording(recording.recording_dir, result, "hand baseline", false);
    } else {
      app::EstimateOptions estimate;
      estimate.use_person_masks = options.use_person_masks;
      if (options.seed) estimate.config.seed = *options.seed;
      estimate.threads = options.threads;
      const Clock::time_point start = Clock::now();
      app::EstimateRun run = app::run_estimate(recording.recording_dir, estimate);
      // A failed run has no timing_ms; its row still shows how long it took.
      if (run.result.timing_ms.count("total") == 0) run.result.timing_ms["total"] = ms_since(start);
      const std::string result_dir = io::join_path(options.cache_dir, recording.scene + ".result");
      io::write_result(result_dir, run.result);
      row.evaluation = evaluate_recording(recording.recording_dir, run.result, io::join_path(result_dir, "result.json"));
    }
  } catch (const io::IoError& e) {
    row.error = e.what();
  }
  return row;
}

}  // namespace

std::string stamp_path(const std::string& cache_dir, const std::string& scene) {
  return io::join_path(cache_dir, scene + ".stamp");
}

CachedRecording ensure_rendered(const std::string& scene_path, const std::string& cache_dir,
                                uint64_t seed_offset) {
  render::Scene scene;
  try {
    scene = render::load_scene(scene_path);
  } catch (const render::SceneError& e) {
    throw io::IoError(scene_path, e.what());
  }
  scene.seed += seed_offset;
  CachedRecording cached;
  cached.scene = stem_of(scene_path);
  cached.recording_dir = io::join_path(cache_dir, cached.scene);
  // The hash covers the scene file's text; another take is stamped apart.
  cached.hash = render::scene_hash_hex(scene);
  if (seed_offset != 0) cached.hash += "+seed" + std::to_string(seed_offset);
  const std::string stamp = stamp_path(cache_dir, cached.scene);
  if (!cache_valid(stamp, cached.hash, cached.recording_dir)) {
    const Clock::time_point start = Clock::now();
    io::make_directories(cache_dir);
    std::error_code ignored;
    std::filesystem::remove(stamp, ignored);
    io::Recording recording;
    try {
      recording = render::render_scene(scene);
    } catch (const std::invalid_argument& e) {
      throw io::IoError(scene_path, std::string("cannot be rendered: ") + e.what());
    }
    io::write_recording(cached.recording_dir, recording);
    io::write_file_atomic(stamp, cached.hash + "\n");
    cached.rendered = true;
    cached.render_ms = ms_since(start);
  }
  cached.frame_count = io::read_manifest(cached.recording_dir).frame_indices.size();
  return cached;
}

std::vector<std::string> list_scene_files(const std::string& dir, const std::string& filter) {
  std::vector<std::string> files;
  std::error_code ec;
  std::filesystem::directory_iterator it(dir, ec);
  if (ec) throw io::IoError(dir, "cannot list the scene folder: " + ec.message());
  for (const auto& entry : it) {
    const std::filesystem::path& p = entry.path();
    if (p.extension() != ".json" || !entry.is_regular_file(ec)) continue;
    if (p.stem().string().find(filter) == std::string::npos) continue;
    files.push_back(p.string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

MethodSummary summarize(const std::string& method, const std::vector<CatalogRow>& rows) {
  MethodSummary s;
  s.method = method;
  std::vector<double> direction, point, state_cm, state_deg, iou;
  for (const CatalogRow& row : rows) {
    if (row.method != method) continue;
    ++s.rows;
    if (!row.evaluation || !row.evaluation->ok()) continue;
    const Evaluation& e = *row.evaluation;
    ++s.ok_rows;
    if (e.type_correct) ++s.type_correct;
    if (e.axis_direction_error_deg) direction.push_back(*e.axis_direction_error_deg);
    if (e.axis_point_error_m) point.push_back(*e.axis_point_error_m);
    if (e.state_error_display()) (e.state_unit == "rad" ? state_deg : state_cm).push_back(*e.state_error_display());
    if (e.mask_iou) iou.push_back(*e.mask_iou);
  }
  s.median_direction_deg = median(direction);
  s.worst_direction_deg = worst(direction);
  s.median_axis_point_m = median(point);
  s.worst_axis_point_m = worst(point);
  s.median_state_error_cm = median(state_cm);
  s.median_state_error_deg = median(state_deg);
  s.median_iou = median(iou);
  return s;
}

CatalogReport run_catalog(const CatalogOptions& options) {
  const Clock::time_point start = Clock::now();
  CatalogReport report;
  const std::vector<std::string> scenes = list_scene_files(options.scenes_dir, options.filter);
  if (scenes.empty()) {
    throw io::IoError(options.scenes_dir, "no scene file (*.json)" +
                                              (options.filter.empty() ? "" : " matching \"" + options.filter + "\""));
  }
  std::vector<std::string> methods = {kMethodBaseline};
  if (!options.baseline_only) methods.push_back(kMethodFull);
  for (const std::string& scene_path : scenes) {
    CachedRecording recording;
    try {
      recording = ensure_rendered(scene_path, options.cache_dir, options.render_seed_offset);
    } catch (const io::IoError& e) {
      ++report.errors;
      report.error_messages.push_back(e.what());
      log(options, std::string("error: ") + e.what());
      continue;
    }
    log(options, recording.scene + ": " + std::to_string(recording.frame_count) + " frames, " +
                     (recording.rendered ? "rendered in " + fixed(recording.render_ms, 0) + " ms"
                                         : "cached (hash " + recording.hash + ")"));
    report.recordings.push_back(recording);
    for (const std::string& method : methods) {
      const Clock::time_point method_start = Clock::now();
      CatalogRow row = run_method(method, recording, options);
      if (!row.evaluation) {
        ++report.errors;
        report.error_messages.push_back(row.error);
        log(options, "  " + method + ": error: " + row.error);
      } else {
        log(options, "  " + method + ": " + row.evaluation->status + " in " + fixed(ms_since(method_start), 0) +
                         " ms");
      }
      report.rows.push_back(std::move(row));
    }
  }
  for (const std::string& method : methods) report.summaries.push_back(summarize(method, report.rows));
  report.wall_ms = ms_since(start);
  return report;
}

std::string format_catalog_text(const CatalogReport& report) {
  std::ostringstream s;
  size_t scene_width = 5;
  for (const CatalogRow& row : report.rows) scene_width = std::max(scene_width, row.scene.size());
  const auto cell = [&s](const std::string& text, size_t width) { s << std::left << std::setw(static_cast<int>(width)) << text << " "; };
  const auto right = [&s](const std::string& text, size_t width) {
    s << std::right << std::setw(static_cast<int>(width)) << text << " ";
  };
  cell("scene", scene_width);
  cell("method", 13);
  cell("status", 18);
  cell("type", 9);
  right("dir err deg", 11);
  right("axis pos cm", 11);
  right("state err", 11);
  right("IoU", 5);
  right("runtime ms", 10);
  s << "\n";
  for (const CatalogRow& row : report.rows) {
    cell(row.scene, scene_width);
    cell(row.method, 13);
    if (!row.evaluation) {
      s << "error: " << row.error << "\n";
      continue;
    }
    const Evaluation& e = *row.evaluation;
    cell(e.status, 18);
    cell(e.ok() ? (e.type_correct ? "ok" : "WRONG") : "failed", 9);
    right(fixed(e.axis_direction_error_deg, 2), 11);
    right(e.axis_point_error_m ? fixed(*e.axis_point_error_m * 100.0, 2) : "-", 11);
    right(state_cell(e), 11);
    right(fixed(e.mask_iou, 3), 5);
    right(fixed(e.runtime_ms, 0), 10);
    s << "\n";
  }
  s << "\n";
  for (const MethodSummary& m : report.summaries) {
    s << m.method << ": type correct " << m.type_correct << "/" << m.rows << " (" << m.ok_rows << " ok)"
      << ", direction err median " << fixed(m.median_direction_deg, 2) << " worst " << fixed(m.worst_direction_deg, 2)
      << " deg, axis pos err (revolute) median "
      << (m.median_axis_point_m ? fixed(*m.median_axis_point_m * 100.0, 2) : "-") << " worst "
      << (m.worst_axis_point_m ? fixed(*m.worst_axis_point_m * 100.0, 2) : "-") << " cm, state err median "
      << fixed(m.median_state_error_cm, 2) << " cm (prismatic) " << fixed(m.median_state_error_deg, 2)
      << " deg (revolute), IoU median " << fixed(m.median_iou, 3) << "\n";
  }
  size_t rendered = 0;
  double render_ms = 0.0;
  for (const CachedRecording& r : report.recordings) {
    if (!r.rendered) continue;
    ++rendered;
    render_ms += r.render_ms;
  }
  s << "recordings: " << report.recordings.size() << " (" << rendered << " rendered in " << fixed(render_ms, 0)
    << " ms, " << report.recordings.size() - rendered << " cached); wall time " << fixed(report.wall_ms, 0)
    << " ms; errors " << report.errors << "\n";
  for (const std::string& message : report.error_messages) s << "error: " << message << "\n";
  return s.str();
}

nlohmann::json catalog_json(const CatalogReport& report) {
  nlohmann::json j;
  j["format"] = "artseg-catalog/1";
  j["wall_ms"] = report.wall_ms;
  j["errors"] = report.error_messages;
  nlohmann::json recordings = nlohmann::json::array();
  for (const CachedRecording& r : report.recordings) {
    recordings.push_back({{"scene", r.scene},
                          {"hash", r.hash},
                          {"frames", r.frame_count},
                          {"rendered", r.rendered},
                          {"render_ms", r.render_ms}});
  }
  j["recordings"] = recordings;
  nlohmann::json rows = nlohmann::json::array();
  for (const CatalogRow& row : report.rows) {
    nlohmann::json r = row.evaluation ? evaluation_json(*row.evaluation) : nlohmann::json::object();
    r["scene"] = row.scene;
    r["method"] = row.method;
    if (!row.evaluation) r["error"] = row.error;
    rows.push_back(r);
  }
  j["rows"] = rows;
  nlohmann::json summaries = nlohmann::json::array();
  for (const MethodSummary& m : report.summaries) {
    summaries.push_back({{"method", m.method},
                         {"rows", m.rows},
                         {"ok_rows", m.ok_rows},
                         {"type_correct", m.type_correct},
                         {"median_direction_deg", optional_json(m.median_direction_deg)},
                         {"worst_direction_deg", optional_json(m.worst_direction_deg)},
                         {"median_axis_point_m", optional_json(m.median_axis_point_m)},
                         {"worst_axis_point_m", optional_json(m.worst_axis_point_m)},
                         {"median_state_error_cm", optional_json(m.median_state_error_cm)},
                         {"median_state_error_deg", optional_json(m.median_state_error_deg)},
                         {"median_iou", optional_json(m.median_iou)}});
  }
  j["summaries"] = summaries;
  return j;
}

}  // namespace artseg::eval
