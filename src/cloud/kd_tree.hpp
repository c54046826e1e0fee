// A static k-d tree over a fixed array of 3D points, in caller memory.
//
// Why not nanoflann: its index allocates from the heap through its own pool,
// which would break artseg's contract that an estimator lives in one buffer
// sized up front (artseg_memory_required). This tree stores one index per
// point and one small node per split, in spans the caller provides; building
// and searching allocate nothing. tests/cloud compares it with brute force and
// with nanoflann.
#pragma once

#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "util/span.hpp"

namespace artseg::cloud {

using Vec3f = Eigen::Vector3f;

// A node's cell is the bounding box of its points: a search skips a node
// whose box is farther than the best found (tight on the thin surfaces of a
// depth cloud, where split planes alone bound the distance poorly).
struct KdNode {
  float box_low[3] = {0.0f, 0.0f, 0.0f};
  float box_high[3] = {0.0f, 0.0f, 0.0f};
  uint8_t axis = 0;  // the split axis 0, 1, 2; 3 marks a leaf
};

// The squared distance from query to the node's box (0 inside).
inline float box_distance2(const KdNode& node, const Eigen::Vector3f& query) {
  float d2 = 0.0f;
  for (int a = 0; a < 3; ++a) {
    const float below = node.box_low[a] - query[a];
    const float above = query[a] - node.box_high[a];
    const float d = below > 0.0f ? below : (above > 0.0f ? above : 0.0f);
    d2 += d * d;
  }
  return d2;
}

// One point's coordinate on a split axis, with its index: the build's
// partition scratch (contiguous, so the median search reads no positions).
struct KdSortKey {
  float value;
  uint32_t index;
};

struct Neighbor {
  int32_t index = -1;  // into the positions the tree was built on; -1 = none
  float squared_distance_m2 = 0.0f;
  bool found() const { return index >= 0; }
};

class KdTree {
 public:
  static constexpr size_t kLeafSize = 16;

  // Nodes needed for point_count points (an upper bound, exact for the build).
  static size_t node_capacity(size_t point_count);

  // Builds over positions[0, count); order must hold count entries and nodes
  // node_capacity(count). The tree keeps pointers to all three: they must
  // outlive it and stay unchanged.
  void build(const Vec3f* positions, size_t count, Span<uint32_t> order, Span<KdNode> nodes);
  // The same tree, faster: keys (count entries) is scratch, free after.
  void build(const Vec3f* positions, size_t count, Span<uint32_t> order, Span<KdNode> nodes,
             Span<KdSortKey> keys);

  size_t size() const { return count_; }

  // The nearest point strictly within max_distance_m of query, or none.
  Neighbor nearest(const Vec3f& query, float max_distance_m) const;

  // Calls visit(index, squared_distance_m2) for every point within radius_m
  // of query (in tree order, which is deterministic).
  template <typename Visit>
  void radius_search(const Vec3f& query, float radius_m, Visit&& visit) const {
    if (count_ == 0) return;
    const float radius2 = radius_m * radius_m;
    if (box_distance2(nodes_[0], query) > radius2 * kPruneMargin) return;
    radius_recursive(0, 0, count_, query, radius2, visit);
  }

 private:
  void build_recursive(size_t node, size_t lo, size_t hi);
  void nearest_recursive(size_t node, size_t lo, size_t hi, const Vec3f& query, Neighbor& best) const;
  template <typename Visit>
  void radius_recursive(size_t node, size_t lo, size_t hi, const Vec3f& query, float radius2,
                        Visit& visit) const {
    const KdNode& n = nodes_[node];
    if (n.axis == kLeafAxis) {
      for (size_t k = lo; k < hi; ++k) {
        const uint32_t index = order_[k];
        const float d2 = (positions_[index] - query).squaredNorm();
        if (d2 <= radius2) visit(index, d2);
      }
      return;
    }
    const size_t mid = lo + (hi - lo) / 2;
    if (box_distance2(nodes_[2 * node + 1], query) <= radius2 * kPruneMargin) {
      radius_recursive(2 * node + 1, lo, mid, query, radius2, visit);
    }
    if (box_distance2(nodes_[2 * node + 2], query) <= radius2 * kPruneMargin) {
      radius_recursive(2 * node + 2, mid, hi, query, radius2, visit);
    }
  }

  static constexpr uint8_t kLeafAxis = 3;
  // A cell is searched unless its distance bound exceeds the best by more than
  // float rounding could explain (relative 1e-5 against about 4e-7).
  static constexpr float kPruneMargin = 1.0f + 1e-5f;
  const Vec3f* positions_ = nullptr;
  size_t count_ = 0;
  Span<uint32_t> order_;
  Span<KdNode> nodes_;
  Span<KdSortKey> keys_;  // during a build only; empty = partition order_ directly
};

}  // namespace artseg::cloud
