// Four pixels' normals at once: normal_at's table form (normals.hpp), bit for
// bit, with the first window (half_window_px) of four pixels computed in the
// four lanes of SSE2 registers. Each lane does normal_in's arithmetic in its
// order: the same neighbour tests, the same differences, the cross product,
// |n| = sqrt(x^2 + (y^2 + z^2)) and n . centre = x cx + (y cy + z cz) summed
// as Eigen sums a 3-vector (halves: element 0, then 1 + 2), the same
// division and sign flip (no contraction: -ffp-contract=off). A pixel whose
// window leaves the image, or whose first window gives no normal (a halved
// window is tried then), is left to the scalar normal_from; so is every
// pixel without SSE2 (ARM).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

#include "cloud/normals.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace artseg::cloud {

// The pixels (u[i], v[i]) with depth z_m[i] > 0 for i < lanes (<= 4):
// has[i] and normal[i] as normal_from(depth, metres_of, rays, u[i], v[i],
// z_m[i], settings, normal[i]) gives them.
template <typename MetresOf>
void normals_x4(const DepthView& depth, const MetresOf& metres_of, const RayTable& rays, const int (&u)[4],
                const int (&v)[4], const float (&z_m)[4], int lanes, const NormalSettings& settings,
                Vec3f (&normal)[4], bool (&has)[4]) {
  int simd_lanes = 0;  // a bit per lane the SSE2 pass answers
#if defined(__SSE2__)
  const int half = settings.half_window_px;
  if (lanes == 4 && half >= 1) {
    const int reach = half;  // normal_from's inside test
    int inside = 0;
    for (int i = 0; i < 4; ++i) {
      if (u[i] >= reach && v[i] >= reach && u[i] < depth.width - reach && v[i] < depth.height - reach) {
        inside |= 1 << i;
      }
    }
    if (inside != 0) {
      // A lane whose window leaves the image reads an inside lane's pixel (and is not used).
      int first_inside = 0;
      while (((inside >> first_inside) & 1) == 0) ++first_inside;
      const uint16_t* count_here[4];
      const Vec2f* ray_here[4];
      float z_lane[4];
      for (int i = 0; i < 4; ++i) {
        const int k = ((inside >> i) & 1) != 0 ? i : first_inside;
        count_here[i] = depth.counts + static_cast<size_t>(v[k]) * depth.stride + static_cast<size_t>(u[k]);
        ray_here[i] = &rays.ray(static_cast<size_t>(v[k]) * static_cast<size_t>(depth.width) +
                                static_cast<size_t>(u[k]));
        z_lane[i] = z_m[k];
      }
      const __m128 zm = _mm_loadu_ps(z_lane);
      const __m128 sign = _mm_set1_ps(-0.0f);
      const __m128 zero = _mm_setzero_ps();
      const __m128 max_change = _mm_mul_ps(_mm_set1_ps(static_cast<float>(settings.max_depth_change_factor)), zm);
      const __m128 cx = _mm_mul_ps(_mm_setr_ps(ray_here[0]->x(), ray_here[1]->x(), ray_here[2]->x(), ray_here[3]->x()), zm);
      const __m128 cy = _mm_mul_ps(_mm_setr_ps(ray_here[0]->y(), ray_here[1]->y(), ray_here[2]->y(), ray_here[3]->y()), zm);
      const auto count_stride = static_cast<std::ptrdiff_t>(depth.stride);
      const auto ray_stride = static_cast<std::ptrdiff_t>(depth.width);
      struct Point4 {
        __m128 x, y, z, valid;
      };
      // normal_in's neighbour: the point at the offset and whether its depth is valid and near.
      const auto neighbour = [&](int du, int dv) {
        const std::ptrdiff_t count_offset = dv * count_stride + du;
        const std::ptrdiff_t ray_offset = dv * ray_stride + du;
        const __m128 z = _mm_setr_ps(metres_of(count_here[0][count_offset]), metres_of(count_here[1][count_offset]),
                                     metres_of(count_here[2][count_offset]), metres_of(count_here[3][count_offset]));
        const Vec2f& r0 = ray_here[0][ray_offset];
        const Vec2f& r1 = ray_here[1][ray_offset];
        const Vec2f& r2 = ray_here[2][ray_offset];
        const Vec2f& r3 = ray_here[3][ray_offset];
        const __m128 far = _mm_cmpgt_ps(_mm_andnot_ps(sign, _mm_sub_ps(z, zm)), max_change);
        const __m128 invalid = _mm_or_ps(_mm_cmple_ps(z, zero), far);
        const __m128 all = _mm_castsi128_ps(_mm_set1_epi32(-1));
        return Point4{_mm_mul_ps(_mm_setr_ps(r0.x(), r1.x(), r2.x(), r3.x()), z),
                      _mm_mul_ps(_mm_setr_ps(r0.y(), r1.y(), r2.y(), r3.y()), z), z, _mm_andnot_ps(invalid, all)};
      };
      const auto select = [](__m128 mask, __m128 a, __m128 b) {
        return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b));
      };
      // normal_in's axis difference: central, one-sided, or none (valid 0).
      const auto axis_difference = [&](int du, int dv) {
        const Point4 plus = neighbour(du, dv);
        const Point4 minus = neighbour(-du, -dv);
        const __m128 both = _mm_and_ps(plus.valid, minus.valid);
        const auto one = [&](__m128 p, __m128 m, __m128 c) {
          return select(both, _mm_sub_ps(p, m), select(plus.valid, _mm_sub_ps(p, c), _mm_sub_ps(c, m)));
        };
        return Point4{one(plus.x, minus.x, cx), one(plus.y, minus.y, cy), one(plus.z, minus.z, zm),
                      _mm_or_ps(plus.valid, minus.valid)};
      };
      const Point4 a = axis_difference(half, 0);
      const Point4 b = axis_difference(0, half);
      // Eigen's cross product, then its norm and dot (see the top).
      __m128 nx = _mm_sub_ps(_mm_mul_ps(a.y, b.z), _mm_mul_ps(a.z, b.y));
      __m128 ny = _mm_sub_ps(_mm_mul_ps(a.z, b.x), _mm_mul_ps(a.x, b.z));
      __m128 nz = _mm_sub_ps(_mm_mul_ps(a.x, b.y), _mm_mul_ps(a.y, b.x));
      const __m128 length = _mm_sqrt_ps(
          _mm_add_ps(_mm_mul_ps(nx, nx), _mm_add_ps(_mm_mul_ps(ny, ny), _mm_mul_ps(nz, nz))));
      // length > 0 and finite (a NaN fails both).
      const __m128 length_ok =
          _mm_and_ps(_mm_cmpgt_ps(length, zero), _mm_cmplt_ps(length, _mm_set1_ps(std::numeric_limits<float>::infinity())));
      const int ok = _mm_movemask_ps(_mm_and_ps(_mm_and_ps(a.valid, b.valid), length_ok)) & inside;
      if (ok != 0) {
        nx = _mm_div_ps(nx, length);
        ny = _mm_div_ps(ny, length);
        nz = _mm_div_ps(nz, length);
        const __m128 toward =
            _mm_add_ps(_mm_mul_ps(nx, cx), _mm_add_ps(_mm_mul_ps(ny, cy), _mm_mul_ps(nz, zm)));
        const __m128 flip = _mm_and_ps(_mm_cmpgt_ps(toward, zero), sign);
        float x[4];
        float y[4];
        float z[4];
        _mm_storeu_ps(x, _mm_xor_ps(nx, flip));
        _mm_storeu_ps(y, _mm_xor_ps(ny, flip));
        _mm_storeu_ps(z, _mm_xor_ps(nz, flip));
        for (int i = 0; i < 4; ++i) {
          if (((ok >> i) & 1) == 0) continue;
          normal[i] = Vec3f(x[i], y[i], z[i]);
          has[i] = true;
        }
        simd_lanes = ok;
      }
    }
  }
#endif
  for (int i = 0; i < lanes; ++i) {
    if (((simd_lanes >> i) & 1) != 0) continue;
    has[i] = detail::normal_from(depth, metres_of, rays, u[i], v[i], z_m[i], settings, normal[i]);
  }
}

}  // namespace artseg::cloud
