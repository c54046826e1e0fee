// `artseg fit-track FILE [--config-seed N] [--pretty]`: fits a prismatic or
// revolute joint to a 3D trajectory file (io/trajectory_file.hpp) with
// artseg_fit_track() and prints an artseg-track-fit/1 JSON object on stdout.
// Exit 0 on a fit; 1 when the file cannot be read or parsed (message on
// stderr) or the fit fails (JSON with status + message on stdout, message on
// stderr); 2 on a usage error.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "artseg/artseg.h"
#include "cli/command_registry.hpp"
#include "io/io_error.hpp"
#include "io/trajectory_file.hpp"

namespace artseg::cli {
namespace {

constexpr const char* kTrackFitFormat = "artseg-track-fit/1";
constexpr const char* kCommandName = "fit-track";
constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;
constexpr int kPrettyIndent = 2;

struct Options {
  std::string file;
  std::string seed_text;  // empty: the config's default seed
  bool pretty = false;
};

// A decimal unsigned 64-bit integer, nothing else (CLI11 2.1 would wrap "-1" and 2^64).
std::optional<std::uint64_t> parse_seed(const std::string& text) {
  std::uint64_t seed = 0;
  const char* last = text.data() + text.size();
  const auto [end, error] = std::from_chars(text.data(), last, seed);
  if (text.empty() || error != std::errc() || end != last) return std::nullopt;
  return seed;
}

nlohmann::json vec3(const double* v) { return nlohmann::json::array({v[0], v[1], v[2]}); }

nlohmann::json fit_json(const artseg_track_fit_t& fit, const std::vector<double>& states,
                        size_t point_count) {
  nlohmann::json out;
  out["format"] = kTrackFitFormat;
  out["status"] = artseg_status_name(ARTSEG_OK);
  out["type"] = artseg_joint_type_name(fit.type);
  out["axis"] = {{"direction", vec3(fit.axis_direction)}, {"point", vec3(fit.axis_point)}};
  out["states"] = states;
  out["radius_m"] = fit.radius_m;
  out["swept_angle_deg"] = fit.swept_angle_rad * kDegreesPerRadian;
  out["type_confidence"] = fit.type_confidence;
  out["inlier_count"] = fit.inlier_count;
  out["rms_residual_m"] = fit.rms_residual_m;
  out["point_count"] = point_count;
  return out;
}

int run(const Options& options) {
  const std::string prefix = std::string("artseg ") + kCommandName + ": ";
  io::Trajectory trajectory;
  try {
    trajectory = io::read_trajectory_file(options.file);
  } catch (const io::IoError& e) {
    std::cerr << prefix << "error: " << e.what() << "\n";
    return kExitFailure;
  }

  artseg_config_t config;
  artseg_config_default(&config);
  if (!options.seed_text.empty()) config.seed = *parse_seed(options.seed_text);  // checked by CLI11

  const std::vector<double> xyz = trajectory.interleaved_xyz();
  const size_t point_count = trajectory.points_m.size();
  std::vector<double> states(point_count, 0.0);
  artseg_track_fit_t fit{};
  const artseg_status status = artseg_fit_track(&config, xyz.data(), point_count, states.data(), &fit);
  const int indent = options.pretty ? kPrettyIndent : -1;
  if (status != ARTSEG_OK) {
    nlohmann::json out;
    out["format"] = kTrackFitFormat;
    out["status"] = artseg_status_name(status);
    out["message"] = artseg_status_string(status);
    out["point_count"] = point_count;
    std::cout << out.dump(indent) << "\n";
    std::cerr << prefix << options.file << ": fit failed (" << artseg_status_name(status)
              << "): " << artseg_status_string(status) << "\n";
    return kExitFailure;
  }
  std::cout << fit_json(fit, states, point_count).dump(indent) << "\n";
  return kExitOk;
}

CommandRun setup(CLI::App& app) {
  auto options = std::make_shared<Options>();
  app.add_option("FILE", options->file,
                 "Trajectory: lines of `x y z` in metres (extra columns ignored; # comments), "
                 "or CSV with a header naming x, y, z")
      ->required();
  app.add_option("--config-seed", options->seed_text, "Seed of the RANSAC fits (default: the config's)")
      ->type_name("UINT64")
      ->check(CLI::Validator(
          [](std::string& text) {
            return parse_seed(text) ? std::string() : "not an unsigned 64-bit integer: " + text;
          },
          "UINT64"));
  app.add_flag("--pretty", options->pretty, "Indent the JSON output");
  return [options] { return run(*options); };
}

const bool registered =
    register_command({kCommandName, "Fit a prismatic or revolute joint to a 3D trajectory file", &setup});

}  // namespace
}  // namespace artseg::cli
