// The estimate in 3D: the joint as a library Joint, the moving part's points
// moved back to the reference state (state 0: the background's pose), and the
// axis as a line segment near the part. Shared by the PLY and the overlays.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "geometry/camera.hpp"
#include "geometry/joint.hpp"
#include "io/recording.hpp"
#include "io/result.hpp"

namespace artseg::app {

// The joint of an ok result (IoError-free: the result was validated when made).
geometry::Joint joint_of(const io::EstimateResult& result);

struct PartPoints {
  std::vector<Vec3> points_m;                 // camera frame, metres
  std::vector<std::array<uint8_t, 3>> rgb;    // parallel; from the colour image, or kPartRgb
};

inline constexpr std::array<uint8_t, 3> kPartRgb = {255, 140, 0};  // part points without a colour image

// The pixels of `mask` with a depth, back-projected (camera frame, metres) and
// moved by T(J, state)^-1 (Eqs. 1-3) to the reference state: where the part
// is in the background image.
PartPoints part_points_at_reference(const geometry::PinholeCamera& camera, double depth_unit_m,
                                    const io::DepthImage& depth, const io::MaskImage& mask,
                                    const io::ColorImage* color, const geometry::Joint& joint, double state);

// The pixels of `mask` with a depth, back-projected, where they are (no motion).
std::vector<Vec3> masked_points(const geometry::PinholeCamera& camera, double depth_unit_m,
                                const io::DepthImage& depth, const io::MaskImage& mask);

std::optional<Vec3> centroid(const std::vector<Vec3>& points_m);

struct AxisSegment {
  Vec3 from_m = Vec3::Zero();
  Vec3 to_m = Vec3::Zero();
};

// Revolute: the axis line through the foot of the part's centroid on it, as
// long as the part's extent along the axis plus a margin (at least
// kMinAxisLength_m). Prismatic: from the part's centroid along the opening
// direction, as long as the state range (at least kMinAxisLength_m).
// nullopt when the part has no points.
inline constexpr double kMinAxisLength_m = 0.1;
inline constexpr double kAxisMargin_m = 0.05;
std::optional<AxisSegment> axis_segment(const geometry::Joint& joint, const std::vector<Vec3>& part_points_m,
                                        const std::array<double, 2>& range);

}  // namespace artseg::app
