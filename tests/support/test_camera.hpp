// A distortion-free pinhole camera for the tests: principal point at the image
// centre, equal focal lengths.
#pragma once

#include "geometry/camera.hpp"

namespace artseg::test {

inline geometry::PinholeCamera centred_camera(int width, int height, double focal_px) {
  geometry::PinholeCamera camera;
  camera.width = width;
  camera.height = height;
  camera.fx = camera.fy = focal_px;
  camera.cx = 0.5 * width;
  camera.cy = 0.5 * height;
  return camera;
}

}  // namespace artseg::test
