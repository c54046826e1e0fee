// The core trajectory fit allocates nothing: the counting global operator new
// (support/counting_allocator.hpp, this executable only) sees no call during fit_track.
#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "fit/track_fit.hpp"
#include "fit_test_tracks.hpp"
#include "support/counting_allocator.hpp"

using namespace artseg;

TEST_CASE("the counting allocator counts blocks, live bytes and their peak") {
  test::start_heap_counting();
  std::vector<double> first(1000);
  std::vector<double> second(10);
  const test::HeapCounts both = test::heap_counts();
  std::vector<double>().swap(first);
  const test::HeapCounts one_left = test::heap_counts();
  std::vector<double>().swap(second);
  test::stop_heap_counting();
  const long long first_bytes = static_cast<long long>(1000 * sizeof(double));
  const long long second_bytes = static_cast<long long>(10 * sizeof(double));
  CHECK(both.allocations == 2);
  CHECK(both.live_bytes == first_bytes + second_bytes);
  CHECK(one_left.live_bytes == second_bytes);
  CHECK(test::heap_counts().live_bytes == 0);
  CHECK(test::heap_counts().peak_bytes == first_bytes + second_bytes);
}

TEST_CASE("fit_track allocates no heap memory") {
  std::mt19937_64 rng(4);
  const fit::Circle3 circle{Vec3(0.1, 0.0, 1.8), Vec3(0, 1, 0), 0.6};
  std::vector<Vec3> points = test::noisy_arc(circle, 1.0, 2000, 0.006, rng);
  std::vector<bool> is_outlier;
  test::add_outliers(points, 0.1, circle.centre, 0.6, rng, &is_outlier);
  std::vector<unsigned char> buffer(fit::track_fit_scratch_bytes(points.size()));
  std::vector<double> states(points.size());
  artseg_config_t config;
  artseg_config_default(&config);
  const fit::TrackFitScratch scratch = fit::make_track_fit_scratch(buffer.data(), points.size());
  fit::TrackFit result;
  test::start_heap_counting();
  const artseg_status status =
      fit::fit_track(points.data(), points.size(), config, scratch, states.data(), &result);
  test::stop_heap_counting();
  CHECK(status == ARTSEG_OK);
  CHECK(result.joint.type == geometry::JointType::kRevolute);
  CHECK(test::heap_counts().allocations == 0);
}
