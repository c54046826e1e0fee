#include "cloud/kd_tree.hpp"

#include <algorithm>

#include "cloud/point_box.hpp"

namespace artseg::cloud {
namespace {

// Node k covers [lo, hi); its children 2k+1 and 2k+2 cover [lo, mid) and
// [mid, hi), mid = lo + (hi - lo) / 2; a range of at most kLeafSize is a leaf.
size_t max_node_index(size_t node, size_t count) {
  if (count <= KdTree::kLeafSize) return node;
  const size_t left = count / 2;
  return std::max(max_node_index(2 * node + 1, left), max_node_index(2 * node + 2, count - left));
}

}  // namespace

size_t KdTree::node_capacity(size_t point_count) { return max_node_index(0, point_count) + 1; }

void KdTree::build(const Vec3f* positions, size_t count, Span<uint32_t> order, Span<KdNode> nodes) {
  build(positions, count, order, nodes, Span<KdSortKey>());
}

void KdTree::build(const Vec3f* positions, size_t count, Span<uint32_t> order, Span<KdNode> nodes,
                   Span<KdSortKey> keys) {
  positions_ = positions;
  count_ = count;
  order_ = order;
  nodes_ = nodes;
  keys_ = keys.size() >= count ? keys : Span<KdSortKey>();
  if (count > 0) {
    for (size_t k = 0; k < count; ++k) order_[k] = static_cast<uint32_t>(k);
    build_recursive(0, 0, count, box_of(0, count));
  }
  keys_ = Span<KdSortKey>();
}

// The box of positions_[order_[k]], k in [lo, hi), hi > lo: the first point,
// then each other one in turn (point_box.hpp: in registers, one SSE2 register
// for the three coordinates where there is one).
KdTree::Box KdTree::box_of(size_t lo, size_t hi) const {
  const uint32_t* order = order_.data() + lo;
  const PointBox box = point_box(positions_, hi - lo, [order](size_t k) { return order[k]; });
  return Box{box.low, box.high};
}

// The same box while keys_[lo, hi) are copied back into order_.
KdTree::Box KdTree::copy_back_box(size_t lo, size_t hi) {
  const KdSortKey* keys = keys_.data() + lo;
  uint32_t* order = order_.data() + lo;
  const PointBox box = point_box(positions_, hi - lo, [keys, order](size_t k) {
    const uint32_t index = keys[k].index;
    order[k] = index;
    return index;
  });
  return Box{box.low, box.high};
}

// Node k's box is made by its parent (the root's by build), from its points
// in order_ in their final order, the first point then the others in turn:
// the same min/max sequence as a pass over the node's own range.
void KdTree::build_recursive(size_t node, size_t lo, size_t hi, const Box& box) {
  KdNode& n = nodes_[node];
  for (int a = 0; a < 3; ++a) {
    n.box_low[a] = box.low[a];
    n.box_high[a] = box.high[a];
  }
  n.box_low[3] = 0.0f;  // the fourth coordinate of every box (see KdNode)
  n.box_high[3] = 0.0f;
  if (hi - lo <= kLeafSize) {
    n.axis = kLeafAxis;
    return;
  }
  // Split along the axis of largest extent at the median.
  Eigen::Index axis = 0;
  (box.high - box.low).maxCoeff(&axis);
  const size_t mid = lo + (hi - lo) / 2;
  Box left;
  Box right;
  if (keys_.empty()) {
    uint32_t* first = order_.data() + lo;
    std::nth_element(first, order_.data() + mid, order_.data() + hi,
                     [this, axis](uint32_t a, uint32_t b) {
                       const float pa = positions_[a][axis];
                       const float pb = positions_[b][axis];
                       return pa < pb || (pa == pb && a < b);  // total order: deterministic
                     });
    left = box_of(lo, mid);
    right = box_of(mid, hi);
  } else {
    // The same comparisons on copies of the coordinates: nth_element moves
    // the keys exactly as it would move the indices, so the order is the same.
    for (size_t k = lo; k < hi; ++k) keys_[k] = KdSortKey{positions_[order_[k]][axis], order_[k]};
    std::nth_element(keys_.data() + lo, keys_.data() + mid, keys_.data() + hi,
                     [](const KdSortKey& a, const KdSortKey& b) {
                       return a.value < b.value || (a.value == b.value && a.index < b.index);
                     });
    // Back into order_, making the children's boxes on the way.
    left = copy_back_box(lo, mid);
    right = copy_back_box(mid, hi);
  }
  n.axis = static_cast<uint8_t>(axis);
  build_recursive(2 * node + 1, lo, mid, left);
  build_recursive(2 * node + 2, mid, hi, right);
}

Neighbor KdTree::nearest(const Vec3f& query, float max_distance_m) const {
  return nearest_below(query, max_distance_m * max_distance_m);
}

Neighbor KdTree::nearest(const Vec3f& query, float max_distance_m, int32_t hint) const {
  const float max2 = max_distance_m * max_distance_m;
  if (hint >= 0 && static_cast<size_t>(hint) < count_) {
    const float hint2 = point_distance2(positions_[static_cast<size_t>(hint)], query);
    const float bound2 = hint2 * kHintMargin + kHintFloor;
    if (bound2 < max2) {
      // The answer is at most as far as the hint, so below bound2 < max2: the
      // same smallest (squared distance, index). Should rounding ever defeat
      // that, the full search below still gives it.
      const Neighbor best = nearest_below(query, bound2);
      if (best.found()) return best;
    }
  }
  return nearest_below(query, max2);
}

// The answer, the point of smallest (squared distance, index) below bound2,
// is the same as a brute-force search's: a node is skipped only when the
// distance to its box (a lower bound of the distance to any of its points)
// exceeds the best squared distance found, with a margin of many float
// roundings. The nearer child is searched first (the left one on a tie), the
// other one is kept on a stack and searched when still near enough.
Neighbor KdTree::nearest_below(const Vec3f& query, float bound2) const {
  Neighbor best;
  best.squared_distance_m2 = bound2;
  if (count_ == 0) return best;
  const Eigen::Array4f query4 = box_query(query);
  if (box_distance2(nodes_[0], query4) > bound2 * kPruneMargin) return best;
#if defined(__SSE2__)
  const LaneQuery query_lanes(query);
#endif
  struct Pending {
    size_t node, lo, hi;
    float box_d2;
  };
  Pending stack[kMaxDepth];
  size_t top = 0;
  size_t node = 0, lo = 0, hi = count_;
  // Moves to the last pending child still within reach; false when none is.
  const auto resume = [&]() {
    while (top > 0) {
      const Pending& p = stack[--top];
      if (p.box_d2 <= best.squared_distance_m2 * kPruneMargin) {
        node = p.node;
        lo = p.lo;
        hi = p.hi;
        return true;
      }
    }
    return false;
  };
  while (true) {
    if (hi - lo <= kLeafSize) {
      // Ties go to the lower index, so the answer does not depend on tree shape.
      const auto offer = [&best](uint32_t index, float d2) {
        if (d2 < best.squared_distance_m2 ||
            (d2 == best.squared_distance_m2 && best.found() && static_cast<int32_t>(index) < best.index)) {
          best.squared_distance_m2 = d2;
          best.index = static_cast<int32_t>(index);
        }
      };
      size_t k = lo;
#if defined(__SSE2__)
      // Four points at a time (the same distances, leaf_distances.hpp); the
      // lanes at most the best are offered in order, as the loop below would.
      for (; k + 4 <= hi; k += 4) {
        const __m128 d2 = lane_distance2(positions_, order_.data() + k, query_lanes);
        if (lanes_at_most(d2, best.squared_distance_m2) == 0) continue;
        alignas(16) float lane[4];
        _mm_store_ps(lane, d2);
        for (size_t l = 0; l < 4; ++l) offer(order_[k + l], lane[l]);
      }
#endif
      for (; k < hi; ++k) offer(order_[k], point_distance2(positions_[order_[k]], query));
      if (!resume()) return best;
      continue;
    }
    const size_t mid = lo + (hi - lo) / 2;
    const size_t left = 2 * node + 1;
    const size_t right = 2 * node + 2;
    const float left_d2 = box_distance2(nodes_[left], query4);
    const float right_d2 = box_distance2(nodes_[right], query4);
    const float reach2 = best.squared_distance_m2 * kPruneMargin;
    if (left_d2 <= right_d2) {
      if (right_d2 <= reach2) stack[top++] = Pending{right, mid, hi, right_d2};
      if (left_d2 <= reach2) {
        node = left;
        hi = mid;
        continue;
      }
    } else {
      if (left_d2 <= reach2) stack[top++] = Pending{left, lo, mid, left_d2};
      if (right_d2 <= reach2) {
        node = right;
        lo = mid;
        continue;
      }
    }
    // Neither child is near enough (the far one is not either: near <= far).
    if (!resume()) return best;
  }
}

}  // namespace artseg::cloud
