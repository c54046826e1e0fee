// `artseg estimate` end to end on a rendered catalog recording
// (lid_chest_above_kinect, rendered here from its scene file): the output
// against the artseg-result/1 contract, progress and --quiet, failures that
// leave no result behind, --ply parsed back, --overlay decoded and compared
// with the masks, and two runs giving identical bytes.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "app/run_estimate.hpp"
#include "cli_runner.hpp"
#include "io/atomic_file.hpp"
#include "io/recording_writer.hpp"
#include "render/render.hpp"
#include "render/scene_json.hpp"

using Catch::Matchers::Contains;
using Json = nlohmann::json;
using artseg::test::CliRun;
using artseg::test::quoted;
using artseg::test::run_cli;
using artseg::test::ScratchDir;
namespace fs = std::filesystem;

namespace {

constexpr int kWidth = 512;  // Kinect v2 depth, the scene's sensor
constexpr int kHeight = 424;
constexpr int kFrames = 18;  // lid_chest_above_kinect.json "frames"

// The recording, rendered once per test run (removed at exit).
struct LidRecording {
  ScratchDir dir{"lid-recording"};
  LidRecording() {
    const artseg::render::Scene scene =
        artseg::render::load_scene(std::string(ARTSEG_SCENE_DIR) + "/lid_chest_above_kinect.json");
    artseg::io::write_recording(dir.path(), artseg::render::render_scene(scene));
  }
};
const ScratchDir& lid_recording() {
  static const LidRecording recording;
  return recording.dir;
}

// One run with every output, shared by the tests that read its files.
struct FullRun {
  ScratchDir dir{"estimate-full"};
  CliRun cli;
  std::string out() const { return dir / "out"; }
  std::string ply() const { return dir / "part.ply"; }
  std::string overlay() const { return dir / "pictures"; }
  FullRun() {
    cli = run_cli("estimate " + quoted(lid_recording().path()) + " --out " + quoted(out()) + " --ply " +
                  quoted(ply()) + " --overlay " + quoted(overlay()));
  }
};
const FullRun& full_run() {
  static const FullRun run;
  return run;
}

std::vector<std::string> names_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string stem(int index) {
  char text[16];
  std::snprintf(text, sizeof text, "%06d", index);
  return text;
}

uint32_t big_endian_u32(const std::vector<unsigned char>& b, size_t at) {
  return (uint32_t{b[at]} << 24) | (uint32_t{b[at + 1]} << 16) | (uint32_t{b[at + 2]} << 8) | uint32_t{b[at + 3]};
}

// PNG signature and IHDR: width, height, bit depth, colour type.
void check_png_header(const std::string& path, int width, int height, int bit_depth, int colour_type) {
  const std::vector<unsigned char> bytes = artseg::io::read_file_bytes(path);
  INFO(path);
  REQUIRE(bytes.size() > 33);
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  CHECK(std::memcmp(bytes.data(), signature, 8) == 0);
  CHECK(std::memcmp(bytes.data() + 12, "IHDR", 4) == 0);
  CHECK(big_endian_u32(bytes, 16) == static_cast<uint32_t>(width));
  CHECK(big_endian_u32(bytes, 20) == static_cast<uint32_t>(height));
  CHECK(int{bytes[24]} == bit_depth);
  CHECK(int{bytes[25]} == colour_type);
}

Json read_json(const std::string& path) { return Json::parse(artseg::io::read_file_text(path)); }

double norm3(const Json& v) {
  return std::sqrt(v[0].get<double>() * v[0].get<double>() + v[1].get<double>() * v[1].get<double>() +
                   v[2].get<double>() * v[2].get<double>());
}

// ---- A PLY reader written from the format's definition, as the oracle ----
struct PlyRead {
  std::vector<std::string> comments;
  std::vector<std::array<float, 3>> xyz;
  std::vector<std::array<uint8_t, 3>> rgb;
  std::vector<std::array<int32_t, 2>> edges;
  size_t header_vertex_count = 0;
  size_t header_edge_count = 0;
};

float le_float(const std::vector<unsigned char>& b, size_t at) {
  const uint32_t bits = uint32_t{b[at]} | (uint32_t{b[at + 1]} << 8) | (uint32_t{b[at + 2]} << 16) |
                        (uint32_t{b[at + 3]} << 24);
  float value = 0.0f;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

PlyRead read_ply(const std::string& path) {
  const std::vector<unsigned char> bytes = artseg::io::read_file_bytes(path);
  const std::string text(bytes.begin(), bytes.end());
  const std::string end_marker = "end_header\n";
  const size_t end = text.find(end_marker);
  REQUIRE(end != std::string::npos);
  std::istringstream header(text.substr(0, end));
  PlyRead ply;
  std::string line;
  std::getline(header, line);
  REQUIRE(line == "ply");
  std::getline(header, line);
  REQUIRE(line == "format binary_little_endian 1.0");
  std::map<std::string, std::vector<std::string>> properties;
  std::string element;
  while (std::getline(header, line)) {
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word == "comment") {
      ply.comments.push_back(line.substr(8));
    } else if (word == "element") {
      size_t count = 0;
      words >> element >> count;
      (element == "vertex" ? ply.header_vertex_count : ply.header_edge_count) = count;
    } else if (word == "property") {
      std::string type, name;
      words >> type >> name;
      properties[element].push_back(type + " " + name);
    }
  }
  const std::vector<std::string> vertex_properties = {"float x",     "float y",      "float z",
                                                      "uchar red",   "uchar green",  "uchar blue"};
  const std::vector<std::string> edge_properties = {"int vertex1", "int vertex2", "uchar red", "uchar green",
                                                    "uchar blue"};
  REQUIRE(properties["vertex"] == vertex_properties);
  REQUIRE(properties["edge"] == edge_properties);
  size_t at = end + end_marker.size();
  // The body holds exactly what the header announces: 15 bytes a vertex, 11 an edge.
  REQUIRE(bytes.size() == at + 15 * ply.header_vertex_count + 11 * ply.header_edge_count);
  for (size_t k = 0; k < ply.header_vertex_count; ++k, at += 15) {
    ply.xyz.push_back({le_float(bytes, at), le_float(bytes, at + 4), le_float(bytes, at + 8)});
    ply.rgb.push_back({bytes[at + 12], bytes[at + 13], bytes[at + 14]});
  }
  for (size_t k = 0; k < ply.header_edge_count; ++k, at += 11) {
    int32_t a = 0, b = 0;
    std::memcpy(&a, bytes.data() + at, 4);  // little-endian host (x86-64, aarch64)
    std::memcpy(&b, bytes.data() + at + 4, 4);
    ply.edges.push_back({a, b});
  }
  return ply;
}

// "NAME FIRST COUNT" from the comments.
std::pair<size_t, size_t> comment_range(const PlyRead& ply, const std::string& name) {
  for (const std::string& comment : ply.comments) {
    std::istringstream words(comment);
    std::string word;
    size_t first = 0, count = 0;
    if (words >> word && word == name && words >> first >> count) return {first, count};
  }
  FAIL("no comment " << name);
  return {0, 0};
}

}  // namespace

