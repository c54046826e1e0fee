/* An installed-artseg consumer in C99: built with find_package(artseg) against the
 * static and the shared library, and by hand with pkg-config. Exit 0 on success. */
#include <artseg/artseg.h>

#include <stdio.h>
#include <string.h>

static int fail(const char* what) {
  fprintf(stderr, "consumer (C): %s\n", what);
  return 1;
}

int main(void) {
  char expected[32];
  char message[128];
  artseg_config_t config;

  /* The library that was linked is the one the installed header describes. */
  snprintf(expected, sizeof expected, "%d.%d.%d", ARTSEG_VERSION_MAJOR, ARTSEG_VERSION_MINOR,
           ARTSEG_VERSION_PATCH);
  if (strcmp(artseg_version(), expected) != 0) return fail("artseg_version() differs from the header");

  artseg_config_default(&config);
  if (artseg_config_validate(&config, message, sizeof message) != ARTSEG_OK) return fail(message);

  config.ransac_iterations = 0;
  if (artseg_config_validate(&config, message, sizeof message) != ARTSEG_ERR_INVALID_CONFIG) {
    return fail("a config with ransac_iterations = 0 was accepted");
  }
  if (strstr(message, "ransac_iterations") == NULL) return fail("the message does not name the field");

  if (strcmp(artseg_status_name(ARTSEG_ERR_DEGENERATE_MOTION), "degenerate_motion") != 0) {
    return fail("artseg_status_name(ARTSEG_ERR_DEGENERATE_MOTION)");
  }
  printf("consumer (C): artseg %s\n", artseg_version());
  return 0;
}
