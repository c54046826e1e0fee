// A pair of points that should coincide once both are moved back to the
// reference: p in frame a, q in frame b. Its residual (Eq. 5, written in frame
// b's coordinates, which leaves the norm unchanged because T is rigid):
//   r = T(J, m_b - m_a) p - q.
// The ICP's nearest-neighbour pairs, the refinement's segmented points (Eq. 8)
// and the hand soft constraint's keypoints (Eq. 9) all take this form.
//
// With a non-zero normal_b the residual is point-to-plane, n_b . r, instead:
// on flat furniture the point-to-point form resists sliding along the surface
// (each nearest neighbour pins the point to a sample), so a weak term such as
// the hand constraint could not move the estimate along it. Point-to-plane is
// a deviation from the paper's Eq. 5, chosen by a setting.
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace artseg::align {

struct Correspondence {
  Eigen::Vector3f p_a_m;  // in frame a's camera coordinates
  Eigen::Vector3f q_b_m;  // in frame b's camera coordinates
  Eigen::Vector3f normal_b = Eigen::Vector3f::Zero();  // unit surface normal at q, or zero
  float weight = 1.0f;    // Eq. 6: w_k w'_k (or lambda alpha alpha for the hand)
  uint8_t frame_a = 0;
  uint8_t frame_b = 0;
  uint8_t loss_group = 0;  // 0: geometric (robust), 1: hand (its own loss)
};

}  // namespace artseg::align
