#include "geometry/camera.hpp"

#include <cmath>

namespace artseg::geometry {

bool PinholeCamera::has_distortion() const {
  for (double k : distortion) {
    if (k != 0.0) return true;
  }
  return false;
}

bool PinholeCamera::is_valid() const {
  const bool finite = std::isfinite(fx) && std::isfinite(fy) && std::isfinite(cx) &&
                      std::isfinite(cy);
  bool distortion_finite = true;
  for (double k : distortion) distortion_finite = distortion_finite && std::isfinite(k);
  return width > 0 && height > 0 && finite && distortion_finite && fx > 0.0 && fy > 0.0;
}

Vec2 PinholeCamera::distort_and_map(const Vec2& normalized) const {
  const double x = normalized.x();
  const double y = normalized.y();
  double xd = x;
  double yd = y;
  if (has_distortion()) {
    const double k1 = distortion[0], k2 = distortion[1], p1 = distortion[2],
                 p2 = distortion[3], k3 = distortion[4];
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
    yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
  }
  return Vec2(fx * xd + cx, fy * yd + cy);
}

Vec2 PinholeCamera::pixel_to_normalized(double u_px, double v_px) const {
  const Vec2 distorted((u_px - cx) / fx, (v_px - cy) / fy);
  if (!has_distortion()) return distorted;
  // Fixed-point iteration x <- (x_d - tangential(x)) / radial(x), as OpenCV's
  // undistortPoints does; converges for the mild distortion of depth cameras.
  const double k1 = distortion[0], k2 = distortion[1], p1 = distortion[2], p2 = distortion[3],
               k3 = distortion[4];
  Vec2 n = distorted;
  for (int iteration = 0; iteration < 20; ++iteration) {
    const double x = n.x();
    const double y = n.y();
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double dx = 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
    const double dy = p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
    n = Vec2((distorted.x() - dx) / radial, (distorted.y() - dy) / radial);
  }
  return n;
}

bool PinholeCamera::rays_well_defined() const {
  const auto ray_ok = [this](int u, int v) {
    const Vec2 n = pixel_to_normalized(u, v);
    // Written so that a NaN fails too.
    if (!(std::abs(n.x()) <= kMaxRaySlope && std::abs(n.y()) <= kMaxRaySlope)) return false;
    if (!has_distortion()) return true;
    const Vec2 back = distort_and_map(n);
    return std::abs(back.x() - u) <= kUndistortTolerancePx && std::abs(back.y() - v) <= kUndistortTolerancePx;
  };
  if (!has_distortion()) {
    return ray_ok(0, 0) && ray_ok(width - 1, 0) && ray_ok(0, height - 1) && ray_ok(width - 1, height - 1);
  }
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      if (!ray_ok(u, v)) return false;
    }
  }
  return true;
}

}  // namespace artseg::geometry
