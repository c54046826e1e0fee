// An installed-artseg consumer in C++17, built with find_package(artseg) against the
// static and the shared library. Exit 0 on success.
#include <artseg/artseg.h>

#include <cstdio>
#include <string>

namespace {

int fail(const std::string& what) {
  std::fprintf(stderr, "consumer (C++): %s\n", what.c_str());
  return 1;
}

}  // namespace

int main() {
  const std::string expected = std::to_string(ARTSEG_VERSION_MAJOR) + "." +
                               std::to_string(ARTSEG_VERSION_MINOR) + "." +
                               std::to_string(ARTSEG_VERSION_PATCH);
  if (artseg_version() != expected) return fail("artseg_version() differs from the header");

  artseg_config_t config{};
  artseg_config_default(&config);
  char message[128] = {};
  if (artseg_config_validate(&config, message, sizeof message) != ARTSEG_OK) return fail(message);
  if (artseg_config_validate(nullptr, message, sizeof message) != ARTSEG_ERR_NULL_ARGUMENT) {
    return fail("artseg_config_validate(NULL) is not ARTSEG_ERR_NULL_ARGUMENT");
  }
  if (std::string(artseg_joint_type_name(ARTSEG_JOINT_REVOLUTE)) != "revolute") {
    return fail("artseg_joint_type_name(ARTSEG_JOINT_REVOLUTE)");
  }
  std::printf("consumer (C++): artseg %s\n", artseg_version());
  return 0;
}
