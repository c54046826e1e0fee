// The evaluator from (recording, result) on disk: a result equal to the ground
// truth scores perfectly; known perturbations read back as themselves; failed
// results are failed rows; missing truth or malformed results are errors.
#include <cmath>
#include <filesystem>

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include "eval/evaluate.hpp"
#include "io/recording_writer.hpp"
#include "io/result.hpp"
#include "port/port_test_support.hpp"

using namespace artseg;
using Catch::Matchers::Contains;

namespace {

constexpr int kWidth = 40;
constexpr int kHeight = 30;
constexpr double kPi = 3.14159265358979323846;

// A rectangle of part pixels that grows with the frame: (4 + 4 k) x 5 px, so
// frames 0 and 1 (20 and 40 px) are below the IoU threshold of 50 px and left out.
io::MaskImage part_mask(int frame) {
  io::MaskImage mask;
  mask.width = kWidth;
  mask.height = kHeight;
  mask.values.assign(static_cast<size_t>(kWidth * kHeight), 0);
  const int w = 4 + 4 * frame;
  for (int v = 5; v < 10; ++v) {
    for (int u = 2; u < 2 + w && u < kWidth; ++u) mask.values[static_cast<size_t>(v * kWidth + u)] = 255;
  }
  return mask;
}

io::Recording small_recording(const io::GroundTruth& truth, bool with_truth) {
  io::Recording r;
  r.camera.width = kWidth;
  r.camera.height = kHeight;
  r.camera.fx = r.camera.fy = 30.0;
  r.camera.cx = 19.5;
  r.camera.cy = 14.5;
  r.background_depth.width = kWidth;
  r.background_depth.height = kHeight;
  r.background_depth.counts.assign(static_cast<size_t>(kWidth * kHeight), 2000);
  for (int k = 0; k < static_cast<int>(truth.states.size()); ++k) {
    io::Frame f;
    f.index = 2 * k;  // a gap between every two frames
    f.depth = r.background_depth;
    f.part_mask = part_mask(k);
    r.frames.push_back(f);
  }
  if (with_truth) r.ground_truth = truth;
  return r;
}

io::GroundTruth door_truth() {
  io::GroundTruth t;
  t.type = "revolute";
  t.direction = {0.0, -1.0, 0.0};
  t.point = {0.31, 0.0, 1.92};
  t.states = {0.0, 0.1, 0.3, 0.6, 0.9};
  t.state_unit = "rad";
  return t;
}

io::GroundTruth drawer_truth() {
  io::GroundTruth t;
  t.type = "prismatic";
  t.direction = {0.0, 0.0, -1.0};
  t.point = {0.0, 0.1, 1.5};
  t.states = {0.0, 0.05, 0.1, 0.2, 0.25};
  t.state_unit = "m";
  return t;
}

// The result a perfect estimator would write.
io::EstimateResult perfect_result(const io::Recording& recording, const io::GroundTruth& truth) {
  io::EstimateResult r;
  r.type = truth.type;
  r.axis_direction = truth.direction;
  r.axis_point = truth.point;
  r.states = truth.states;
  r.range = {truth.states.front(), truth.states.back()};
  for (const io::Frame& f : recording.frames) {
    r.frame_indices.push_back(f.index);
    r.frames_used.push_back(f.index);
    r.masks.push_back(*f.part_mask);
  }
  r.timing_ms["total"] = 12.5;
  return r;
}

struct Fixture {
  test::ScratchDir dir{"eval"};
  io::GroundTruth truth;
  io::Recording recording;
  std::string recording_dir = dir / "recording";
  std::string result_dir = dir / "result";
  explicit Fixture(io::GroundTruth t, bool with_truth = true) : truth(std::move(t)) {
    recording = small_recording(truth, with_truth);
    io::write_recording(recording_dir, recording);
  }
  eval::Evaluation run(const io::EstimateResult& result) {
    io::write_result(result_dir, result);
    return eval::evaluate_result_dir(recording_dir, result_dir);
  }
};

Vec3 to_vec(const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); }
std::array<double, 3> to_array(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

TEST_CASE("a revolute result equal to the ground truth scores perfectly") {
  Fixture f(door_truth());
  const eval::Evaluation e = f.run(perfect_result(f.recording, f.truth));
  CHECK(e.ok());
  CHECK(e.type_correct);
  CHECK(e.estimate_type == "revolute");
  REQUIRE(e.axis_direction_error_deg.has_value());
  CHECK(*e.axis_direction_error_deg == 0.0);
  REQUIRE(e.axis_point_error_m.has_value());
  CHECK(*e.axis_point_error_m == 0.0);
  CHECK(*e.axis_line_distance_m == 0.0);
  REQUIRE(e.state_error.has_value());
  CHECK(*e.state_error == 0.0);
  REQUIRE(e.mask_iou.has_value());
  CHECK(*e.mask_iou == 1.0);
  CHECK(e.iou_frames == 3);  // frames 0 and 1 have < 50 part px
  CHECK(e.frame_count == 5);
  REQUIRE(e.runtime_ms.has_value());
  CHECK(*e.runtime_ms == 12.5);
}

TEST_CASE("a prismatic result equal to the ground truth scores perfectly, with no axis position") {
  Fixture f(drawer_truth());
  const eval::Evaluation e = f.run(perfect_result(f.recording, f.truth));
  CHECK(e.type_correct);
  CHECK(*e.axis_direction_error_deg == 0.0);
  CHECK_FALSE(e.axis_point_error_m.has_value());
  CHECK(*e.state_error == 0.0);
  CHECK(*e.mask_iou == 1.0);
}

TEST_CASE("a 5 degree tilt reads 5 degrees and a 2 cm axis shift reads 2 cm") {
  Fixture f(door_truth());
  io::EstimateResult tilted = perfect_result(f.recording, f.truth);
  // Tilt about the x axis through the true axis point: the point stays on the line.
  tilted.axis_direction = to_array(Eigen::AngleAxisd(5.0 * kPi / 180.0, Vec3::UnitX()) * to_vec(f.truth.direction));
  eval::Evaluation e = f.run(tilted);
  CHECK(*e.axis_direction_error_deg == Approx(5.0).epsilon(1e-9));
  CHECK(*e.axis_point_error_m == Approx(0.0).margin(1e-12));

  io::EstimateResult shifted = perfect_result(f.recording, f.truth);
  shifted.axis_point = to_array(to_vec(f.truth.point) + Vec3(0.02, 0.5, 0.0));  // 2 cm across, 50 cm along
  e = f.run(shifted);
  CHECK(*e.axis_direction_error_deg == Approx(0.0).margin(1e-12));
  CHECK(*e.axis_point_error_m == Approx(0.02).epsilon(1e-9));
  CHECK(*e.axis_line_distance_m == Approx(0.02).epsilon(1e-9));
}

TEST_CASE("states 1 cm too far read 1 cm; a flipped direction with flipped states is still perfect") {
  Fixture f(drawer_truth());
  io::EstimateResult off = perfect_result(f.recording, f.truth);
  for (double& s : off.states) s += 0.01;
  eval::Evaluation e = f.run(off);
  CHECK(*e.state_error == Approx(0.01).epsilon(1e-9));
  CHECK(*e.state_error_display() == Approx(1.0).epsilon(1e-9));  // cm

  io::EstimateResult flipped = perfect_result(f.recording, f.truth);
  for (double& d : flipped.axis_direction) d = -d;
  for (double& s : flipped.states) s = -s;
  e = f.run(flipped);
  CHECK(*e.axis_direction_error_deg == 0.0);
  CHECK(*e.state_error == Approx(0.0).margin(1e-15));
}

TEST_CASE("revolute state errors are reported in rad and degrees") {
  Fixture f(door_truth());
  io::EstimateResult off = perfect_result(f.recording, f.truth);
  for (double& s : off.states) s -= 2.0 * kPi / 180.0;
  const eval::Evaluation e = f.run(off);
  CHECK(*e.state_error == Approx(2.0 * kPi / 180.0).epsilon(1e-9));
  CHECK(*e.state_error_display() == Approx(2.0).epsilon(1e-9));
  CHECK_THAT(eval::format_evaluation_text(e), Contains("(2.00 deg)"));
  CHECK(eval::evaluation_json(e)["state_error_deg"].get<double>() == Approx(2.0).epsilon(1e-9));
}

TEST_CASE("mask IoU: half of every part mask missed reads 0.5 on average") {
  Fixture f(drawer_truth());
  io::EstimateResult r = perfect_result(f.recording, f.truth);
  // Oracle: per frame |A n B| / |A u B| counted here by hand on the same masks.
  double expected_sum = 0.0;
  size_t frames = 0;
  for (size_t k = 0; k < r.masks.size(); ++k) {
    std::vector<uint8_t>& m = r.masks[k].values;
    size_t truth_px = 0, kept_px = 0;
    for (size_t p = 0; p < m.size(); ++p) {
      if (m[p] == 0) continue;
      ++truth_px;
      if (p % 2 == 0) {
        ++kept_px;
      } else {
        m[p] = 0;
      }
    }
    if (truth_px < eval::kMinPartPixelsForIou) continue;
    expected_sum += static_cast<double>(kept_px) / static_cast<double>(truth_px);
    ++frames;
  }
  const eval::Evaluation e = f.run(r);
  CHECK(e.iou_frames == frames);
  CHECK(*e.mask_iou == Approx(expected_sum / static_cast<double>(frames)).epsilon(1e-12));
  CHECK(*e.mask_iou == Approx(0.5).margin(0.05));
}

TEST_CASE("a wrong joint type is a row with type incorrect and no state error") {
  Fixture f(door_truth());
  io::EstimateResult r = perfect_result(f.recording, f.truth);
  r.type = "prismatic";
  const eval::Evaluation e = f.run(r);
  CHECK(e.ok());
  CHECK_FALSE(e.type_correct);
  CHECK_FALSE(e.state_error.has_value());
  CHECK_FALSE(e.axis_point_error_m.has_value());
  CHECK_THAT(eval::format_evaluation_text(e), Contains("INCORRECT"));
}

TEST_CASE("a failed result is a failed row, not an error") {
  Fixture f(door_truth());
  io::EstimateResult r;
  r.status = "degenerate_motion";
  r.message = "the hand moved less than 5 cm";
  const eval::Evaluation e = f.run(r);
  CHECK(e.status == "degenerate_motion");
  CHECK_FALSE(e.type_correct);
  CHECK_FALSE(e.axis_direction_error_deg.has_value());
  CHECK_FALSE(e.state_error.has_value());
  CHECK_FALSE(e.mask_iou.has_value());
  const nlohmann::json j = eval::evaluation_json(e);
  CHECK(j["status"] == "degenerate_motion");
  CHECK(j["type_correct"] == false);
  CHECK(j["axis_direction_error_deg"].is_null());
}

TEST_CASE("no ground truth, a missing result or a result that does not fit the recording are errors") {
  {
    Fixture f(door_truth(), false);
    io::write_result(f.result_dir, perfect_result(f.recording, f.truth));
    CHECK_THAT(test::io_error_of([&] { eval::evaluate_result_dir(f.recording_dir, f.result_dir); }),
               Contains("ground_truth.json"));
  }
  Fixture f(door_truth());
  CHECK_THAT(test::io_error_of([&] { eval::evaluate_result_dir(f.recording_dir, f.dir / "nowhere"); }),
             Contains("nowhere"));
  io::EstimateResult short_result = perfect_result(f.recording, f.truth);
  short_result.states.pop_back();
  short_result.frame_indices.pop_back();
  short_result.masks.pop_back();
  io::write_result(f.result_dir, short_result);
  CHECK_THAT(test::io_error_of([&] { eval::evaluate_result_dir(f.recording_dir, f.result_dir); }),
             Contains("4 states, the recording 5 frames"));
  io::EstimateResult wrong_size = perfect_result(f.recording, f.truth);
  wrong_size.masks[2].width = 10;
  wrong_size.masks[2].height = 10;
  wrong_size.masks[2].values.assign(100, 255);
  io::write_result(f.result_dir, wrong_size);
  CHECK_THAT(test::io_error_of([&] { eval::evaluate_result_dir(f.recording_dir, f.result_dir); }),
             Contains("10x10"));
}

TEST_CASE("a result without masks has no IoU; the other figures stay") {
  Fixture f(drawer_truth());
  io::EstimateResult r = perfect_result(f.recording, f.truth);
  r.masks.clear();
  const eval::Evaluation e = f.run(r);
  CHECK_FALSE(e.mask_iou.has_value());
  CHECK(*e.state_error == 0.0);
}
