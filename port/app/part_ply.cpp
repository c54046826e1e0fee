#include "app/part_ply.hpp"

#include <cstdio>

namespace artseg::app {
namespace {

std::string vec3_text(const Vec3& v) {
  char text[96];
  std::snprintf(text, sizeof text, "%.9g %.9g %.9g", v.x(), v.y(), v.z());
  return text;
}

io::PlyVertex vertex(const Vec3& p, const std::array<uint8_t, 3>& rgb) {
  io::PlyVertex v;
  v.x = static_cast<float>(p.x());
  v.y = static_cast<float>(p.y());
  v.z = static_cast<float>(p.z());
  v.red = rgb[0];
  v.green = rgb[1];
  v.blue = rgb[2];
  return v;
}

}  // namespace

io::PlyCloud part_ply(const PartPoints& part, const AxisSegment& axis, const geometry::Joint& joint,
                      const PartPlySource& source) {
  io::PlyCloud cloud;
  const size_t part_count = part.points_m.size();
  char frame_stem[16];
  std::snprintf(frame_stem, sizeof frame_stem, "%06d", source.frame_index);
  char state_text[64];
  std::snprintf(state_text, sizeof state_text, "%.9g", source.state);
  cloud.comments = {
      "artseg estimate: the moving part and its joint axis",
      "frame: camera of the recording (x right, y down, z forward), metres, part at the reference state 0",
      std::string("part from frame ") + frame_stem + " at state " + state_text + " moved back by T(J, -state)",
      "joint " + source.type + " direction " + vec3_text(joint.direction) + " point " + vec3_text(joint.point),
      "part_vertices 0 " + std::to_string(part_count),
      "axis_vertices " + std::to_string(part_count) + " " + std::to_string(kAxisSamples),
      "axis_segment " + vec3_text(axis.from_m) + " " + vec3_text(axis.to_m)};
  cloud.vertices.reserve(part_count + static_cast<size_t>(kAxisSamples));
  for (size_t k = 0; k < part_count; ++k) cloud.vertices.push_back(vertex(part.points_m[k], part.rgb[k]));
  for (int k = 0; k < kAxisSamples; ++k) {
    const double t = static_cast<double>(k) / static_cast<double>(kAxisSamples - 1);
    cloud.vertices.push_back(vertex(axis.from_m + t * (axis.to_m - axis.from_m), kAxisRgb));
  }
  io::PlyEdge edge;
  edge.vertex1 = static_cast<int32_t>(part_count);
  edge.vertex2 = static_cast<int32_t>(part_count + static_cast<size_t>(kAxisSamples) - 1);
  edge.red = kAxisRgb[0];
  edge.green = kAxisRgb[1];
  edge.blue = kAxisRgb[2];
  cloud.edges.push_back(edge);
  return cloud;
}

}  // namespace artseg::app
