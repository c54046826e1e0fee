#include "cloud/depth_table.hpp"

namespace artseg::cloud {

void DepthTable::build(double unit_m, const LabelSettings& range, Span<float> storage) {
  metres_ = storage;
  for (size_t count = 0; count < kEntries; ++count) {
    metres_[count] = depth_or_zero_m(static_cast<uint16_t>(count), unit_m, range);
  }
}

}  // namespace artseg::cloud
