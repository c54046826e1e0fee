// The unknowns of the alignment (paper SIII-B): the joint J and one state m per
// used frame. Slot 0 is the reference (the background: state 0, fixed).
#pragma once

#include <array>

#include "geometry/joint.hpp"

namespace artseg::align {

// The background plus at most 15 used frames (paper SIV).
inline constexpr int kMaxAlignFrames = 16;

struct JointEstimate {
  geometry::Joint joint;
  std::array<double, kMaxAlignFrames> states_m_or_rad{};  // [0] stays 0
  int frame_count = 1;                                    // reference included

  // The motion that takes a point of frame a into frame b: T(J, m_b - m_a)
  // (T(m_b) T(-m_a) for a one-parameter joint).
  geometry::RigidMotion motion_b_from_a(int a, int b) const {
    return geometry::joint_motion(joint, states_m_or_rad[static_cast<size_t>(b)] -
                                             states_m_or_rad[static_cast<size_t>(a)]);
  }
};

}  // namespace artseg::align
