// 3D trajectory files for `artseg fit-track`: one point per line, metres.
//
// Plain text: `x y z [more columns ignored]` per line, separated by whitespace
// or commas; `#` starts a comment; blank lines are skipped.
// CSV with a header: if the first data line does not start with a number it is
// a header; the columns named x, y, z (case-insensitive; also tx/ty/tz,
// pos_x/..., position_x/..., p_x/..., px/..., pos.x/..., position.x/...) are read.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace artseg::io {

struct Trajectory {
  std::vector<std::array<double, 3>> points_m;  // in file order
  std::vector<int> line_numbers;                // 1-based source line of each point
  // Interleaved x, y, z (the layout artseg_fit_track takes).
  std::vector<double> interleaved_xyz() const;
};

// IoError "<source>:<line>: <problem>" for a non-numeric value, fewer than 3
// columns, NaN or infinity, a header without x/y/z columns, or no points at all.
Trajectory parse_trajectory_text(const std::string& text, const std::string& source);
// IoError naming the file if it cannot be read.
Trajectory read_trajectory_file(const std::string& path);

}  // namespace artseg::io
