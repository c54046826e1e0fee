// The floor no estimator can go under, measured in the same run: decode every
// depth PNG of the recording (background + frames) and back-project every
// valid pixel once with the pinhole model. The issue defines it with OpenCV's
// PNG decoder (libpng + zlib); the same with our decoder (port/io/png_decode,
// what the CLI uses) is measured beside it.
#pragma once

#include <string>

namespace artseg::bench {

struct FloorRun {
  double ms = 0.0;
  size_t images = 0;
  size_t points = 0;
};

enum class FloorDecoder { kOpenCv, kArtseg };

FloorRun decode_and_backproject(const std::string& recording_dir, FloorDecoder decoder = FloorDecoder::kOpenCv);

}  // namespace artseg::bench
