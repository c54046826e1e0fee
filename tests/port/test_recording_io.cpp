// artseg-recording/1: write-then-read round trips, streaming reads, and every
// malformed input the reader must refuse with a message naming file and problem.
#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "io/atomic_file.hpp"
#include "io/png_image.hpp"
#include "io/recording_paths.hpp"
#include "io/recording_reader.hpp"
#include "io/recording_writer.hpp"
#include "port_test_support.hpp"

using namespace artseg;
using Catch::Matchers::Contains;

namespace {

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string read_text(const std::string& path) { return io::read_file_text(path); }

// Replaces the first occurrence of `from` in the file by `to`.
void edit_file(const std::string& path, const std::string& from, const std::string& to) {
  std::string text = read_text(path);
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  write_text(path, text);
}

std::string depth_path(const std::string& dir, int index) {
  return dir + "/frames/" + io::frame_stem(index) + "_depth.png";
}

}  // namespace

TEST_CASE("recording round trip with every optional part") {
  test::ScratchDir dir("rec-full");
  const io::Recording written = test::sample_recording(11, true);
  io::write_recording(dir.path(), written);
  const io::Recording read = io::read_recording(dir.path());
  test::check_same_recording(written, read);
}

TEST_CASE("recording round trip without optional parts") {
  test::ScratchDir dir("rec-min");
  const io::Recording written = test::sample_recording(12, false);
  io::write_recording(dir.path(), written);
  CHECK_FALSE(std::filesystem::exists(dir / "ground_truth.json"));
  CHECK_FALSE(std::filesystem::exists(dir / "background_color.png"));
  const io::Recording read = io::read_recording(dir.path());
  test::check_same_recording(written, read);
}

TEST_CASE("colour is RGB in memory and BGR on disk") {
  test::ScratchDir dir("rgb");
  const io::ColorImage pixels{2, 1, {255, 0, 0, 10, 20, 30}};  // red, then (10, 20, 30)
  io::write_color_png(dir / "c.png", pixels);
  // Oracle: OpenCV's own reader returns B, G, R.
  const cv::Mat bgr = cv::imread(dir / "c.png", cv::IMREAD_UNCHANGED);
  REQUIRE(bgr.type() == CV_8UC3);
  CHECK(bgr.at<cv::Vec3b>(0, 0) == cv::Vec3b(0, 0, 255));
  CHECK(bgr.at<cv::Vec3b>(0, 1) == cv::Vec3b(30, 20, 10));
  CHECK(io::read_color_png(dir / "c.png").rgb == pixels.rgb);
  // A 4-channel PNG written by another tool: the alpha channel is dropped.
  const cv::Mat bgra(1, 1, CV_8UC4, cv::Scalar(1, 2, 3, 128));
  REQUIRE(cv::imwrite(dir / "a.png", bgra));
  CHECK(io::read_color_png(dir / "a.png").rgb == std::vector<uint8_t>{3, 2, 1});
}

TEST_CASE("16-bit depth survives the PNG byte order") {
  test::ScratchDir dir("depth16");
  const io::DepthImage depth{3, 1, {1, 256, 65535}};
  io::write_depth_png(dir / "d.png", depth);
  const cv::Mat oracle = cv::imread(dir / "d.png", cv::IMREAD_UNCHANGED);
  REQUIRE(oracle.type() == CV_16UC1);
  CHECK(oracle.at<uint16_t>(0, 0) == 1);
  CHECK(oracle.at<uint16_t>(0, 1) == 256);
  CHECK(oracle.at<uint16_t>(0, 2) == 65535);
  CHECK(io::read_depth_png(dir / "d.png").counts == depth.counts);
}

TEST_CASE("rewriting a recording replaces the old one") {
  test::ScratchDir dir("rec-rewrite");
  io::write_recording(dir.path(), test::sample_recording(13, true));
  io::Recording smaller = test::sample_recording(14, false);
  smaller.frames.resize(2);
  io::write_recording(dir.path(), smaller);
  const io::Recording read = io::read_recording(dir.path());
  test::check_same_recording(smaller, read);
  CHECK_FALSE(std::filesystem::exists(dir / "frames/000005_depth.png"));
  CHECK_FALSE(std::filesystem::exists(dir / "frames/000000_color.png"));
  // No temporaries are left behind.
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir.path())) {
    CHECK_THAT(entry.path().string(), !Contains(".tmp-"));
  }
}

