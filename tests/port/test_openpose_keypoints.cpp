// OpenPose --write_json keypoint files of every shape OpenPose writes, and the
// malformed ones the parser must refuse.
#include <limits>
#include <string>

#include <catch2/catch.hpp>

#include "io/openpose_keypoints.hpp"
#include "port_test_support.hpp"

using namespace artseg;
using Catch::Matchers::Contains;

namespace {

// 21 points: x = 10 + k, y = 20 + k, confidence c (all zeros when c = 0).
std::string hand_array(double confidence, double offset = 0.0) {
  std::string text = "[";
  for (int k = 0; k < io::kHandKeypointCount; ++k) {
    if (k > 0) text += ",";
    const double x = confidence == 0.0 ? 0.0 : 10.0 + k + offset;
    const double y = confidence == 0.0 ? 0.0 : 20.0 + k + offset;
    text += std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(confidence);
  }
  return text + "]";
}

// What OpenPose 1.7 writes with --hand (pose and face members included).
std::string openpose_person(const std::string& left, const std::string& right) {
  return "{\"person_id\":[-1],\"pose_keypoints_2d\":[320.5,200.1,0.9,330.2,240.0,0.8],"
         "\"face_keypoints_2d\":[],\"hand_left_keypoints_2d\":" + left +
         ",\"hand_right_keypoints_2d\":" + right +
         ",\"pose_keypoints_3d\":[],\"face_keypoints_3d\":[],\"hand_left_keypoints_3d\":[],"
         "\"hand_right_keypoints_3d\":[]}";
}

std::string file_with(const std::string& people) { return "{\"version\":1.3,\"people\":[" + people + "]}"; }

}  // namespace

TEST_CASE("OpenPose: nobody detected") {
  const auto people = io::parse_openpose_keypoints("{\"version\":1.3,\"people\":[]}", "k.json");
  CHECK(people.empty());
  CHECK(io::choose_hand(people, "right") == nullptr);
}

TEST_CASE("OpenPose: one person with both hands, extra members ignored") {
  const auto people = io::parse_openpose_keypoints(
      file_with(openpose_person(hand_array(0.5), hand_array(0.75, 100.0))), "k.json");
  REQUIRE(people.size() == 1);
  REQUIRE(people[0].left.has_value());
  REQUIRE(people[0].right.has_value());
  CHECK(people[0].right->uvc[0] == 110.0f);
  CHECK(people[0].right->uvc[1] == 120.0f);
  CHECK(people[0].right->uvc[2] == 0.75f);
  CHECK(people[0].right->uvc[60] == 130.0f);
  CHECK(people[0].right->total_confidence() == Approx(21 * 0.75));
  const io::HandKeypoints* right = io::choose_hand(people, "right");
  REQUIRE(right != nullptr);
  CHECK(right == &*people[0].right);
  CHECK(io::choose_hand(people, "left") == &*people[0].left);
}

TEST_CASE("OpenPose: a hand array missing, null or empty is no hand") {
  const std::string text = file_with(
      "{\"person_id\":[-1],\"hand_right_keypoints_2d\":" + hand_array(0.5) + "},"
      "{\"hand_left_keypoints_2d\":null,\"hand_right_keypoints_2d\":[]}");
  const auto people = io::parse_openpose_keypoints(text, "k.json");
  REQUIRE(people.size() == 2);
  CHECK_FALSE(people[0].left.has_value());
  CHECK(people[0].right.has_value());
  CHECK_FALSE(people[1].left.has_value());
  CHECK_FALSE(people[1].right.has_value());
  CHECK(io::choose_hand(people, "left") == nullptr);
  CHECK(io::choose_hand(people, "right") == &*people[0].right);
}

TEST_CASE("OpenPose: an all-zero hand is kept but never chosen") {
  const auto people = io::parse_openpose_keypoints(file_with(openpose_person(hand_array(0.0), hand_array(0.0))), "k.json");
  REQUIRE(people.size() == 1);
  REQUIRE(people[0].right.has_value());
  CHECK(people[0].right->total_confidence() == 0.0f);
  CHECK(io::choose_hand(people, "right") == nullptr);
  CHECK(io::choose_hand(people, "left") == nullptr);
}

