// PLY point clouds with optional edges (binary_little_endian 1.0), as MeshLab
// and CloudCompare open them: vertices x y z (float, metres) + red green blue
// (uchar); edges vertex1 vertex2 (int) + red green blue.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace artseg::io {

struct PlyVertex {
  float x = 0.0f, y = 0.0f, z = 0.0f;
  uint8_t red = 0, green = 0, blue = 0;
};

struct PlyEdge {
  int32_t vertex1 = 0, vertex2 = 0;  // indices into the vertices
  uint8_t red = 0, green = 0, blue = 0;
};

struct PlyCloud {
  std::vector<std::string> comments;  // header comments, one line each (no newlines)
  std::vector<PlyVertex> vertices;
  std::vector<PlyEdge> edges;
};

// The file's bytes. IoError (naming `source`) for a non-finite coordinate, an
// edge index outside the vertices, or a comment with a line break.
std::string format_ply(const PlyCloud& cloud, const std::string& source);
// format_ply written atomically to path.
void write_ply(const std::string& path, const PlyCloud& cloud);

}  // namespace artseg::io
