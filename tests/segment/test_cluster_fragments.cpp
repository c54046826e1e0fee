#include <catch2/catch.hpp>

#include <vector>

#include "segment/clustering.hpp"
#include "support/cloud_builder.hpp"

using artseg::Span;
using artseg::cloud::Vec3f;
using namespace artseg::segment;

namespace {

// A thin strip (a shallow drawer's front) 2 m out, 1 cm spacing, 3 rows,
// from x_lo to x_hi; returns the indices of its points in the cloud.
std::vector<size_t> strip(float x_lo, float x_hi, artseg::test::OwnedCloud& cloud) {
  std::vector<size_t> indices;
  for (float x = x_lo; x <= x_hi + 1e-4f; x += 0.01f) {
    for (int row = 0; row < 3; ++row) {
      indices.push_back(cloud.positions.size());
      cloud.add(Vec3f(x, 0.01f * static_cast<float>(row), 2.0f), Vec3f(0, 0, -1), false);
    }
  }
  return indices;
}

struct Run {
  size_t kept = 0;
  std::vector<uint8_t> flags;
};

Run select(artseg::test::OwnedCloud& cloud, const std::vector<size_t>& candidates, const Vec3f& hand,
           const ClusterSettings& settings) {
  cloud.finish();
  Run run;
  run.flags.assign(cloud.positions.size(), 0);
  for (size_t k : candidates) run.flags[k] = 1;
  std::vector<int32_t> cluster_of(cloud.positions.size());
  std::vector<uint32_t> queue(cloud.positions.size());
  run.kept = select_attached_clusters(cloud.cloud, Span<const Vec3f>(&hand, 1), settings,
                                      ClusterScratch{Span<int32_t>(cluster_of.data(), cluster_of.size()),
                                                     Span<uint32_t>(queue.data(), queue.size())},
                                      Span<uint8_t>(run.flags.data(), run.flags.size()));
  return run;
}

}  // namespace

TEST_CASE("a thin front the hand cuts in two: its attached halves are kept together") {
  ClusterSettings settings;  // min_points 30, min_fragment_points 10
  artseg::test::OwnedCloud cloud;
  // Two halves of 7 x 3 = 21 points (each below min_points, together 42),
  // 6 cm apart where the hand covered the front in every frame.
  std::vector<size_t> left = strip(-0.09f, -0.03f, cloud);
  const std::vector<size_t> right = strip(0.03f, 0.09f, cloud);
  // A speck of 2 points near the hand: below min_fragment_points.
  const size_t speck = cloud.positions.size();
  cloud.add(Vec3f(0.0f, 0.06f, 2.0f), Vec3f(0, 0, -1), false);
  cloud.add(Vec3f(0.0f, 0.07f, 2.0f), Vec3f(0, 0, -1), false);
  std::vector<size_t> candidates = left;
  candidates.insert(candidates.end(), right.begin(), right.end());
  candidates.push_back(speck);
  candidates.push_back(speck + 1);
  const Vec3f hand(0.0f, 0.01f, 1.97f);

  const Run with = select(cloud, candidates, hand, settings);
  CHECK(with.kept == left.size() + right.size());
  for (size_t k : left) CHECK(with.flags[k] == 1);
  for (size_t k : right) CHECK(with.flags[k] == 1);
  CHECK(with.flags[speck] == 0);
  CHECK(with.flags[speck + 1] == 0);

  // Without the rule (the paper's): each half is too small, nothing is kept.
  settings.min_fragment_points = 0;
  artseg::test::OwnedCloud again;
  left = strip(-0.09f, -0.03f, again);
  strip(0.03f, 0.09f, again);
  again.add(Vec3f(0.0f, 0.06f, 2.0f), Vec3f(0, 0, -1), false);
  again.add(Vec3f(0.0f, 0.07f, 2.0f), Vec3f(0, 0, -1), false);
  CHECK(select(again, candidates, hand, settings).kept == 0);
}

TEST_CASE("attached fragments are not added to a cluster that is kept, nor kept when too few together") {
  ClusterSettings settings;
  SECTION("a full cluster and an attached fragment: only the cluster") {
    artseg::test::OwnedCloud cloud;
    const std::vector<size_t> big = strip(-0.15f, -0.03f, cloud);     // 13 x 3 = 39 points
    const std::vector<size_t> small = strip(0.03f, 0.07f, cloud);     // 5 x 3 = 15 points
    std::vector<size_t> candidates = big;
    candidates.insert(candidates.end(), small.begin(), small.end());
    const Run run = select(cloud, candidates, Vec3f(0.0f, 0.01f, 1.97f), settings);
    CHECK(run.kept == big.size());
    for (size_t k : small) CHECK(run.flags[k] == 0);
  }
  SECTION("two attached fragments below min_points together: nothing") {
    artseg::test::OwnedCloud cloud;
    const std::vector<size_t> left = strip(-0.07f, -0.03f, cloud);   // 15 points
    const std::vector<size_t> right = strip(0.03f, 0.06f, cloud);    // 12 points
    std::vector<size_t> candidates = left;
    candidates.insert(candidates.end(), right.begin(), right.end());
    const Run run = select(cloud, candidates, Vec3f(0.0f, 0.01f, 1.97f), settings);
    CHECK(run.kept == 0);
  }
  SECTION("a fragment far from the hand does not count") {
    artseg::test::OwnedCloud cloud;
    const std::vector<size_t> near = strip(-0.09f, -0.03f, cloud);   // 21 points, attached
    const std::vector<size_t> far = strip(0.30f, 0.36f, cloud);      // 21 points, 30 cm away
    std::vector<size_t> candidates = near;
    candidates.insert(candidates.end(), far.begin(), far.end());
    const Run run = select(cloud, candidates, Vec3f(0.0f, 0.01f, 1.97f), settings);
    CHECK(run.kept == 0);
  }
}
