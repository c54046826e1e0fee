// The core trajectory fit allocates nothing: a counting global operator new
// (replaced for this executable only) sees no call during fit_track.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "fit/track_fit.hpp"
#include "fit_test_tracks.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace artseg;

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
  const long before = g_allocations.load();
  const artseg_status status =
      fit::fit_track(points.data(), points.size(), config, scratch, states.data(), &result);
  const long after = g_allocations.load();
  CHECK(status == ARTSEG_OK);
  CHECK(result.joint.type == geometry::JointType::kRevolute);
  CHECK(after - before == 0);
}
