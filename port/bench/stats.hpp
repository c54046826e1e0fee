// Median and spread of repeated timings.
#pragma once

#include <cstddef>
#include <vector>

namespace artseg::bench {

struct Summary {
  size_t n = 0;
  double median = 0.0, min = 0.0, max = 0.0;
  double q1 = 0.0, q3 = 0.0;  // quartiles (linear interpolation)
};

Summary summarize(std::vector<double> values);

}  // namespace artseg::bench