TEST_CASE("estimate: result.json and masks/ follow artseg-result/1") {
  const FullRun& run = full_run();
  INFO("stderr: " << run.cli.err);
  REQUIRE(run.cli.exit_code == 0);
  const Json j = read_json(run.out() + "/result.json");
  CHECK(j.at("format") == "artseg-result/1");
  CHECK(j.at("status") == "ok");
  CHECK((j.at("type") == "revolute"));  // a lid on a hinge
  CHECK(std::abs(norm3(j.at("axis").at("direction")) - 1.0) < 1e-9);
  CHECK(j.at("axis").at("point").size() == 3);
  REQUIRE(j.at("states").size() == static_cast<size_t>(kFrames));
  const double low = j.at("range")[0].get<double>();
  const double high = j.at("range")[1].get<double>();
  double min_state = 1e9, max_state = -1e9;
  for (const Json& s : j.at("states")) {
    min_state = std::min(min_state, s.get<double>());
    max_state = std::max(max_state, s.get<double>());
  }
  CHECK(low == min_state);
  CHECK(high == max_state);
  CHECK(!j.at("frames_used").empty());
  CHECK(j.at("frames_used").size() <= 15);
  // A solved lid: its axis is determined, so 1-sigma is positive and small.
  const double direction_sigma_deg = j.at("uncertainty").at("direction_deg").get<double>();
  const double point_sigma_m = j.at("uncertainty").at("point_m").get<double>();
  CHECK(direction_sigma_deg > 0.0);
  CHECK(direction_sigma_deg < 5.0);
  CHECK(point_sigma_m > 0.0);
  CHECK(point_sigma_m < 0.05);
  CHECK(j.at("timing_ms").at("total").get<double>() > 0.0);
  CHECK(fs::exists(run.out() + "/masks"));

  // masks/: exactly one NNNNNN_part.png per input frame, 8-bit grey, 0 or 255.
  std::vector<std::string> expected;
  for (int k = 0; k < kFrames; ++k) expected.push_back(stem(k) + "_part.png");
  CHECK(names_in(run.out() + "/masks") == expected);
  CHECK(names_in(run.out()) == std::vector<std::string>{"masks", "result.json"});  // no temporaries left
  size_t on = 0, neither = 0;
  for (const std::string& name : expected) {
    const std::string path = run.out() + "/masks/" + name;
    check_png_header(path, kWidth, kHeight, 8, 0);
    const cv::Mat mask = cv::imread(path, cv::IMREAD_UNCHANGED);
    REQUIRE(mask.type() == CV_8UC1);
    for (int v = 0; v < mask.rows; ++v) {
      for (int u = 0; u < mask.cols; ++u) {
        const uint8_t value = mask.at<uint8_t>(v, u);
        neither += (value != 0 && value != 255) ? 1u : 0u;
        on += value != 0 ? 1u : 0u;
      }
    }
  }
  CHECK(neither == 0);
  CHECK(on > 1000);  // the lid is found
  // The summary on stdout names the result.
  CHECK_THAT(run.cli.out, Contains("type revolute"));
  CHECK_THAT(run.cli.out, Contains(run.out() + "/result.json"));
}

