/* SPDX-License-Identifier: GPL-3.0-or-later */
/* stop.c - SIGINT, SIGTERM and SIGHUP as a request to stop (cli.h).
 *
 * The handler only records the signal in a volatile sig_atomic_t (the one
 * piece of process state the tool has: a signal belongs to the process).
 * The commands that write files look at it between chunks of work (md:
 * after every sample; sweep: between tasks), remove their temporaries and
 * return EXIT_SIGNAL + the signal's number.  SA_RESETHAND: a second signal
 * takes the default action at once. */
#include <signal.h>
#include <string.h>

#include "cli.h"

static volatile sig_atomic_t stop_sig;

static const int stop_sigs[CLI_STOP_SIGNALS] = {SIGINT, SIGTERM, SIGHUP};

static void on_stop(int sig) { stop_sig = sig; }

void cli_stop_begin(cli_stop *s) {
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_stop;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND | SA_RESTART;
  stop_sig = 0;
  for (int i = 0; i < CLI_STOP_SIGNALS; i++) {
    /* a signal ignored when the tool started (nohup) stays ignored */
    sigaction(stop_sigs[i], NULL, &s->old[i]);
    s->set[i] = s->old[i].sa_handler != SIG_IGN && sigaction(stop_sigs[i], &sa, NULL) == 0;
  }
}

void cli_stop_end(const cli_stop *s) {
  for (int i = 0; i < CLI_STOP_SIGNALS; i++)
    if (s->set[i]) sigaction(stop_sigs[i], &s->old[i], NULL);
}

int cli_stopped(void) { return (int)stop_sig; }

const char *cli_stop_name(int sig) {
  return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : sig == SIGHUP ? "SIGHUP" : "a signal";
}
