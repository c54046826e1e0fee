#include "bench/floor.hpp"

#include "bench/cpu_clock.hpp"
#include "io/png_image.hpp"
#include "io/recording_paths.hpp"
#include "io/recording_reader.hpp"

namespace artseg::bench {
namespace {

volatile double g_sink = 0.0;

}  // namespace

FloorRun decode_and_backproject(const std::string& dir) {
  FloorRun run;
  const double start_ms = cpu_ms();
  const io::RecordingManifest manifest = io::read_manifest(dir);
  const double fx = manifest.camera.fx, fy = manifest.camera.fy;
  const double cx = manifest.camera.cx, cy = manifest.camera.cy;
  std::vector<std::string> paths{io::join_path(dir, io::kBackgroundDepthFile)};
  for (int index : manifest.frame_indices) paths.push_back(io::frame_file(dir, index, io::FrameFileKind::kDepth));
  double sum = 0.0;
  for (const std::string& path : paths) {
    const io::DepthImage image = io::read_depth_png(path);
    for (int v = 0; v < image.height; ++v) {
      const double y_over_z = (v - cy) / fy;
      for (int u = 0; u < image.width; ++u) {
        const uint16_t count = image.counts[static_cast<size_t>(v) * static_cast<size_t>(image.width) +
                                            static_cast<size_t>(u)];
        if (count == 0) continue;
        const double z = count * manifest.depth_unit_m;
        sum += (u - cx) / fx * z + y_over_z * z + z;
        ++run.points;
      }
    }
    ++run.images;
  }
  g_sink = sum;
  run.ms = cpu_ms() - start_ms;
  return run;
}

}  // namespace artseg::bench
