// Non-owning views of caller images (row-major, stride in elements), so stages
// read a robot's frame buffers where they are, without copies.
#pragma once

#include <cstddef>
#include <cstdint>

namespace artseg::cloud {

// A depth count in metres (count * unit_m, in double): the one conversion of
// every reader, so that the stages judging one pixel read the same depth.
inline double count_metres(uint16_t count, double unit_m) { return static_cast<double>(count) * unit_m; }

// 16-bit depth counts; metres = count_metres(count, unit_m); 0 = no measurement.
struct DepthView {
  const uint16_t* counts = nullptr;
  int width = 0;
  int height = 0;
  size_t stride = 0;  // elements per row, >= width
  double unit_m = 0.001;

  uint16_t at(int u, int v) const {
    return counts[static_cast<size_t>(v) * stride + static_cast<size_t>(u)];
  }
  bool contains(int u, int v) const { return u >= 0 && v >= 0 && u < width && v < height; }
};

// 8-bit mask; non-zero = set. A view with values == nullptr is "no mask".
struct MaskView {
  const uint8_t* values = nullptr;
  int width = 0;
  int height = 0;
  size_t stride = 0;

  bool present() const { return values != nullptr; }
  bool at(int u, int v) const {
    return values[static_cast<size_t>(v) * stride + static_cast<size_t>(u)] != 0;
  }
};

}  // namespace artseg::cloud
