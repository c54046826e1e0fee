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

#include "cloud/leaf_distances.hpp"
#include "util/span.hpp"

namespace artseg::cloud {

using Vec3f = Eigen::Vector3f;

// A node's cell is the bounding box of its points: a search skips a node
// whose box is farther than the best found (tight on the thin surfaces of a
// depth cloud, where split planes alone bound the distance poorly). The boxes
// have a fourth coordinate, always 0, so that a box distance is one 4-lane
// operation.
struct KdNode {
  float box_low[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  float box_high[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  uint8_t axis = 0;  // the split axis 0, 1, 2; 3 marks a leaf
};

// A query point with the fourth coordinate 0 (see KdNode).
inline Eigen::Array4f box_query(const Eigen::Vector3f& query) {
  return Eigen::Array4f(query.x(), query.y(), query.z(), 0.0f);
}

// The squared distance from query to the node's box (0 inside). Per axis, at
// most one of low - q and q - high is positive (low <= high). Only used to
// prune, with a margin (KdTree::kPruneMargin): its rounding never changes an answer.
inline float box_distance2(const KdNode& node, const Eigen::Array4f& query) {
  const Eigen::Map<const Eigen::Array4f> low(node.box_low);
  const Eigen::Map<const Eigen::Array4f> high(node.box_high);
  const Eigen::Array4f d = (low - query).max(query - high).max(0.0f);
  return (d * d).sum();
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

  // The nearest point strictly within max_distance_m of query, or none: of
  // those, the one of smallest (squared distance, index), as brute force finds.
  Neighbor nearest(const Vec3f& query, float max_distance_m) const;

  // The same answer, found faster when hint (an index into the positions, or
  // -1) is near the answer: the search starts from a bound just above the
  // hint's distance instead of max_distance_m. Nearby queries in a row pass
  // the previous answer.
  Neighbor nearest(const Vec3f& query, float max_distance_m, int32_t hint) const;

  // Calls visit(index, squared_distance_m2) for every point within radius_m
  // of query (in tree order, which is deterministic: depth first, the left
  // child before the right one; the pending right children on a stack, so
  // the box test inlines into one loop instead of a recursion).
  template <typename Visit>
  void radius_search(const Vec3f& query, float radius_m, Visit&& visit) const {
    if (count_ == 0) return;
    const float radius2 = radius_m * radius_m;
    const float reach2 = radius2 * kPruneMargin;
    const Eigen::Array4f query4 = box_query(query);
    if (box_distance2(nodes_[0], query4) > reach2) return;
#if defined(__SSE2__)
    const LaneQuery query_lanes(query);
#endif
    struct Range {
      size_t node, lo, hi;
    };
    Range stack[kMaxDepth];
    size_t top = 0;
    size_t node = 0, lo = 0, hi = count_;
    while (true) {
      if (hi - lo <= kLeafSize) {  // a leaf
        size_t k = lo;
#if defined(__SSE2__)
        // Four points at a time, the same distances (leaf_distances.hpp), visited in order.
        for (; k + 4 <= hi; k += 4) {
          const __m128 d2 = lane_distance2(positions_, order_.data() + k, query_lanes);
          const int within = lanes_at_most(d2, radius2);
          if (within == 0) continue;
          alignas(16) float lane[4];
          _mm_store_ps(lane, d2);
          for (size_t l = 0; l < 4; ++l) {
            if ((within >> l) & 1) visit(order_[k + l], lane[l]);
          }
        }
#endif
        for (; k < hi; ++k) {
          const uint32_t index = order_[k];
          const float d2 = point_distance2(positions_[index], query);
          if (d2 <= radius2) visit(index, d2);
        }
      } else {
        const size_t mid = lo + (hi - lo) / 2;
        const size_t left = 2 * node + 1, right = 2 * node + 2;
        const bool left_near = box_distance2(nodes_[left], query4) <= reach2;
        const bool right_near = box_distance2(nodes_[right], query4) <= reach2;
        if (left_near) {
          if (right_near) stack[top++] = Range{right, mid, hi};
          node = left;
          hi = mid;
          continue;
        }
        if (right_near) {
          node = right;
          lo = mid;
          continue;
        }
      }
      if (top == 0) return;
      const Range& next = stack[--top];
      node = next.node;
      lo = next.lo;
      hi = next.hi;
    }
  }

 private:
  // The bounding box of a node's points while the tree is built.
  struct Box {
    Vec3f low;
    Vec3f high;
  };
  Box box_of(size_t lo, size_t hi) const;
  Box copy_back_box(size_t lo, size_t hi);
  void build_recursive(size_t node, size_t lo, size_t hi, const Box& box);
  // The smallest (squared distance, index) below bound2, or none (best's
  // distance is then bound2).
  Neighbor nearest_below(const Vec3f& query, float bound2) const;
  static constexpr uint8_t kLeafAxis = 3;
  // A cell is searched unless its distance bound exceeds the best by more than
  // float rounding could explain (relative 1e-5 against about 4e-7).
  static constexpr float kPruneMargin = 1.0f + 1e-5f;
  // A hint at squared distance h2 starts the search at h2 * kHintMargin +
  // kHintFloor: above h2 however the hint's distance rounds in the leaf (a few
  // ulps), so the hint, or something nearer, is found.
  static constexpr float kHintMargin = 1.0f + 1e-5f;
  static constexpr float kHintFloor = 1e-30f;
  // Pending far children of a search: at most one per tree level (64 levels
  // hold 2^64 points).
  static constexpr size_t kMaxDepth = 64;
  const Vec3f* positions_ = nullptr;
  size_t count_ = 0;
  Span<uint32_t> order_;
  Span<KdNode> nodes_;
  Span<KdSortKey> keys_;  // during a build only; empty = partition order_ directly
};

}  // namespace artseg::cloud
