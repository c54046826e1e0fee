// In-memory form of an artseg-recording/1 (../shared/design/RECORDING_FORMAT.md).
// Plain data: the reader fills it, the writer and the renderer produce it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace artseg::io {

inline constexpr const char* kRecordingFormat = "artseg-recording/1";
inline constexpr const char* kResultFormat = "artseg-result/1";
inline constexpr int kHandKeypointCount = 21;  // OpenPose / MediaPipe hand order

// recording.json "camera": the pinhole model of the depth image.
struct CameraModel {
  int width = 0;
  int height = 0;
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
  // Brown-Conrady k1 k2 p1 p2 k3 (OpenCV order); absent in the file = none.
  std::optional<std::array<double, 5>> distortion;
};

// Row-major images; pixel (u, v) is at [v * width + u].
struct DepthImage {  // 16-bit counts; multiply by depth_unit_m; 0 = no measurement
  int width = 0;
  int height = 0;
  std::vector<uint16_t> counts;
};
struct MaskImage {  // 8-bit; non-zero = in the mask
  int width = 0;
  int height = 0;
  std::vector<uint8_t> values;
};
struct ColorImage {  // 8-bit RGB, 3 bytes per pixel in R, G, B order
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;
};

// 21 points (u, v, confidence) in depth-image pixels; confidence 0 = not detected.
struct HandKeypoints {
  std::array<float, 3 * kHandKeypointCount> uvc{};
  float total_confidence() const {
    float sum = 0.0f;
    for (int k = 0; k < kHandKeypointCount; ++k) sum += uvc[static_cast<size_t>(3 * k + 2)];
    return sum;
  }
};

// One entry of OpenPose's "people" array; a hand absent from the file is nullopt.
struct PersonKeypoints {
  std::optional<HandKeypoints> left;
  std::optional<HandKeypoints> right;
};

struct Frame {
  int index = 0;  // the 6-digit file index; increasing, gaps allowed
  DepthImage depth;
  std::vector<PersonKeypoints> people;  // may be empty: hand not detected
  std::optional<MaskImage> person_mask;
  std::optional<ColorImage> color;
  std::optional<MaskImage> part_mask;  // ground truth only
};

// ground_truth.json.
struct GroundTruth {
  std::string type;  // "prismatic" | "revolute"
  std::array<double, 3> direction{};
  std::array<double, 3> point{};
  std::vector<double> states;  // one per frame in index order
  std::string state_unit;      // "m" | "rad"
};

struct Recording {
  CameraModel camera;
  double depth_unit_m = 0.001;
  std::string hand = "right";  // "right" | "left"
  std::optional<double> frame_rate_hz;
  std::optional<std::string> sensor;
  DepthImage background_depth;
  std::optional<ColorImage> background_color;
  std::vector<Frame> frames;
  std::optional<GroundTruth> ground_truth;
};

}  // namespace artseg::io
