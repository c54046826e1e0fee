#include "app/write_estimate.hpp"

#include <cstdio>
#include <filesystem>
#include <set>

#include "app/overlay.hpp"
#include "app/part_geometry.hpp"
#include "app/part_ply.hpp"
#include "io/atomic_file.hpp"
#include "io/io_error.hpp"
#include "io/pinhole_camera.hpp"
#include "io/png_image.hpp"
#include "io/ply_file.hpp"
#include "io/recording_paths.hpp"
#include "io/recording_reader.hpp"
#include "io/staged_output.hpp"

namespace artseg::app {
namespace {

namespace fs = std::filesystem;

void report(const OutputOptions& options, const char* stage, size_t done, size_t total) {
  if (options.progress) options.progress(stage, done, total);
}

std::string overlay_file(const std::string& dir, int frame_index) {
  return io::join_path(dir, io::frame_stem(frame_index) + kOverlaySuffix);
}

// The NNNNNN_overlay.png files already in dir (an earlier run's pictures).
std::vector<std::string> existing_overlays(const std::string& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return found;
  const std::string suffix = kOverlaySuffix;
  for (fs::directory_iterator it(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() == 6 + suffix.size() && name.compare(6, suffix.size(), suffix) == 0 &&
        name.find_first_not_of("0123456789") == 6) {
      found.push_back(io::join_path(dir, name));
    }
  }
  if (ec) throw io::IoError(dir, "cannot list folder: " + ec.message());
  return found;
}

size_t count_on(const io::MaskImage& mask) {
  size_t on = 0;
  for (uint8_t value : mask.values) on += value != 0 ? 1u : 0u;
  return on;
}

std::string state_caption(const io::EstimateResult& r, size_t position) {
  char text[96];
  const bool revolute = r.type == "revolute";
  const double state = r.states[position];
  std::snprintf(text, sizeof text, "frame %06d  %s  state %.3f %s", r.frame_indices[position], r.type.c_str(),
                revolute ? state * 180.0 / 3.14159265358979323846 : state, revolute ? "deg" : "m");
  return text;
}

void stage_ply(const std::string& recording_dir, const io::RecordingManifest& manifest, const EstimateRun& run,
               const std::string& path, io::StagedOutput& output) {
  const io::EstimateResult& r = run.result;
  size_t best = 0;
  for (size_t k = 1; k < r.masks.size(); ++k) {
    if (count_on(r.masks[k]) > count_on(r.masks[best])) best = k;
  }
  const io::Frame frame = io::read_frame(recording_dir, manifest, r.frame_indices[best]);
  const geometry::PinholeCamera camera = io::pinhole_camera(manifest.camera);
  const geometry::Joint joint = joint_of(r);
  const PartPoints part = part_points_at_reference(camera, manifest.depth_unit_m, frame.depth, r.masks[best],
                                                   frame.color ? &*frame.color : nullptr, joint, r.states[best]);
  const std::optional<AxisSegment> axis = axis_segment(joint, part.points_m, r.range);
  if (!axis) throw io::IoError(path, "no PLY: the part mask of every frame is empty");
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) io::make_directories(parent.string());
  io::write_ply(output.stage_file(path), part_ply(part, *axis, joint, {r.frame_indices[best], r.states[best], r.type}));
}

void stage_overlays(const std::string& recording_dir, const io::RecordingManifest& manifest, const EstimateRun& run,
                    const std::string& dir, io::StagedOutput& output, const OutputOptions& options) {
  const io::EstimateResult& r = run.result;
  const geometry::PinholeCamera camera = io::pinhole_camera(manifest.camera);
  const geometry::Joint joint = joint_of(r);
  const std::vector<size_t> positions = overlay_positions(r.frame_indices.size());
  io::make_directories(dir);
  for (size_t n = 0; n < positions.size(); ++n) {
    report(options, "writing overlays", n + 1, positions.size());
    const size_t k = positions[n];
    const io::Frame frame = io::read_frame(recording_dir, manifest, r.frame_indices[k]);
    OverlayInputs in;
    in.camera = &camera;
    in.depth_unit_m = manifest.depth_unit_m;
    in.depth = &frame.depth;
    in.color = frame.color ? &*frame.color : nullptr;
    in.mask = &r.masks[k];
    in.joint = &joint;
    in.range = r.range;
    in.hand_track_px = &run.hand_track_px;
    in.position = k;
    in.caption = state_caption(r, k);
    io::write_color_png(output.stage_file(overlay_file(dir, r.frame_indices[k])), draw_overlay(in));
  }
}

}  // namespace

void write_estimate_outputs(const std::string& recording_dir, const EstimateRun& run, const OutputOptions& options) {
  const io::EstimateResult& r = run.result;
  const bool pictures = r.ok() && !r.masks.empty();
  io::StagedOutput output;
  std::set<std::string> written;
  if (!options.ply_path.empty()) {
    if (pictures) {
      report(options, "writing ply", 1, 1);
      stage_ply(recording_dir, io::read_manifest(recording_dir), run, options.ply_path, output);
    } else {
      output.stage_removal(options.ply_path);
    }
  }
  if (!options.overlay_dir.empty()) {
    if (pictures) {
      stage_overlays(recording_dir, io::read_manifest(recording_dir), run, options.overlay_dir, output, options);
      for (size_t k : overlay_positions(r.frame_indices.size())) {
        written.insert(overlay_file(options.overlay_dir, r.frame_indices[k]));
      }
    }
    for (const std::string& stale : existing_overlays(options.overlay_dir)) {
      if (written.count(stale) == 0) output.stage_removal(stale);
    }
  }
  report(options, "writing masks", 1, 1);
  io::stage_result(options.out_dir, r, output);
  output.commit();
}

}  // namespace artseg::app
