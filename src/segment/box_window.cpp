#include "segment/box_window.hpp"

#include <algorithm>
#include <cmath>

namespace artseg::segment {

BoxWindow box_window(const Box3f& box_ref, const geometry::RigidMotion& T_ref_frame) {
  BoxWindow window;
  for (int axis = 0; axis < 3; ++axis) {
    if (!(box_ref.low[axis] <= box_ref.high[axis])) return window;
  }
  const geometry::RigidMotion T_frame_ref = T_ref_frame.inverse();
  double x_low = HUGE_VAL, x_high = -HUGE_VAL, y_low = HUGE_VAL, y_high = -HUGE_VAL;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 c_ref((corner & 1) != 0 ? box_ref.high.x() : box_ref.low.x(),
                               (corner & 2) != 0 ? box_ref.high.y() : box_ref.low.y(),
                               (corner & 4) != 0 ? box_ref.high.z() : box_ref.low.z());
    const Vec3 c = T_frame_ref.apply(c_ref);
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

}  // namespace artseg::segment
