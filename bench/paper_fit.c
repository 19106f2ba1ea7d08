/* SPDX-License-Identifier: GPL-3.0-or-later */
/* paper_fit: the library's cluster fits and scalings as a filter for
 * scripts/paper.sh, so that every fitted number
 * of `make paper` comes from include/sqwell_cluster.h, not from awk.
 *
 *   paper_fit m2 TC TLO THI     stdin "t M2" rows; fit 1/M2 = alpha1 - alpha2 (t - TC)
 *                               over TLO <= t <= THI (sqw_fit_m2); prints
 *                               "alpha1 alpha1_err alpha2 alpha2_err K0 rms n_used"
 *   paper_fit powerlaw KMIN KMAX  stdin "k n_k" rows (counts, summed over frames);
 *                               c_k ~ k^-beta (sqw_fit_powerlaw); prints
 *                               "beta beta_err chi2_dof n_used n_skipped ln_amp"
 *   paper_fit scale             stdin "t M2 eta gammadot"; prints the row followed by
 *                               eta_eff gammadot_eff in the paper's form (M2^-1/6,
 *                               M2^-5/6) and in the cluster-gas form (M2^+1/6, M2^+5/6)
 *   paper_fit labels L SHIFT    stdin "x y z" (a Lees-Edwards box of side L with offset
 *                               SHIFT); prints "x y z size" with size the number of
 *                               particles in the particle's cluster (cutoff CUTOFF env
 *                               or 1.5)
 *   paper_fit blockmean         stdin one value a line; prints "mean err" (sqw_md_block_mean)
 * Exit 0 on success, 2 on bad input or a failed fit (the message on stderr). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sqwell_cluster.h"
#include "sqwell_md.h"

static int fail(const char *what, const sqw_error *err) {
  fprintf(stderr, "paper_fit: %s%s%s\n", what, err ? ": " : "", err ? err->message : "");
  return 2;
}

/* Reads rows of `cols` numbers from stdin into a growing array. */
static double *read_rows(int cols, size_t *n_out) {
  size_t n = 0, cap = 1024;
  double *a = malloc(cap * (size_t)cols * sizeof *a);
  if (!a) return NULL;
  for (;;) {
    if (n == cap) {
      double *b = realloc(a, 2 * cap * (size_t)cols * sizeof *a);
      if (!b) { free(a); return NULL; }
      a = b, cap *= 2;
    }
    int got = 0;
    for (int j = 0; j < cols; j++) got += scanf("%lf", &a[n * (size_t)cols + (size_t)j]) == 1;
    if (got == 0) break;
    if (got != cols) { free(a); return NULL; }
    n++;
  }
  *n_out = n;
  return a;
}

static int do_m2(char **av) {
  sqw_fit_m2_opts o = {.t_c = atof(av[0]), .t_lo = atof(av[1]), .t_hi = atof(av[2])};
  size_t n;
  double *r = read_rows(2, &n);
  if (!r) return fail("m2: stdin must hold rows 't M2'", NULL);
  double *t = malloc((n + 1) * sizeof *t), *m = malloc((n + 1) * sizeof *m);
  if (!t || !m) { free(r); free(t); free(m); return fail("out of memory", NULL); }
  for (size_t i = 0; i < n; i++) t[i] = r[2 * i], m[i] = r[2 * i + 1];
  sqw_fit_m2_result f;
  sqw_error err;
  int st = sqw_fit_m2(t, m, n, &o, &f, &err);
  free(r), free(t), free(m);
  if (st) return fail("m2 fit", &err);
  printf("%.10g %.4g %.10g %.4g %.10g %.4g %zu\n", f.alpha1, f.alpha1_err, f.alpha2,
         f.alpha2_err, f.K0, f.rms, f.n_used);
  return 0;
}

