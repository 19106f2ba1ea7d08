/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_main.c - runs every suite; the last line is "N passed, M failed".
 * GSL's default error handler (abort) stays installed throughout: a
 * library path that let gsl_error fire would kill this process. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "harness.h"

int h_pass, h_fail;

long test_scaled(long n, long least) {
  const char *s = getenv("SQW_TEST_SCALE");
  double k = s ? atof(s) : 1;
  if (!(k >= 0.01 && k <= 1)) k = 1;
  long m = (long)(k * (double)n);
  return m > least ? m : least < n ? least : n;
}

sqw_params test_params(double e, double lambda, double phi,
                       sqw_nu12_convention nu12) {
  sqw_params p;
  sqw_params_default(&p);
  p.e = e;
  p.lambda = lambda;
  p.phi = phi;
  p.nu12 = nu12;
  return p;
}

sqw_model *test_model(double e, double lambda, double phi,
                      sqw_nu12_convention nu12, sqw_method method) {
  sqw_params p = test_params(e, lambda, phi, nu12);
  p.method = method;
  sqw_model *m = NULL;
  int st = sqw_model_new(&p, &m, NULL);
  CHECK(st == SQW_OK, "model e=%g lambda=%g phi=%g: status %d", e, lambda, phi, st);
  return m;
}

void suite_series(void); /* test_series.c */
void suite_md_sample(void), suite_md_ensemble(void), suite_md_calib(void); /* test_sample.c */

static const struct { const char *name; void (*run)(void); } suites[] = {
    {"geometry", suite_geometry},
    {"integrals", suite_integrals},
    {"rates", suite_rates},
    {"errors", suite_errors},
    {"error_fields", suite_error_fields},
    {"rheology", suite_rheology},
    {"fastpath", suite_fastpath},
    {"evolve", suite_evolve},
    {"transients", suite_transients},
    {"threads", suite_threads},
    {"extremes", suite_extremes},
    {"folds", suite_folds},
    {"abi", suite_abi},
    {"cluster", suite_cluster},
    {"cluster_theory", suite_cluster_theory},
    {"tables", suite_tables},
    {"fmt", suite_fmt},
    {"md", suite_md},
    {"md_threads", suite_md_threads},
    {"md_stats", suite_md_stats},
    {"series", suite_series},
    {"md_sample", suite_md_sample},
    {"md_ensemble", suite_md_ensemble},
    {"md_calib", suite_md_calib},
};

int main(int argc, char **argv) {
  for (size_t i = 0; i < sizeof suites / sizeof suites[0]; i++) {
    if (argc > 1 && strcmp(argv[1], suites[i].name) != 0) continue;
    int p0 = h_pass, f0 = h_fail;
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    suites[i].run();
    clock_gettime(CLOCK_MONOTONIC, &t1);
    /* the time too: make check should stay about a minute (docs/reliability.md) */
    fprintf(stderr, "suite %-12s %4d passed, %d failed  (%.1f s)\n", suites[i].name,
            h_pass - p0, h_fail - f0, (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec));
  }
  printf("%d passed, %d failed\n", h_pass, h_fail);
  return h_fail ? 1 : 0;
}
