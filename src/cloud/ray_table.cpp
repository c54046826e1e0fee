#include "cloud/ray_table.hpp"

#include <algorithm>
#include <limits>

namespace artseg::cloud {

void RayTable::build(const geometry::PinholeCamera& camera, Span<Vec2f> storage, Span<Vec2f> bounds) {
  rays_ = storage;
  bounds_ = bounds.size() >= bound_entries(camera) ? bounds.first(bound_entries(camera)) : Span<Vec2f>();
  width_ = camera.width;
  height_ = camera.height;
  for (int v = 0; v < height_; ++v) {
    for (int u = 0; u < width_; ++u) {
      const Vec2 n = camera.pixel_to_normalized(u, v);
      rays_[static_cast<size_t>(v) * static_cast<size_t>(width_) + static_cast<size_t>(u)] =
          n.cast<float>();
    }
  }
  if (bounds_.empty()) return;
  for (int v = 0; v < height_; ++v) {
    Vec2f& b = bounds_[static_cast<size_t>(v)];
    b = Vec2f(std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity());
    for (int u = 0; u < width_; ++u) {
      const float y = rays_[static_cast<size_t>(v) * static_cast<size_t>(width_) + static_cast<size_t>(u)].y();
      b.x() = std::min(b.x(), y);
      b.y() = std::max(b.y(), y);
    }
  }
  for (int u = 0; u < width_; ++u) {
    Vec2f& b = bounds_[static_cast<size_t>(height_ + u)];
    b = Vec2f(std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity());
    for (int v = 0; v < height_; ++v) {
      const float x = rays_[static_cast<size_t>(v) * static_cast<size_t>(width_) + static_cast<size_t>(u)].x();
      b.x() = std::min(b.x(), x);
      b.y() = std::max(b.y(), x);
    }
  }
}

}  // namespace artseg::cloud
