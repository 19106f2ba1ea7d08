/* fuzz_cli.c - libFuzzer harness of the sqwell command line.
 *
 * The input is split at NUL and newline bytes into at most 15 arguments
 * and handed to the tool's main() (compiled as sqwell_cli_main).  Any
 * crash, sanitizer report or leak is a finding; so is an exit status
 * outside 0..3.  Runs that would only take long (flow/evolve with large
 * --n, --points or --tmax) are skipped: their parsing is the same. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int sqwell_cli_main(int argc, char **argv);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size > 512) return 0;
  char buf[520];
  memcpy(buf, data, size);
  buf[size] = '\0';
  char *argv[17] = {"sqwell"};
  int argc = 1;
  char *p = buf, *end = buf + size;
  while (p < end && argc < 16) {
    argv[argc++] = p;
    while (p < end && *p && *p != '\n') p++;
    *p++ = '\0';
  }
  argv[argc] = NULL;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (strncmp(a, "--n", 3) == 0 || strncmp(a, "--points", 8) == 0 ||
        strncmp(a, "--tmax", 6) == 0) {
      const char *v = strchr(a, '=') ? strchr(a, '=') + 1 : (i + 1 < argc ? argv[i + 1] : "");
      if (strtod(v, NULL) > 1000 || strtod(v, NULL) != strtod(v, NULL)) return 0;
    }
  }
  int rc = sqwell_cli_main(argc, argv);
  if (rc < 0 || rc > 3) abort();
  return 0;
}
