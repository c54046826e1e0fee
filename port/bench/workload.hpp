// The benchmark's recordings: catalog scenes re-rendered at a chosen sensor
// and frame count (the scene JSON is copied with "sensor" and "frames"
// replaced; the catalog's own files and renders are untouched), cached by
// scene hash in the work folder, then held decoded in memory.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "io/recording.hpp"

namespace artseg::bench {

inline constexpr const char* kKinectV2Sensor = "kinect_v2";             // 512 x 424
inline constexpr const char* kAzureSensor = "azure_kinect_nfov_unbinned";  // 640 x 576
// "kinect" | "azure" (for names and tables).
std::string sensor_label(const std::string& sensor);

struct WorkloadSpec {
  std::string scene;   // catalog stem, e.g. "drawer_far_oblique_kinect"
  std::string sensor;  // the renderer's names: kKinectV2Sensor | kAzureSensor
  int frames = 30;
  std::string stem() const;  // "<scene>--<kinect|azure>--<frames>f"
};

// Renders (unless cached) and returns the recording folder. IoError naming
// the scene file when it cannot be read or rendered.
std::string ensure_workload(const std::string& scenes_dir, const std::string& work_dir, const WorkloadSpec& spec);

// One frame, decoded, with what push_frame takes.
struct PushFrame {
  std::vector<uint16_t> depth;
  bool has_hand = false;
  std::array<float, 63> keypoints_uvc{};
  std::vector<uint8_t> person_mask;  // empty: none
};

struct LoadedWorkload {
  WorkloadSpec spec;
  std::string dir;
  io::Recording recording;      // frames' images are moved into `frames`
  std::vector<PushFrame> frames;
};

LoadedWorkload load_workload(const std::string& dir, const WorkloadSpec& spec);

}  // namespace artseg::bench
