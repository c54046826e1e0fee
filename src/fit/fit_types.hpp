// Types shared by the trajectory fit (ALGORITHM.md stage 2): the models, the
// RANSAC settings and the internal status of one model fit.
#pragma once

#include <cstddef>
#include <cstdint>

#include "artseg/artseg.h"
#include "geometry/types.hpp"

namespace artseg::fit {

// A 3D line: a point on it and a unit direction.
struct Line3 {
  Vec3 point = Vec3::Zero();
  Vec3 direction = Vec3::UnitX();
};

// A 3D circle: centre, unit normal of its plane, radius (m).
struct Circle3 {
  Vec3 centre = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  double radius_m = 1.0;
};

// How one model fit went (internal; the C API maps it to artseg_status).
enum class FitStatus {
  kOk,
  kTooFewPoints,  // fewer points than the model's minimal sample
  kDegenerate,    // every minimal sample was degenerate (coincident / collinear points)
};

struct RansacSettings {
  uint32_t iterations = 50;           // hypotheses drawn (authors: 50)
  double inlier_distance_m = 0.05;    // authors: 5 cm
  double stop_inlier_fraction = 0.9;  // stop once this fraction are inliers (authors: 0.9)
  uint64_t seed = 0;
};

inline RansacSettings ransac_settings(const artseg_config_t& config) {
  RansacSettings s;
  s.iterations = config.ransac_iterations;
  s.inlier_distance_m = config.ransac_inlier_distance_m;
  s.stop_inlier_fraction = config.ransac_stop_inlier_fraction;
  s.seed = config.seed;
  return s;
}

// The streams of the seed used by each model's RANSAC (independent sequences).
inline constexpr uint64_t kLineRansacStream = 1;
inline constexpr uint64_t kCircleRansacStream = 2;

}  // namespace artseg::fit
