// Per-pixel viewing rays (x/z, y/z) of the depth camera, computed once, so
// back-projection is two multiplications per pixel with or without distortion.
#pragma once

#include <Eigen/Core>

#include "geometry/camera.hpp"
#include "util/span.hpp"

namespace artseg::cloud {

using Vec2f = Eigen::Vector2f;
using Vec3f = Eigen::Vector3f;

class RayTable {
 public:
  static size_t entries(const geometry::PinholeCamera& camera) {
    return static_cast<size_t>(camera.width) * static_cast<size_t>(camera.height);
  }
  // The bounds table: the (least, greatest) y of each row's rays, then the
  // (least, greatest) x of each column's rays.
  static size_t bound_entries(const geometry::PinholeCamera& camera) {
    return static_cast<size_t>(camera.width) + static_cast<size_t>(camera.height);
  }
  // storage: entries(camera) elements; bounds: bound_entries(camera) or
  // empty (no bounds: has_bounds() is false).
  void build(const geometry::PinholeCamera& camera, Span<Vec2f> storage, Span<Vec2f> bounds = {});
  bool has_bounds() const { return !bounds_.empty(); }
  // (least, greatest) ray y of row v / ray x of column u; requires has_bounds().
  const Vec2f& row_y_bounds(int v) const { return bounds_[static_cast<size_t>(v)]; }
  const Vec2f& column_x_bounds(int u) const { return bounds_[static_cast<size_t>(height_ + u)]; }

  Vec3f point(size_t pixel, float depth_m) const {
    const Vec2f& r = rays_[pixel];
    return Vec3f(r.x() * depth_m, r.y() * depth_m, depth_m);
  }
  const Vec2f& ray(size_t pixel) const { return rays_[pixel]; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  Span<Vec2f> rays_;
  Span<Vec2f> bounds_;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace artseg::cloud
