/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bench_prof.c - one timed sqw_md_advance, for profiles and interleaved
 * before/after pairs of the engine (docs/performance.md, "Third pass").
 *
 *   bench_prof hs|paper CELLS PHI WARM SPAN [CELL_WIDTH]
 *
 * hs: elastic hard spheres at rest (T0 = 1, periodic; the rows of make
 * bench-peer); paper: the paper's system (e = 0.99, lambda = 1.5,
 * Lees-Edwards, gammadot = 0.1, the Bagnold T0; the rows of make bench-md).
 * Runs to WARM, then times the advance to WARM + SPAN (process CPU time) in
 * the function timed_advance, so that
 *   valgrind --tool=callgrind --collect-atstart=no --toggle-collect=timed_advance
 * counts the instructions of that span alone.  Prints N, the pair events,
 * all events, crossings, stale predictions, CPU seconds and pair events per
 * CPU second.  Built by hand (not by make, not a test):
 *   cc -std=c11 -D_XOPEN_SOURCE=700 -O2 -g -Iinclude -o build/bench/bench_prof \
 *      bench/bench_prof.c build/libsqwell.a $(pkg-config --libs gsl) -lm -pthread */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sqwell_md.h"

static double cpu(void) {
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* not inlined: callgrind's --toggle-collect names it */
__attribute__((noinline)) static int timed_advance(sqw_md *md, double t, sqw_error *err) {
  return sqw_md_advance(md, t, UINT64_MAX, err);
}

int main(int argc, char **argv) {
  if (argc < 6 || (strcmp(argv[1], "hs") && strcmp(argv[1], "paper"))) {
    fprintf(stderr, "usage: bench_prof hs|paper CELLS PHI WARM SPAN [CELL_WIDTH]\n");
    return 2;
  }
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = atoi(argv[2]), p.phi = atof(argv[3]);
  double warm = atof(argv[4]), span = atof(argv[5]);
  if (argc > 6) p.cell_width = atof(argv[6]);
  if (!strcmp(argv[1], "hs")) {
    p.eps = 0, p.e = 1, p.gammadot = 0, p.T0 = 1;
    p.boundary = SQW_MD_PERIODIC;
  }
  sqw_md *md = NULL;
  sqw_error err = {0};
  sqw_md_info a, f;
  if (sqw_md_new(&p, &md, &err) || sqw_md_advance(md, warm, UINT64_MAX, &err)) {
    fprintf(stderr, "bench_prof: %s\n", err.message);
    sqw_md_free(md);
    return 1;
  }
  sqw_md_info_get(md, &a, NULL);
  double c0 = cpu();
  int st = timed_advance(md, warm + span, &err);
  double dt = cpu() - c0;
  sqw_md_info_get(md, &f, NULL);
  sqw_md_free(md);
  if (st) {
    fprintf(stderr, "bench_prof: %s\n", err.message);
    return 1;
  }
  unsigned long long d[SQW_MD_EV_KINDS], pairs, all = 0;
  for (int k = 0; k < SQW_MD_EV_KINDS; k++) all += d[k] = f.events[k] - a.events[k];
  pairs = d[SQW_MD_EV_CORE] + d[SQW_MD_EV_ENTRY] + d[SQW_MD_EV_ESCAPE] + d[SQW_MD_EV_BOUNCE];
  printf("%zu pairs %llu all %llu cell %llu stale %llu cpu %.4f pair/s %.4g\n", f.n, pairs, all,
         d[SQW_MD_EV_CELL], d[SQW_MD_EV_STALE], dt, dt > 0 ? (double)pairs / dt : 0);
  return 0;
}
