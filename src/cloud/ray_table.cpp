#include "cloud/ray_table.hpp"

namespace artseg::cloud {

void RayTable::build(const geometry::PinholeCamera& camera, Span<Vec2f> storage) {
  rays_ = storage;
  width_ = camera.width;
  height_ = camera.height;
  for (int v = 0; v < height_; ++v) {
    for (int u = 0; u < width_; ++u) {
      const Vec2 n = camera.pixel_to_normalized(u, v);
      rays_[static_cast<size_t>(v) * static_cast<size_t>(width_) + static_cast<size_t>(u)] =
          n.cast<float>();
    }
  }
}

}  // namespace artseg::cloud