TEST_CASE("estimate: progress on stderr names the stages and counts frames") {
  const std::string& err = full_run().cli.err;
  CHECK_THAT(err, Contains("artseg estimate: reading frames 1/18"));
  CHECK_THAT(err, Contains("artseg estimate: reading frames 10/18"));
  CHECK_THAT(err, Contains("artseg estimate: reading frames 18/18"));
  CHECK_THAT(err, Contains("artseg estimate: estimating"));
  CHECK_THAT(err, Contains("artseg estimate: writing ply"));
  CHECK_THAT(err, Contains("artseg estimate: writing overlays 5/5"));
  CHECK_THAT(err, Contains("artseg estimate: writing masks"));
}

TEST_CASE("estimate --ply: vertex count as announced, finite, the axis on the estimated axis line") {
  const FullRun& run = full_run();
  REQUIRE(run.cli.exit_code == 0);
  const PlyRead ply = read_ply(run.ply());
  REQUIRE(ply.xyz.size() == ply.header_vertex_count);
  size_t not_finite = 0;
  for (const auto& p : ply.xyz) not_finite += (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) ? 0u : 1u;
  CHECK(not_finite == 0);
  const auto [part_first, part_count] = comment_range(ply, "part_vertices");
  const auto [axis_first, axis_count] = comment_range(ply, "axis_vertices");
  CHECK(part_first == 0);
  CHECK(axis_first == part_count);
  CHECK(axis_first + axis_count == ply.xyz.size());
  CHECK(axis_count >= 2);

  // The part: as many points as its frame has part pixels with a depth.
  std::string frame_stem;
  for (const std::string& c : ply.comments) {
    if (c.rfind("part from frame ", 0) == 0) frame_stem = c.substr(16, 6);
  }
  REQUIRE(frame_stem.size() == 6);
  const cv::Mat mask = cv::imread(run.out() + "/masks/" + frame_stem + "_part.png", cv::IMREAD_UNCHANGED);
  const cv::Mat depth = cv::imread(lid_recording() / ("frames/" + frame_stem + "_depth.png"), cv::IMREAD_UNCHANGED);
  REQUIRE(mask.type() == CV_8UC1);
  REQUIRE(depth.type() == CV_16UC1);
  size_t with_depth = 0;
  for (int v = 0; v < mask.rows; ++v) {
    for (int u = 0; u < mask.cols; ++u) with_depth += (mask.at<uint8_t>(v, u) && depth.at<uint16_t>(v, u)) ? 1u : 0u;
  }
  CHECK(part_count == with_depth);
  CHECK(part_count > 1000);
  size_t behind = 0;  // points nearer than the Kinect's 0.5 m range, or behind the camera
  for (size_t k = 0; k < part_count; ++k) behind += ply.xyz[k][2] > 0.3f ? 0u : 1u;
  CHECK(behind == 0);

  // The axis points: on the line of result.json's axis (revolute), float precision.
  const Json j = read_json(run.out() + "/result.json");
  const Json& d = j.at("axis").at("direction");
  const Json& a = j.at("axis").at("point");
  double max_distance_m = 0.0;
  for (size_t k = axis_first; k < axis_first + axis_count; ++k) {
    const double r[3] = {ply.xyz[k][0] - a[0].get<double>(), ply.xyz[k][1] - a[1].get<double>(),
                         ply.xyz[k][2] - a[2].get<double>()};
    const double dd[3] = {d[0].get<double>(), d[1].get<double>(), d[2].get<double>()};
    const double cross[3] = {r[1] * dd[2] - r[2] * dd[1], r[2] * dd[0] - r[0] * dd[2], r[0] * dd[1] - r[1] * dd[0]};
    max_distance_m = std::max(max_distance_m, std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]));
  }
  INFO("largest distance of an axis vertex from the axis line " << max_distance_m << " m");
  CHECK(max_distance_m < 1e-5);
  // One edge joining the axis's two ends.
  REQUIRE(ply.edges.size() == 1);
  CHECK(ply.edges[0][0] == static_cast<int32_t>(axis_first));
  CHECK(ply.edges[0][1] == static_cast<int32_t>(axis_first + axis_count - 1));
}