TEST_CASE("read_manifest lists frames without reading images; read_frame streams") {
  test::ScratchDir dir("rec-stream");
  const io::Recording written = test::sample_recording(15, true);
  io::write_recording(dir.path(), written);
  // Corrupt frame 6's depth: the manifest and the other frames still read.
  write_text(depth_path(dir.path(), 6), "not a png");
  const io::RecordingManifest manifest = io::read_manifest(dir.path());
  CHECK(manifest.frame_indices == std::vector<int>{0, 1, 2, 5, 6});
  REQUIRE(manifest.frames.size() == 5);
  CHECK(manifest.frames[0].has_color);
  CHECK(manifest.frames[0].has_person_mask);
  CHECK(manifest.frames[0].has_part_mask);
  CHECK(manifest.has_background_color);
  CHECK(manifest.has_ground_truth);
  CHECK(manifest.hand == "left");
  CHECK(manifest.sensor == std::optional<std::string>("kinect_v2"));
  const io::Frame frame5 = io::read_frame(dir.path(), manifest, 5);
  CHECK(test::same_depth(frame5.depth, written.frames[3].depth));
  const std::string message = test::io_error_of([&] { io::read_frame(dir.path(), manifest, 6); });
  CHECK_THAT(message, Contains("000006_depth.png") && Contains("not a PNG"));
  CHECK_THAT(test::io_error_of([&] { io::read_frame(dir.path(), manifest, 3); }),
             Contains("000003_depth.png") && Contains("not in the recording"));
  CHECK_THAT(test::io_error_of([&] { io::read_recording(dir.path()); }), Contains("000006_depth.png"));
}

TEST_CASE("optional per-frame files may differ between frames") {
  test::ScratchDir dir("rec-mixed");
  io::Recording recording = test::sample_recording(16, true);
  recording.frames[1].color.reset();
  recording.frames[2].person_mask.reset();
  io::write_recording(dir.path(), recording);
  test::check_same_recording(recording, io::read_recording(dir.path()));
}

TEST_CASE("unknown files in the recording folder are ignored") {
  test::ScratchDir dir("rec-extra");
  const io::Recording written = test::sample_recording(17, false);
  io::write_recording(dir.path(), written);
  write_text(dir / "frames/notes.txt", "hello");
  write_text(dir / "frames/000009_depth.png.tmp-1-2", "half-written");
  write_text(dir / "frames/12345_depth.png", "five digits: not a frame");
  test::check_same_recording(written, io::read_recording(dir.path()));
}

