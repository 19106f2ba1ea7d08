/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bench_md.c - speed of the event-driven engine on the paper's system
 * (e = 0.99, lambda = 1.5, phi = 0.01, Lees-Edwards, gammadot* = 0.1,
 * started at the Bagnold temperature T* = 68, next to the steady T* ~ 66):
 * simulated t0 per CPU second, pair events and all events (cell crossings
 * included) per CPU second, CPU cost per particle and t0, memory per
 * particle (the engine's count) and the peak RSS of the process, at
 * N = 1372, 10976, 87808, 702464 (and 1000188 with LARGE=1); then the cell
 * width (the main tuning knob) at N = 1372.  `make bench-md [LARGE=1]`.
 * Process CPU time: the machine is shared.  Not a test. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "sqwell_md.h"

static double cpu(void) {
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

/* Peak resident set of the process so far, MB (sizes run in increasing
 * order, so after each size it is that size's peak). */
static double peak_rss_mb(void) {
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return (double)ru.ru_maxrss / 1024;
}

typedef struct result {
  size_t n, bytes;
  double t0_per_s, pair_per_s, all_per_s, ns_per_particle_t0, T;
} result;

/* Relaxes for `warm` t0, then times `span` t0. */
static int measure(int cells, double cell_width, double warm, double span, result *r) {
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = cells;
  p.cell_width = cell_width;
  sqw_md *md = NULL;
  sqw_error err = {0};
  if (sqw_md_new(&p, &md, &err) || sqw_md_advance(md, warm, UINT64_MAX, &err)) {
    fprintf(stderr, "bench_md: %s\n", err.message);
    sqw_md_free(md);
    return 1;
  }
  sqw_md_info a, b;
  sqw_md_info_get(md, &a, NULL);
  sqw_md_window_reset(md);
  double c0 = cpu();
  int st = sqw_md_advance(md, warm + span, UINT64_MAX, &err);
  double dt = cpu() - c0;
  sqw_md_info_get(md, &b, NULL);
  sqw_md_window w;
  sqw_md_window_get(md, &w, NULL);
  sqw_md_free(md);
  if (st) {
    fprintf(stderr, "bench_md: %s\n", err.message);
    return 1;
  }
  double pair = 0, all = 0;
  for (int k = 0; k < SQW_MD_EV_STALE; k++) {
    double d = (double)(b.events[k] - a.events[k]);
    all += d;
    if (k <= SQW_MD_EV_BOUNCE) pair += d;
  }
  r->n = b.n;
  r->bytes = b.bytes;
  r->t0_per_s = span / dt;
  r->pair_per_s = pair / dt;
  r->all_per_s = all / dt;
  r->ns_per_particle_t0 = 1e9 * dt / (span * (double)b.n);
  r->T = w.T;
  return 0;
}

int main(int argc, char **argv) {
  int quick = argc > 1 && strcmp(argv[1], "--quick") == 0;
  const char *large = getenv("LARGE");
  int nsize = large && atoi(large) > 0 ? 5 : 4;
  const int cells[5] = {7, 14, 28, 56, 63};
  const double warm[5] = {2, 2, 1, 0.3, 0.3};
  const double span[5] = {quick ? 20 : 100, quick ? 2 : 10, quick ? 0.3 : 1.5, quick ? 0.05 : 0.2,
                          quick ? 0.05 : 0.15};
  result r[5];
  printf("MD engine, e = 0.99, lambda = 1.5, phi = 0.01, Lees-Edwards, gammadot = 0.1, one thread\n");
  printf("%8s %8s %10s %12s %12s %16s %10s %10s %8s\n", "N", "t0 span", "t0/s", "pair ev/s",
         "all ev/s", "ns/(particle t0)", "B/particle", "peak RSS MB", "T");
  for (int i = 0; i < nsize; i++) {
    if (measure(cells[i], 1, warm[i], span[i], &r[i])) return 1;
    printf("%8zu %8g %10.4g %12.4g %12.4g %16.4g %10.4g %10.1f %8.4g\n", r[i].n, span[i],
           r[i].t0_per_s, r[i].pair_per_s, r[i].all_per_s, r[i].ns_per_particle_t0,
           (double)r[i].bytes / (double)r[i].n, peak_rss_mb(), r[i].T);
    fflush(stdout);
  }
  for (int i = 2; i < nsize; i++)
    printf("pair events/s, N = %zu over N = %zu: %.3f (target >= 0.8)\n", r[i].n, r[0].n,
           r[i].pair_per_s / r[0].pair_per_s);
  if (nsize == 5)
    printf("bytes per particle at N = %zu: %.1f (target <= 300)\n", r[4].n,
           (double)r[4].bytes / (double)r[4].n);
  printf("\ncell width (x lambda) at N = 1372:\n%10s %10s %12s\n", "width", "t0/s", "all ev/s");
  const double widths[] = {1, 1.25, 1.5, 2, 3};
  for (size_t k = 0; k < sizeof widths / sizeof widths[0]; k++) {
    result q;
    if (measure(7, widths[k], 2, quick ? 10 : 30, &q)) return 1;
    printf("%10g %10.4g %12.4g\n", widths[k], q.t0_per_s, q.all_per_s);
  }
  return 0;
}
