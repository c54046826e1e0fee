#include "bench/workload.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "eval/catalog.hpp"
#include "io/atomic_file.hpp"
#include "io/io_error.hpp"
#include "io/openpose_keypoints.hpp"
#include "io/recording_paths.hpp"
#include "io/recording_reader.hpp"

namespace artseg::bench {

std::string sensor_label(const std::string& sensor) { return sensor == kAzureSensor ? "azure" : "kinect"; }

std::string WorkloadSpec::stem() const {
  return scene + "--" + sensor_label(sensor) + "--" + std::to_string(frames) + "f";
}

std::string ensure_workload(const std::string& scenes_dir, const std::string& work_dir, const WorkloadSpec& spec) {
  const std::string source = io::join_path(scenes_dir, spec.scene + ".json");
  const std::string text = io::read_file_text(source);
  nlohmann::json scene;
  try {
    scene = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw io::IoError(source, std::string("not JSON: ") + e.what());
  }
  scene["name"] = spec.stem();
  scene["sensor"] = spec.sensor;
  scene["frames"] = spec.frames;
  // Dropped frames past the new end would make the scene invalid.
  if (scene.contains("dropped_frames")) {
    nlohmann::json kept = nlohmann::json::array();
    for (const auto& k : scene["dropped_frames"]) {
      if (k.is_number_integer() && k.get<int>() < spec.frames) kept.push_back(k);
    }
    scene["dropped_frames"] = kept;
  }
  const std::string derived = io::join_path(work_dir, spec.stem() + ".json");
  io::make_directories(work_dir);
  io::write_file_atomic(derived, scene.dump(2) + "\n");
  return eval::ensure_rendered(derived, work_dir).recording_dir;
}

LoadedWorkload load_workload(const std::string& dir, const WorkloadSpec& spec) {
  LoadedWorkload w;
  w.spec = spec;
  w.dir = dir;
  w.recording = io::read_recording(dir);
  for (io::Frame& frame : w.recording.frames) {
    PushFrame f;
    f.depth = std::move(frame.depth.counts);
    if (const io::HandKeypoints* hand = io::choose_hand(frame, w.recording.hand)) {
      f.has_hand = true;
      std::copy(hand->uvc.begin(), hand->uvc.end(), f.keypoints_uvc.begin());
    }
    if (frame.person_mask) f.person_mask = std::move(frame.person_mask->values);
    frame.color.reset();
    frame.part_mask.reset();
    w.frames.push_back(std::move(f));
  }
  return w;
}

}  // namespace artseg::bench
