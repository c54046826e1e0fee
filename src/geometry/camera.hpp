// The pinhole depth camera with optional Brown-Conrady distortion (OpenCV's
// k1 k2 p1 p2 k3), back-projection of depth pixels and projection of points.
#pragma once

#include <array>

#include "geometry/types.hpp"

namespace artseg::geometry {

struct PinholeCamera {
  int width = 0;
  int height = 0;
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
  std::array<double, 5> distortion{};  // k1 k2 p1 p2 k3; all zero = none

  bool has_distortion() const;
  // True when the size is positive and the focal lengths and centre are finite,
  // with positive focal lengths.
  bool is_valid() const;

  // Normalised image coordinates (x/z, y/z) of an undistorted ray -> pixel.
  Vec2 distort_and_map(const Vec2& normalized) const;
  // Pixel -> normalised coordinates of the ray through it (inverts the
  // distortion by fixed-point iteration; exact when there is none).
  Vec2 pixel_to_normalized(double u_px, double v_px) const;
  // True when every pixel centre has a well-defined ray: finite, within
  // kMaxRaySlope of the optical axis (|x/z|, |y/z|; 100 is 89.4 degrees), and
  // with distortion, the iteration of pixel_to_normalized ends at a ray that
  // maps back to the pixel within kUndistortTolerancePx. A valid camera
  // (is_valid) can still fail: a finite but absurd centre, focal length or
  // distortion coefficient (1e300, 1e-310) gives infinite or NaN rays.
  // O(width * height) with distortion; the 4 corners without (the rays are
  // then linear in the pixel).
  bool rays_well_defined() const;
  static constexpr double kUndistortTolerancePx = 0.01;
  static constexpr double kMaxRaySlope = 100.0;

  // The 3D point on the ray through pixel (u, v) with depth z (along the
  // optical axis, as depth cameras measure it), in the camera frame.
  Vec3 back_project(double u_px, double v_px, double depth_m) const {
    const Vec2 n = pixel_to_normalized(u_px, v_px);
    return Vec3(n.x() * depth_m, n.y() * depth_m, depth_m);
  }
  // The pixel a camera-frame point projects to; requires p.z() > 0.
  Vec2 project(const Vec3& p_camera) const {
    return distort_and_map(Vec2(p_camera.x() / p_camera.z(), p_camera.y() / p_camera.z()));
  }
};

}  // namespace artseg::geometry