TEST_CASE("malformed recordings are refused naming the file and the problem") {
  test::ScratchDir dir("rec-bad");
  const std::string d = dir.path();
  io::write_recording(d, test::sample_recording(18, true));
  const std::string manifest = d + "/recording.json";
  const std::string original = read_text(manifest);
  const auto restore = [&] { write_text(manifest, original); };

  SECTION("missing folder") {
    CHECK_THAT(test::io_error_of([&] { io::read_manifest(d + "/nope"); }),
               Contains("nope") && Contains("does not exist"));
  }
  SECTION("missing manifest") {
    std::filesystem::remove(manifest);
    CHECK_THAT(test::io_error_of([&] { io::read_manifest(d); }),
               Contains("recording.json") && Contains("missing manifest"));
  }
  SECTION("wrong format version") {
    edit_file(manifest, "artseg-recording/1", "artseg-recording/2");
    CHECK_THAT(test::io_error_of([&] { io::read_manifest(d); }),
               Contains("recording.json") && Contains("unsupported format version \"artseg-recording/2\""));
  }
  SECTION("missing format version") {
    edit_file(manifest, "\"format\"", "\"formats\"");
    CHECK_THAT(test::io_error_of([&] { io::read_manifest(d); }),
               Contains("recording.json") && Contains("format: missing format version"));
  }
  SECTION("not JSON") {
    write_text(manifest, "{\"format\": \"artseg-recording/1\", \"camera\": ");
    CHECK_THAT(test::io_error_of([&] { io::read_manifest(d); }),
               Contains("recording.json") && Contains("not valid JSON"));
  }
  SECTION("JSON of the wrong type") {
    edit_file(manifest, "\"width\": 12", "\"width\": \"12\"");
    CHECK_THAT(test::io_error_of([&] { io::read_manifest(d); }),
               Contains("recording.json") && Contains("camera.width: expected an integer, got string"));
    restore();
    edit_file(manifest, "\"width\": 12", "\"width\": 12.5");
    CHECK_THAT(test::io_error_of([&] { io::read_manifest(d); }),
               Contains("camera.width: expected an integer, got 12.5"));
    restore();
    edit_file(manifest, "\"width\": 12", "\"width\": 12.0");  // an integral float is an integer
    CHECK(io::read_manifest(d).camera.width == 12);
    restore();
    edit_file(manifest, "\"fx\": 10.5", "\"fx\": [10.5]");
    CHECK_THAT(test::io_error_of([&] { io::read_manifest(d); }),
               Contains("camera.fx: expected a number, got array"));
    restore();
    write_text(manifest, "[1, 2, 3]");
    CHECK_THAT(test::io_error_of([&] { io::read_manifest(d); }),
               Contains("recording.json") && Contains("expected an object, got array"));
  }
  SECTION("missing required members") {
    edit_file(manifest, "\"fy\"", "\"fyy\"");
    CHECK_THAT(test::io_error_of([&] { io::read_manifest(d); }),
               Contains("recording.json") && Contains("camera.fy: missing required member"));
    restore();
    edit_file(manifest, "\"hand\"", "\"hands\"");
    CHECK_THAT(test::io_error_of([&] { io::read_manifest(d); }), Contains("hand: missing required member"));
    restore();
    edit_file(manifest, "\"depth_unit_m\"", "\"depth_unit\"");
    CHECK_THAT(test::io_error_of([&] { io::read_manifest(d); }),
               Contains("depth_unit_m: missing required member"));
  }
  SECTION("invalid values") {
    edit_file(manifest, "\"left\"", "\"both\"");
    CHECK_THAT(test::io_error_of([&] { io::read_manifest(d); }), Contains("hand: must be \"right\" or \"left\""));
    restore();
    edit_file(manifest, "\"width\": 12", "\"width\": 0");
    CHECK_THAT(test::io_error_of([&] { io::read_manifest(d); }), Contains("width and height must be positive"));
    restore();
    edit_file(manifest, "\"depth_unit_m\": 0.001", "\"depth_unit_m\": -0.001");
    CHECK_THAT(test::io_error_of([&] { io::read_manifest(d); }), Contains("depth_unit_m: must be positive"));
    restore();
    edit_file(manifest, "-0.002,", "");
    CHECK_THAT(test::io_error_of([&] { io::read_manifest(d); }),
               Contains("distortion: expected 5 numbers") && Contains("got 4"));
  }
  SECTION("missing background depth") {
    std::filesystem::remove(d + "/background_depth.png");
    CHECK_THAT(test::io_error_of([&] { io::read_manifest(d); }),
               Contains("background_depth.png") && Contains("missing"));
  }
  SECTION("a frame without its depth file") {
    std::filesystem::remove(depth_path(d, 2));
    CHECK_THAT(test::io_error_of([&] { io::read_manifest(d); }),
               Contains("000002_depth.png") && Contains("frame has no depth file"));
  }
  SECTION("a frame without its keypoint file") {
    std::filesystem::remove(d + "/frames/000005_keypoints.json");
    CHECK_THAT(test::io_error_of([&] { io::read_manifest(d); }),
               Contains("000005_keypoints.json") && Contains("no keypoint file"));
  }
  SECTION("keypoint file removed after the manifest was read") {
    const io::RecordingManifest listed = io::read_manifest(d);
    std::filesystem::remove(d + "/frames/000005_keypoints.json");
    CHECK_THAT(test::io_error_of([&] { io::read_frame(d, listed, 5); }),
               Contains("000005_keypoints.json") && Contains("keypoint file is missing"));
  }
  SECTION("no frames") {
    std::filesystem::remove_all(d + "/frames");
    std::filesystem::create_directory(d + "/frames");
    CHECK_THAT(test::io_error_of([&] { io::read_manifest(d); }), Contains("frames") && Contains("no frames"));
  }
  SECTION("image size differing from the camera") {
    std::mt19937_64 rng(1);
    io::write_depth_png(depth_path(d, 1), test::random_depth(rng, 13, 9));
    CHECK_THAT(test::io_error_of([&] { io::read_recording(d); }),
               Contains("000001_depth.png") && Contains("image is 13x9, the camera is 12x9"));
    io::write_depth_png(depth_path(d, 1), test::random_depth(rng, 12, 9));
    io::write_mask_png(d + "/frames/000002_part.png", test::random_mask(rng, 12, 8, true));
    CHECK_THAT(test::io_error_of([&] { io::read_recording(d); }),
               Contains("000002_part.png") && Contains("image is 12x8"));
  }
  SECTION("8-bit where 16-bit depth is required") {
    std::mt19937_64 rng(2);
    io::write_mask_png(depth_path(d, 0), test::random_mask(rng, 12, 9, false));
    CHECK_THAT(test::io_error_of([&] { io::read_recording(d); }),
               Contains("000000_depth.png") && Contains("8-bit with 1 channel") && Contains("must be 16-bit"));
    io::write_color_png(d + "/background_depth.png", test::random_color(rng, 12, 9));
    CHECK_THAT(test::io_error_of([&] { io::read_recording(d); }),
               Contains("background_depth.png") && Contains("3 channels"));
  }
  SECTION("16-bit where an 8-bit mask is required") {
    std::mt19937_64 rng(3);
    io::write_depth_png(d + "/frames/000001_person.png", test::random_depth(rng, 12, 9));
    CHECK_THAT(test::io_error_of([&] { io::read_recording(d); }),
               Contains("000001_person.png") && Contains("16-bit") && Contains("must be 8-bit"));
  }
  SECTION("truncated PNG") {
    const std::string path = depth_path(d, 5);
    const std::vector<unsigned char> bytes = io::read_file_bytes(path);
    io::write_file_atomic(path, bytes.data(), bytes.size() / 2);
    CHECK_THAT(test::io_error_of([&] { io::read_recording(d); }),
               Contains("000005_depth.png") && Contains("truncated or corrupted"));
  }
  SECTION("corrupted PNG") {
    const std::string path = depth_path(d, 5);
    std::vector<unsigned char> bytes = io::read_file_bytes(path);
    for (size_t k = 40; k < bytes.size() - 16; k += 7) bytes[k] = static_cast<unsigned char>(bytes[k] ^ 0x5A);
    io::write_file_atomic(path, bytes.data(), bytes.size());
    CHECK_THAT(test::io_error_of([&] { io::read_recording(d); }),
               Contains("000005_depth.png") && Contains("truncated or corrupted"));
  }
  SECTION("empty file named .png") {
    write_text(d + "/background_color.png", "");
    CHECK_THAT(test::io_error_of([&] { io::read_recording(d); }),
               Contains("background_color.png") && Contains("not a PNG"));
  }
  SECTION("bad keypoint file") {
    write_text(d + "/frames/000002_keypoints.json", "{\"people\": [{\"hand_right_keypoints_2d\": [1, 2, 3]}]}");
    CHECK_THAT(test::io_error_of([&] { io::read_recording(d); }),
               Contains("000002_keypoints.json") && Contains("has 3 values, expected 63"));
  }
  SECTION("bad ground truth") {
    const std::string truth = d + "/ground_truth.json";
    const std::string truth_text = read_text(truth);
    edit_file(truth, "\"revolute\"", "\"spherical\"");
    CHECK_THAT(test::io_error_of([&] { io::read_recording(d); }),
               Contains("ground_truth.json") && Contains("type: must be \"prismatic\" or \"revolute\""));
    write_text(truth, truth_text);
    edit_file(truth, "0.047,", "");
    CHECK_THAT(test::io_error_of([&] { io::read_recording(d); }),
               Contains("ground_truth.json") && Contains("states: has 4 entries, the recording has 5 frames"));
    write_text(truth, truth_text);
    edit_file(truth, "-1.0", "-2.0");
    CHECK_THAT(test::io_error_of([&] { io::read_recording(d); }),
               Contains("axis.direction: must be a unit vector"));
    write_text(truth, truth_text);
    edit_file(truth, "\"rad\"", "\"m\"");
    CHECK_THAT(test::io_error_of([&] { io::read_recording(d); }), Contains("state_unit"));
  }
}

