// Helpers of the port tests: scratch folders, seeded sample recordings and
// results, member-by-member equality, and catching IoError messages.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>

#include <catch2/catch.hpp>
#include <unistd.h>

#include "io/io_error.hpp"
#include "io/recording.hpp"
#include "io/result.hpp"
#include "support/random.hpp"

namespace artseg::test {

// A fresh folder under the system temp dir, removed when the test ends.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag) {
    static std::atomic<int> counter{0};
    path_ = (std::filesystem::temp_directory_path() /
             ("artseg-" + tag + "-" + std::to_string(getpid()) + "-" + std::to_string(counter++)))
                .string();
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::string& path() const { return path_; }
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

// The IoError message of f(); fails the test if f() does not throw IoError.
template <typename F>
std::string io_error_of(F&& f) {
  try {
    f();
  } catch (const io::IoError& e) {
    return e.what();
  }
  FAIL("expected an IoError, none was thrown");
  return "";
}

inline io::DepthImage random_depth(std::mt19937_64& rng, int width, int height) {
  io::DepthImage image{width, height, {}};
  test::UniformInt<int> counts(0, 65535);
  for (int k = 0; k < width * height; ++k) image.counts.push_back(static_cast<uint16_t>(counts(rng)));
  return image;
}

inline io::MaskImage random_mask(std::mt19937_64& rng, int width, int height, bool binary) {
  io::MaskImage image{width, height, {}};
  test::UniformInt<int> values(0, 255);
  for (int k = 0; k < width * height; ++k) {
    const int value = values(rng);
    image.values.push_back(static_cast<uint8_t>(binary ? (value < 128 ? 0 : 255) : value));
  }
  return image;
}

inline io::ColorImage random_color(std::mt19937_64& rng, int width, int height) {
  io::ColorImage image{width, height, {}};
  test::UniformInt<int> values(0, 255);
  for (int k = 0; k < 3 * width * height; ++k) image.rgb.push_back(static_cast<uint8_t>(values(rng)));
  return image;
}

inline io::HandKeypoints random_hand(std::mt19937_64& rng) {
  io::HandKeypoints hand;
  test::Uniform<float> pixel(0.0f, 500.0f);
  test::Uniform<float> confidence(0.0f, 1.0f);
  for (size_t k = 0; k < hand.uvc.size(); k += 3) {
    hand.uvc[k] = pixel(rng);
    hand.uvc[k + 1] = pixel(rng);
    hand.uvc[k + 2] = confidence(rng);
  }
  return hand;
}

// A small recording; `with_optional` adds every optional file and member.
inline io::Recording sample_recording(uint64_t seed, bool with_optional) {
  std::mt19937_64 rng(seed);
  constexpr int kWidth = 12;
  constexpr int kHeight = 9;
  io::Recording recording;
  recording.camera = io::CameraModel{kWidth, kHeight, 10.5, 10.25, 6.0, 4.5, std::nullopt};
  recording.depth_unit_m = 0.001;
  recording.hand = with_optional ? "left" : "right";
  recording.background_depth = random_depth(rng, kWidth, kHeight);
  if (with_optional) {
    recording.camera.distortion = std::array<double, 5>{0.1, -0.05, 0.001, -0.002, 0.01};
    recording.frame_rate_hz = 30.0;
    recording.sensor = "kinect_v2";
    recording.background_color = random_color(rng, kWidth, kHeight);
  }
  const int indices[] = {0, 1, 2, 5, 6};  // a gap: frames 3 and 4 dropped
  for (int index : indices) {
    io::Frame frame;
    frame.index = index;
    frame.depth = random_depth(rng, kWidth, kHeight);
    if (index != 1) {  // frame 1: nobody detected
      io::PersonKeypoints person;
      person.right = random_hand(rng);
      if (index == 2) person.left = random_hand(rng);
      frame.people.push_back(person);
    }
    if (with_optional) {
      frame.person_mask = random_mask(rng, kWidth, kHeight, false);
      frame.color = random_color(rng, kWidth, kHeight);
      frame.part_mask = random_mask(rng, kWidth, kHeight, true);
    }
    recording.frames.push_back(frame);
  }
  if (with_optional) {
    recording.ground_truth = io::GroundTruth{"revolute", {0.0, -1.0, 0.0}, {0.31, 0.0, 1.92},
                                             {0.0, 0.01, 0.021, 0.047, 0.06}, "rad"};
  }
  return recording;
}

inline bool same_depth(const io::DepthImage& a, const io::DepthImage& b) {
  return a.width == b.width && a.height == b.height && a.counts == b.counts;
}
inline bool same_mask(const io::MaskImage& a, const io::MaskImage& b) {
  return a.width == b.width && a.height == b.height && a.values == b.values;
}
inline bool same_color(const io::ColorImage& a, const io::ColorImage& b) {
  return a.width == b.width && a.height == b.height && a.rgb == b.rgb;
}
template <typename T, typename Same>
bool same_optional(const std::optional<T>& a, const std::optional<T>& b, Same same) {
  return a.has_value() == b.has_value() && (!a || same(*a, *b));
}
inline bool same_hand(const io::HandKeypoints& a, const io::HandKeypoints& b) { return a.uvc == b.uvc; }

inline void check_same_recording(const io::Recording& a, const io::Recording& b) {
  CHECK(a.camera.width == b.camera.width);
  CHECK(a.camera.height == b.camera.height);
  CHECK(a.camera.fx == b.camera.fx);
  CHECK(a.camera.fy == b.camera.fy);
  CHECK(a.camera.cx == b.camera.cx);
  CHECK(a.camera.cy == b.camera.cy);
  CHECK(a.camera.distortion == b.camera.distortion);
  CHECK(a.depth_unit_m == b.depth_unit_m);
  CHECK(a.hand == b.hand);
  CHECK(a.frame_rate_hz == b.frame_rate_hz);
  CHECK(a.sensor == b.sensor);
  CHECK(same_depth(a.background_depth, b.background_depth));
  CHECK(same_optional(a.background_color, b.background_color, same_color));
  REQUIRE(a.frames.size() == b.frames.size());
  for (size_t k = 0; k < a.frames.size(); ++k) {
    const io::Frame& fa = a.frames[k];
    const io::Frame& fb = b.frames[k];
    INFO("frame " << fa.index);
    CHECK(fa.index == fb.index);
    CHECK(same_depth(fa.depth, fb.depth));
    REQUIRE(fa.people.size() == fb.people.size());
    for (size_t p = 0; p < fa.people.size(); ++p) {
      CHECK(same_optional(fa.people[p].left, fb.people[p].left, same_hand));
      CHECK(same_optional(fa.people[p].right, fb.people[p].right, same_hand));
    }
    CHECK(same_optional(fa.person_mask, fb.person_mask, same_mask));
    CHECK(same_optional(fa.color, fb.color, same_color));
    CHECK(same_optional(fa.part_mask, fb.part_mask, same_mask));
  }
  REQUIRE(a.ground_truth.has_value() == b.ground_truth.has_value());
  if (a.ground_truth) {
    CHECK(a.ground_truth->type == b.ground_truth->type);
    CHECK(a.ground_truth->direction == b.ground_truth->direction);
    CHECK(a.ground_truth->point == b.ground_truth->point);
    CHECK(a.ground_truth->states == b.ground_truth->states);
    CHECK(a.ground_truth->state_unit == b.ground_truth->state_unit);
  }
}

}  // namespace artseg::test
