/* SPDX-License-Identifier: GPL-3.0-or-later */
/* main.c - the sqwell tool's entry point (sqwell.c does the work, so that
 * the fuzz harness can run it with its own models). */
#include <signal.h>

#include "cli.h"

int main(int argc, char **argv) {
  /* a write past `ulimit -f` or into a closed pipe is an error the
   * command reports (exit 3, its temporary files removed), not a signal
   * that kills it mid-file */
  signal(SIGXFSZ, SIG_IGN);
  signal(SIGPIPE, SIG_IGN);
  static const cli_models library = {.create = sqw_model_new, .release = sqw_model_free};
  return sqwell_main(argc, argv, &library);
}
