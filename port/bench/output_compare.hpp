// Two `artseg estimate` output folders compared (the aarch64 and x86-64 builds
// on one recording): result.json's numbers, and the mask PNGs byte for byte.
#pragma once

#include <cstddef>
#include <string>

namespace artseg::bench {

struct OutputComparison {
  bool result_same_shape = false;  // the same keys, array lengths, strings and booleans
  double result_max_difference = 0.0;  // the largest |a - b| over result.json's numbers
  size_t masks = 0;                // mask files in the first folder
  size_t masks_identical = 0;      // of those, byte-identical to the second folder's
};

// Throws io::IoError when a result.json cannot be read or parsed.
OutputComparison compare_outputs(const std::string& dir_a, const std::string& dir_b);

}  // namespace artseg::bench
