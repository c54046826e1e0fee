#include "bench/push_breakdown.hpp"

#include <vector>

#include "bench/cpu_clock.hpp"
#include "bench/core_run.hpp"
#include "api/camera_conversion.hpp"
#include "bench/stats.hpp"
#include "cloud/frame_cloud.hpp"
#include "io/pinhole_camera.hpp"
#include "cloud/labels.hpp"
#include "cloud/normals.hpp"
#include "cloud/queries.hpp"
#include "cloud/ray_table.hpp"
#include "pipeline/settings.hpp"
#include "track/hand_track.hpp"
#include "util/arena.hpp"

namespace artseg::bench {
namespace {

double now_ms() { return cpu_ms(); }

// The buffers push_frame uses, from one arena.
struct Buffers {
  Span<cloud::Vec2f> rays;
  Span<float> depth_table;
  Span<cloud::PixelLabel> labels;
  Span<uint8_t> scratch;
  Span<uint32_t> queries;
  cloud::FrameCloud background, cloud;
  cloud::VoxelScratch voxels;
  void layout(Arena& arena, size_t pixels, const pipeline::EstimatorSettings& s) {
    const size_t background_capacity = s.background_capacity_factor * s.max_points_per_frame;
    rays = arena.allocate<cloud::Vec2f>(pixels);
    depth_table = arena.allocate<float>(cloud::DepthTable::kEntries);
    labels = arena.allocate<cloud::PixelLabel>(pixels);
    scratch = arena.allocate<uint8_t>(pixels);
    queries = arena.allocate<uint32_t>(s.max_queries_per_frame);
    background.reserve(arena, background_capacity);
    cloud.reserve(arena, s.max_points_per_frame);
    voxels.reserve(arena, background_capacity, pixels);
  }
};

bool labelled(cloud::PixelLabel label) {
  return label == cloud::PixelLabel::kStatic || label == cloud::PixelLabel::kDynamic;
}

volatile float g_sink = 0.0f;  // keeps the standalone loops from being optimised away

}  // namespace

PushBreakdown push_breakdown(const LoadedWorkload& workload, const artseg_config_t& config) {
  const pipeline::EstimatorSettings settings = pipeline::make_settings(config);
  const artseg_camera_t c_camera = io::c_camera(workload.recording.camera, workload.recording.depth_unit_m);
  const geometry::PinholeCamera camera = api::to_camera(c_camera);
  const size_t pixels = static_cast<size_t>(camera.width) * static_cast<size_t>(camera.height);
  const auto width = static_cast<size_t>(camera.width);
  Buffers b;
  Arena measuring;
  b.layout(measuring, pixels, settings);
  std::vector<unsigned char> memory(measuring.high_water() + 64);
  Arena arena(memory.data(), memory.size());
  b.layout(arena, pixels, settings);
  cloud::RayTable rays;
  rays.build(camera, b.rays);
  cloud::DepthTable depth_table;
  depth_table.build(c_camera.depth_unit_m, settings.cloud.labels, b.depth_table);

  const cloud::DepthView background{workload.recording.background_depth.counts.data(), camera.width, camera.height,
                                    width, c_camera.depth_unit_m};
  std::vector<double> hand, labels, backproject, normals, cloud_ms, tree, queries;
  double points = 0.0, labelled_pixels = 0.0;
  bool background_built = false;
  for (const PushFrame& f : workload.frames) {
    if (!f.has_hand) continue;
    const cloud::DepthView view{f.depth.data(), camera.width, camera.height, width, c_camera.depth_unit_m};
    const cloud::MaskView person{f.person_mask.empty() ? nullptr : f.person_mask.data(), camera.width,
                                 camera.height, width};
    double t = now_ms();
    const track::HandObservation observed =
        track::observe_hand(view, camera, f.keypoints_uvc.data(), person, settings.hand);
    const double hand_ms = now_ms() - t;
    if (!observed.detected) continue;
    const cloud::Vec3f hand_m = observed.centroid_m.cast<float>();
    if (!background_built) {
      cloud::label_pixels(background, background, cloud::MaskView{}, depth_table, settings.cloud.labels, b.scratch,
                          b.labels);
      cloud::build_frame_cloud(background, Span<const cloud::PixelLabel>(b.labels.data(), pixels), rays, depth_table,
                               &hand_m, settings.cloud, b.voxels, b.background);
      background_built = true;
    }
    hand.push_back(hand_ms);
    t = now_ms();
    cloud::label_pixels(view, background, person, depth_table, settings.cloud.labels, b.scratch, b.labels);
    labels.push_back(now_ms() - t);

    // Standalone back-projection and normals over the pixels the cloud pass visits.
    t = now_ms();
    float sum = 0.0f;
    size_t count = 0;
    for (size_t k = 0; k < pixels; ++k) {
      if (!labelled(b.labels[k])) continue;
      const float z = depth_table.metres(f.depth[k]);
      sum += rays.point(k, z).x();
      ++count;
    }
    backproject.push_back(now_ms() - t);
    labelled_pixels += static_cast<double>(count);
    const float roi2 = settings.cloud.roi_radius_m * settings.cloud.roi_radius_m;
    t = now_ms();
    for (int v = 0; v < camera.height; ++v) {
      for (int u = 0; u < camera.width; ++u) {
        const size_t k = static_cast<size_t>(v) * width + static_cast<size_t>(u);
        if (!labelled(b.labels[k])) continue;
        const float z = depth_table.metres(f.depth[k]);
        if (z <= 0.0f || (rays.point(k, z) - hand_m).squaredNorm() > roi2) continue;
        cloud::Vec3f n = cloud::Vec3f::Zero();
        if (cloud::normal_at(view, depth_table, rays, u, v, z, settings.cloud.normals, n)) sum += n.z();
      }
    }
    normals.push_back(now_ms() - t);
    g_sink = sum;

    t = now_ms();
    cloud::build_frame_cloud(view, Span<const cloud::PixelLabel>(b.labels.data(), pixels), rays, depth_table, &hand_m,
                             settings.cloud, b.voxels, b.cloud);
    cloud_ms.push_back(now_ms() - t);
    points += static_cast<double>(b.cloud.count);
    t = now_ms();
    b.cloud.tree.build(b.cloud.positions_m.data(), b.cloud.count, b.cloud.tree_order, b.cloud.tree_nodes,
                       b.voxels.tree_keys);
    tree.push_back(now_ms() - t);
    t = now_ms();
    cloud::select_queries(b.cloud, settings.query_voxel_m, b.voxels, b.queries);
    queries.push_back(now_ms() - t);
  }
  PushBreakdown r;
  r.frames = hand.size();
  if (r.frames == 0) return r;
  r.hand_ms = summarize(hand).median;
  r.labels_ms = summarize(labels).median;
  r.backproject_ms = summarize(backproject).median;
  r.normals_ms = summarize(normals).median;
  r.cloud_ms = summarize(cloud_ms).median;
  r.tree_ms = summarize(tree).median;
  r.queries_ms = summarize(queries).median;
  r.voxel_grid_ms = r.cloud_ms - r.tree_ms;
  r.points_per_frame = points / static_cast<double>(r.frames);
  r.labelled_pixels = labelled_pixels / static_cast<double>(r.frames);
  return r;
}

}  // namespace artseg::bench
