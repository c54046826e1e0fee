// Where a camera-frame point falls in a depth image: the one rounding rule of
// every stage that looks a point up in what a frame measured (the alignment's
// visibility check, the segmentation's votes and growth, the refinement's
// projective pairs).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "cloud/image_view.hpp"
#include "geometry/camera.hpp"

namespace artseg::cloud {

// The pixel nearest to a point's projection.
struct PointPixel {
  int u = 0, v = 0;
  size_t index = 0;  // v * width + u
};

// False when p is not in front of the camera or falls outside the image.
inline bool pixel_of_point(const geometry::PinholeCamera& camera, const DepthView& depth, const Eigen::Vector3f& p,
                           PointPixel& out) {
  if (!(p.z() > 0.0f)) return false;
  const Eigen::Vector2d px = camera.project(p.cast<double>());
  const double u = std::floor(px.x() + 0.5), v = std::floor(px.y() + 0.5);
  if (!(u >= 0.0 && v >= 0.0 && u < depth.width && v < depth.height)) return false;
  out.u = static_cast<int>(u);
  out.v = static_cast<int>(v);
  out.index = static_cast<size_t>(out.v) * static_cast<size_t>(depth.width) + static_cast<size_t>(out.u);
  return true;
}

// The depth measured at a pixel, in metres: false where it has no measurement.
inline bool measured_depth_at_pixel(const DepthView& depth, const PointPixel& pixel, double& depth_m) {
  const uint16_t counts = depth.at(pixel.u, pixel.v);
  if (counts == 0) return false;
  depth_m = count_metres(counts, depth.unit_m);
  return true;
}

// The depth measured at p's pixel: false where pixel_of_point is false or the
// pixel has no measurement.
inline bool measured_depth_of_point(const geometry::PinholeCamera& camera, const DepthView& depth,
                                    const Eigen::Vector3f& p, PointPixel& pixel, double& depth_m) {
  return pixel_of_point(camera, depth, p, pixel) && measured_depth_at_pixel(depth, pixel, depth_m);
}

}  // namespace artseg::cloud