TEST_CASE("estimate --overlay: five pictures of the image size; the tint is exactly the mask") {
  const FullRun& run = full_run();
  REQUIRE(run.cli.exit_code == 0);
  // 18 frames: positions 0, 17/4, 17/2, 3*17/4, 17.
  const std::vector<std::string> expected = {"000000_overlay.png", "000004_overlay.png", "000008_overlay.png",
                                             "000012_overlay.png", "000017_overlay.png"};
  REQUIRE(names_in(run.overlay()) == expected);
  size_t tinted_total = 0;
  for (const std::string& name : expected) {
    const std::string path = run.overlay() + "/" + name;
    check_png_header(path, kWidth, kHeight, 8, 2);  // 8-bit RGB
    const cv::Mat picture = cv::imread(path, cv::IMREAD_COLOR);
    REQUIRE(picture.type() == CV_8UC3);
    REQUIRE(picture.cols == kWidth);
    REQUIRE(picture.rows == kHeight);
    const cv::Mat mask = cv::imread(run.out() + "/masks/" + name.substr(0, 6) + "_part.png", cv::IMREAD_UNCHANGED);
    REQUIRE(mask.type() == CV_8UC1);
    // No colour image in this recording: the base is grey (R = G = B); the tint
    // pulls red and blue up by at least 127 over green; lines are neither.
    size_t tinted_off_mask = 0, grey_on_mask = 0, tinted = 0;
    for (int v = 0; v < kHeight; ++v) {
      for (int u = 0; u < kWidth; ++u) {
        const cv::Vec3b bgr = picture.at<cv::Vec3b>(v, u);
        const int b = bgr[0], g = bgr[1], r = bgr[2];
        const bool grey = r == g && g == b;
        const bool is_tinted = r - g >= 127 && b - g >= 127 && std::abs(r - b) <= 1;
        const bool on = mask.at<uint8_t>(v, u) != 0;
        tinted += is_tinted ? 1u : 0u;
        tinted_off_mask += (is_tinted && !on) ? 1u : 0u;
        grey_on_mask += (grey && on) ? 1u : 0u;
      }
    }
    INFO(name << ": " << tinted << " tinted, " << tinted_off_mask << " tinted off the mask, " << grey_on_mask
              << " untinted on the mask");
    CHECK(tinted_off_mask == 0);
    CHECK(grey_on_mask == 0);
    tinted_total += tinted;
  }
  CHECK(tinted_total > 1000);
}