TEST_CASE("the writer refuses inconsistent recordings and unwritable folders") {
  test::ScratchDir dir("rec-write-bad");
  io::Recording recording = test::sample_recording(19, true);

  SECTION("unwritable output folder") {
    write_text(dir / "a_file", "x");
    CHECK_THAT(test::io_error_of([&] { io::write_recording(dir / "a_file/sub", recording); }),
               Contains("a_file/sub") && Contains("cannot create folder"));
  }
  SECTION("image size differing from the camera") {
    recording.frames[2].color->width = 11;
    CHECK_THAT(test::io_error_of([&] { io::write_recording(dir / "out", recording); }),
               Contains("out") && Contains("frame 000002 colour is 11x9, the camera is 12x9"));
    CHECK_FALSE(std::filesystem::exists(dir / "out"));
  }
  SECTION("frame indices not increasing") {
    recording.frames[3].index = 2;
    CHECK_THAT(test::io_error_of([&] { io::write_recording(dir / "out", recording); }),
               Contains("frame indices must increase strictly"));
  }
  SECTION("ground truth state count") {
    recording.ground_truth->states.pop_back();
    CHECK_THAT(test::io_error_of([&] { io::write_recording(dir / "out", recording); }),
               Contains("ground truth has 4 states for 5 frames"));
  }
  SECTION("ground truth the reader would refuse") {
    recording.ground_truth->type = "ball";
    CHECK_THAT(test::io_error_of([&] { io::write_recording(dir / "out", recording); }),
               Contains("ground truth type must be"));
    recording.ground_truth->type = "revolute";
    recording.ground_truth->direction = {0.0, -2.0, 0.0};
    CHECK_THAT(test::io_error_of([&] { io::write_recording(dir / "out", recording); }),
               Contains("ground truth direction must be a unit vector"));
    recording.ground_truth->direction = {0.0, -1.0, 0.0};
    recording.ground_truth->state_unit = "m";
    CHECK_THAT(test::io_error_of([&] { io::write_recording(dir / "out", recording); }),
               Contains("are in \"rad\", got \"m\""));
    CHECK_FALSE(std::filesystem::exists(dir / "out"));
  }
  SECTION("non-finite ground truth") {
    recording.ground_truth->states[1] = std::numeric_limits<double>::quiet_NaN();
    CHECK_THAT(test::io_error_of([&] { io::write_recording(dir / "out", recording); }),
               Contains("ground_truth.json") && Contains("non-finite state"));
    CHECK_FALSE(std::filesystem::exists(dir / "out"));
  }
  SECTION("buffer size differing from the stated size") {
    recording.frames[0].depth.counts.pop_back();
    recording.frames[0].depth.width = 12;
    CHECK_THAT(test::io_error_of([&] { io::write_depth_png(dir / "d.png", recording.frames[0].depth); }),
               Contains("d.png") && Contains("buffer holds 107 values"));
  }
}

