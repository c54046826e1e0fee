// Surface normals from the organised depth image: the cross product of the
// horizontal and vertical 3D differences over a window (the authors smooth
// over 10 px and skip depth jumps larger than 0.1 z), turned toward the camera.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "cloud/depth_table.hpp"
#include "cloud/image_view.hpp"
#include "cloud/labels.hpp"
#include "cloud/ray_table.hpp"

namespace artseg::cloud {

struct NormalSettings {
  int half_window_px = 5;                // the authors' 10 px smoothing window
  double max_depth_change_factor = 0.1;  // a neighbour farther than 0.1 z is across an edge
};

// The unit normal at pixel (u, v) with depth z_m > 0, or false where the
// neighbourhood has no valid depth on both axes (then the window is halved
// once before giving up).
bool normal_at(const DepthView& depth, const RayTable& rays, const LabelSettings& range, int u,
               int v, float z_m, const NormalSettings& settings, Vec3f& normal_out);

// The same normal, bit for bit, with the counts converted by a table built
// for depth.unit_m and the same range (the push path's form).
bool normal_at(const DepthView& depth, const DepthTable& table, const RayTable& rays, int u, int v,
               float z_m, const NormalSettings& settings, Vec3f& normal_out);

namespace detail {

// The per-pixel helpers below are called several times per normal on the
// push path: inline them (GCC's -O2 heuristics would not).
#if defined(__GNUC__)
#define ARTSEG_NORMAL_INLINE __attribute__((always_inline))
#else
#define ARTSEG_NORMAL_INLINE
#endif

// The one implementation of both forms: metres_of(count) is the valid depth
// of a depth count in metres, or 0. A neighbour is read at an offset from the
// pixel's count and ray (no index computed per neighbour). kInside: the
// caller checked that the whole window (half_window_px each side) is in the
// image, so no neighbour needs a bounds test (the same neighbours, the same
// arithmetic).
template <bool kInside, typename MetresOf>
ARTSEG_NORMAL_INLINE inline bool normal_in(const DepthView& depth, const MetresOf& metres_of, const RayTable& rays,
                                           int u, int v, float z_m, const NormalSettings& settings,
                                           Vec3f& normal_out) {
  const float max_change_m = static_cast<float>(settings.max_depth_change_factor) * z_m;
  const int width = depth.width;
  const int height = depth.height;
  const uint16_t* count_here = depth.counts + static_cast<size_t>(v) * depth.stride + static_cast<size_t>(u);
  const Vec2f* ray_here = &rays.ray(static_cast<size_t>(v) * static_cast<size_t>(width) + static_cast<size_t>(u));
  const auto count_stride = static_cast<std::ptrdiff_t>(depth.stride);
  const auto ray_stride = static_cast<std::ptrdiff_t>(width);
  // The 3D point at (u + du, v + dv) when its depth is valid and within max_change of z_m.
  const auto neighbour = [&](int du, int dv, Vec3f& out) ARTSEG_NORMAL_INLINE {
    if (!kInside && (u + du < 0 || v + dv < 0 || u + du >= width || v + dv >= height)) return false;
    const float z = metres_of(count_here[dv * count_stride + du]);
    if (z <= 0.0f || std::abs(z - z_m) > max_change_m) return false;
    const Vec2f& r = ray_here[dv * ray_stride + du];
    out = Vec3f(r.x() * z, r.y() * z, z);  // RayTable::point
    return true;
  };
  const Vec3f centre = rays.point(static_cast<size_t>(v) * static_cast<size_t>(width) + static_cast<size_t>(u), z_m);
  // The difference along one image axis: central where both sides are valid, one-sided otherwise.
  const auto axis_difference = [&](int du, int dv, Vec3f& out) ARTSEG_NORMAL_INLINE {
    Vec3f plus = Vec3f::Zero();
    Vec3f minus = Vec3f::Zero();
    const bool has_plus = neighbour(du, dv, plus);
    const bool has_minus = neighbour(-du, -dv, minus);
    if (has_plus && has_minus) {
      out = plus - minus;
    } else if (has_plus) {
      out = plus - centre;
    } else if (has_minus) {
      out = centre - minus;
    } else {
      return false;
    }
    return true;
  };
  for (int half = settings.half_window_px; half >= 1; half = half / 2) {
    Vec3f du_vec = Vec3f::Zero();
    Vec3f dv_vec = Vec3f::Zero();
    if (axis_difference(half, 0, du_vec) && axis_difference(0, half, dv_vec)) {
      Vec3f n = du_vec.cross(dv_vec);
      const float length = n.norm();
      if (length > 0.0f && std::isfinite(length)) {
        n /= length;
        if (n.dot(centre) > 0.0f) n = -n;  // toward the camera
        normal_out = n;
        return true;
      }
    }
    if (half == 1) break;
  }
  return false;
}

template <typename MetresOf>
ARTSEG_NORMAL_INLINE inline bool normal_from(const DepthView& depth, const MetresOf& metres_of, const RayTable& rays,
                                             int u, int v, float z_m, const NormalSettings& settings,
                                             Vec3f& normal_out) {
  const int reach = settings.half_window_px;  // the window's widest offset (halves only shrink it)
  if (u >= reach && v >= reach && u < depth.width - reach && v < depth.height - reach) {
    return normal_in<true>(depth, metres_of, rays, u, v, z_m, settings, normal_out);
  }
  return normal_in<false>(depth, metres_of, rays, u, v, z_m, settings, normal_out);
}

#undef ARTSEG_NORMAL_INLINE

}  // namespace detail
}  // namespace artseg::cloud
