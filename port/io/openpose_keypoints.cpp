#include "io/openpose_keypoints.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/json_fields.hpp"

namespace artseg::io {
namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

float keypoint_value(const Json& value, const JsonPlace& place) {
  if (value.is_string()) {
    const std::string text = lower(value.get<std::string>());
    if (text == "nan" || text == "-nan" || text == "+nan") place.fail("NaN in keypoints (\"" + value.get<std::string>() + "\")");
    place.fail("non-numeric keypoint value: the string \"" + value.get<std::string>() + "\"");
  }
  if (!value.is_number()) place.fail("non-numeric keypoint value: " + json_type_name(value));
  const double number = value.get<double>();
  if (std::isnan(number)) place.fail("NaN in keypoints");
  if (!std::isfinite(number) || std::fabs(number) > 3.0e38) place.fail("keypoint value is not finite");
  return static_cast<float>(number);
}

std::optional<HandKeypoints> parse_hand(const Json& person, const char* key, const JsonPlace& place) {
  const Json* found = find_member(person, key, place);
  if (found == nullptr || found->is_null()) return std::nullopt;
  const JsonPlace here = place.member(key);
  if (!found->is_array()) here.fail("expected an array, got " + json_type_name(*found));
  if (found->empty()) return std::nullopt;
  if (found->size() != kHandKeypointValues) {
    here.fail("keypoint array has " + std::to_string(found->size()) + " values, expected " +
              std::to_string(kHandKeypointValues) + " (21 points x, y, confidence)");
  }
  HandKeypoints hand;
  for (size_t k = 0; k < kHandKeypointValues; ++k) hand.uvc[k] = keypoint_value((*found)[k], here.element(k));
  return hand;
}

Json hand_json(const std::optional<HandKeypoints>& hand, const std::string& source) {
  Json values = Json::array();
  if (hand) {
    for (float value : hand->uvc) {
      values.push_back(require_finite_for_writing(static_cast<double>(value), source, "keypoint value"));
    }
  }
  return values;
}

}  // namespace

std::vector<PersonKeypoints> parse_openpose_keypoints(const std::string& text,
                                                      const std::string& source) {
  const Json root = parse_json_text(text, source);
  const JsonPlace top{source, ""};
  const Json& people = require_member(root, "people", top);
  const JsonPlace people_place = top.member("people");
  if (!people.is_array()) people_place.fail("expected an array, got " + json_type_name(people));
  std::vector<PersonKeypoints> result;
  result.reserve(people.size());
  for (size_t p = 0; p < people.size(); ++p) {
    const JsonPlace person_place = people_place.element(p);
    PersonKeypoints person;
    person.left = parse_hand(people[p], kOpenPoseHandLeftKey, person_place);
    person.right = parse_hand(people[p], kOpenPoseHandRightKey, person_place);
    result.push_back(person);
  }
  return result;
}

std::vector<PersonKeypoints> read_openpose_keypoints(const std::string& path) {
  return parse_openpose_keypoints(read_file_text(path), path);
}

std::string format_openpose_keypoints(const std::vector<PersonKeypoints>& people,
                                      const std::string& source) {
  Json root;
  root["version"] = 1.3;
  root["people"] = Json::array();
  for (const PersonKeypoints& person : people) {
    Json entry;
    entry["person_id"] = Json::array({-1});
    entry["pose_keypoints_2d"] = Json::array();
    entry[kOpenPoseHandLeftKey] = hand_json(person.left, source);
    entry[kOpenPoseHandRightKey] = hand_json(person.right, source);
    root["people"].push_back(entry);
  }
  return root.dump() + "\n";
}

const HandKeypoints* choose_hand(const std::vector<PersonKeypoints>& people, const std::string& hand) {
  if (hand != "right" && hand != "left") {
    throw std::invalid_argument("choose_hand: hand must be \"right\" or \"left\", got \"" + hand + "\"");
  }
  const HandKeypoints* best = nullptr;
  float best_confidence = 0.0f;
  for (const PersonKeypoints& person : people) {
    const std::optional<HandKeypoints>& candidate = hand == "right" ? person.right : person.left;
    if (!candidate) continue;
    const float confidence = candidate->total_confidence();
    if (confidence > best_confidence) {
      best_confidence = confidence;
      best = &*candidate;
    }
  }
  return best;
}

const HandKeypoints* choose_hand(const Frame& frame, const std::string& hand) {
  return choose_hand(frame.people, hand);
}

}  // namespace artseg::io
