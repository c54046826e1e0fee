// The reference cloud of the segment tests' hinged panel (shared by
// test_projected_fill and test_mask_state): a 0.5 m square panel's front face
// at z = 2 m on a 1 cm grid, flagged as the part, and a wall at z = 2.99 m on
// a coarser grid (2 * wall_half_count + 1 points a side, wall_step_m apart),
// not flagged. The caller calls reference.finish() after any additions.
#pragma once

#include <cstdint>
#include <vector>

#include "support/cloud_builder.hpp"

namespace artseg::test {

inline void add_panel_and_wall(OwnedCloud& reference, std::vector<uint8_t>& flags, int wall_half_count,
                               float wall_step_m) {
  using cloud::Vec3f;
  for (int i = 0; i <= 50; ++i) {
    for (int j = 0; j <= 50; ++j) {
      reference.add(Vec3f(-0.25f + 0.01f * static_cast<float>(i), -0.25f + 0.01f * static_cast<float>(j), 2.0f),
                    Vec3f(0, 0, -1), false);
      flags.push_back(1);
    }
  }
  for (int i = -wall_half_count; i <= wall_half_count; ++i) {
    for (int j = -wall_half_count; j <= wall_half_count; ++j) {
      reference.add(Vec3f(wall_step_m * static_cast<float>(i), wall_step_m * static_cast<float>(j), 2.99f),
                    Vec3f(0, 0, -1), false);
      flags.push_back(0);
    }
  }
}

}  // namespace artseg::test