TEST_CASE("estimate: the same recording twice gives identical bytes (--no-timing), --quiet is silent") {
  ScratchDir scratch("estimate-twice");
  const std::string args = "estimate " + quoted(lid_recording().path()) + " --no-timing --out ";
  const CliRun first = run_cli(args + quoted(scratch / "a"));
  const CliRun second = run_cli(args + quoted(scratch / "b") + " --quiet");
  REQUIRE(first.exit_code == 0);
  REQUIRE(second.exit_code == 0);
  CHECK(second.err.empty());
  CHECK(!first.err.empty());
  const std::string a_json = artseg::io::read_file_text(scratch / "a/result.json");
  CHECK(a_json == artseg::io::read_file_text(scratch / "b/result.json"));
  CHECK(read_json(scratch / "a/result.json").count("timing_ms") == 1);
  CHECK(read_json(scratch / "a/result.json").at("timing_ms").empty());
  const std::vector<std::string> masks = names_in(scratch / "a/masks");
  REQUIRE(masks.size() == static_cast<size_t>(kFrames));
  REQUIRE(names_in(scratch / "b/masks") == masks);
  for (const std::string& name : masks) {
    INFO(name);
    CHECK(artseg::io::read_file_bytes(scratch / ("a/masks/" + name)) ==
          artseg::io::read_file_bytes(scratch / ("b/masks/" + name)));
  }
}

TEST_CASE("estimate: masks of frames the estimator let go are the same held or read again") {
  // 18 frames, at most 15 buffered: the others reach the mask stage from the
  // held frames or, beyond the budget, from their files. No budget: every one
  // read again; room for 9 frames: the first 9 held, the rest read again; 16 MiB: all held.
  const size_t frame_bytes = size_t{2} * kWidth * kHeight + (size_t{kWidth} * kHeight + 7) / 8;
  std::vector<std::vector<artseg::io::MaskImage>> masks;
  for (const size_t budget : {size_t{0}, 9 * frame_bytes, size_t{16} << 20}) {
    artseg::app::EstimateOptions options;
    options.held_frame_bytes = budget;
    REQUIRE(options.config.max_frames < static_cast<uint32_t>(kFrames));  // some frames let go
    const artseg::app::EstimateRun run = artseg::app::run_estimate(lid_recording().path(), options);
    REQUIRE(run.result.status == "ok");
    REQUIRE(run.result.masks.size() == static_cast<size_t>(kFrames));
    masks.push_back(run.result.masks);
  }
  for (size_t k = 0; k < static_cast<size_t>(kFrames); ++k) {
    INFO("frame " << k);
    CHECK(masks[1][k].values == masks[0][k].values);
    CHECK(masks[2][k].values == masks[0][k].values);
  }
}

