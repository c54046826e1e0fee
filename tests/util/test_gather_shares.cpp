// gather_shares against the obvious oracle: the shares' items appended one
// share after the other into a fresh vector.
#include <catch2/catch.hpp>

#include <cstddef>
#include <random>
#include <vector>

#include "support/random.hpp"
#include "util/gather_shares.hpp"

namespace {

using artseg::Span;
using artseg::test::UniformInt;

}  // namespace

TEST_CASE("gather_shares: the shares' items in share order, on random layouts") {
  std::mt19937_64 random(20261225u);
  for (int trial = 0; trial < 500; ++trial) {
    const size_t shares = UniformInt<size_t>(0, 8)(random);
    std::vector<size_t> offsets, counts;
    size_t at = UniformInt<size_t>(0, 3)(random);  // share 0 may start late
    for (size_t k = 0; k < shares; ++k) {
      const size_t room = UniformInt<size_t>(0, 12)(random);
      offsets.push_back(at);
      counts.push_back(room == 0 ? 0 : UniformInt<size_t>(0, room)(random));
      at += room;
    }
    std::vector<int> out(at + UniformInt<size_t>(0, 3)(random));
    for (size_t k = 0; k < out.size(); ++k) out[k] = -static_cast<int>(k) - 1;  // unwritten slots
    std::vector<int> expected;
    for (size_t k = 0; k < shares; ++k) {
      for (size_t j = 0; j < counts[k]; ++j) {
        const int item = static_cast<int>(1000 * k + j);
        out[offsets[k] + j] = item;
        expected.push_back(item);
      }
    }
    const size_t total = artseg::gather_shares(Span<int>(out.data(), out.size()),
                                               Span<const size_t>(offsets.data(), offsets.size()),
                                               Span<const size_t>(counts.data(), counts.size()));
    REQUIRE(total == expected.size());
    REQUIRE(std::vector<int>(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(total)) == expected);
  }
}

TEST_CASE("gather_shares: full shares stay in place; no shares give nothing") {
  std::vector<int> out = {1, 2, 3, 4, 5};
  const std::vector<size_t> offsets = {0, 2}, counts = {2, 3};
  CHECK(artseg::gather_shares(Span<int>(out.data(), out.size()), Span<const size_t>(offsets.data(), 2),
                              Span<const size_t>(counts.data(), 2)) == 5);
  CHECK(out == std::vector<int>({1, 2, 3, 4, 5}));
  CHECK(artseg::gather_shares(Span<int>(out.data(), out.size()), Span<const size_t>(), Span<const size_t>()) == 0);
}
