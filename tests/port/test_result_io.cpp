// artseg-result/1: round trips with and without masks, failures, replacing an
// older result, and the refusals.
#include <filesystem>
#include <fstream>
#include <limits>

#include <catch2/catch.hpp>

#include "io/atomic_file.hpp"
#include "io/png_image.hpp"
#include "io/result.hpp"
#include "port_test_support.hpp"

using namespace artseg;
using Catch::Matchers::Contains;

namespace {

io::EstimateResult sample_result(uint64_t seed, bool with_masks) {
  std::mt19937_64 rng(seed);
  io::EstimateResult result;
  result.type = "revolute";
  result.axis_direction = {0.0, -0.6, 0.8};
  result.axis_point = {0.31, 0.1, 1.92};
  result.frame_indices = {0, 2, 3, 7};
  result.states = {0.0, 0.02, 0.1234567890123, 1.31};
  result.range = {0.0, 1.31};
  result.frames_used = {0, 3, 7};
  result.uncertainty = {0.4, 0.006};
  result.timing_ms = {{"total", 85.2}, {"align", 40.125}};
  if (with_masks) {
    for (size_t k = 0; k < result.frame_indices.size(); ++k) result.masks.push_back(test::random_mask(rng, 8, 5, true));
  }
  return result;
}

void check_same_result(const io::EstimateResult& a, const io::EstimateResult& b) {
  CHECK(a.status == b.status);
  CHECK(a.message == b.message);
  CHECK(a.type == b.type);
  CHECK(a.axis_direction == b.axis_direction);
  CHECK(a.axis_point == b.axis_point);
  CHECK(a.states == b.states);
  CHECK(a.range == b.range);
  CHECK(a.frames_used == b.frames_used);
  CHECK(a.uncertainty.direction_deg == b.uncertainty.direction_deg);
  CHECK(a.uncertainty.point_m == b.uncertainty.point_m);
  CHECK(a.timing_ms == b.timing_ms);
  CHECK(a.frame_indices == b.frame_indices);
  REQUIRE(a.masks.size() == b.masks.size());
  for (size_t k = 0; k < a.masks.size(); ++k) CHECK(test::same_mask(a.masks[k], b.masks[k]));
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

}  // namespace

TEST_CASE("result round trip with masks") {
  test::ScratchDir dir("res-masks");
  const io::EstimateResult written = sample_result(1, true);
  io::write_result(dir.path(), written);
  CHECK(std::filesystem::exists(dir / "masks/000007_part.png"));
  check_same_result(written, io::read_result(dir.path()));
}

TEST_CASE("result round trip without masks, prismatic") {
  test::ScratchDir dir("res-nomasks");
  io::EstimateResult written = sample_result(2, false);
  written.type = "prismatic";
  written.timing_ms.clear();
  io::write_result(dir.path(), written);
  CHECK_FALSE(std::filesystem::exists(dir / "masks"));
  check_same_result(written, io::read_result(dir.path()));
}

TEST_CASE("a failed result keeps status and message") {
  test::ScratchDir dir("res-fail");
  io::EstimateResult failed;
  failed.status = "no_hand";
  failed.message = "the hand was not detected in enough frames";
  failed.frame_indices = {0, 1};
  failed.timing_ms = {{"total", 3.5}};
  io::write_result(dir.path(), failed);
  const io::EstimateResult back = io::read_result(dir.path());
  check_same_result(failed, back);
  CHECK_FALSE(back.ok());
  const std::string json = io::read_file_text(dir / "result.json");
  CHECK_THAT(json, Contains("\"status\": \"no_hand\"") && !Contains("\"type\""));
}

TEST_CASE("masks are written as 0 / 255") {
  test::ScratchDir dir("res-binary");
  io::EstimateResult result = sample_result(3, true);
  result.masks[1].values.assign(result.masks[1].values.size(), 1);
  io::write_result(dir.path(), result);
  const io::EstimateResult back = io::read_result(dir.path());
  for (uint8_t value : back.masks[1].values) CHECK(value == 255);
}

TEST_CASE("a result without frame_indices reads its masks in index order") {
  test::ScratchDir dir("res-scan");
  io::write_result(dir.path(), sample_result(4, true));
  // As another writer would write it: the spec's members only.
  const std::string path = dir / "result.json";
  std::string text = io::read_file_text(path);
  const size_t at = text.find("\"frame_indices\"");
  REQUIRE(at != std::string::npos);
  const size_t end = text.find(']', at);
  text.erase(at, end - at + 1);
  // remove the comma the member left behind
  const size_t comma = text.rfind(',', at);
  text.erase(comma, 1);
  write_text(path, text);
  const io::EstimateResult back = io::read_result(dir.path());
  CHECK(back.frame_indices == std::vector<int>{0, 2, 3, 7});
  CHECK(back.masks.size() == 4);
}

TEST_CASE("writing over an older result replaces it entirely") {
  test::ScratchDir dir("res-replace");
  io::write_result(dir.path(), sample_result(5, true));
  io::EstimateResult newer = sample_result(6, true);
  newer.frame_indices = {1, 2};
  newer.states = {0.0, 0.5};
  newer.masks.resize(2);
  io::write_result(dir.path(), newer);
  check_same_result(newer, io::read_result(dir.path()));
  CHECK_FALSE(std::filesystem::exists(dir / "masks/000007_part.png"));
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir.path())) {
    CHECK_THAT(entry.path().string(), !Contains(".tmp-"));
  }
}

