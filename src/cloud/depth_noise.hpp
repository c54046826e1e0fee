// Depth noise of a time-of-flight camera and the static/dynamic threshold
// derived from it (ALGORITHM.md stage 0).
#pragma once

#include <algorithm>
#include <cmath>

namespace artseg::cloud {

// Kinect v2 axial noise at normal incidence, m: sigma_z(z) = 1.5 - 0.5 z + 0.3 z^2 mm,
// z in m (Fankhauser et al. 2015, the incidence term left out).
inline double axial_noise_m(double depth_m) {
  return 1e-3 * (1.5 - 0.5 * depth_m + 0.3 * depth_m * depth_m);
}

// The incidence-angle term of the same model, m: 0.1 z^1.5 theta^2 / (pi/2 - theta)^2 mm.
inline double axial_noise_m(double depth_m, double incidence_rad) {
  const double half_pi = 1.57079632679489661923;
  const double theta = std::clamp(incidence_rad, 0.0, half_pi - 1e-3);
  const double grazing = theta * theta / ((half_pi - theta) * (half_pi - theta));
  return axial_noise_m(depth_m) + 1e-4 * std::pow(depth_m, 1.5) * grazing;
}

// A pixel is static when |D_i - D_bg| is at most this: the authors' fixed 20 mm,
// grown with the noise at larger depth, max(min_m, factor * sigma_z(z)).
inline double static_threshold_m(double depth_m, double min_m, double sigma_factor) {
  return std::max(min_m, sigma_factor * axial_noise_m(depth_m));
}

}  // namespace artseg::cloud
