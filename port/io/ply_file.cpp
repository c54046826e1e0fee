#include "io/ply_file.hpp"

#include <cmath>
#include <cstring>

#include "io/atomic_file.hpp"
#include "io/io_error.hpp"

namespace artseg::io {
namespace {

// Little-endian bytes whatever the host's order.
void append_u32(std::string& out, uint32_t value) {
  for (int shift = 0; shift < 32; shift += 8) out.push_back(static_cast<char>((value >> shift) & 0xFFu));
}

void append_float(std::string& out, float value) {
  uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  append_u32(out, bits);
}

void append_rgb(std::string& out, uint8_t red, uint8_t green, uint8_t blue) {
  out.push_back(static_cast<char>(red));
  out.push_back(static_cast<char>(green));
  out.push_back(static_cast<char>(blue));
}

void check(const PlyCloud& cloud, const std::string& source) {
  for (const std::string& comment : cloud.comments) {
    if (comment.find_first_of("\r\n") != std::string::npos) throw IoError(source, "PLY comment holds a line break");
  }
  for (size_t k = 0; k < cloud.vertices.size(); ++k) {
    const PlyVertex& v = cloud.vertices[k];
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
      throw IoError(source, "PLY vertex " + std::to_string(k) + " is not finite");
    }
  }
  const auto vertex_count = static_cast<int64_t>(cloud.vertices.size());
  for (size_t k = 0; k < cloud.edges.size(); ++k) {
    const PlyEdge& e = cloud.edges[k];
    if (e.vertex1 < 0 || e.vertex2 < 0 || e.vertex1 >= vertex_count || e.vertex2 >= vertex_count) {
      throw IoError(source, "PLY edge " + std::to_string(k) + " names a vertex outside [0, " +
                                std::to_string(vertex_count) + ")");
    }
  }
}

}  // namespace

std::string format_ply(const PlyCloud& cloud, const std::string& source) {
  check(cloud, source);
  std::string out = "ply\nformat binary_little_endian 1.0\n";
  for (const std::string& comment : cloud.comments) out += "comment " + comment + "\n";
  out += "element vertex " + std::to_string(cloud.vertices.size()) +
         "\nproperty float x\nproperty float y\nproperty float z\n"
         "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (!cloud.edges.empty()) {
    out += "element edge " + std::to_string(cloud.edges.size()) +
           "\nproperty int vertex1\nproperty int vertex2\n"
           "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  }
  out += "end_header\n";
  out.reserve(out.size() + 15 * cloud.vertices.size() + 11 * cloud.edges.size());
  for (const PlyVertex& v : cloud.vertices) {
    append_float(out, v.x);
    append_float(out, v.y);
    append_float(out, v.z);
    append_rgb(out, v.red, v.green, v.blue);
  }
  for (const PlyEdge& e : cloud.edges) {
    append_u32(out, static_cast<uint32_t>(e.vertex1));
    append_u32(out, static_cast<uint32_t>(e.vertex2));
    append_rgb(out, e.red, e.green, e.blue);
  }
  return out;
}

void write_ply(const std::string& path, const PlyCloud& cloud) { write_file_atomic(path, format_ply(cloud, path)); }

}  // namespace artseg::io
