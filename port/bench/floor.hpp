// The floor no estimator can go under, measured in the same run: decode every
// depth PNG of the recording (background + frames) and back-project every
// valid pixel once with the pinhole model.
#pragma once

#include <string>

namespace artseg::bench {

struct FloorRun {
  double ms = 0.0;
  size_t images = 0;
  size_t points = 0;
};

FloorRun decode_and_backproject(const std::string& recording_dir);

}  // namespace artseg::bench
