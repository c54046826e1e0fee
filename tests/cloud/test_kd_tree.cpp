#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include <nanoflann.hpp>

#include "cloud/kd_tree.hpp"
#include "cloud/leaf_distances.hpp"
#include "cloud/point_box.hpp"
#include "support/random.hpp"

using artseg::Span;
using namespace artseg::cloud;

namespace {

struct Built {
  std::vector<Vec3f> points;
  std::vector<uint32_t> order;
  std::vector<KdNode> nodes;
  KdTree tree;
  explicit Built(std::vector<Vec3f> pts) : points(std::move(pts)) {
    order.resize(points.size());
    nodes.resize(KdTree::node_capacity(points.size()));
    tree.build(points.data(), points.size(), Span<uint32_t>(order.data(), order.size()),
               Span<KdNode>(nodes.data(), nodes.size()));
  }
};

// The obvious oracle: look at every point.
Neighbor brute_nearest(const std::vector<Vec3f>& points, const Vec3f& q, float max_distance) {
  Neighbor best;
  best.squared_distance_m2 = max_distance * max_distance;
  for (size_t i = 0; i < points.size(); ++i) {
    const float d2 = (points[i] - q).squaredNorm();
    if (d2 < best.squared_distance_m2) {
      best.squared_distance_m2 = d2;
      best.index = static_cast<int32_t>(i);
    }
  }
  return best;
}

// x, y, z drawn in that order (one draw per statement: argument order is unspecified).
Vec3f random_vec3f(const artseg::test::Uniform<float>& u, std::mt19937_64& rng) {
  const float x = u(rng);
  const float y = u(rng);
  const float z = u(rng);
  return Vec3f(x, y, z);
}

std::vector<Vec3f> random_cloud(std::mt19937_64& rng, size_t n, bool planar) {
  artseg::test::Uniform<float> u(-1.0f, 1.0f);
  std::vector<Vec3f> pts;
  for (size_t i = 0; i < n; ++i) {
    const float x = u(rng);  // one draw per statement: argument order is unspecified
    const float y = u(rng);
    const float z = planar ? 2.0f : u(rng) + 2.0f;
    pts.emplace_back(x, y, z);
  }
  return pts;
}

// nanoflann adaptor over a std::vector<Vec3f>.
struct VectorAdaptor {
  const std::vector<Vec3f>& pts;
  size_t kdtree_get_point_count() const { return pts.size(); }
  float kdtree_get_pt(size_t i, size_t dim) const { return pts[i][static_cast<Eigen::Index>(dim)]; }
  template <class B>
  bool kdtree_get_bbox(B&) const { return false; }
};

}  // namespace

TEST_CASE("k-d tree nearest neighbour equals brute force (random and planar clouds)") {
  std::mt19937_64 rng(2024);
  for (size_t n : {1u, 2u, 7u, 8u, 9u, 100u, 1000u, 5000u}) {
    for (bool planar : {false, true}) {
      const Built built(random_cloud(rng, n, planar));
      artseg::test::Uniform<float> u(-1.5f, 1.5f);
      for (int q = 0; q < 200; ++q) {
        const Vec3f offset = random_vec3f(u, rng);
        const Vec3f query(offset.x(), offset.y(), 2.0f + offset.z() * (planar ? 0.1f : 1.0f));
        for (float max_distance : {0.05f, 0.3f, 10.0f}) {
          const Neighbor expected = brute_nearest(built.points, query, max_distance);
          const Neighbor got = built.tree.nearest(query, max_distance);
          REQUIRE(got.index == expected.index);
          if (got.found()) CHECK(got.squared_distance_m2 == expected.squared_distance_m2);
        }
      }
    }
  }
}

