#include "io/huffman_code_lengths.hpp"

#include <algorithm>
#include <vector>

namespace artseg::io {
namespace {

struct Item {
  uint64_t weight = 0;
  int leaf = -1;  // the symbol, or -1 for a package of two items of the next deeper list
};

}  // namespace

void huffman_code_lengths(const uint32_t* freq, int symbols, int max_bits, uint8_t* lengths) {
  std::vector<Item> leaves;
  for (int s = 0; s < symbols; ++s) {
    lengths[s] = 0;
    if (freq[s] > 0) leaves.push_back(Item{freq[s], s});
  }
  if (leaves.empty()) return;
  if (leaves.size() == 1) {
    lengths[leaves[0].leaf] = 1;
    return;
  }
  std::stable_sort(leaves.begin(), leaves.end(), [](const Item& a, const Item& b) { return a.weight < b.weight; });

  // lists[d] is the list of depth d + 1 (lists[max_bits - 1] = the leaves alone): each
  // shallower list merges the leaves with the pairs ("packages") of the deeper one.
  std::vector<std::vector<Item>> lists(static_cast<size_t>(max_bits));
  lists[static_cast<size_t>(max_bits - 1)] = leaves;
  for (int d = max_bits - 2; d >= 0; --d) {
    const std::vector<Item>& deeper = lists[static_cast<size_t>(d + 1)];
    std::vector<Item>& list = lists[static_cast<size_t>(d)];
    list.reserve(leaves.size() + deeper.size() / 2);
    size_t leaf = 0;
    size_t pair = 0;
    while (leaf < leaves.size() || pair + 1 < deeper.size()) {
      const bool take_pair = pair + 1 < deeper.size() &&
                             (leaf == leaves.size() || deeper[pair].weight + deeper[pair + 1].weight < leaves[leaf].weight);
      if (take_pair) {
        list.push_back(Item{deeper[pair].weight + deeper[pair + 1].weight, -1});
        pair += 2;
      } else {
        list.push_back(leaves[leaf++]);
      }
    }
  }
  // The first 2n - 2 items of the shallowest list; each package taken at depth d
  // takes its two items at depth d + 1 (always a prefix of that list). A leaf's
  // code length is the number of lists in which it is taken.
  size_t take = 2 * leaves.size() - 2;
  for (size_t d = 0; d < lists.size() && take > 0; ++d) {
    size_t packages = 0;
    for (size_t i = 0; i < take; ++i) {
      const Item& item = lists[d][i];
      if (item.leaf >= 0) {
        ++lengths[item.leaf];
      } else {
        ++packages;
      }
    }
    take = 2 * packages;
  }
}

}  // namespace artseg::io
