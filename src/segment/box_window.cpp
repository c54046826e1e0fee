#include "segment/box_window.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace artseg::segment {

namespace {

bool is_empty(const Box3f& box) {
  for (int axis = 0; axis < 3; ++axis) {
    if (!(box.low[axis] <= box.high[axis])) return true;
  }
  return false;
}

Vec3 corner(const Box3f& box, int k) {
  return Vec3((k & 1) != 0 ? box.high.x() : box.low.x(), (k & 2) != 0 ? box.high.y() : box.low.y(),
              (k & 4) != 0 ? box.high.z() : box.low.z());
}

}  // namespace

BoxWindow hull_window(const Vec3* points_frame, size_t count) {
  BoxWindow window;
  if (count == 0) return window;
  double x_low = HUGE_VAL, x_high = -HUGE_VAL, y_low = HUGE_VAL, y_high = -HUGE_VAL;
  for (size_t k = 0; k < count; ++k) {
    const Vec3& c = points_frame[k];
    if (!c.allFinite() || !(c.z() >= kBoxWindowMinDepthM)) return window;
    x_low = std::min(x_low, c.x() / c.z());
    x_high = std::max(x_high, c.x() / c.z());
    y_low = std::min(y_low, c.y() / c.z());
    y_high = std::max(y_high, c.y() / c.z());
  }
  window.everywhere = false;
  window.x_low = static_cast<float>(x_low - kBoxWindowMargin);
  window.x_high = static_cast<float>(x_high + kBoxWindowMargin);
  window.y_low = static_cast<float>(y_low - kBoxWindowMargin);
  window.y_high = static_cast<float>(y_high + kBoxWindowMargin);
  return window;
}

namespace {

// [begin, end) from the first to the last of count bounds (least, greatest)
// that overlap [low, high]; false when none does.
template <typename BoundsAt>
bool overlapping_run(int count, const BoundsAt& bounds_at, float low, float high, int& begin, int& end) {
  int first = -1, last = -1;
  for (int k = 0; k < count; ++k) {
    const cloud::Vec2f& bounds = bounds_at(k);
    if (!(bounds.x() <= high && bounds.y() >= low)) continue;
    if (first < 0) first = k;
    last = k;
  }
  begin = first;
  end = last + 1;
  return first >= 0;
}

}  // namespace

PixelRect window_rect(const BoxWindow& window, const cloud::RayTable& rays, int width, int height) {
  PixelRect rect{0, width, 0, height};
  if (window.everywhere || !rays.has_bounds() || rays.width() != width || rays.height() != height) return rect;
  const auto row = [&rays](int v) -> const cloud::Vec2f& { return rays.row_y_bounds(v); };
  const auto column = [&rays](int u) -> const cloud::Vec2f& { return rays.column_x_bounds(u); };
  if (!overlapping_run(height, row, window.y_low, window.y_high, rect.v_begin, rect.v_end) ||
      !overlapping_run(width, column, window.x_low, window.x_high, rect.u_begin, rect.u_end)) {
    return PixelRect{};
  }
  return rect;
}

BoxWindow box_window(const Box3f& box_ref, const geometry::RigidMotion& T_ref_frame) {
  if (is_empty(box_ref)) return BoxWindow{};
  const geometry::RigidMotion T_frame_ref = T_ref_frame.inverse();
  std::array<Vec3, 8> corners;
  for (int k = 0; k < 8; ++k) corners[static_cast<size_t>(k)] = T_frame_ref.apply(corner(box_ref, k));
  return hull_window(corners.data(), corners.size());
}

BoxWindow swept_box_window(const Box3f& box_frame, const Vec3& direction, double reach_m) {
  if (is_empty(box_frame)) return BoxWindow{};
  std::array<Vec3, 16> corners;
  for (int k = 0; k < 8; ++k) {
    corners[static_cast<size_t>(k)] = corner(box_frame, k);
    corners[static_cast<size_t>(k) + 8] = corner(box_frame, k) - reach_m * direction;
  }
  return hull_window(corners.data(), corners.size());
}

}  // namespace artseg::segment
