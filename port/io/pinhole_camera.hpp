// recording.json's camera as the core's camera model.
#pragma once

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

}  // namespace artseg::io
