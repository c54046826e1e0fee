#include "bench/floor.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "bench/cpu_clock.hpp"
#include "io/atomic_file.hpp"
#include "io/io_error.hpp"
#include "io/png_image.hpp"
#include "io/recording_paths.hpp"
#include "io/recording_reader.hpp"

namespace artseg::bench {
namespace {

volatile double g_sink = 0.0;

io::DepthImage read_depth(const std::string& path, FloorDecoder decoder) {
  if (decoder == FloorDecoder::kArtseg) return io::read_depth_png(path);
  std::vector<unsigned char> bytes = io::read_file_bytes(path);
  const cv::Mat image =
      cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1, bytes.data()), cv::IMREAD_UNCHANGED);
  if (image.empty() || image.type() != CV_16UC1) throw io::IoError(path, "OpenCV cannot decode a 16-bit depth PNG");
  io::DepthImage depth;
  depth.width = image.cols;
  depth.height = image.rows;
  depth.counts.assign(image.ptr<uint16_t>(0), image.ptr<uint16_t>(0) + image.total());
  return depth;
}

}  // namespace

FloorRun decode_and_backproject(const std::string& dir, FloorDecoder decoder) {
  FloorRun run;
  const double start_ms = cpu_ms();
  const io::RecordingManifest manifest = io::read_manifest(dir);
  const double fx = manifest.camera.fx, fy = manifest.camera.fy;
  const double cx = manifest.camera.cx, cy = manifest.camera.cy;
  std::vector<std::string> paths{io::join_path(dir, io::kBackgroundDepthFile)};
  for (int index : manifest.frame_indices) paths.push_back(io::frame_file(dir, index, io::FrameFileKind::kDepth));
  double sum = 0.0;
  for (const std::string& path : paths) {
    const io::DepthImage image = read_depth(path, decoder);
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
