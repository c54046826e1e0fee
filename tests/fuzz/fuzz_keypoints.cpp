// libFuzzer target: the OpenPose keypoint parser (one *_keypoints.json text).
// Contract (port/io/openpose_keypoints.hpp): accepted (every value finite, 63
// per hand) or an IoError; a parsed file formats and parses back to the same.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "io/io_error.hpp"
#include "io/openpose_keypoints.hpp"

namespace {

using artseg::io::HandKeypoints;
using artseg::io::PersonKeypoints;

void check_hand(const std::optional<HandKeypoints>& hand) {
  if (!hand) return;
  for (float v : hand->uvc) {
    if (!std::isfinite(v)) std::abort();
  }
}

bool same(const std::optional<HandKeypoints>& a, const std::optional<HandKeypoints>& b) {
  return a.has_value() == b.has_value() && (!a || a->uvc == b->uvc);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<PersonKeypoints> people;
  try {
    people = artseg::io::parse_openpose_keypoints(text, "k.json");
  } catch (const artseg::io::IoError&) {
    return 0;  // refused, naming the source
  }
  for (const PersonKeypoints& p : people) {
    check_hand(p.left);
    check_hand(p.right);
  }
  artseg::io::choose_hand(people, "right");
  artseg::io::choose_hand(people, "left");
  // Round trip: what we write, we read back bit for bit.
  const std::vector<PersonKeypoints> again =
      artseg::io::parse_openpose_keypoints(artseg::io::format_openpose_keypoints(people), "again");
  if (again.size() != people.size()) std::abort();
  for (size_t k = 0; k < people.size(); ++k) {
    if (!same(people[k].left, again[k].left) || !same(people[k].right, again[k].right)) std::abort();
  }
  return 0;
}
