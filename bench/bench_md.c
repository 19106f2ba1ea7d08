/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bench_md.c - speed of the event-driven engine on the paper's system
 * (e = 0.99, lambda = 1.5, phi = 0.01, Lees-Edwards, gammadot* = 0.1,
 * started at the Bagnold temperature T* = 68, next to the steady T* ~ 66):
 * simulated t0 per CPU second, pair events and all events (cell crossings
 * included) per CPU second, CPU cost per particle and t0, memory per
 * particle; then the cell width (the main tuning knob) at N = 1372.
 * `make bench-md`.  Process CPU time: the machine is shared.  Not a test. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sqwell_md.h"

static double cpu(void) {
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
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
  sqw_md_get_info(md, &a, NULL);
  sqw_md_window_reset(md);
  double c0 = cpu();
  int st = sqw_md_advance(md, warm + span, UINT64_MAX, &err);
  double dt = cpu() - c0;
  sqw_md_get_info(md, &b, NULL);
  sqw_md_window w;
  sqw_md_get_window(md, &w, NULL);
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
  const int cells[3] = {7, 14, 28};
  const double span[3] = {quick ? 20 : 100, quick ? 2 : 10, quick ? 0.3 : 1.5};
  result r[3];
  printf("MD engine, e = 0.99, lambda = 1.5, phi = 0.01, Lees-Edwards, gammadot = 0.1, one thread\n");
  printf("%8s %8s %10s %12s %12s %16s %10s %8s\n", "N", "t0 span", "t0/s", "pair ev/s",
         "all ev/s", "ns/(particle t0)", "B/particle", "T");
  for (int i = 0; i < 3; i++) {
    if (measure(cells[i], 1, 2, span[i], &r[i])) return 1;
    printf("%8zu %8g %10.4g %12.4g %12.4g %16.4g %10.4g %8.4g\n", r[i].n, span[i], r[i].t0_per_s,
           r[i].pair_per_s, r[i].all_per_s, r[i].ns_per_particle_t0,
           (double)r[i].bytes / (double)r[i].n, r[i].T);
  }
  printf("cost per particle-time, N = %zu over N = %zu: %.3f (target <= 1.2)\n", r[2].n, r[0].n,
         r[2].ns_per_particle_t0 / r[0].ns_per_particle_t0);
  printf("targets at N = 1372: >= 60 t0/s (%s), >= 2.5e5 pair events/s (%s)\n",
         r[0].t0_per_s >= 60 ? "met" : "NOT met", r[0].pair_per_s >= 2.5e5 ? "met" : "NOT met");
  printf("\ncell width (x lambda) at N = 1372:\n%10s %10s %12s\n", "width", "t0/s", "all ev/s");
  const double widths[] = {1, 1.25, 1.5, 2, 3};
  for (size_t k = 0; k < sizeof widths / sizeof widths[0]; k++) {
    result q;
    if (measure(7, widths[k], 2, quick ? 20 : 60, &q)) return 1;
    printf("%10g %10.4g %12.4g\n", widths[k], q.t0_per_s, q.all_per_s);
  }
  return 0;
}
