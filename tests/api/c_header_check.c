/* The public header as a C99 program sees it. */
#include "artseg/artseg.h"

#include <stdio.h>
#include <string.h>

int main(void) {
  artseg_config_t config;
  char message[128];
  artseg_config_default(&config);
  if (artseg_config_validate(&config, message, sizeof message) != ARTSEG_OK) {
    fprintf(stderr, "default config invalid: %s\n", message);
    return 1;
  }
  if (strcmp(artseg_status_name(ARTSEG_OK), "ok") != 0) return 1;
  if (strlen(artseg_version()) < 5) return 1;
  /* C callers may pass any int: out-of-range codes get a placeholder. */
  if (strcmp(artseg_status_name((artseg_status)-1), "unknown_status") != 0) return 1;
  printf("artseg %s from C99\n", artseg_version());
  return 0;
}
