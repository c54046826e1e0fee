// The obvious frame cloud, as the oracle of build_frame_cloud: every attempt
// of an edge rescans the whole image, converting each count with
// depth_or_zero_m and computing the normal of each pixel it adds (legacy
// normal_at, no depth table); cells in a std::map, kept in first-seen order.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "cloud/frame_cloud.hpp"
#include "cloud/voxel_key.hpp"

namespace artseg::test {

struct ReferenceCloud {
  std::vector<cloud::Vec3f> positions_m;
  std::vector<cloud::Vec3f> normals;
  std::vector<uint32_t> pixels;
  std::vector<cloud::PixelLabel> labels;
  size_t dynamic_count = 0;
  float voxel_m = 0.0f;
  float dynamic_voxel_m = 0.0f;
  bool truncated = false;
};

namespace reference_detail {

struct Cell {
  float sum[3] = {0, 0, 0};
  float normal_sum[3] = {0, 0, 0};
  uint32_t count = 0;
  uint32_t pixel = 0;
  bool dynamic = false;
};

struct Table {
  std::map<int64_t, size_t> index;  // key -> cells
  std::vector<Cell> cells;
};

// Adds one label's pixels at one edge; false when a new cell would make more
// than limit (the pass stops there).
inline bool add_label(const cloud::DepthView& depth, const std::vector<cloud::PixelLabel>& labels,
                      const cloud::RayTable& rays, const cloud::Vec3f* roi, cloud::PixelLabel only, float voxel_m,
                      const cloud::CloudSettings& settings, size_t limit, Table& table) {
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const size_t pixel = static_cast<size_t>(v) * static_cast<size_t>(depth.width) + static_cast<size_t>(u);
      if (labels[pixel] != only) continue;
      const float z = cloud::depth_or_zero_m(depth.at(u, v), depth.unit_m, settings.labels);
      if (z <= 0.0f) continue;
      const cloud::Vec3f p = rays.point(pixel, z);
      if (roi != nullptr && (p - *roi).squaredNorm() > settings.roi_radius_m * settings.roi_radius_m) continue;
      const bool dynamic = only == cloud::PixelLabel::kDynamic;
      const int64_t key = cloud::voxel_key(p, 1.0f / voxel_m, dynamic ? 1u : 0u);
      auto found = table.index.find(key);
      if (found == table.index.end()) {
        if (table.cells.size() == limit) return false;
        found = table.index.emplace(key, table.cells.size()).first;
        Cell cell;
        cell.pixel = static_cast<uint32_t>(pixel);
        cell.dynamic = dynamic;
        table.cells.push_back(cell);
      }
      Cell& cell = table.cells[found->second];
      cell.sum[0] += p.x();
      cell.sum[1] += p.y();
      cell.sum[2] += p.z();
      cloud::Vec3f n = cloud::Vec3f::Zero();
      if (cloud::normal_at(depth, rays, settings.labels, u, v, z, settings.normals, n)) {
        cell.normal_sum[0] += n.x();
        cell.normal_sum[1] += n.y();
        cell.normal_sum[2] += n.z();
      }
      ++cell.count;
    }
  }
  return true;
}

}  // namespace reference_detail

// The dynamic points at the fine edge, coarsened (up to max_coarsening times)
// while they make more than capacity / 2 cells; then the static points into
// the rest, coarsened the same way; each attempt made from scratch.
inline ReferenceCloud reference_frame_cloud(const cloud::DepthView& depth,
                                            const std::vector<cloud::PixelLabel>& labels,
                                            const cloud::RayTable& rays, const cloud::Vec3f* roi,
                                            const cloud::CloudSettings& settings, size_t capacity) {
  using reference_detail::Table;
  const auto dynamic_pass = [&](float edge, Table& table) {
    return add_label(depth, labels, rays, roi, cloud::PixelLabel::kDynamic, edge, settings, capacity / 2, table);
  };
  float dynamic_edge = settings.voxel_m;
  Table table;
  bool dynamic_fits = dynamic_pass(dynamic_edge, table);
  for (int step = 1; step <= settings.max_coarsening && !dynamic_fits; ++step) {
    dynamic_edge *= settings.coarsening_factor;
    table = Table{};
    dynamic_fits = dynamic_pass(dynamic_edge, table);
  }
  const Table dynamic_table = table;
  float static_edge = settings.voxel_m;
  bool static_fits = false;
  for (int step = 0; step <= settings.max_coarsening && !static_fits; ++step) {
    if (step > 0) static_edge *= settings.coarsening_factor;
    table = dynamic_table;
    static_fits = add_label(depth, labels, rays, roi, cloud::PixelLabel::kStatic, static_edge, settings, capacity,
                            table);
  }
  ReferenceCloud out;
  out.voxel_m = static_edge;
  out.dynamic_voxel_m = dynamic_edge;
  out.truncated = !(dynamic_fits && static_fits);
  for (const reference_detail::Cell& cell : table.cells) {
    const float inverse_count = 1.0f / static_cast<float>(cell.count);
    out.positions_m.push_back(cloud::Vec3f(cell.sum[0], cell.sum[1], cell.sum[2]) * inverse_count);
    const cloud::Vec3f normal_sum(cell.normal_sum[0], cell.normal_sum[1], cell.normal_sum[2]);
    const float length = normal_sum.norm();
    out.normals.push_back(length > 1e-6f ? cloud::Vec3f(normal_sum / length) : cloud::Vec3f::Zero());
    out.pixels.push_back(cell.pixel);
    out.labels.push_back(cell.dynamic ? cloud::PixelLabel::kDynamic : cloud::PixelLabel::kStatic);
    if (cell.dynamic) ++out.dynamic_count;
  }
  return out;
}

}  // namespace artseg::test