TEST_CASE("k-d tree radius search returns exactly the points within the radius") {
  std::mt19937_64 rng(77);
  const Built built(random_cloud(rng, 3000, false));
  artseg::test::Uniform<float> u(-1.0f, 1.0f);
  for (int q = 0; q < 100; ++q) {
    const Vec3f query = random_vec3f(u, rng) + Vec3f(0.0f, 0.0f, 2.0f);
    const float radius = 0.15f;
    std::vector<uint32_t> got;
    built.tree.radius_search(query, radius, [&](uint32_t i, float) { got.push_back(i); });
    std::vector<uint32_t> expected;
    for (size_t i = 0; i < built.points.size(); ++i) {
      if ((built.points[i] - query).squaredNorm() <= radius * radius) {
        expected.push_back(static_cast<uint32_t>(i));
      }
    }
    std::sort(got.begin(), got.end());
    CHECK(got == expected);
  }
}

TEST_CASE("k-d tree radius search visits in tree order, with the leaf's squared distances") {
  // Depth first, left before right, covers the ranges of `order` front to
  // back, and a skipped cell holds no point within the radius: the visits are
  // the points within the radius in the order the build left them, whatever
  // the search's traversal (the clustering and growth stages rely on it).
  std::mt19937_64 rng(78);
  size_t visits_total = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const Built built(random_cloud(rng, trial == 0 ? 17 : 500 * static_cast<size_t>(trial), trial % 2 == 1));
    artseg::test::Uniform<float> u(-1.0f, 1.0f);
    for (int q = 0; q < 200; ++q) {
      const Vec3f query = random_vec3f(u, rng) + Vec3f(0.0f, 0.0f, 2.0f);
      const float radius = 0.02f + 0.6f * static_cast<float>(q % 10) / 10.0f;
      std::vector<std::pair<uint32_t, float>> got, expected;
      built.tree.radius_search(query, radius, [&](uint32_t i, float d2) { got.emplace_back(i, d2); });
      for (const uint32_t i : built.order) {
        const float d2 = (built.points[i] - query).squaredNorm();
        if (d2 <= radius * radius) expected.emplace_back(i, d2);
      }
      CHECK(got == expected);
      visits_total += got.size();
    }
  }
  CHECK(visits_total > 10000);
}

TEST_CASE("k-d tree handles duplicates, ties and empty trees deterministically") {
  std::vector<Vec3f> pts(50, Vec3f(0.1f, 0.2f, 1.0f));
  pts.push_back(Vec3f(0.5f, 0.5f, 1.0f));
  const Built built(pts);
  const Neighbor n = built.tree.nearest(Vec3f(0.1f, 0.2f, 1.0f), 1.0f);
  CHECK(n.index == 0);  // lowest index among the 50 equal points
  CHECK(n.squared_distance_m2 == 0.0f);
  CHECK_FALSE(built.tree.nearest(Vec3f(5, 5, 5), 0.1f).found());

  const Built empty(std::vector<Vec3f>{});
  CHECK_FALSE(empty.tree.nearest(Vec3f::Zero(), 100.0f).found());
  int visits = 0;
  empty.tree.radius_search(Vec3f::Zero(), 100.0f, [&](uint32_t, float) { ++visits; });
  CHECK(visits == 0);
  CHECK(KdTree::node_capacity(0) == 1);
  CHECK(KdTree::node_capacity(KdTree::kLeafSize) == 1);
  CHECK(KdTree::node_capacity(KdTree::kLeafSize + 1) == 3);
}

