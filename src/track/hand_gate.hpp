// Temporal gating of the hand track: a detector that jumps to the wrong blob
// for a frame (ALGORITHM.md stage 2) gives a hand far from where the hand
// just was. A detection farther than the gate from the median of the last few
// accepted ones is rejected; a run of rejections means the hand really moved
// (or the track started on an outlier), and the gate starts over.
#pragma once

#include <array>

#include "geometry/types.hpp"

namespace artseg::track {

class HandGate {
 public:
  static constexpr int kWindow = 5;          // recent accepted hands in the median
  static constexpr int kRestartAfter = 3;    // consecutive rejections that restart the gate

  explicit HandGate(double gate_m = 0.3) : gate_m_(gate_m) {}

  // True when the hand at p is accepted (and remembered).
  bool accept(const Vec3& p);
  void reset() { count_ = 0; rejected_in_a_row_ = 0; }

 private:
  Vec3 median() const;
  double gate_m_;
  std::array<Vec3, kWindow> recent_{};
  int count_ = 0;  // accepted so far (the ring holds min(count_, kWindow))
  int rejected_in_a_row_ = 0;
};

}  // namespace artseg::track
