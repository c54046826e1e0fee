// Seeded mutations of valid files (truncation at every length, random byte
// flips): each read must either succeed or throw IoError; never crash, never
// throw anything else. Run under ARTSEG_SANITIZE=ON to catch memory errors too.
#include <random>
#include <string>

#include <catch2/catch.hpp>

#include "io/atomic_file.hpp"
#include "io/openpose_keypoints.hpp"
#include "io/png_image.hpp"
#include "io/recording_reader.hpp"
#include "io/trajectory_file.hpp"
#include "port_test_support.hpp"

using namespace artseg;

namespace {

constexpr int kFlipsPerInput = 200;

enum class Outcome { kAccepted, kIoError, kOtherException };

template <typename F>
Outcome outcome_of(F&& f) {
  try {
    f();
    return Outcome::kAccepted;
  } catch (const io::IoError&) {
    return Outcome::kIoError;
  } catch (...) {
    return Outcome::kOtherException;
  }
}

std::string flip_bytes(std::string text, std::mt19937_64& rng) {
  test::UniformInt<size_t> where(0, text.size() - 1);
  test::UniformInt<int> byte(0, 255);
  const int flips = 1 + static_cast<int>(where(rng) % 3);
  for (int k = 0; k < flips; ++k) text[where(rng)] = static_cast<char>(byte(rng));
  return text;
}

// Every truncation and kFlipsPerInput random corruptions of `valid` through `parse`.
template <typename Parse>
void check_mutations(const std::string& valid, Parse parse, uint64_t seed) {
  REQUIRE(outcome_of([&] { parse(valid); }) == Outcome::kAccepted);
  int refused = 0;
  for (size_t length = 0; length < valid.size(); ++length) {
    const Outcome outcome = outcome_of([&] { parse(valid.substr(0, length)); });
    INFO("truncated to " << length << " bytes");
    REQUIRE(outcome != Outcome::kOtherException);
    refused += outcome == Outcome::kIoError ? 1 : 0;
  }
  std::mt19937_64 rng(seed);
  for (int k = 0; k < kFlipsPerInput; ++k) {
    const std::string mutated = flip_bytes(valid, rng);
    INFO("mutation " << k);
    REQUIRE(outcome_of([&] { parse(mutated); }) != Outcome::kOtherException);
  }
  CHECK(refused > 0);  // the mutations did reach the error paths
}

}  // namespace

TEST_CASE("mutated OpenPose keypoint files: accepted or IoError") {
  std::mt19937_64 rng(21);
  std::vector<io::PersonKeypoints> people(2);
  people[0].right = test::random_hand(rng);
  people[1].left = test::random_hand(rng);
  check_mutations(io::format_openpose_keypoints(people),
                  [](const std::string& text) { io::parse_openpose_keypoints(text, "k.json"); }, 22);
}

TEST_CASE("mutated manifests: accepted or IoError") {
  const std::string text = "{\"format\": \"artseg-recording/1\", \"camera\": {\"width\": 12, \"height\": 9, "
                           "\"fx\": 10.5, \"fy\": 10.25, \"cx\": 6.0, \"cy\": 4.5, \"distortion\": [0, 0, 0, 0, 0]}, "
                           "\"depth_unit_m\": 0.001, \"hand\": \"right\", \"frame_rate_hz\": 30.0, \"sensor\": \"x\"}";
  check_mutations(text, [](const std::string& t) { io::parse_manifest_text(t, "recording.json"); }, 24);
}

TEST_CASE("mutated trajectory files: accepted or IoError") {
  const std::string text = "# header comment\ntime_s,x,y,z\n0.0,0.1,0.2,1.5\n0.1,0.11,0.2,1.49\n0.2,0.12,0.21,1.47\n";
  check_mutations(text, [](const std::string& t) { io::parse_trajectory_text(t, "t.csv"); }, 25);
}

TEST_CASE("mutated depth PNGs: accepted or IoError") {
  test::ScratchDir dir("mut-png");
  std::mt19937_64 rng(26);
  io::write_depth_png(dir / "d.png", test::random_depth(rng, 12, 9));
  const std::vector<unsigned char> bytes = io::read_file_bytes(dir / "d.png");
  const std::string valid(bytes.begin(), bytes.end());
  const std::string path = dir / "m.png";
  check_mutations(valid, [&](const std::string& t) {
    io::write_file_atomic(path, t);
    io::read_depth_png(path);
  }, 27);
}