TEST_CASE("k-d tree agrees with nanoflann on nearest distances") {
  std::mt19937_64 rng(99);
  const Built built(random_cloud(rng, 4000, false));
  VectorAdaptor adaptor{built.points};
  using NanoTree = nanoflann::KDTreeSingleIndexAdaptor<
      nanoflann::L2_Simple_Adaptor<float, VectorAdaptor>, VectorAdaptor, 3>;
  NanoTree nano(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  nano.buildIndex();
  artseg::test::Uniform<float> u(-1.2f, 1.2f);
  for (int q = 0; q < 500; ++q) {
    const Vec3f query = random_vec3f(u, rng) + Vec3f(0.0f, 0.0f, 2.0f);
    unsigned int nano_index = 0;  // nanoflann 1.4 indexes with unsigned int
    float nano_d2 = 0.0f;
    nano.knnSearch(query.data(), 1, &nano_index, &nano_d2);
    const Neighbor ours = built.tree.nearest(query, 100.0f);
    CHECK(ours.squared_distance_m2 == Approx(nano_d2).epsilon(1e-6));
  }
}

TEST_CASE("the keyed tree build gives the indirect build's order and nodes, ties included") {
  std::mt19937_64 rng(21);
  for (const size_t n : {size_t{0}, size_t{1}, size_t{16}, size_t{17}, size_t{500}, size_t{5000}}) {
    std::vector<Vec3f> points;
    for (size_t i = 0; i < n; ++i) {
      // Coordinates on a coarse lattice: many equal values on every axis.
      points.emplace_back(static_cast<float>(rng() % 7) * 0.1f, static_cast<float>(rng() % 5) * 0.1f,
                          static_cast<float>(rng() % 50) * 0.01f);
    }
    const Built indirect(points);
    std::vector<uint32_t> order(n);
    std::vector<KdNode> nodes(KdTree::node_capacity(n));
    std::vector<KdSortKey> keys(n);
    KdTree keyed;
    keyed.build(points.data(), n, Span<uint32_t>(order.data(), order.size()), Span<KdNode>(nodes.data(), nodes.size()),
                Span<KdSortKey>(keys.data(), keys.size()));
    CHECK(order == indirect.order);
    REQUIRE(nodes.size() == indirect.nodes.size());
    for (size_t k = 0; k < nodes.size(); ++k) {  // field by field (the padding is not compared)
      CHECK(std::memcmp(nodes[k].box_low, indirect.nodes[k].box_low, sizeof(nodes[k].box_low)) == 0);
      CHECK(std::memcmp(nodes[k].box_high, indirect.nodes[k].box_high, sizeof(nodes[k].box_high)) == 0);
      CHECK(nodes[k].axis == indirect.nodes[k].axis);
    }
  }
}

namespace {

// The obvious oracle of the boxes: node k covers order[lo, hi) (children
// [lo, mid) and [mid, hi), mid = lo + (hi - lo) / 2); its box is the min and
// max over those points, its axis the largest extent's (3 at a leaf).
void check_boxes(const std::vector<Vec3f>& points, const std::vector<uint32_t>& order,
                 const std::vector<KdNode>& nodes, size_t node, size_t lo, size_t hi, size_t& visited) {
  Vec3f low = points[order[lo]];
  Vec3f high = low;
  for (size_t k = lo + 1; k < hi; ++k) {
    for (Eigen::Index a = 0; a < 3; ++a) {
      low[a] = std::min(low[a], points[order[k]][a]);
      high[a] = std::max(high[a], points[order[k]][a]);
    }
  }
  for (int a = 0; a < 3; ++a) {
    REQUIRE(nodes[node].box_low[a] == low[a]);
    REQUIRE(nodes[node].box_high[a] == high[a]);
  }
  REQUIRE(nodes[node].box_low[3] == 0.0f);
  REQUIRE(nodes[node].box_high[3] == 0.0f);
  ++visited;
  if (hi - lo <= KdTree::kLeafSize) {
    REQUIRE(nodes[node].axis == 3);
    return;
  }
  Eigen::Index axis = 0;
  (high - low).maxCoeff(&axis);
  REQUIRE(nodes[node].axis == axis);
  const size_t mid = lo + (hi - lo) / 2;
  // A median split: no point on the left beyond any on the right.
  float left_max = points[order[lo]][axis];
  for (size_t k = lo; k < mid; ++k) left_max = std::max(left_max, points[order[k]][axis]);
  for (size_t k = mid; k < hi; ++k) REQUIRE(points[order[k]][axis] >= left_max);
  check_boxes(points, order, nodes, 2 * node + 1, lo, mid, visited);
  check_boxes(points, order, nodes, 2 * node + 2, mid, hi, visited);
}

}  // namespace

TEST_CASE("k-d tree boxes are the min and max over each node's points (both builds)") {
  std::mt19937_64 rng(33);
  for (const size_t n : {size_t{1}, size_t{16}, size_t{17}, size_t{33}, size_t{1000}, size_t{7000}}) {
    for (const bool planar : {false, true}) {
      const std::vector<Vec3f> points = random_cloud(rng, n, planar);
      const Built indirect(points);
      std::vector<uint32_t> order(n);
      std::vector<KdNode> nodes(KdTree::node_capacity(n));
      std::vector<KdSortKey> keys(n);
      KdTree keyed;
      keyed.build(points.data(), n, Span<uint32_t>(order.data(), order.size()),
                  Span<KdNode>(nodes.data(), nodes.size()), Span<KdSortKey>(keys.data(), keys.size()));
      size_t visited_indirect = 0;
      size_t visited_keyed = 0;
      check_boxes(points, indirect.order, indirect.nodes, 0, 0, n, visited_indirect);
      check_boxes(points, order, nodes, 0, 0, n, visited_keyed);
      CHECK(visited_keyed == visited_indirect);
      CHECK(visited_keyed >= (n > KdTree::kLeafSize ? 3u : 1u));
    }
  }
}

namespace {

// Points on a coarse grid: many equal distances, so ties decide the answers.
std::vector<Vec3f> grid_cloud(std::mt19937_64& rng, size_t n) {
  std::uniform_int_distribution<int> cell(-6, 6);
  std::vector<Vec3f> pts;
  for (size_t i = 0; i < n; ++i) {
    const int x = cell(rng);
    const int y = cell(rng);
    const int z = cell(rng);
    pts.emplace_back(0.05f * static_cast<float>(x), 0.05f * static_cast<float>(y), 2.0f + 0.05f * static_cast<float>(z));
  }
  return pts;
}

}  // namespace

TEST_CASE("k-d tree nearest with a hint gives the answer without one (brute force oracle)") {
  std::mt19937_64 rng(515);
  for (size_t n : {1u, 17u, 300u, 4000u}) {
    for (int kind = 0; kind < 3; ++kind) {
      const Built built(kind == 2 ? grid_cloud(rng, n) : random_cloud(rng, n, kind == 1));
      artseg::test::Uniform<float> u(-1.2f, 1.2f);
      std::uniform_int_distribution<int32_t> any(-3, static_cast<int32_t>(n) + 3);
      int32_t previous = -1;
      for (int q = 0; q < 300; ++q) {
        const Vec3f offset = random_vec3f(u, rng);
        // Queries on grid points (exact ties) and between them.
        Vec3f query(offset.x(), offset.y(), 2.0f + offset.z() * 0.3f);
        if (kind == 2 && q % 2 == 0) query = built.points[static_cast<size_t>(q) % n];
        for (float max_distance : {0.02f, 0.05f, 0.3f, 10.0f}) {
          const Neighbor expected = brute_nearest(built.points, query, max_distance);
          const Neighbor plain = built.tree.nearest(query, max_distance);
          REQUIRE(plain.index == expected.index);
          // Hints: none, out of range, any point, the answer itself, the previous answer.
          for (int32_t hint : {int32_t{-1}, static_cast<int32_t>(n), any(rng), expected.index, previous}) {
            const Neighbor got = built.tree.nearest(query, max_distance, hint);
            REQUIRE(got.index == expected.index);
            REQUIRE(got.squared_distance_m2 == plain.squared_distance_m2);
          }
        }
        previous = built.tree.nearest(query, 10.0f).index;
      }
    }
  }
}

TEST_CASE("the leaf's four-lane squared distances have the bits of Eigen's squaredNorm") {
  std::mt19937_64 rng(77);
  // Magnitudes from sub-millimetre to far beyond a room, so every rounding case is met.
  std::vector<Vec3f> points;
  for (float scale : {1e-4f, 0.01f, 1.0f, 3.0f, 1e3f}) {
    artseg::test::Uniform<float> u(-scale, scale);
    for (int k = 0; k < 4000; ++k) points.push_back(random_vec3f(u, rng));
  }
  std::vector<uint32_t> index(points.size());
  for (size_t k = 0; k < index.size(); ++k) index[k] = static_cast<uint32_t>((k * 7919) % index.size());
  artseg::test::Uniform<float> uq(-2.0f, 2.0f);
  size_t compared = 0;
  for (int trial = 0; trial < 16; ++trial) {
    const Vec3f query = random_vec3f(uq, rng);
    for (size_t k = 0; k + 4 <= index.size(); k += 4) {
      float lanes[4];
      if constexpr (kLeafLanes) {
#if defined(__SSE2__)
        _mm_storeu_ps(lanes, lane_distance2(points.data(), index.data() + k, LaneQuery(query)));
#endif
      } else {
        for (size_t l = 0; l < 4; ++l) lanes[l] = point_distance2(points[index[k + l]], query);
      }
      for (size_t l = 0; l < 4; ++l) {
        const float expected = (points[index[k + l]] - query).squaredNorm();
        REQUIRE(std::memcmp(&lanes[l], &expected, sizeof expected) == 0);
        ++compared;
      }
    }
  }
  CHECK(compared == 16 * points.size());
}


// Boxes of runs of points with the awkward values (both zeros, NaNs,
// infinities, ties) and random ones: the lanes must pick what Eigen's
// cwiseMin/cwiseMax pick, bit for bit.
TEST_CASE("the SSE2 point box has the bits of Eigen's cwiseMin/cwiseMax, signed zeros and NaNs included") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const float special[] = {0.0f, -0.0f, nan, -nan, inf, -inf, 1.0f, -1.0f, 1e-40f, -1e-40f, 0.5f};
  std::mt19937_64 rng(91);
  std::uniform_int_distribution<size_t> pick(0, std::size(special) - 1);
  std::uniform_int_distribution<int> coin(0, 3);
  artseg::test::Uniform<float> u(-2.0f, 2.0f);
  std::vector<Vec3f> points(5000);
  for (Vec3f& p : points) {
    for (int a = 0; a < 3; ++a) p[a] = coin(rng) == 0 ? u(rng) : special[pick(rng)];
  }
  std::vector<uint32_t> index(points.size());
  for (size_t k = 0; k < index.size(); ++k) index[k] = static_cast<uint32_t>((k * 7919) % index.size());
  std::uniform_int_distribution<size_t> length(1, 40);
  size_t runs = 0;
  for (size_t lo = 0; lo < index.size();) {
    const size_t n = std::min(length(rng), index.size() - lo);
    const uint32_t* order = index.data() + lo;
    const auto at = [order](size_t k) { return order[k]; };
    // The oracle: the expression the k-d build used before the lanes.
    Vec3f low = points[order[0]];
    Vec3f high = low;
    for (size_t k = 1; k < n; ++k) {
      low = low.cwiseMin(points[order[k]]);
      high = high.cwiseMax(points[order[k]]);
    }
    const PointBox scalar = point_box_scalar(points.data(), n, at);
    const PointBox box = point_box(points.data(), n, at);
    for (int a = 0; a < 3; ++a) {
      REQUIRE(std::memcmp(&scalar.low[a], &low[a], sizeof(float)) == 0);
      REQUIRE(std::memcmp(&scalar.high[a], &high[a], sizeof(float)) == 0);
      REQUIRE(std::memcmp(&box.low[a], &low[a], sizeof(float)) == 0);
      REQUIRE(std::memcmp(&box.high[a], &high[a], sizeof(float)) == 0);
    }
    lo += n;
    ++runs;
  }
  CHECK(runs > 100);
}
