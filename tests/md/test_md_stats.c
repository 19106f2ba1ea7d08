/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_md_stats.c - the engine against standard statistical results
 * (docs/simulation.md section 6): hard-sphere pressure (Carnahan-Starling) and
 * core-hit frequency (Enskog), Haff's law of homogeneous cooling, sheared
 * inelastic hard spheres against Bagnold/Grad with the g(d) correction.
 * Fixed seeds; each tolerance is a few measured block-average error bars
 * plus, where a theory is approximate, its stated accuracy.  Set
 * SQW_MD_VERBOSE=1 to print the measured values; SQW_MD_SCALE=K runs every
 * average K times longer (`make validate` uses K = 10, `make
 * check-valgrind` K = 0.1: the tolerances follow the error bars). */
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "sqwell_md.h"

static int verbose(void) { return getenv("SQW_MD_VERBOSE") != NULL; }

static double scale(void) { return md_test_scale(); }

/* Carnahan-Starling contact value and compressibility. */
static double g_cs(double phi) { return (1 - phi / 2) / pow(1 - phi, 3); }
static double Z_cs(double phi) {
  return (1 + phi + phi * phi - phi * phi * phi) / pow(1 - phi, 3);
}

enum { S_T, S_Z, S_RATE, S_ETA, S_ETAK, S_DT, NS };

/* Runs to t_total, averaging windows of length dt after t_discard; mean
 * and block-average error of each quantity. */
static int steady(const sqw_md_params *p, double t_discard, double t_total,
                  double dt, double mean[NS], double err[NS]) {
  sqw_md *md = NULL;
  sqw_error e = {0};
  int st = sqw_md_new(p, &md, &e);
  CHECK(st == SQW_OK, "new: %s", e.message);
  if (st) return st;
  size_t n = (size_t)((t_total - t_discard) / dt + 0.5), k = 0;
  double *x = malloc(NS * n * sizeof *x);
  st = sqw_md_advance(md, t_discard, UINT64_MAX, &e);
  sqw_md_info f;
  sqw_md_info_get(md, &f, NULL);
  double nd = (double)f.n / (f.L * f.L * f.L);
  sqw_md_window_reset(md);
  for (k = 0; k < n && !st; k++) {
    st = sqw_md_advance(md, t_discard + (k + 1) * dt, UINT64_MAX, &e);
    sqw_md_window w;
    sqw_md_window_get(md, &w, NULL);
    sqw_md_window_reset(md);
    x[S_T * n + k] = w.T;
    x[S_Z * n + k] = w.p / (nd * w.T);
    x[S_RATE * n + k] = w.core_rate / sqrt(w.T);
    x[S_ETA * n + k] = w.eta;
    x[S_ETAK * n + k] = p->gammadot > 0 ? -w.Pk[3] / p->gammadot : 0;
    x[S_DT * n + k] = w.dT;
  }
  CHECK(st == SQW_OK, "advance: %s", e.message);
  /* the library's estimator (docs/statistics.md); where a short run (the
   * thinned SQW_MD_SCALE of check-valgrind) finds no plateau, its err is
   * the largest blocking level, the best lower bound there is */
  for (int q = 0; q < NS && !st; q++) {
    sqw_series_stats ss;
    int finite = 1;
    for (size_t j = 0; j < n; j++) finite &= isfinite(x[q * n + j]) != 0;
    mean[q] = err[q] = NAN; /* eta at rest: no such quantity */
    if (!finite) continue;
    st = sqw_series_stats_eval(x + q * n, n, 0, &ss, &e);
    CHECK(st == SQW_OK, "series of quantity %d: %s", q, e.message);
    if (!st) mean[q] = ss.mean, err[q] = ss.err;
  }
  free(x);
  sqw_md_free(md);
  return st;
}

/* Elastic hard spheres at equilibrium: Z = P/(nT) against Carnahan-Starling
 * and the core-hit frequency per particle against Enskog,
 * 4 n sqrt(pi T) g(d) (docs/simulation.md s.6). */
