// The bad-input matrix through the command line (issue #6): `artseg estimate`
// on a valid recording spoiled one way at a time. Each row: a non-zero exit,
// an error on stderr naming the file and the problem, and nothing left in the
// output folder (no result.json, no masks/, no temporaries).
//
// What the readers alone do with every truncation and random byte flips of each
// format is in tests/port/test_mutated_inputs.cpp; the malformed-member cases
// of each reader are in tests/port/test_recording_io.cpp. These rows check the
// whole tool end to end: the error reaches the user and no result is faked.
#include <filesystem>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "io/atomic_file.hpp"
#include "io/openpose_keypoints.hpp"
#include "io/png_image.hpp"
#include "io/recording_paths.hpp"
#include "io/recording_writer.hpp"
#include "cli_runner.hpp"
#include "port_test_support.hpp"
#include "support/mini_scene.hpp"

using Catch::Matchers::Contains;
namespace fs = std::filesystem;
using namespace artseg;

namespace {

using test::CliRun;
using test::quoted;
using test::run_cli;

constexpr int kFrames = 8;

// The mini scene's door (192 x 144 camera), opening over kFrames frames.
io::Recording door_recording() {
  const test::MiniScene scene = test::cabinet_door();
  io::Recording r;
  const auto& c = scene.camera;
  r.camera = io::CameraModel{c.width, c.height, c.fx, c.fy, c.cx, c.cy, std::nullopt};
  r.depth_unit_m = 0.001;
  r.hand = "right";
  std::vector<uint8_t> part;
  r.background_depth = io::DepthImage{c.width, c.height, {}};
  scene.render(0.0, r.background_depth.counts, part);
  for (int k = 0; k < kFrames; ++k) {
    const double state = 0.9 * k / (kFrames - 1);
    io::Frame frame;
    frame.index = k;
    frame.depth = io::DepthImage{c.width, c.height, {}};
    scene.render(state, frame.depth.counts, part);
    io::PersonKeypoints person;
    io::HandKeypoints hand;
    const std::vector<float> uvc = scene.keypoints(state);
    std::copy(uvc.begin(), uvc.end(), hand.uvc.begin());
    person.right = hand;
    frame.people.push_back(person);
    r.frames.push_back(frame);
  }
  return r;
}

// A recording folder and an output folder in a scratch dir.
struct Case {
  test::ScratchDir dir{"cli-bad"};
  std::string recording = dir / "rec";
  std::string out = dir / "out";
  Case() { io::write_recording(recording, door_recording()); }
  std::string frame(int index, io::FrameFileKind kind) const { return io::frame_file(recording, index, kind); }
  CliRun estimate() const { return estimate_into(out); }
  CliRun estimate_into(const std::string& out_folder) const {
    return run_cli("estimate " + quoted(recording) + " --out " + quoted(out_folder) + " --quiet");
  }
};

// The out folder holds nothing a reader could take for a result: at most the
// result.json of a failure (RECORDING_FORMAT.md: a status other than "ok" and
// a message), no masks, no staging leftovers.
void check_no_result(const std::string& out) {
  std::error_code ec;
  if (!fs::exists(out, ec)) return;
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(out)) names.push_back(entry.path().filename().string());
  INFO("left in the output folder: " << names.size() << " entries");
  for (const std::string& name : names) INFO(name);
  CHECK(names.size() <= 1);
  for (const std::string& name : names) {
    CHECK(name == io::kResultFile);
    if (name != io::kResultFile) continue;
    const std::string text = io::read_file_text(io::join_path(out, name));
    CHECK_THAT(text, Contains("\"status\": \"invalid_recording\"") && Contains("\"message\""));
  }
}

// A failed run: exit 1, the message names `file` and says `problem`, no result.
void check_refused(const Case& c, const CliRun& run, const std::string& file, const std::string& problem) {
  INFO("stderr: " << run.err);
  CHECK(run.exit_code == 1);
  CHECK_THAT(run.err, Contains(file) && Contains(problem));
  check_no_result(c.out);
}

std::string bytes_of(const std::string& path) { return io::read_file_text(path); }

// A keypoint file with one person whose right hand holds `count` copies of `value`.
std::string right_hand_json(int count, const std::string& value) {
  std::string values;
  for (int k = 0; k < count; ++k) values += std::string(k > 0 ? ", " : "") + value;
  return "{\"version\": 1.3, \"people\": [{\"hand_right_keypoints_2d\": [" + values + "]}]}";
}

}  // namespace

TEST_CASE("the valid recording estimates (the control for every row below)") {
  Case c;
  const CliRun run = c.estimate();
  INFO("stderr: " << run.err);
  REQUIRE(run.exit_code == 0);
  CHECK(fs::exists(io::join_path(c.out, io::kResultFile)));
  CHECK(fs::exists(io::result_mask_file(c.out, kFrames - 1)));
}

