// Hidden ([.perf]): write and stream-read a Kinect-v2-sized recording, print the
// per-frame times. Run: test_port_io "[.perf]"
#include <chrono>

#include <catch2/catch.hpp>

#include "io/recording_reader.hpp"
#include "io/recording_writer.hpp"
#include "port_test_support.hpp"

using namespace artseg;

TEST_CASE("recording write/read timing at 512x424", "[.perf]") {
  constexpr int kWidth = 512;
  constexpr int kHeight = 424;
  constexpr int kFrames = 30;
  std::mt19937_64 rng(31);
  io::Recording recording;
  recording.camera = io::CameraModel{kWidth, kHeight, 365.5, 365.5, 256.0, 212.0, std::nullopt};
  // Smooth depth (a plane with noise), as a sensor gives: random counts would not compress.
  const auto plane = [&](int offset) {
    io::DepthImage depth{kWidth, kHeight, {}};
    test::Normal noise(0.0, 3.0);
    for (int v = 0; v < kHeight; ++v) {
      for (int u = 0; u < kWidth; ++u) depth.counts.push_back(static_cast<uint16_t>(1500 + offset + u + v + noise(rng)));
    }
    return depth;
  };
  recording.background_depth = plane(0);
  for (int k = 0; k < kFrames; ++k) {
    io::Frame frame;
    frame.index = k;
    frame.depth = plane(k);
    io::PersonKeypoints person;
    person.right = test::random_hand(rng);
    frame.people.push_back(person);
    frame.person_mask = test::random_mask(rng, kWidth, kHeight, true);
    recording.frames.push_back(frame);
  }
  test::ScratchDir dir("perf");
  const auto t0 = std::chrono::steady_clock::now();
  io::write_recording(dir.path(), recording);
  const auto t1 = std::chrono::steady_clock::now();
  const io::RecordingManifest manifest = io::read_manifest(dir.path());
  const auto t2 = std::chrono::steady_clock::now();
  for (int index : manifest.frame_indices) {
    const io::Frame frame = io::read_frame(dir.path(), manifest, index);
    REQUIRE(test::same_depth(frame.depth, recording.frames[static_cast<size_t>(index)].depth));
  }
  const auto t3 = std::chrono::steady_clock::now();
  const auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
  WARN("512x424, " << kFrames << " frames (depth + keypoints + person mask): write " << ms(t0, t1) / kFrames
                   << " ms/frame, read_manifest " << ms(t1, t2) << " ms, read_frame " << ms(t2, t3) / kFrames
                   << " ms/frame");
}