TEST_CASE("read_frame reads only the optional images asked for") {
  test::ScratchDir dir("rec-parts");
  io::write_recording(dir.path(), test::sample_recording(31, true));
  const io::RecordingManifest manifest = io::read_manifest(dir.path());
  const int index = manifest.frame_indices[0];
  REQUIRE(manifest.frames[0].has_color);
  REQUIRE(manifest.frames[0].has_person_mask);
  const io::Frame all = io::read_frame(dir.path(), manifest, index);
  CHECK(all.color.has_value());
  CHECK(all.person_mask.has_value());
  // A colour file that cannot be read: the default read refuses it, a read without colour never opens it.
  write_text(dir.path() + "/frames/" + io::frame_stem(index) + "_color.png", "not a png");
  CHECK_THAT(test::io_error_of([&] { io::read_frame(dir.path(), manifest, index); }), Contains("_color.png"));
  io::FrameParts parts;
  parts.color = false;
  parts.part_mask = false;
  const io::Frame some = io::read_frame(dir.path(), manifest, index, parts);
  CHECK_FALSE(some.color.has_value());
  CHECK_FALSE(some.part_mask.has_value());
  REQUIRE(some.person_mask.has_value());
  CHECK(some.person_mask->values == all.person_mask->values);
  CHECK(some.depth.counts == all.depth.counts);
}