TEST_CASE("CLI: truncated and corrupted PNGs") {
  Case c;
  SECTION("a frame's depth PNG cut short by a full disk") {
    const std::string path = c.frame(3, io::FrameFileKind::kDepth);
    const std::string bytes = bytes_of(path);
    io::write_file_atomic(path, bytes.substr(0, bytes.size() / 2));
    check_refused(c, c.estimate(), "frames/000003_depth.png", "truncated or corrupted");
  }
  SECTION("the background PNG cut to its signature") {
    const std::string path = io::join_path(c.recording, io::kBackgroundDepthFile);
    io::write_file_atomic(path, bytes_of(path).substr(0, 8));
    check_refused(c, c.estimate(), io::kBackgroundDepthFile, "truncated or corrupted");
  }
  SECTION("a zero-byte depth PNG") {
    io::write_file_atomic(c.frame(5, io::FrameFileKind::kDepth), "");
    check_refused(c, c.estimate(), "frames/000005_depth.png", "not a PNG");
  }
  SECTION("a depth PNG whose signature is corrupted") {
    const std::string path = c.frame(0, io::FrameFileKind::kDepth);
    std::string bytes = bytes_of(path);
    bytes[1] = 'X';
    io::write_file_atomic(path, bytes);
    check_refused(c, c.estimate(), "frames/000000_depth.png", "bad signature");
  }
  SECTION("a depth PNG whose image data is corrupted (the chunk CRC no longer matches)") {
    const std::string path = c.frame(2, io::FrameFileKind::kDepth);
    std::string bytes = bytes_of(path);
    const size_t idat = bytes.find("IDAT");
    REQUIRE(idat != std::string::npos);
    for (size_t k = idat + 8; k < idat + 40 && k < bytes.size(); ++k) bytes[k] = static_cast<char>(bytes[k] ^ 0x5a);
    io::write_file_atomic(path, bytes);
    check_refused(c, c.estimate(), "frames/000002_depth.png", "PNG");
  }
  SECTION("a depth PNG of another size than the camera") {
    std::mt19937_64 rng(61);
    io::write_depth_png(c.frame(4, io::FrameFileKind::kDepth), test::random_depth(rng, 10, 10));
    check_refused(c, c.estimate(), "frames/000004_depth.png", "10x10");
  }
  SECTION("an 8-bit PNG where 16-bit depth is required") {
    std::mt19937_64 rng(62);
    io::write_mask_png(c.frame(1, io::FrameFileKind::kDepth), test::random_mask(rng, 192, 144, false));
    check_refused(c, c.estimate(), "frames/000001_depth.png", "depth image is");
  }
}

TEST_CASE("CLI: JSON that is not JSON, and JSON with the wrong types") {
  Case c;
  const std::string manifest = io::join_path(c.recording, io::kManifestFile);
  SECTION("recording.json is not JSON") {
    io::write_file_atomic(manifest, "format: artseg-recording/1\ncamera: {width: 96");
    check_refused(c, c.estimate(), io::kManifestFile, "JSON");
  }
  SECTION("recording.json cut short") {
    const std::string text = bytes_of(manifest);
    io::write_file_atomic(manifest, text.substr(0, text.size() / 2));
    check_refused(c, c.estimate(), io::kManifestFile, "JSON");
  }
  SECTION("recording.json: the camera width is a string") {
    std::string text = bytes_of(manifest);
    const size_t at = text.find("\"width\": 192");
    REQUIRE(at != std::string::npos);
    text.replace(at, 12, "\"width\": \"192\"");
    io::write_file_atomic(manifest, text);
    check_refused(c, c.estimate(), io::kManifestFile, "width");
  }
  SECTION("recording.json: the camera is an array") {
    io::write_file_atomic(manifest, "{\"format\": \"artseg-recording/1\", \"camera\": [96, 72], \"depth_unit_m\": 0.001, "
                                    "\"hand\": \"right\"}");
    check_refused(c, c.estimate(), io::kManifestFile, "camera");
  }
  SECTION("a keypoint file is not JSON") {
    io::write_file_atomic(c.frame(3, io::FrameFileKind::kKeypoints), "{\"people\": [{\"hand_right_keypoints_2d\": [1, 2,");
    check_refused(c, c.estimate(), "frames/000003_keypoints.json", "JSON");
  }
  SECTION("a keypoint file: people is a number") {
    io::write_file_atomic(c.frame(6, io::FrameFileKind::kKeypoints), "{\"version\": 1.3, \"people\": 7}");
    check_refused(c, c.estimate(), "frames/000006_keypoints.json", "people");
  }
  SECTION("a keypoint file: the hand holds strings") {
    io::write_file_atomic(c.frame(2, io::FrameFileKind::kKeypoints), right_hand_json(63, "\"1\""));
    check_refused(c, c.estimate(), "frames/000002_keypoints.json", "hand_right_keypoints_2d");
  }
  SECTION("a keypoint file: the hand holds 62 numbers, not 63") {
    io::write_file_atomic(c.frame(2, io::FrameFileKind::kKeypoints), right_hand_json(62, "1"));
    check_refused(c, c.estimate(), "frames/000002_keypoints.json", "63");
  }
}