static int do_powerlaw(char **av) {
  size_t kmin = (size_t)atol(av[0]), kmax = (size_t)atol(av[1]), n;
  double *r = read_rows(2, &n);
  if (!r) return fail("powerlaw: stdin must hold rows 'k n_k'", NULL);
  double *counts = calloc(kmax + 1, sizeof *counts);
  if (!counts) { free(r); return fail("out of memory", NULL); }
  for (size_t i = 0; i < n; i++) {
    double k = r[2 * i];
    if (k >= 1 && k <= (double)kmax) counts[(size_t)k] += r[2 * i + 1];
  }
  free(r);
  sqw_fit_powerlaw_result f;
  sqw_error err;
  /* counts[0] is unused: index k holds size k, so len = kmax + 1 */
  int st = sqw_fit_powerlaw(counts, kmax + 1, kmin, kmax, &f, &err);
  free(counts);
  if (st) return fail("powerlaw fit", &err);
  printf("%.6g %.3g %.4g %zu %zu %.6g\n", f.beta, f.beta_err, f.chi2_dof, f.n_used,
         f.n_skipped, f.ln_amp);
  return 0;
}

static int do_scale(void) {
  double t, M2, eta, g;
  while (scanf("%lf %lf %lf %lf", &t, &M2, &eta, &g) == 4) {
    double ep, gp, ec, gcl;
    sqw_error err;
    if (sqw_cluster_scale(SQW_SCALING_PAPER, M2, eta, g, &ep, &gp, &err) ||
        sqw_cluster_scale(SQW_SCALING_CLUSTER_GAS, M2, eta, g, &ec, &gcl, &err))
      return fail("scale", &err);
    printf("%.8g %.8g %.8g %.8g %.8g %.8g %.8g %.8g\n", t, M2, eta, g, ep, gp, ec, gcl);
  }
  return 0;
}

static int do_labels(char **av) {
  size_t n;
  double *pos = read_rows(3, &n);
  if (!pos) return fail("labels: stdin must hold rows 'x y z'", NULL);
  const char *c = getenv("CUTOFF");
  double L = atof(av[0]);
  sqw_cluster_box box = {{L, L, L}, atof(av[1]), 1};
  size_t *lab = malloc((n + 1) * sizeof *lab), *size = calloc(n + 1, sizeof *size);
  sqw_cluster_stats s;
  sqw_error err;
  int st = !lab || !size ? SQW_ENOMEM
                         : sqw_cluster_find(pos, n, &box, c ? atof(c) : 1.5, lab, NULL, &s, &err);
  if (!st) {
    for (size_t i = 0; i < n; i++) size[lab[i]]++;
    for (size_t i = 0; i < n; i++)
      printf("%.6g %.6g %.6g %zu\n", pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], size[lab[i]]);
  }
  free(pos), free(lab), free(size);
  return st ? fail("labels", st == SQW_ENOMEM ? NULL : &err) : 0;
}

static int do_blockmean(void) {
  size_t n;
  double *x = read_rows(1, &n), m, e;
  sqw_error err;
  if (!x) return fail("blockmean: stdin must hold one number a line", NULL);
  int st = sqw_md_block_mean(x, n, &m, &e, &err);
  free(x);
  if (st) return fail("blockmean", &err);
  printf("%.10g %.4g\n", m, e);
  return 0;
}

int main(int argc, char **argv) {
  const char *cmd = argc > 1 ? argv[1] : "";
  if (!strcmp(cmd, "m2") && argc == 5) return do_m2(argv + 2);
  if (!strcmp(cmd, "powerlaw") && argc == 4) return do_powerlaw(argv + 2);
  if (!strcmp(cmd, "scale") && argc == 2) return do_scale();
  if (!strcmp(cmd, "labels") && argc == 4) return do_labels(argv + 2);
  if (!strcmp(cmd, "blockmean") && argc == 2) return do_blockmean();
  fprintf(stderr, "usage: paper_fit m2 TC TLO THI | powerlaw KMIN KMAX | scale | labels L SHIFT | blockmean\n");
  return 2;
}