static void hard_sphere_eos(double phi, int cells, double t) {
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = cells, p.phi = phi, p.e = 1, p.eps = 0, p.gammadot = 0, p.T0 = 1;
  p.boundary = SQW_MD_PERIODIC, p.seed = 3;
  double m[NS], s[NS];
  t *= scale();
  if (steady(&p, 10, 10 + t, t / 64, m, s)) return;
  /* T = sum V^2/(3N) with the total momentum zero: the pairs collide at
   * the temperature sum V^2/(3(N-1)), so the collisional pressure over n T
   * and the rate over sqrt(T) are N/(N-1) and sqrt(N/(N-1)) times the
   * infinite-system values (resolved by make validate at N = 256) */
  double N = 4.0 * cells * cells * cells, f = N / (N - 1);
  double n = 6 * phi / M_PI, g = g_cs(phi);
  double Zt = 1 + (Z_cs(phi) - 1) * f, rate = 4 * n * sqrt(M_PI) * g * sqrt(f);
  if (verbose())
    fprintf(stderr, "hs phi=%g N=%d: Z-1 = %.5f +- %.5f (CS %.5f), rate/sqrt(T) = %.5f +- %.5f "
            "(Enskog %.5f; both x N/(N-1) or its root)\n", phi, 4 * cells * cells * cells, m[S_Z] - 1, s[S_Z], Zt - 1,
            m[S_RATE], s[S_RATE], rate);
  CHECK(fabs(m[S_T] - 1) < 1e-12, "elastic: T stays 1 (%.17g)", m[S_T]);
  /* Carnahan-Starling and Enskog are within 1e-3 of exact here, far
   * below the statistical error: the tolerance is 4 error bars */
  CHECK(fabs(m[S_Z] - Zt) < 4 * s[S_Z],
        "phi %g: Z = %.6f +- %.6f, Carnahan-Starling %.6f", phi, m[S_Z], s[S_Z], Zt);
  CHECK(fabs(m[S_RATE] - rate) < 4 * s[S_RATE],
        "phi %g: hit rate %.6f +- %.6f, Enskog %.6f", phi, m[S_RATE], s[S_RATE], rate);
}

/* Haff's law: 1/sqrt(T) grows linearly at zeta0/2, zeta0 = (4/3)(1-e^2)
 * n sqrt(pi) g(d) (1 + 3 a2/16); fitted from a few collisions per particle
 * on, mean over seeds.  Measured: 1.3 % +- 1.9 % below zeta0/2. */
static void haff(void) {
  const double e = 0.9, phi = 0.05;
  double n = 6 * phi / M_PI, g = g_cs(phi);
  double a2 = 16 * (1 - e) * (1 - 2 * e * e) / (81 - 17 * e + 30 * e * e * (1 - e));
  double zeta0 = (4.0 / 3) * (1 - e * e) * n * sqrt(M_PI) * g * (1 + 3 * a2 / 16);
  enum { NT = 40 };
  int NSEED = (int)fmin(fmax(4 * scale(), 3), 64);
  double slope[64], mean = 0, var = 0;
  for (int sd = 0; sd < NSEED; sd++) {
    sqw_md_params p;
    sqw_md_params_default(&p);
    p.cells = 5, p.phi = phi, p.e = e, p.eps = 0, p.gammadot = 0, p.T0 = 1;
    p.boundary = SQW_MD_PERIODIC, p.seed = 100 + sd;
    sqw_md *md = NULL;
    if (sqw_md_new(&p, &md, NULL)) return;
    /* start after ~3 collisions per particle; end where T ~ T0/4 */
    double t1 = 4, t2 = 2 / zeta0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int k = 0; k <= NT; k++) {
      double t = t1 + (t2 - t1) * k / NT;
      sqw_md_advance(md, t, UINT64_MAX, NULL);
      sqw_md_energy E;
      sqw_md_energy_get(md, &E, NULL);
      double y = 1 / sqrt(2 * E.K / (3.0 * 4 * p.cells * p.cells * p.cells));
      sx += t, sy += y, sxx += t * t, sxy += t * y;
    }
    sqw_md_free(md);
    slope[sd] = ((NT + 1) * sxy - sx * sy) / ((NT + 1) * sxx - sx * sx);
    mean += slope[sd] / NSEED;
  }
  for (int sd = 0; sd < NSEED; sd++) var += (slope[sd] - mean) * (slope[sd] - mean);
  double se = sqrt(var / (NSEED * (NSEED - 1.0)));
  if (verbose())
    fprintf(stderr, "haff e=%g phi=%g: d(1/sqrt T)/dt = %.5f +- %.5f, zeta0/2 = %.5f (rel %.4f)\n",
            e, phi, mean, se, zeta0 / 2, mean / (zeta0 / 2) - 1);
  CHECK(fabs(mean - zeta0 / 2) < 4 * se + 0.01 * zeta0 / 2,
        "Haff: slope %.6f +- %.6f, zeta0/2 %.6f", mean, se, zeta0 / 2);
}

/* Sheared inelastic hard spheres: T g^2 against T_B and the kinetic
 * viscosity eta_k g^2 against eta_B (docs/simulation.md s.6; Grad + Enskog
 * scaling, expected within ~2 %).  Measured: T g^2/T_B = 0.998 +- 0.005,
 * eta_k g^2/eta_B = 0.999 +- 0.010, uncorrected T/T_B = 0.950 (-5 %),
 * dT g^2/dT_B = 1.05 +- 0.02. */