TEST_CASE("CLI: a recording with frames missing") {
  Case c;
  SECTION("a frame's depth file is gone (its keypoints are there)") {
    fs::remove(c.frame(4, io::FrameFileKind::kDepth));
    check_refused(c, c.estimate(), "frames/000004_depth.png", "no depth file");
  }
  SECTION("a frame's keypoint file is gone") {
    fs::remove(c.frame(2, io::FrameFileKind::kKeypoints));
    check_refused(c, c.estimate(), "frames/000002_keypoints.json", "no keypoint file");
  }
  SECTION("every frame is gone") {
    fs::remove_all(io::join_path(c.recording, io::kFramesFolder));
    fs::create_directories(io::join_path(c.recording, io::kFramesFolder));
    check_refused(c, c.estimate(), "frames", "holds no frames");
  }
  SECTION("the background is gone") {
    fs::remove(io::join_path(c.recording, io::kBackgroundDepthFile));
    check_refused(c, c.estimate(), io::kBackgroundDepthFile, "missing");
  }
  SECTION("the recording folder does not exist") {
    fs::remove_all(c.recording);
    check_refused(c, c.estimate(), "rec", "does not exist");
  }
  SECTION("dropped frames (gaps in the indices) are valid: the estimate runs") {
    for (int index : {2, 3, 5}) {
      fs::remove(c.frame(index, io::FrameFileKind::kDepth));
      fs::remove(c.frame(index, io::FrameFileKind::kKeypoints));
    }
    const CliRun run = c.estimate();
    INFO("stderr: " << run.err);
    CHECK(run.exit_code == 0);
    CHECK(fs::exists(io::result_mask_file(c.out, 7)));
    CHECK_FALSE(fs::exists(io::result_mask_file(c.out, 2)));
  }
}

TEST_CASE("CLI: an unwritable output folder") {
  // Tests may run as root, where permissions do not stop a write: the output
  // goes under a regular file instead, which nobody can create a folder in.
  Case c;
  io::write_file_atomic(c.dir / "a_file", "not a folder");
  // `estimate --out out_folder`, a folder that cannot be created: exit 1, an
  // error naming it, and the file in the way untouched.
  const auto check_cannot_create = [&c](const std::string& out_folder, const std::string& named) {
    const CliRun run = c.estimate_into(out_folder);
    INFO("stderr: " << run.err);
    CHECK(run.exit_code == 1);
    CHECK_THAT(run.err, Contains("error") && Contains(named) && Contains("cannot create folder"));
    CHECK(bytes_of(c.dir / "a_file") == "not a folder");
  };
  SECTION("--out under a regular file") { check_cannot_create(c.dir / "a_file/out", "a_file/out"); }
  SECTION("--out is a regular file") { check_cannot_create(c.dir / "a_file", "a_file"); }
  SECTION("--out/masks is a regular file: the masks cannot be placed, so no result.json") {
    fs::create_directories(c.out);
    io::write_file_atomic(io::join_path(c.out, io::kMasksFolder), "in the way");
    // The staging folder is a sibling of masks/ and works; replacing the file
    // named masks by the staged folder works too, so this must either succeed
    // completely or leave no result.json.
    const CliRun run = c.estimate();
    INFO("stderr: " << run.err);
    if (run.exit_code == 0) {
      CHECK(fs::is_directory(io::join_path(c.out, io::kMasksFolder)));
      CHECK(fs::exists(io::join_path(c.out, io::kResultFile)));
    } else {
      CHECK_FALSE(fs::exists(io::join_path(c.out, io::kResultFile)));
    }
  }
}

TEST_CASE("CLI: a bad input replaces an earlier result by the failure, with no stale masks") {
  Case c;
  REQUIRE(c.estimate().exit_code == 0);
  REQUIRE(fs::exists(io::join_path(c.out, io::kMasksFolder)));
  io::write_file_atomic(c.frame(3, io::FrameFileKind::kKeypoints), "not json");
  const CliRun run = c.estimate();
  INFO("stderr: " << run.err);
  CHECK(run.exit_code == 1);
  CHECK_THAT(run.err, Contains("frames/000003_keypoints.json"));
  // The old result does not survive to be mistaken for this run's, and the
  // failure is not mixed with old masks.
  check_no_result(c.out);
  CHECK(fs::exists(io::join_path(c.out, io::kResultFile)));
}

TEST_CASE("CLI: an estimator failure writes a result that says so, with no masks, and exits 1") {
  Case c;
  // The hand is never detected: every keypoint file holds nobody.
  for (int k = 0; k < kFrames; ++k) {
    io::write_file_atomic(c.frame(k, io::FrameFileKind::kKeypoints), "{\"version\": 1.3, \"people\": []}");
  }
  const CliRun run = c.estimate();
  INFO("stderr: " << run.err);
  CHECK(run.exit_code == 1);
  CHECK_THAT(run.err, Contains("no_hand"));
  const std::string result = bytes_of(io::join_path(c.out, io::kResultFile));
  CHECK_THAT(result, Contains("\"status\": \"no_hand\"") || Contains("\"status\":\"no_hand\""));
  CHECK_FALSE(fs::exists(io::join_path(c.out, io::kMasksFolder)));
}
