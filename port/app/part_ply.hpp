// The PLY of `artseg estimate --ply`: the moving part's points at the reference
// state (camera frame of the background image, metres, coloured) followed by
// the joint axis as a thin line of kAxisSamples points and one edge between
// its ends (MeshLab and CloudCompare show either). Header comments name the
// vertex ranges ("part_vertices FIRST COUNT", "axis_vertices FIRST COUNT").
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "app/part_geometry.hpp"
#include "io/ply_file.hpp"

namespace artseg::app {

inline constexpr int kAxisSamples = 200;
inline constexpr std::array<uint8_t, 3> kAxisRgb = {0, 160, 255};

struct PartPlySource {
  int frame_index = 0;   // the file index of the frame the points come from
  double state = 0.0;    // its state (m or rad), undone to reach the reference
  std::string type;      // "prismatic" | "revolute"
};

io::PlyCloud part_ply(const PartPoints& part, const AxisSegment& axis, const geometry::Joint& joint,
                      const PartPlySource& source);

}  // namespace artseg::app
