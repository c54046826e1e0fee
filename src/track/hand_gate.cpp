#include "track/hand_gate.hpp"

#include <algorithm>
#include <utility>

namespace artseg::track {

Vec3 HandGate::median() const {
  const int n = std::min(count_, kWindow);
  Vec3 m;
  for (int axis = 0; axis < 3; ++axis) {
    std::array<double, kWindow> values{};
    for (int k = 0; k < n; ++k) values[static_cast<size_t>(k)] = recent_[static_cast<size_t>(k)][axis];
    for (int i = 1; i < n; ++i) {  // insertion sort of at most kWindow values
      for (int j = i; j > 0 && values[static_cast<size_t>(j)] < values[static_cast<size_t>(j - 1)]; --j) {
        std::swap(values[static_cast<size_t>(j)], values[static_cast<size_t>(j - 1)]);
      }
    }
    m[axis] = (n % 2 == 1) ? values[static_cast<size_t>(n / 2)]
                           : 0.5 * (values[static_cast<size_t>(n / 2 - 1)] + values[static_cast<size_t>(n / 2)]);
  }
  return m;
}

bool HandGate::accept(const Vec3& p) {
  if (count_ >= 2 && (p - median()).norm() > gate_m_) {
    if (++rejected_in_a_row_ < kRestartAfter) return false;
    count_ = 0;  // the hand is elsewhere now: start over from here
  }
  rejected_in_a_row_ = 0;
  recent_[static_cast<size_t>(count_ % kWindow)] = p;
  ++count_;
  return true;
}

}  // namespace artseg::track