TEST_CASE("a result that cannot be written leaves no result.json") {
  test::ScratchDir dir("res-bad");
  io::write_result(dir.path(), sample_result(7, true));
  io::EstimateResult bad = sample_result(8, true);
  SECTION("non-finite number") {
    bad.states[2] = std::numeric_limits<double>::infinity();
    CHECK_THAT(test::io_error_of([&] { io::write_result(dir.path(), bad); }),
               Contains("result.json") && Contains("non-finite state"));
    // The JSON is checked before anything is touched: the old result is intact.
    check_same_result(sample_result(7, true), io::read_result(dir.path()));
  }
  SECTION("a mask of the wrong buffer size") {
    bad.masks[3].values.pop_back();
    CHECK_THAT(test::io_error_of([&] { io::write_result(dir.path(), bad); }),
               Contains("result.json") && Contains("mask of frame 000007 is 8x5 but its buffer holds 39 values"));
    check_same_result(sample_result(7, true), io::read_result(dir.path()));
  }
  SECTION("an interrupted write reads as incomplete") {
    std::filesystem::remove(dir / "result.json");  // what write_result does first
    CHECK_THAT(test::io_error_of([&] { io::read_result(dir.path()); }),
               Contains("result.json") && Contains("incomplete"));
  }
  SECTION("lengths that disagree") {
    bad.states.pop_back();
    CHECK_THAT(test::io_error_of([&] { io::write_result(dir.path(), bad); }),
               Contains("result has 3 states for 4 frame indices"));
    bad = sample_result(8, true);
    bad.masks.pop_back();
    CHECK_THAT(test::io_error_of([&] { io::write_result(dir.path(), bad); }),
               Contains("result has 3 masks for 4 frame indices"));
  }
  SECTION("an ok result without a type") {
    bad.type = "unknown";
    CHECK_THAT(test::io_error_of([&] { io::write_result(dir.path(), bad); }), Contains("needs type"));
  }
  SECTION("unwritable output folder") {
    write_text(dir / "a_file", "x");
    CHECK_THAT(test::io_error_of([&] { io::write_result(dir / "a_file/out", bad); }),
               Contains("a_file/out") && Contains("cannot create folder"));
  }
}

TEST_CASE("malformed result files are refused naming the file and the problem") {
  test::ScratchDir dir("res-read-bad");
  io::write_result(dir.path(), sample_result(9, true));
  const std::string path = dir / "result.json";
  const std::string original = io::read_file_text(path);
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string text = original;
    const size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
    write_text(path, text);
    return test::io_error_of([&] { io::read_result(dir.path()); });
  };
  CHECK_THAT(with("artseg-result/1", "artseg-result/0"), Contains("result.json") && Contains("unsupported format version"));
  CHECK_THAT(with("\"format\"", "\"fmt\""), Contains("missing format version"));
  CHECK_THAT(with("\"revolute\"", "\"twisty\""), Contains("type: must be"));
  CHECK_THAT(with("\"range\": [", "\"range\": [1, "), Contains("range: expected 2 numbers, got 3"));
  CHECK_THAT(with("\"status\": \"ok\"", "\"status\": 0"), Contains("status: expected a string, got number"));
  CHECK_THAT(with("\"status\": \"ok\"", "\"status\": \"fit_failed\""), Contains("message: missing"));
  CHECK_THAT(with("{", "["), Contains("not valid JSON"));
  write_text(path, original);
  std::filesystem::remove(dir / "masks/000003_part.png");
  CHECK_THAT(test::io_error_of([&] { io::read_result(dir.path()); }),
             Contains("000003_part.png") && Contains("mask is missing"));
  CHECK_THAT(test::io_error_of([&] { io::read_result(dir / "nope"); }), Contains("does not exist"));
}
