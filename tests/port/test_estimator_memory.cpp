// EstimatorMemory: the CLI's buffer for the estimator, huge-page aligned and
// rounded. (The CLI tests run whole recordings through it.)
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <vector>

#include "app/estimator_memory.hpp"
#include "artseg/artseg.h"

namespace artseg {
namespace {

TEST_CASE("EstimatorMemory: aligned to and rounded up to a huge page; none for 0 or too many bytes") {
  const app::EstimatorMemory one(1);
  REQUIRE(one.data() != nullptr);
  CHECK(one.size() == app::kHugePageBytes);
  CHECK(reinterpret_cast<uintptr_t>(one.data()) % app::kHugePageBytes == 0);
  const app::EstimatorMemory more(app::kHugePageBytes + 1);
  REQUIRE(more.data() != nullptr);
  CHECK(more.size() == 2 * app::kHugePageBytes);
  std::memset(more.data(), 0xab, more.size());  // all of it is ours
  const app::EstimatorMemory none(0);
  CHECK(none.data() == nullptr);
  CHECK(none.size() == 0);
  const app::EstimatorMemory absurd(static_cast<size_t>(-1));
  CHECK(absurd.data() == nullptr);
}

TEST_CASE("EstimatorMemory: an estimator made in it runs, with the statuses of one in its own allocation") {
  artseg_camera_t camera{};
  camera.width = 64;
  camera.height = 48;
  camera.fx = camera.fy = 50.0;
  camera.cx = 32.0;
  camera.cy = 24.0;
  camera.depth_unit_m = 0.001;
  const size_t bytes = artseg_memory_required(nullptr, &camera);
  REQUIRE(bytes > 0);
  const app::EstimatorMemory memory(bytes);
  REQUIRE(memory.size() >= bytes);
  artseg_estimator* in_memory = nullptr;
  artseg_estimator* own = nullptr;
  REQUIRE(artseg_create(nullptr, &camera, memory.data(), memory.size(), &in_memory) == ARTSEG_OK);
  REQUIRE(artseg_create(nullptr, &camera, nullptr, 0, &own) == ARTSEG_OK);
  // A flat wall at 1.5 m and no hand: both refuse the estimate alike.
  const std::vector<uint16_t> wall(static_cast<size_t>(camera.width * camera.height), 1500);
  for (artseg_estimator* e : {in_memory, own}) {
    REQUIRE(artseg_set_background(e, wall.data(), static_cast<size_t>(camera.width)) == ARTSEG_OK);
    for (int k = 0; k < 5; ++k) {
      REQUIRE(artseg_push_frame(e, wall.data(), static_cast<size_t>(camera.width), nullptr, nullptr, 0, k) ==
              ARTSEG_OK);
    }
  }
  artseg_result_t a{}, b{};
  const artseg_status status_a = artseg_estimate(in_memory, &a);
  const artseg_status status_b = artseg_estimate(own, &b);
  CHECK(status_a == status_b);
  CHECK(status_a != ARTSEG_OK);  // no hand, no motion: a clear status, not a result
  artseg_destroy(in_memory);
  artseg_destroy(own);
}

}  // namespace
}  // namespace artseg
