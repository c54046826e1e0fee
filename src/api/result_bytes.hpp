// The C API's results as bytes, field by field, for bit-for-bit comparisons
// (two runs, one thread against several): the structs' padding is left out,
// and so is the result's timing, which no two runs share.
#pragma once

#include <vector>

#include "artseg/artseg.h"

namespace artseg::api {

namespace detail {

template <typename... Fields>
std::vector<unsigned char> bytes_of_fields(const Fields&... fields) {
  std::vector<unsigned char> out;
  const auto append = [&out](const auto& field) {
    const auto* p = reinterpret_cast<const unsigned char*>(&field);
    out.insert(out.end(), p, p + sizeof field);
  };
  (append(fields), ...);
  return out;
}

}  // namespace detail

// Every field of artseg_result_t but timing, in declaration order.
inline std::vector<unsigned char> result_bytes(const artseg_result_t& r) {
  return detail::bytes_of_fields(r.type, r.type_confidence, r.axis_direction, r.axis_point, r.range, r.residual_m,
                                 r.iterations, r.direction_uncertainty_deg, r.point_uncertainty_m, r.frames_used,
                                 r.frames_used_index, r.segmented_points);
}

// Every field of artseg_track_fit_t, in declaration order.
inline std::vector<unsigned char> track_fit_bytes(const artseg_track_fit_t& f) {
  return detail::bytes_of_fields(f.type, f.type_confidence, f.axis_direction, f.axis_point, f.radius_m,
                                 f.swept_angle_rad, f.inlier_count, f.rms_residual_m);
}

}  // namespace artseg::api