static void sheared_hs(void) {
  const double e = 0.9, phi = 0.01, gd = 1;
  sqw_params tp;
  sqw_params_default(&tp);
  tp.e = e, tp.phi = phi, tp.method = SQW_METHOD_PLAIN;
  sqw_model *tm = NULL;
  sqw_bagnold b;
  if (sqw_model_new(&tp, &tm, NULL) || sqw_bagnold_eval(tm, gd, &b, NULL)) return;
  sqw_model_free(tm);
  double g = g_cs(phi), g2 = g * g;
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = 7, p.phi = phi, p.e = e, p.eps = 0, p.gammadot = gd, p.T0 = b.T / g2;
  p.seed = 9;
  /* time in units of the mean free time at T_B: ~1/(4 n sqrt(pi T) g) */
  double tau = 1 / (4 * (6 * phi / M_PI) * sqrt(M_PI * b.T) * g);
  double m[NS], s[NS];
  double span = 400 * tau * scale();
  if (steady(&p, 30 * tau, 30 * tau + span, span / 64, m, s)) return;
  double rT = m[S_T] * g2 / b.T, rE = m[S_ETAK] * g2 / b.eta;
  if (verbose())
    fprintf(stderr, "sheared hs e=%g phi=%g: T g^2/T_B = %.4f +- %.4f, eta_k g^2/eta_B = "
            "%.4f +- %.4f, T/T_B = %.4f, dT g^2/dT_B = %.4f +- %.4f\n", e, phi, rT,
            s[S_T] * g2 / b.T, rE, s[S_ETAK] * g2 / b.eta, m[S_T] / b.T,
            m[S_DT] * g2 / b.dT, s[S_DT] * g2 / b.dT);
  /* the theory's accuracy (2 %, docs/simulation.md s.6) plus 3 error bars */
  CHECK(fabs(rT - 1) < 0.02 + 3 * s[S_T] * g2 / b.T, "T g^2 / T_B = %.5f", rT);
  CHECK(fabs(rE - 1) < 0.02 + 3 * s[S_ETAK] * g2 / b.eta, "eta_k g^2 / eta_B = %.5f", rE);
}

/* Elastic square wells at equilibrium: Z - 1 = n B2 + n^2 B3 + O(n^3) at
 * the measured T (it rises from T0 = 1 as bound pairs form through
 * three-body events, ~500 t0 here), with B2 = b0 [1 - (lambda^3 - 1) x]
 * and Kihara's B3 for lambda <= 2,
 * B3 = (b0^2/8)[5 - (l^6 - 18 l^4 + 32 l^3 - 15) x
 *      - (2 l^6 - 36 l^4 + 32 l^3 + 18 l^2 - 16) x^2 - (6 l^6 - 18 l^4 + 18 l^2 - 6) x^3],
 * b0 = 2 pi/3, x = exp(eps/T) - 1.  n^2 B3 is 0.4 % of n B2 at T = 1
 * (docs/simulation.md's figure) but 1.6 % at the T = 1.15 the gas reaches, which
 * a 10x longer run resolves (make validate).  Tolerance: 4 error bars plus
 * 0.5 % of n B2 for n^3 B4.  Measured at N = 500: Z - 1 = -0.0896 +- 0.0009
 * against n B2 + n^2 B3 = -0.0900 (n B2 alone -0.0915). */
static void square_well(int cells, double t_discard, double t) {
  const double phi = 0.01, l = 1.5;
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = cells, p.phi = phi, p.e = 1, p.gammadot = 0, p.T0 = 1;
  p.boundary = SQW_MD_PERIODIC, p.seed = 21;
  double m[NS], s[NS];
  t *= scale();
  if (steady(&p, t_discard, t_discard + t, t / 64, m, s)) return;
  double n = 6 * phi / M_PI, T = m[S_T], b0 = 2 * M_PI / 3, x = exp(1 / T) - 1;
  double l2 = l * l, l3 = l2 * l, l4 = l2 * l2, l6 = l3 * l3;
  double nB2 = n * b0 * (1 - (l3 - 1) * x);
  double n2B3 = n * n * b0 * b0 / 8 *
                (5 - (l6 - 18 * l4 + 32 * l3 - 15) * x -
                 (2 * l6 - 36 * l4 + 32 * l3 + 18 * l2 - 16) * x * x -
                 (6 * l6 - 18 * l4 + 18 * l2 - 6) * x * x * x);
  double want = nB2 + n2B3;
  if (verbose())
    fprintf(stderr, "square well phi=%g N=%d: T = %.4f, Z-1 = %.5f +- %.5f, n B2 + n^2 B3 = "
            "%.5f (n B2 = %.5f; dev %.2f sigma)\n", phi, 4 * cells * cells * cells, T,
            m[S_Z] - 1, s[S_Z], want, nB2, (m[S_Z] - 1 - want) / s[S_Z]);
  CHECK(fabs(m[S_Z] - 1 - want) < 4 * s[S_Z] + 0.005 * fabs(nB2),
        "square well: Z - 1 = %.5f +- %.5f, n B2 + n^2 B3 = %.5f", m[S_Z] - 1, s[S_Z], want);
}

void suite_md_stats(void) {
  /* measured values in docs/md.md */
  hard_sphere_eos(0.1, 4, 600);
  hard_sphere_eos(0.01, 7, 1100);
  haff();
  sheared_hs();
  square_well(5, 1000, 4000);
}