namespace {

// A copy of the recording with frame `index`'s depth PNG replaced by text.
std::string broken_copy(const ScratchDir& scratch, int index) {
  const std::string copy = scratch / "broken";
  fs::copy(lid_recording().path(), copy, fs::copy_options::recursive);
  artseg::io::write_file_atomic(copy + "/frames/" + stem(index) + "_depth.png", std::string("not a PNG"));
  return copy;
}

// An earlier run's outputs, to be removed by a failing run.
void plant_stale_outputs(const ScratchDir& scratch) {
  fs::create_directories(scratch / "out/masks");
  fs::create_directories(scratch / "pictures");
  artseg::io::write_file_atomic(scratch / "out/result.json", std::string("{\"stale\": true}"));
  artseg::io::write_file_atomic(scratch / "out/masks/000000_part.png", std::string("stale"));
  artseg::io::write_file_atomic(scratch / "part.ply", std::string("stale"));
  artseg::io::write_file_atomic(scratch / "pictures/000003_overlay.png", std::string("stale"));
  artseg::io::write_file_atomic(scratch / "pictures/notes.txt", std::string("the user's"));
}

void check_failure_left_no_result(const ScratchDir& scratch, const CliRun& run, const std::string& status) {
  INFO("stderr: " << run.err);
  CHECK(run.exit_code == 1);
  CHECK_THAT(run.err, Contains("artseg estimate: " + status));
  CHECK(names_in(scratch / "out") == std::vector<std::string>{"result.json"});  // no masks, no temporaries
  const Json j = read_json(scratch / "out/result.json");
  CHECK(j.at("format") == "artseg-result/1");
  CHECK(j.at("status") == status);
  CHECK(!j.at("message").get<std::string>().empty());
  CHECK(j.count("type") == 0);
  CHECK(j.count("states") == 0);
  CHECK(!fs::exists(scratch / "part.ply"));
  CHECK(names_in(scratch / "pictures") == std::vector<std::string>{"notes.txt"});  // only our pictures go
}

}  // namespace

TEST_CASE("estimate: an unreadable frame fails with its name; no result, masks, PLY or pictures remain") {
  ScratchDir scratch("estimate-broken");
  const std::string recording = broken_copy(scratch, 9);
  plant_stale_outputs(scratch);
  const CliRun run = run_cli("estimate " + quoted(recording) + " --out " + quoted(scratch / "out") + " --ply " +
                             quoted(scratch / "part.ply") + " --overlay " + quoted(scratch / "pictures"));
  check_failure_left_no_result(scratch, run, "invalid_recording");
  CHECK_THAT(run.err, Contains("000009_depth.png"));
  CHECK_THAT(read_json(scratch / "out/result.json").at("message").get<std::string>(), Contains("000009_depth.png"));
}

TEST_CASE("estimate: a recording without a detected hand fails with no_hand; no result remains") {
  ScratchDir scratch("estimate-no-hand");
  const std::string copy = scratch / "no-hand";
  fs::copy(lid_recording().path(), copy, fs::copy_options::recursive);
  for (int k = 0; k < kFrames; ++k) {
    artseg::io::write_file_atomic(copy + "/frames/" + stem(k) + "_keypoints.json",
                                  std::string("{\"version\": 1.3, \"people\": []}"));
  }
  plant_stale_outputs(scratch);
  const CliRun run = run_cli("estimate " + quoted(copy) + " --out " + quoted(scratch / "out") + " --ply " +
                             quoted(scratch / "part.ply") + " --overlay " + quoted(scratch / "pictures"));
  check_failure_left_no_result(scratch, run, "no_hand");
}

TEST_CASE("estimate: an output folder that cannot be written fails naming it, and leaves no temporaries") {
  ScratchDir scratch("estimate-unwritable");
  artseg::io::write_file_atomic(scratch / "a-file", std::string("not a folder"));
  const CliRun run = run_cli("estimate " + quoted(lid_recording().path()) + " --quiet --out " +
                             quoted(scratch / "a-file/out"));
  CHECK(run.exit_code == 1);
  CHECK_THAT(run.err, Contains("artseg estimate: error: "));
  CHECK_THAT(run.err, Contains("a-file"));
  CHECK(names_in(scratch.path()) == std::vector<std::string>{"a-file"});
}
