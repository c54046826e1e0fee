// Frame clouds made straight from point lists, for stage tests that need a
// FrameCloud without rendering depth images.
#pragma once

#include <vector>

#include "cloud/frame_cloud.hpp"

namespace artseg::test {

struct OwnedCloud {
  std::vector<cloud::Vec3f> positions, normals;
  std::vector<uint32_t> pixels, order;
  std::vector<cloud::PixelLabel> labels;
  std::vector<cloud::KdNode> nodes;
  cloud::FrameCloud cloud;

  void add(const cloud::Vec3f& p, const cloud::Vec3f& n, bool dynamic) {
    positions.push_back(p);
    normals.push_back(n);
    labels.push_back(dynamic ? cloud::PixelLabel::kDynamic : cloud::PixelLabel::kStatic);
    pixels.push_back(static_cast<uint32_t>(pixels.size()));
  }
  // Call once all points are added (the spans point into the vectors).
  void finish(float voxel_m = 0.01f) {
    order.resize(positions.size());
    nodes.resize(cloud::KdTree::node_capacity(positions.size()));
    cloud.positions_m = Span<cloud::Vec3f>(positions.data(), positions.size());
    cloud.normals = Span<cloud::Vec3f>(normals.data(), normals.size());
    cloud.pixels = Span<uint32_t>(pixels.data(), pixels.size());
    cloud.labels = Span<cloud::PixelLabel>(labels.data(), labels.size());
    cloud.tree_order = Span<uint32_t>(order.data(), order.size());
    cloud.tree_nodes = Span<cloud::KdNode>(nodes.data(), nodes.size());
    cloud.count = positions.size();
    cloud.dynamic_count = 0;
    for (auto l : labels) cloud.dynamic_count += l == cloud::PixelLabel::kDynamic ? 1u : 0u;
    cloud.voxel_m = voxel_m;
    cloud.tree.build(cloud.positions_m.data(), cloud.count, cloud.tree_order, cloud.tree_nodes);
  }
};

}  // namespace artseg::test
