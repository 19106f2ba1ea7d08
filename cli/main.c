/* SPDX-License-Identifier: GPL-3.0-or-later */
/* main.c - the sqwell tool's entry point (sqwell.c does the work, so that
 * the fuzz harness can run it with its own models). */
#include "cli.h"

int main(int argc, char **argv) {
  static const cli_models library = {.create = sqw_model_new, .release = sqw_model_free};
  return sqwell_main(argc, argv, &library);
}
