// recording.json's camera as the core's camera model and as the C API's.
#pragma once

#include <cstddef>

#include "artseg/artseg.h"
#include "geometry/camera.hpp"
#include "io/recording.hpp"

namespace artseg::io {

inline geometry::PinholeCamera pinhole_camera(const CameraModel& model) {
  geometry::PinholeCamera camera;
  camera.width = model.width;
  camera.height = model.height;
  camera.fx = model.fx;
  camera.fy = model.fy;
  camera.cx = model.cx;
  camera.cy = model.cy;
  if (model.distortion) camera.distortion = *model.distortion;
  return camera;
}

// recording.json's camera and depth unit as the C API's camera.
inline artseg_camera_t c_camera(const CameraModel& model, double depth_unit_m) {
  artseg_camera_t c{};
  c.width = static_cast<uint32_t>(model.width);
  c.height = static_cast<uint32_t>(model.height);
  c.fx = model.fx;
  c.fy = model.fy;
  c.cx = model.cx;
  c.cy = model.cy;
  if (model.distortion) {
    for (size_t k = 0; k < 5; ++k) c.distortion[k] = (*model.distortion)[k];
  }
  c.depth_unit_m = depth_unit_m;
  return c;
}

}  // namespace artseg::io