TEST_CASE("OpenPose: of several people the one with the most confident chosen hand") {
  const std::string text = file_with(openpose_person(hand_array(0.9), hand_array(0.2)) + "," +
                                     openpose_person(hand_array(0.1), hand_array(0.6)) + "," +
                                     openpose_person(hand_array(0.0), hand_array(0.4)));
  const auto people = io::parse_openpose_keypoints(text, "k.json");
  REQUIRE(people.size() == 3);
  // Oracle: the arg-max of the summed confidences, computed here by hand.
  CHECK(io::choose_hand(people, "right") == &*people[1].right);
  CHECK(io::choose_hand(people, "left") == &*people[0].left);
  io::Frame frame;
  frame.people = people;
  CHECK(io::choose_hand(frame, "right") == &*frame.people[1].right);
  CHECK_THROWS_AS(io::choose_hand(people, "both"), std::invalid_argument);
}

TEST_CASE("OpenPose: format then parse gives the same hands") {
  std::mt19937_64 rng(5);
  std::vector<io::PersonKeypoints> people(3);
  people[0].right = test::random_hand(rng);
  people[1].left = test::random_hand(rng);
  people[1].right = test::random_hand(rng);
  const auto back = io::parse_openpose_keypoints(io::format_openpose_keypoints(people), "k.json");
  REQUIRE(back.size() == 3);
  for (size_t p = 0; p < 3; ++p) {
    CHECK(test::same_optional(people[p].left, back[p].left, test::same_hand));
    CHECK(test::same_optional(people[p].right, back[p].right, test::same_hand));
  }
}

TEST_CASE("OpenPose: malformed keypoint files name the file and the problem") {
  const std::string src = "frames/000007_keypoints.json";
  const auto error = [&](const std::string& text) {
    return test::io_error_of([&] { io::parse_openpose_keypoints(text, src); });
  };
  CHECK_THAT(error("{\"people\": [{\"hand_right_keypoints_2d\": [1, 2, 3]}]}"),
             Contains(src) && Contains("people[0].hand_right_keypoints_2d") &&
                 Contains("has 3 values, expected 63"));
  std::string long_array = hand_array(0.5);
  long_array.insert(long_array.size() - 1, ",1");
  CHECK_THAT(error(file_with(openpose_person("[]", long_array))), Contains("has 64 values, expected 63"));
  std::string text = file_with(openpose_person("[]", hand_array(0.5)));
  text.replace(text.find("10.000000"), 9, "\"abc\"");
  CHECK_THAT(error(text), Contains(src) && Contains("hand_right_keypoints_2d[0]") &&
                              Contains("non-numeric keypoint value: the string \"abc\""));
  text = file_with(openpose_person("[]", hand_array(0.5)));
  text.replace(text.find("0.500000"), 8, "\"NaN\"");
  CHECK_THAT(error(text), Contains(src) && Contains("hand_right_keypoints_2d[2]") && Contains("NaN in keypoints"));
  text = file_with(openpose_person("[]", hand_array(0.5)));
  text.replace(text.find("0.500000"), 8, "null");
  CHECK_THAT(error(text), Contains("non-numeric keypoint value: null"));
  text = file_with(openpose_person("[]", hand_array(0.5)));
  text.replace(text.find("0.500000"), 8, "NaN");  // not JSON at all
  CHECK_THAT(error(text), Contains(src) && Contains("not valid JSON"));
  text = file_with(openpose_person("[]", hand_array(0.5)));
  text.replace(text.find("0.500000"), 8, "1e999");  // overflows a double
  CHECK_THAT(error(text), Contains(src) && Contains("number overflow"));
  CHECK_THAT(error("{\"version\": 1.3}"), Contains(src) && Contains("people: missing required member"));
  CHECK_THAT(error("{\"people\": {}}"), Contains("people: expected an array, got object"));
  CHECK_THAT(error("[]"), Contains("top level: expected an object, got array"));
  CHECK_THAT(error("{\"people\": [{\"hand_left_keypoints_2d\": \"none\"}]}"),
             Contains("hand_left_keypoints_2d: expected an array, got string"));
  CHECK_THAT(error("{\"people\": [7]}"), Contains("people[0]: expected an object, got number"));
  CHECK_THAT(error(""), Contains(src) && Contains("not valid JSON"));
}

TEST_CASE("OpenPose: NaN keypoints are refused when writing") {
  std::vector<io::PersonKeypoints> people(1);
  people[0].left = io::HandKeypoints{};
  people[0].left->uvc[5] = std::numeric_limits<float>::quiet_NaN();
  CHECK_THAT(test::io_error_of([&] { io::format_openpose_keypoints(people, "frames/000001_keypoints.json"); }),
             Contains("frames/000001_keypoints.json") && Contains("non-finite keypoint value"));
}

TEST_CASE("OpenPose: a missing file is an IoError naming it") {
  CHECK_THAT(test::io_error_of([] { io::read_openpose_keypoints("/nonexistent/000000_keypoints.json"); }),
             Contains("/nonexistent/000000_keypoints.json") && Contains("cannot open"));
}
