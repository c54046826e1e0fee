// libFuzzer target: the trajectory text / CSV parser of `artseg fit-track`,
// then the trajectory fit on what it accepted.
// Contract (port/io/trajectory_file.hpp): accepted (finite points, one line
// number each, increasing) or an IoError naming the source and line.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "artseg/artseg.h"
#include "io/io_error.hpp"
#include "io/trajectory_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  artseg::io::Trajectory trajectory;
  try {
    trajectory = artseg::io::parse_trajectory_text(text, "t.csv");
  } catch (const artseg::io::IoError&) {
    return 0;
  }
  if (trajectory.points_m.empty() || trajectory.line_numbers.size() != trajectory.points_m.size()) std::abort();
  for (size_t k = 0; k < trajectory.points_m.size(); ++k) {
    for (double v : trajectory.points_m[k]) {
      if (!std::isfinite(v)) std::abort();
    }
    if (k > 0 && trajectory.line_numbers[k] <= trajectory.line_numbers[k - 1]) std::abort();
  }
  // The fit on it: a status, never a crash; a fitted joint is finite.
  if (trajectory.points_m.size() <= 2000) {
    const std::vector<double> xyz = trajectory.interleaved_xyz();
    artseg_track_fit_t fit;
    const artseg_status status = artseg_fit_track(nullptr, xyz.data(), trajectory.points_m.size(), nullptr, &fit);
    if (static_cast<int>(status) < 0 || status >= ARTSEG_STATUS_COUNT) std::abort();
    if (status == ARTSEG_OK) {
      const double* d = fit.axis_direction;
      const double norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (!(std::abs(norm - 1.0) < 1e-6) || !std::isfinite(fit.rms_residual_m)) std::abort();
    } else if (fit.type != ARTSEG_JOINT_UNKNOWN) {
      std::abort();
    }
  }
  return 0;
}
