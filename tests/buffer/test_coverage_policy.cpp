#include <catch2/catch.hpp>

#include <algorithm>
#include <set>
#include <vector>

#include "buffer/coverage_policy.hpp"

using namespace artseg::buffer;

namespace {

std::vector<int64_t> kept(const CoveragePolicy& policy) {
  std::vector<int64_t> out;
  for (int s = 0; s < policy.slot_count(); ++s) {
    if (policy.ordinal_in(s) >= 0) out.push_back(policy.ordinal_in(s));
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("the first frames fill the slots in order") {
  CoveragePolicy policy(15);
  for (int64_t n = 0; n < 15; ++n) policy.place(n);
  const std::vector<int64_t> k = kept(policy);
  REQUIRE(k.size() == 15);
  for (int64_t n = 0; n < 15; ++n) CHECK(k[static_cast<size_t>(n)] == n);
}

TEST_CASE("any prefix of a long stream keeps even coverage and the latest frame") {
  for (int slots : {2, 5, 15}) {
    CoveragePolicy policy(slots);
    for (int64_t n = 0; n < 2000; ++n) {
      policy.place(n);
      const std::vector<int64_t> k = kept(policy);
      INFO("slots " << slots << " after frame " << n);
      REQUIRE(k.back() == n);                                  // the latest is kept
      REQUIRE(k.size() <= static_cast<size_t>(slots));
      REQUIRE(std::set<int64_t>(k.begin(), k.end()).size() == k.size());
      if (slots < 3 || n < slots) continue;
      // The grid frames are the multiples of the stride from 0, one stride
      // apart; the newest frame may sit off the grid, less than a stride on.
      CHECK(k.front() == 0);
      for (size_t i = 1; i + 1 < k.size(); ++i) CHECK(k[i] - k[i - 1] == policy.stride());
      CHECK(k.back() - k[k.size() - 2] <= policy.stride());
      // At least half the slots are in use once the stream is long.
      CHECK(k.size() >= static_cast<size_t>(slots / 2));
    }
  }
}

TEST_CASE("the slot count is clamped to [2, kMaxSlots]") {
  CHECK(CoveragePolicy(0).slot_count() == 2);
  CHECK(CoveragePolicy(99).slot_count() == kMaxSlots);
}
