#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "artseg/artseg.h"

TEST_CASE("every status has a distinct name and a sentence") {
  std::set<std::string> names;
  for (int s = 0; s < ARTSEG_STATUS_COUNT; ++s) {
    const auto status = static_cast<artseg_status>(s);
    const std::string name = artseg_status_name(status);
    const std::string sentence = artseg_status_string(status);
    CHECK_FALSE(name.empty());
    CHECK(sentence.size() > 5);
    CHECK(name.find(' ') == std::string::npos);
    names.insert(name);
  }
  CHECK(names.size() == static_cast<size_t>(ARTSEG_STATUS_COUNT));
  CHECK(std::string(artseg_status_name(ARTSEG_OK)) == "ok");
  CHECK(std::string(artseg_status_name(ARTSEG_ERR_DEGENERATE_MOTION)) == "degenerate_motion");
}

TEST_CASE("out-of-range status codes get a placeholder, not a crash") {
  CHECK(std::string(artseg_status_name(ARTSEG_STATUS_COUNT)) == "unknown_status");
  CHECK(std::string(artseg_status_string(ARTSEG_STATUS_COUNT)) == "unknown status code");
  CHECK(std::string(artseg_joint_type_name(static_cast<artseg_joint_type>(3))) == "unknown");
  CHECK(std::string(artseg_joint_type_name(ARTSEG_JOINT_REVOLUTE)) == "revolute");
}

TEST_CASE("version string comes from the header macros") {
  const std::string expected = std::to_string(ARTSEG_VERSION_MAJOR) + "." +
                               std::to_string(ARTSEG_VERSION_MINOR) + "." +
                               std::to_string(ARTSEG_VERSION_PATCH);
  CHECK(std::string(artseg_version()) == expected);
}
