// The C API's camera (artseg_camera_t) as the core's camera model.
#pragma once

#include <cstddef>

#include "artseg/artseg.h"
#include "geometry/camera.hpp"

namespace artseg::api {

inline geometry::PinholeCamera to_camera(const artseg_camera_t& c) {
  geometry::PinholeCamera p;
  p.width = static_cast<int>(c.width);
  p.height = static_cast<int>(c.height);
  p.fx = c.fx;
  p.fy = c.fy;
  p.cx = c.cx;
  p.cy = c.cy;
  for (size_t k = 0; k < 5; ++k) p.distortion[k] = c.distortion[k];
  return p;
}

}  // namespace artseg::api
