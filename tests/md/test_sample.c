/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_sample.c - the sampling API (include/sqwell_md.h "Sampling"):
 * suite md_sample: the sample record against the window's raw numbers and
 *   the clusters of the state, exact sums (eta = eta_k + eta_c, p = p_k +
 *   p_c), the equation of state of elastic hard spheres at rest through
 *   sqw_md_run, the summary on synthetic series of known truth (the same
 *   estimator as sqw_series_stats_eval, the walls' ratio error), the
 *   Student-t error of an ensemble (tables, and its coverage on synthetic
 *   seeds), the checks of the run options;
 * suite md_ensemble: sqw_md_ensemble_run bitwise the same for 1 and 3
 *   threads (also under ThreadSanitizer: make check-tsan);
 * suite md_calib: a small calibration, 4 seeds whose chi2/dof of T and eta
 *   stays below the 99 % point (make validate: 4x longer).
 * SQW_MD_VERBOSE=1 prints the measured values. */
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "sqwell_cluster.h"
#include "sqwell_md.h"

static int verbose(void) { return getenv("SQW_MD_VERBOSE") != NULL; }

/* A generator of the test's own (splitmix64 and Box-Muller), so that the
 * synthetic series do not come from the code under test. */
static uint64_t sm_state = 12345;
static double unif(void) {
  uint64_t z = (sm_state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return ((double)(z >> 11) + 0.5) / 9007199254740992.0;
}
static double gauss(void) { return sqrt(-2 * log(unif())) * cos(2 * M_PI * unif()); }

static void small_params(sqw_md_params *p, sqw_md_boundary b) {
  sqw_md_params_default(p);
  p->cells = 3, p->phi = 0.05, p->T0 = 3, p->seed = 7, p->boundary = b;
  p->gammadot = b == SQW_MD_PERIODIC ? 0 : 0.2;
}

/* The record against the window of an identical simulation (same seed:
 * bitwise the same dynamics) and the clusters of its state. */
static void record_vs_window(sqw_md_boundary b) {
  sqw_md_params p;
  small_params(&p, b);
  sqw_md *a = NULL, *c = NULL;
  CHECK_OK(sqw_md_new(&p, &a, NULL));
  CHECK_OK(sqw_md_new(&p, &c, NULL));
  if (!a || !c) return;
  sqw_md_sample s;
  sqw_md_window w;
  sqw_md_info f;
  size_t hist[109] = {0};
  CHECK_OK(sqw_md_sample_next(a, &p, 5, 1, hist, &s, NULL));
  CHECK_OK(sqw_md_advance(c, 5, UINT64_MAX, NULL));
  CHECK_OK(sqw_md_window_get(c, &w, NULL));
  CHECK_OK(sqw_md_info_get(c, &f, NULL));
  double nd = (double)f.n / (f.L * f.L * f.L), g = p.gammadot;
  CHECK(s.t == 5 && s.dt == 5 && s.gammadot == g, "t %g dt %g", s.t, s.dt);
  CHECK(s.T == w.T, "T %.17g window %.17g", s.T, w.T);
  CHECK_REL(s.Pk_xy, w.Pk[3] / nd, 1e-15, "Pk_xy");
  CHECK_REL(s.Pc_xy, w.Pc[3] / nd, 1e-15, "Pc_xy");
  CHECK(s.Pxy == w.P[3] / nd && s.p == w.p / nd, "Pxy, p: the window's, per particle");
  /* the parts add up to round-off (the window sums them before dividing) */
  CHECK(fabs(s.Pxy - s.Pk_xy - s.Pc_xy) <= 1e-14 * (fabs(s.Pk_xy) + fabs(s.Pc_xy)), "Pxy = Pk_xy + Pc_xy");
  CHECK(fabs(s.p - s.p_k - s.p_c) <= 1e-14 * s.p, "p = p_k + p_c");
  CHECK_REL(s.p_k, s.T, 1e-14, "p_k = n T / n");
  CHECK_REL(s.dT_k, (w.Pk[0] - w.Pk[1]) / nd, 1e-15, "dT_k");
  CHECK(s.dT == w.dT && s.Pk_ratio == w.Pk_ratio && s.inside == w.inside &&
        s.core_rate == w.core_rate, "dT, Pk_ratio, inside, core_rate from the window");
  double nev = 0;
  for (int k = 0; k < SQW_MD_EV_STALE; k++) nev += (double)w.events[k];
  CHECK(s.events == nev && nev > 0, "events %g window %g", s.events, nev);
  if (g > 0) {
    CHECK(b == SQW_MD_WALLS || fabs(s.eta - s.eta_k - s.eta_c) <= 1e-14 * s.eta,
          "eta = eta_k + eta_c: %.17g %.17g", s.eta, s.eta_k + s.eta_c);
    CHECK(s.eta == w.eta, "eta is the window's");
    /* walls: eta is the wall flux, the parts the bulk virial; they agree
     * only on average */
    CHECK_REL(s.eta_k, -w.Pk[3] / g, 1e-15, "eta_k");
    CHECK(s.eta_k > 0 && s.eta_c > 0, "both viscosities positive: %g %g", s.eta_k, s.eta_c);
  } else {
    CHECK(isnan(s.eta) && isnan(s.eta_k) && isnan(s.eta_c), "no viscosity at rest");
  }
  /* walls: the bulk rate is a fit to the profile; elsewhere the imposed one */
  if (b == SQW_MD_WALLS) {
    CHECK(isfinite(s.gammadot_bulk) && s.gammadot_bulk != g, "bulk rate %g", s.gammadot_bulk);
    /* the documented fit by hand: least squares of the mean v_x of 12
     * slabs against their centres, the 2 next to each wall left out */
    double vx[12], sx = 0, sy = 0, sxx = 0, sxy = 0, m = 0;
    CHECK_OK(sqw_md_profile_get(c, 12, NULL, vx, NULL));
    for (int k = 2; k < 10; k++)
      if (isfinite(vx[k])) {
        double y = (k + 0.5) * f.L / 12 - f.L / 2;
        sx += y, sy += vx[k], sxx += y * y, sxy += y * vx[k], m += 1;
      }
    CHECK_REL(s.gammadot_bulk, (m * sxy - sx * sy) / (m * sxx - sx * sx), 1e-12,
              "the bulk rate is the fit over the central 8 of 12 slabs");
  } else {
    CHECK(s.gammadot_bulk == g, "gammadot_bulk %g", s.gammadot_bulk);
  }
  /* clusters of the same state by hand */
  double pos[3 * 108];
  sqw_md_state_get(c, pos, NULL, NULL);
  sqw_cluster_box box = {{f.L, f.L, f.L}, f.shift, b != SQW_MD_WALLS};
  sqw_cluster_stats cs;
  size_t h2[109] = {0};
  CHECK_OK(sqw_cluster_find(pos, f.n, &box, p.lambda, NULL, h2, &cs, NULL));
  CHECK(s.M2 == cs.M2 && s.n_clusters == (double)cs.n_clusters, "M2 %g %g", s.M2, cs.M2);
  CHECK(memcmp(hist, h2, sizeof hist) == 0, "the size histogram");
  /* the window was reset: the next sample covers (5, 6] only */
  CHECK_OK(sqw_md_sample_next(a, &p, 6, 0, NULL, &s, NULL));
  CHECK(s.dt == 1 && isnan(s.M2) && isnan(s.n_clusters), "second window dt %g, no clusters", s.dt);
  CHECK(sqw_md_sample_next(a, &p, 6, 0, NULL, &s, NULL) == SQW_EINVAL, "t_end not after the clock");
  /* fields by index */
  for (int k = 0; k < SQW_MD_NFIELDS; k++) CHECK(sqw_md_field_name(k) != NULL, "field %d named", k);
  CHECK(sqw_md_field_name(SQW_MD_NFIELDS) == NULL && isnan(sqw_md_sample_get(&s, -1)), "outside");
  CHECK(sqw_md_sample_get(&s, SQW_MD_F_T) == s.T && sqw_md_sample_get(&s, SQW_MD_F_EVENTS) == s.events &&
        !strcmp(sqw_md_field_name(SQW_MD_F_ETA_C), "eta_c"), "sqw_md_sample_get");
  sqw_md_free(a);
  sqw_md_free(c);
}

/* Elastic hard spheres at rest through sqw_md_run: p / (n T) against
 * Carnahan-Starling x N/(N-1) (see test_md_stats.c), within 4 of the
 * summary's own errors; T stays 1. */
static void eos_run(void) {
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = 4, p.phi = 0.1, p.e = 1, p.eps = 0, p.gammadot = 0, p.T0 = 1, p.seed = 3;
  p.boundary = SQW_MD_PERIODIC;
  sqw_md_run_opts o;
  sqw_md_run_opts_default(&o);
  o.time = 2000 * md_test_scale(), o.sample = o.time / 500, o.discard = 0, o.clusters = 0;
  sqw_md_result r;
  sqw_error e = {0};
  int st = sqw_md_run(&p, &o, NULL, NULL, &r, &e);
  CHECK(st == SQW_OK, "run: %s", e.message);
  if (st) return;
  const sqw_md_summary *s = &r.summary;
  double phi = p.phi, N = 256, f = N / (N - 1);
  double Zcs = (1 + phi + phi * phi - phi * phi * phi) / pow(1 - phi, 3);
  double Zm1 = s->f[SQW_MD_F_P_C].mean / s->f[SQW_MD_F_T].mean, Zerr = s->f[SQW_MD_F_P_C].err;
  if (verbose())
    fprintf(stderr, "eos via sqw_md_run: Z-1 = %.5f +- %.5f (CS x N/(N-1) %.5f), tau %.2g samples\n",
            Zm1, Zerr, (Zcs - 1) * f, s->f[SQW_MD_F_P_C].tau);
  CHECK(fabs(s->f[SQW_MD_F_T].mean - 1) < 1e-12 && !(s->f[SQW_MD_F_T].err > 1e-12), "T stays 1");
  CHECK(s->discard == 0 && s->n == 500, "discard %zu n %zu", s->discard, s->n);
  CHECK(s->f[SQW_MD_F_P_C].converged, "p_c converged");
  CHECK(fabs(Zm1 - (Zcs - 1) * f) < 4 * Zerr, "Z-1 %.5f +- %.5f, CS %.5f", Zm1, Zerr, (Zcs - 1) * f);
  CHECK(isnan(s->f[SQW_MD_F_ETA].mean) && s->f[SQW_MD_F_ETA].n == 0 && isnan(s->f[SQW_MD_F_M2].mean),
        "eta and M2 do not exist here");
}

/* The summary on synthetic series of known truth: T an AR(1) process
 * after an exponential transient, eta = 2 T + noise.  Every field goes
 * through sqw_series_stats_eval with the one discard detected on T. */
static void summary_synthetic(void) {
  enum { N = 20000 };
  static sqw_md_sample s[N];
  static double col[N];
  const double a = 0.9, mu = 5, sig = 0.1; /* stationary sd sig/sqrt(1-a^2) */
  double x = mu, sd_inf = sig / sqrt(1 - a * a);
  sm_state = 99;
  for (int i = 0; i < N; i++) {
    x = mu + a * (x - mu) + sig * gauss();
    memset(&s[i], 0, sizeof s[i]);
    s[i].t = i + 1, s[i].dt = 1, s[i].gammadot = 0.1;
    s[i].T = x + 3 * exp(-i / 200.0); /* the transient: 3 sd_inf... */
    s[i].eta = 2 * s[i].T + 0.01 * gauss();
    s[i].eta_k = s[i].eta_c = s[i].dT = s[i].dT_k = s[i].Pxy = NAN;
    s[i].p = 1;           /* a constant */
    s[i].gammadot_bulk = 0.1;
    s[i].M2 = s[i].n_clusters = NAN;
  }
  sqw_md_summary r;
  sqw_error e = {0};
  CHECK(sqw_md_summarize(s, N, NULL, &r, &e) == SQW_OK, "summarize: %s", e.message);
  /* the transient 3 exp(-i/200) is below the noise's error after ~2000 */
  CHECK(r.discard >= 600 && r.discard <= N / 2, "discard %zu", r.discard);
  CHECK(r.dt == 1 && r.n == N && !r.walls, "dt %g n %zu", r.dt, r.n);
  for (int i = 0; i < N; i++) col[i] = s[i].T;
  sqw_series_stats ref;
  CHECK_OK(sqw_series_stats_eval(col, N, r.discard, &ref, NULL));
  CHECK(memcmp(&ref, &r.f[SQW_MD_F_T], sizeof ref) == 0, "T through the same estimator");
  /* the truth: var(mean) = sd^2 (1+a)/(1-a) / n for AR(1) */
  double n = (double)(N - r.discard), err_true = sd_inf * sqrt((1 + a) / (1 - a) / n);
  const sqw_series_stats *T = &r.f[SQW_MD_F_T];
  if (verbose())
    fprintf(stderr, "AR(1): mean %.5f +- %.5f (true err %.5f), tau %.2f (true %.2f), discard %zu\n",
            T->mean, T->err, err_true, T->tau, 0.5 * (1 + a) / (1 - a), r.discard);
  CHECK(fabs(T->mean - mu) < 4 * err_true, "mean %.5f, truth %g +- %.5f", T->mean, mu, err_true);
  CHECK(fabs(T->err / err_true - 1) < 0.25, "err %.5f, truth %.5f", T->err, err_true);
  CHECK(T->converged, "a series of %g tau is converged", n / 9.5);
  CHECK(fabs(r.f[SQW_MD_F_ETA].mean - 2 * T->mean) < 4 * 0.01 / sqrt(n) + 1e-12, "eta follows T");
  CHECK(r.f[SQW_MD_F_ETA].discard == r.discard, "one discard for all");
  CHECK(r.f[SQW_MD_F_P].mean == 1 && r.f[SQW_MD_F_P].err == 0 && r.f[SQW_MD_F_P].converged, "constant");
  CHECK(isnan(r.f[SQW_MD_F_DT].mean) && r.f[SQW_MD_F_DT].n == 0, "absent field");
  /* an explicit discard overrides */
  sqw_md_summary_opts so;
  sqw_md_summary_opts_default(&so);
  so.discard = 5000;
  CHECK_OK(sqw_md_summarize(s, N, &so, &r, NULL));
  CHECK(r.discard == 5000 && r.f[SQW_MD_F_T].n == N - 5000, "discard as asked");
  so.discard = N - 1;
  CHECK(sqw_md_summarize(s, N, &so, &r, NULL) == SQW_EINVAL, "1 sample left");
  CHECK(sqw_md_summarize(s, 3, NULL, &r, NULL) == SQW_EINVAL, "3 samples cannot detect");
  so.discard = 0, so.reserved[1] = 1;
  CHECK(sqw_md_summarize(s, N, &so, &r, NULL) == SQW_EINVAL, "reserved");
  /* a last window shorter than the one before (time not a multiple of
   * sample) is left out, not weighed like a whole one: the summary of N
   * samples whose last is 1e-3 long and far off is that of the N - 1 */
  so.discard = 0, so.reserved[1] = 0;
  double keep_T = s[N - 1].T, keep_dt = s[N - 1].dt;
  s[N - 1].T = 1e3, s[N - 1].dt = 1e-3;
  CHECK_OK(sqw_md_summarize(s, N, &so, &r, NULL));
  for (int i = 0; i < N - 1; i++) col[i] = s[i].T;
  CHECK_OK(sqw_series_stats_eval(col, N - 1, 0, &ref, NULL));
  CHECK(r.n == N && r.f[SQW_MD_F_T].n == N - 1 && r.dt == 1 &&
            memcmp(&ref, &r.f[SQW_MD_F_T], sizeof ref) == 0,
        "the short last window: n %zu, T's n %zu, mean %.17g (the N - 1: %.17g)", r.n,
        r.f[SQW_MD_F_T].n, r.f[SQW_MD_F_T].mean, ref.mean);
  s[N - 1].dt = 1; /* a whole last window counts */
  CHECK_OK(sqw_md_summarize(s, N, &so, &r, NULL));
  CHECK(r.f[SQW_MD_F_T].n == N, "a whole last window: T's n %zu", r.f[SQW_MD_F_T].n);
  s[N - 1].T = keep_T, s[N - 1].dt = keep_dt;
  /* T slow (a = 0.995, tau ~ 200 over 2000 samples: no verdict), eta iid:
   * eta's own error would be converged, but no field is more converged
   * than T; the constant p stays converged */
  x = mu;
  for (int i = 0; i < 2000; i++) {
    x = mu + 0.995 * (x - mu) + sig * gauss();
    s[i].T = x, s[i].eta = 1 + 0.01 * gauss();
  }
  so.discard = 0, so.reserved[1] = 0;
  CHECK_OK(sqw_md_summarize(s, 2000, &so, &r, NULL));
  for (int i = 0; i < 2000; i++) col[i] = s[i].eta;
  CHECK_OK(sqw_series_stats_eval(col, 2000, 0, &ref, NULL));
  CHECK(!r.f[SQW_MD_F_T].converged && ref.converged && !r.f[SQW_MD_F_ETA].converged &&
        r.f[SQW_MD_F_ETA].n_needed >= r.f[SQW_MD_F_T].n_needed && r.f[SQW_MD_F_P].converged,
        "no field more converged than T (T %d, eta alone %d, eta %d)", r.f[SQW_MD_F_T].converged,
        ref.converged, r.f[SQW_MD_F_ETA].converged);
}

/* Walls: eta over the bulk rate, R = mean(a) / mean(b), with iid a and b
 * correlated at rho: its error against the delta method,
 * var R = (var a - 2 R cov + R^2 var b) / (n B^2). */
static void walls_ratio(void) {
  enum { N = 8192 };
  static sqw_md_sample s[N];
  const double g0 = 0.1, B = 0.08, sb = 0.01, A = 0.5, sa = 0.05, rho = -0.8;
  sm_state = 7;
  double ma = 0, mb = 0;
  for (int i = 0; i < N; i++) {
    double z1 = gauss(), z2 = gauss();
    double ai = A + sa * z1, bi = B + sb * (rho * z1 + sqrt(1 - rho * rho) * z2);
    memset(&s[i], 0, sizeof s[i]);
    s[i].t = i + 1, s[i].dt = 1, s[i].gammadot = g0, s[i].T = 1 + 0.01 * gauss();
    s[i].eta = ai / g0, s[i].eta_k = s[i].eta_c = ai / g0;
    s[i].gammadot_bulk = bi;
    s[i].M2 = s[i].n_clusters = NAN;
    ma += ai, mb += bi;
  }
  ma /= N, mb /= N;
  sqw_md_summary_opts so;
  sqw_md_summary_opts_default(&so);
  so.discard = 0;
  sqw_md_summary r;
  CHECK_OK(sqw_md_summarize(s, N, &so, &r, NULL));
  double R = A / B, var = (sa * sa - 2 * R * rho * sa * sb + R * R * sb * sb) / (N * B * B);
  const sqw_series_stats *q = &r.f[SQW_MD_F_ETA];
  if (verbose()) fprintf(stderr, "walls ratio: %.5f +- %.5f (delta method %.5f)\n", q->mean, q->err, sqrt(var));
  CHECK(r.walls, "walls detected from the varying bulk rate");
  CHECK_REL(q->mean, ma / mb, 1e-13, "R = mean(a)/mean(b)");
  CHECK(fabs(q->err / sqrt(var) - 1) < 0.15, "err %.5g, delta method %.5g", q->err, sqrt(var));
  /* without the rate's error it would be sa/(B sqrt N), half of it;
   * without the covariance 0.75 of it */
  CHECK(q->err > 1.5 * sa / (B * sqrt(N)), "the rate's error is included");
  CHECK(q->err > 1.15 * sqrt((sa * sa + R * R * sb * sb) / (N * B * B)), "the covariance is included");
}

/* Student-t: the factors against tables, chi2/dof by hand, then the
 * coverage of the 68.27 % interval on synthetic seeds. */
static void student_t(void) {
  sqw_md_result r[4];
  memset(r, 0, sizeof r);
  const double m[4] = {1.0, 1.2, 0.9, 1.1}, er[4] = {0.1, 0.1, 0.2, 0.05};
  for (int i = 0; i < 4; i++) {
    for (int f = 0; f < SQW_MD_NFIELDS; f++) r[i].summary.f[f].mean = NAN;
    r[i].summary.f[SQW_MD_F_T] = (sqw_series_stats){.n = 100, .mean = m[i], .err = er[i], .converged = 1};
  }
  sqw_md_ensemble E;
  CHECK_OK(sqw_md_ensemble_eval(r, 4, &E, NULL));
  const sqw_md_ensemble_stat *q = &E.f[SQW_MD_F_T];
  double mean = 1.05, ss = 0.05 * 0.05 + 0.15 * 0.15 + 0.15 * 0.15 + 0.05 * 0.05;
  double sd = sqrt(ss / 3), chi2 = (0.0025 / 0.01 + 0.0225 / 0.01 + 0.0225 / 0.04 + 0.0025 / 0.0025) / 3;
  /* chi2 0.99 at 3 dof: 11.3449 (tables); the t factor t3 solves the
   * closed-form CDF of Student's t at 3 dof,
   * 1/2 + (x/(sqrt3 (1 + x^2/3)) + atan(x/sqrt3))/pi = 0.8413447 */
  double t3 = q->err / (sd / 2), r3 = sqrt(3.0);
  CHECK(fabs(0.5 + (t3 / (r3 * (1 + t3 * t3 / 3)) + atan(t3 / r3)) / M_PI - 0.8413447460685429) < 1e-9,
        "Student-t factor at 3 dof: %.10g", t3);
  CHECK_REL(q->mean, mean, 1e-15, "mean");
  CHECK_REL(q->sd, sd, 1e-14, "sd");
  CHECK_REL(q->chi2_dof, chi2, 1e-13, "chi2/dof");
  CHECK_REL(q->chi2_dof_99, 11.3449 / 3, 2e-5, "99 %% point");
  CHECK(q->converged == 4 && E.m == 4 && isnan(E.f[SQW_MD_F_ETA].mean), "counts, absent field");
  /* a seed without a plateau counts with its err_estimate (0.4), not
   * with its err (a lower bound, 0.02) */
  r[2].summary.f[SQW_MD_F_T].converged = 0;
  r[2].summary.f[SQW_MD_F_T].err = 0.02, r[2].summary.f[SQW_MD_F_T].err_estimate = 0.4;
  CHECK_OK(sqw_md_ensemble_eval(r, 4, &E, NULL));
  CHECK_REL(E.f[SQW_MD_F_T].chi2_dof, (0.0025 / 0.01 + 0.0225 / 0.01 + 0.0225 / 0.16 + 0.0025 / 0.0025) / 3,
            1e-13, "chi2/dof with a seed's estimate");
  CHECK(E.f[SQW_MD_F_T].converged == 3, "3 of 4 converged");
  r[2].summary.f[SQW_MD_F_T].converged = 1, r[2].summary.f[SQW_MD_F_T].err = er[2];
  CHECK_OK(sqw_md_ensemble_eval(r, 2, &E, NULL));
  /* t at 1 dof (Cauchy): tan(pi (0.8413447 - 1/2)) */
  CHECK_REL(E.f[SQW_MD_F_T].err, tan(M_PI * (0.8413447460685429 - 0.5)) * fabs(m[1] - m[0]) / 2,
            1e-12, "1 dof");
  CHECK(sqw_md_ensemble_eval(r, 1, &E, NULL) == SQW_EINVAL, "one seed");
  /* a seed's field with samples (n > 0) and a mean no series gives: NaN
   * was dropped in silence, +-1e308 gave sd = inf, both with SQW_OK */
  {
    const double badm[3] = {NAN, 1e308, -INFINITY};
    for (int k = 0; k < 3; k++) {
      sqw_error ee = {0};
      r[1].summary.f[SQW_MD_F_T].mean = badm[k];
      int st = sqw_md_ensemble_eval(r, 4, &E, &ee);
      CHECK(st == SQW_EINVAL && strcmp(ee.param, "results") == 0 && ee.index == 1 &&
                strstr(ee.message, "results[1].summary.f[0].mean"),
            "bad mean %g: %d %s", badm[k], st, ee.message);
    }
    r[1].summary.f[SQW_MD_F_T].mean = m[1];
  }
  /* scale-free: means and errors of 1e-200 give sd and err 1e-200 times
   * those of 1, and the same chi2 (sd = 0, chi2 nan with SQW_OK before) */
  {
    sqw_md_ensemble E1, Es;
    CHECK_OK(sqw_md_ensemble_eval(r, 4, &E1, NULL));
    sqw_md_result rs[4];
    memcpy(rs, r, sizeof rs);
    for (int i = 0; i < 4; i++) {
      rs[i].summary.f[SQW_MD_F_T].mean *= 1e-200;
      rs[i].summary.f[SQW_MD_F_T].err *= 1e-200;
      rs[i].summary.f[SQW_MD_F_T].err_estimate *= 1e-200;
    }
    CHECK_OK(sqw_md_ensemble_eval(rs, 4, &Es, NULL));
    const sqw_md_ensemble_stat *a1 = &E1.f[SQW_MD_F_T], *as = &Es.f[SQW_MD_F_T];
    CHECK(fabs(as->sd / 1e-200 / a1->sd - 1) < 1e-12 && fabs(as->err / 1e-200 / a1->err - 1) < 1e-12 &&
              fabs(as->chi2_dof / a1->chi2_dof - 1) < 1e-12,
          "ensemble at 1e-200: sd %g err %g chi2 %g; at 1: %g %g %g", as->sd, as->err, as->chi2_dof,
          a1->sd, a1->err, a1->chi2_dof);
  }
  /* coverage: 4 gaussian seeds, 20000 ensembles, |mean - mu| <= err in
   * 68.27 % of them (binomial sd 0.33 %) */
  sm_state = 4;
  int hit = 0, trials = 20000;
  for (int k = 0; k < trials; k++) {
    for (int i = 0; i < 4; i++) r[i].summary.f[SQW_MD_F_T].mean = 3 + 0.5 * gauss();
    sqw_md_ensemble_eval(r, 4, &E, NULL);
    hit += fabs(E.f[SQW_MD_F_T].mean - 3) <= E.f[SQW_MD_F_T].err;
  }
  double cov = (double)hit / trials;
  if (verbose()) fprintf(stderr, "Student-t coverage at m = 4: %.4f (0.6827)\n", cov);
  CHECK(fabs(cov - 0.6827) < 0.012, "coverage %.4f", cov);
}

static void run_opts(void) {
  sqw_md_run_opts o;
  sqw_md_run_opts_default(&o);
  sqw_error e;
  CHECK(sqw_md_run_opts_check(&o, NULL) == SQW_OK && sqw_md_run_samples(&o) == 5000, "defaults");
  o.time = 10, o.sample = 5;
  CHECK(sqw_md_run_opts_check(&o, &e) == SQW_EINVAL && strstr(e.message, "need at least 4"),
        "2 samples: %s", e.message);
  o.discard = 4.9;
  CHECK(sqw_md_run_opts_check(&o, &e) == SQW_EINVAL, "1 sample after the discard");
  o.discard = 0;
  CHECK(sqw_md_run_opts_check(&o, &e) == SQW_OK, "2 samples, no discard");
  o.time = 2305843009213693952.0, o.sample = 1;
  CHECK(sqw_md_run_opts_check(&o, &e) == SQW_EINVAL && strstr(e.message, "SQW_MD_MAX_SAMPLES"),
        "the cap: %s", e.message);
  CHECK(sqw_md_run_samples(&o) == 0, "no samples for bad options");
  o.time = INFINITY;
  CHECK(sqw_md_run_opts_check(&o, &e) == SQW_EINVAL && strstr(e.message, "time"), "infinite time");
  o.time = 10, o.sample = 20;
  CHECK(sqw_md_run_opts_check(&o, &e) == SQW_EINVAL && strstr(e.message, "sample"), "sample > time");
  o.sample = 1, o.discard = 10;
  CHECK(sqw_md_run_opts_check(&o, &e) == SQW_EINVAL && strstr(e.message, "discard"), "discard = time");
  sqw_md_params p;
  small_params(&p, SQW_MD_LEES_EDWARDS);
  sqw_md_result r;
  o.discard = NAN, o.time = 10, o.sample = 1;
  p.cells = 0;
  CHECK(sqw_md_run(&p, &o, NULL, NULL, &r, &e) == SQW_EINVAL && strstr(e.message, "cells"), "bad params");
}

/* A callback's status stops the run. */
static int stop_at_3(void *ctx, const sqw_md *md, const sqw_md_sample *s, size_t k) {
  (void)md, (void)s;
  *(size_t *)ctx = k;
  return k == 3 ? SQW_ERANGE : SQW_OK;
}
static void callback_stops(void) {
  sqw_md_params p;
  small_params(&p, SQW_MD_LEES_EDWARDS);
  sqw_md_run_opts o;
  sqw_md_run_opts_default(&o);
  o.time = 10, o.clusters = 0;
  size_t last = 0;
  sqw_md_result r;
  CHECK(sqw_md_run(&p, &o, stop_at_3, &last, &r, NULL) == SQW_ERANGE && last == 3, "stopped at %zu", last);
}

/* A field that follows T's slow mode with a small amplitude: T = mu +
 * slow AR(1) (tau 100) + white, eta = 1 + b (T - mu) + fast AR(1): eta's
 * own blocking sees mostly its fast noise, while T's slow moves carry most
 * of var(mean eta).  The summary's err_estimate of eta (eta - b T apart,
 * b times T's error added) covers the true mean 1; eta's own estimate
 * does not (so the test can fail). */
static void follows_T(void) {
  enum { N = 2000 };
  static sqw_md_sample s[N];
  static double col[N];
  const long m = 300;
  const double mu = 15, aT = exp(-1.0 / 100), sT = 0.3, aE = 0.5, sE = 0.03, b = 0.05;
  long cov = 0, cov_own = 0, bad = 0;
  sm_state = 4242;
  for (long k = 0; k < m; k++) {
    double xT = sT * gauss(), xE = sE * gauss();
    for (int i = 0; i < N; i++) {
      xT = aT * xT + sT * sqrt(1 - aT * aT) * gauss();
      xE = aE * xE + sE * sqrt(1 - aE * aE) * gauss();
      memset(&s[i], 0, sizeof s[i]);
      s[i].t = i + 1, s[i].dt = 1, s[i].gammadot = 0.1, s[i].gammadot_bulk = 0.1;
      s[i].T = mu + xT + 0.1 * gauss();
      s[i].eta = 1 + b * xT + xE;
      s[i].eta_k = s[i].eta_c = s[i].dT = s[i].dT_k = s[i].Pxy = NAN;
      s[i].M2 = s[i].n_clusters = NAN;
      col[i] = s[i].eta;
    }
    sqw_md_summary_opts so;
    sqw_md_summary_opts_default(&so);
    so.discard = 0;
    sqw_md_summary r;
    sqw_series_stats own;
    if (sqw_md_summarize(s, N, &so, &r, NULL) || sqw_series_stats_eval(col, N, 0, &own, NULL)) {
      bad++;
      continue;
    }
    const sqw_series_stats *q = &r.f[SQW_MD_F_ETA];
    if (!(q->err_estimate > 0 && isfinite(q->err_estimate))) bad++;
    cov += fabs(q->mean - 1) <= q->err_estimate;
    cov_own += fabs(own.mean - 1) <= own.err_estimate;
  }
  double fc = (double)cov / (double)m, fo = (double)cov_own / (double)m;
  if (verbose())
    fprintf(stderr, "eta following T (%ld series): coverage %.3f, its own estimate %.3f\n", m, fc, fo);
  const double p68 = 0.682689492137086, band = 4 * sqrt(p68 * (1 - p68) / (double)m);
  CHECK(bad == 0, "%ld series failed", bad);
  CHECK(fc >= p68 - fmax(0.06, band) && fc <= p68 + 0.09 + band, "eta's estimate covers %.3f", fc);
  CHECK(fo < p68 - band, "eta's own estimate covers %.3f: the case has no teeth", fo);
}

/* The sampling calls take p, "the parameters md was made from": a p that
 * differs in any field is refused naming that field, before anything runs
 * (the red team's case: another lambda gave other clusters with SQW_OK);
 * a NaN or infinite cutoff is refused, only cutoff <= 0 means lambda. */
static void params_checked(void) {
  sqw_md_params p;
  small_params(&p, SQW_MD_LEES_EDWARDS);
  sqw_md *md = NULL;
  CHECK_OK(sqw_md_new(&p, &md, NULL));
  if (!md) return;
  CHECK_OK(sqw_md_advance(md, 2, UINT64_MAX, NULL));
  sqw_error err;
  sqw_cluster_stats cs, ref;
  /* the default cutoff is lambda: against the clusters of the state by hand */
  sqw_md_info f;
  CHECK_OK(sqw_md_info_get(md, &f, NULL));
  double pos[3 * 108];
  CHECK_OK(sqw_md_state_get(md, pos, NULL, NULL));
  sqw_cluster_box box = {{f.L, f.L, f.L}, f.shift, 1};
  CHECK_OK(sqw_cluster_find(pos, f.n, &box, p.lambda, NULL, NULL, &ref, NULL));
  for (int k = 0; k < 2; k++) {
    CHECK_OK(sqw_md_cluster_find(md, &p, k ? -1 : 0, NULL, &cs, NULL));
    CHECK(cs.n_clusters == ref.n_clusters && cs.M2 == ref.M2, "cutoff %d: %zu clusters, want %zu",
          k ? -1 : 0, cs.n_clusters, ref.n_clusters);
  }
  const double bad_cut[3] = {NAN, INFINITY, -INFINITY};
  for (int k = 0; k < 3; k++) {
    int st = sqw_md_cluster_find(md, &p, bad_cut[k], NULL, &cs, &err);
    CHECK(st == SQW_EINVAL && !strcmp(err.param, "cutoff") && strstr(err.message, "cutoff"),
          "cutoff %g: status %d, %s", bad_cut[k], st, err.message);
  }
  /* each field changed alone; the clock and *out stay as they were */
  static const char *const names[] = {"cells", "phi", "e", "lambda", "eps", "gammadot", "T0",
                                      "boundary", "wall", "seed", "cell_width", "collapse_hits",
                                      "collapse_time"};
  for (int k = 0; k < 13; k++) {
    sqw_md_params q = p;
    switch (k) {
      case 0: q.cells = 4; break;
      case 1: q.phi = 0.06; break;
      case 2: q.e = 0.9; break;
      case 3: q.lambda = 1.2; break;
      case 4: q.eps = 0; break;
      case 5: q.gammadot = 0.3; break;
      case 6: q.T0 = 2; break;
      case 7: q.boundary = SQW_MD_WALLS; break;
      case 8: q.wall = SQW_MD_WALL_PRINTED; break;
      case 9: q.seed = 8; break;
      case 10: q.cell_width = 2; break;
      case 11: q.collapse_hits = 5; break;
      default: q.collapse_time = 2;
    }
    int st = sqw_md_cluster_find(md, &q, 0, NULL, &cs, &err);
    CHECK(st == SQW_EINVAL && !strcmp(err.param, names[k]) && strstr(err.message, "the simulation's"),
          "cluster_find with another %s: status %d, %s", names[k], st, err.message);
    sqw_md_sample s, s0;
    memset(&s, 0x55, sizeof s);
    s0 = s;
    st = sqw_md_sample_next(md, &q, 3, 1, NULL, &s, &err);
    CHECK(st == SQW_EINVAL && !strcmp(err.param, names[k]) && memcmp(&s, &s0, sizeof s) == 0,
          "sample_next with another %s: status %d, %s", names[k], st, err.message);
  }
  CHECK_OK(sqw_md_info_get(md, &f, NULL));
  CHECK(f.t == 2, "a refused sample moved the clock to %g", f.t);
  /* T0 NAN: the default, resolved in md; it matches */
  sqw_md_params q = p;
  q.T0 = NAN;
  CHECK_OK(sqw_md_cluster_find(md, &q, 0, NULL, &cs, NULL));
  q.reserved[0] = 1;
  CHECK(sqw_md_cluster_find(md, &q, 0, NULL, &cs, &err) == SQW_EINVAL && strstr(err.message, "reserved"),
        "reserved: %s", err.message);
  sqw_md_free(md);
}


/* sqw_md_summarize checks every value before anything is computed, and
 * names it as the caller indexes it, s[i].field (red team 5: dt NaN, inf
 * or 1e308 gave OK with a non-finite summary.dt; dt = -1 and t = NaN were
 * taken; a bad T was named x[3]); *out stays as it was on a refusal. */
static void summary_refuses(void) {
  enum { N = 64 };
  sqw_md_sample s[N];
  memset(s, 0, sizeof s);
  for (int i = 0; i < N; i++) {
    s[i].t = i + 1, s[i].dt = 1, s[i].gammadot = 0.1;
    s[i].T = 1 + 0.1 * ((i * 7) % 5), s[i].eta = 0.3 + 0.01 * (i % 3);
    s[i].eta_k = s[i].eta_c = s[i].dT = s[i].dT_k = s[i].Pxy = NAN;
    s[i].M2 = s[i].n_clusters = NAN;
  }
  struct {
    size_t i;
    double *at; /* the field changed in s[i] */
    double v;
    const char *name; /* the message's "s[i].name = " */
  } bad[] = {
      {3, &s[3].dt, NAN, "s[3].dt = "},       {3, &s[3].dt, INFINITY, "s[3].dt = "},
      {3, &s[3].dt, -1, "s[3].dt = "},        {0, &s[0].dt, 0, "s[0].dt = "},
      {N - 1, &s[N - 1].dt, -1, "s[63].dt = "}, /* the short last window's rule saw it */
      {3, &s[3].t, NAN, "s[3].t = "},         {3, &s[3].t, 3, "s[3].t = "}, /* = s[2].t */
      {3, &s[3].T, INFINITY, "s[3].T = "},    {3, &s[3].T, NAN, "s[3].T = "},
      {5, &s[5].T, 1e308, "s[5].T = "},       {5, &s[5].eta, -INFINITY, "s[5].eta = "},
      {7, &s[7].p, 1e200, "s[7].p = "},       {2, &s[2].gammadot, NAN, "s[2].gammadot = "},
      {2, &s[2].gammadot, -0.1, "s[2].gammadot = "},
  };
  for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
    double keep = *bad[k].at;
    *bad[k].at = bad[k].v;
    sqw_md_summary r;
    memset(&r, 0x5a, sizeof r);
    unsigned char before[sizeof r];
    memcpy(before, &r, sizeof r);
    sqw_md_summary_opts so; /* with a given discard as with the detection */
    sqw_md_summary_opts_default(&so);
    for (int d = 0; d < 2; d++) {
      so.discard = d ? 4 : SQW_SERIES_DETECT;
      sqw_error e = {0};
      int st = sqw_md_summarize(s, N, &so, &r, &e);
      CHECK(st == SQW_EINVAL && strncmp(e.message, bad[k].name, strlen(bad[k].name)) == 0 &&
                strcmp(e.param, "s") == 0 && e.index == (long long)bad[k].i &&
                memcmp(before, &r, sizeof r) == 0,
            "%s%g (discard %s): status %d, param %s[%lld], message '%s'", bad[k].name,
            bad[k].v, d ? "4" : "detected", st, e.param, (long long)e.index, e.message);
    }
    *bad[k].at = keep;
  }
  /* a field absent (NAN in a sample) is still no error: its statistics
   * are NAN (the documented rule), the others' finite */
  sqw_md_summary r;
  s[9].eta = NAN;
  CHECK_OK(sqw_md_summarize(s, N, NULL, &r, NULL));
  CHECK(isnan(r.f[SQW_MD_F_ETA].mean) && r.f[SQW_MD_F_ETA].n == 0 && isfinite(r.f[SQW_MD_F_T].mean),
        "eta absent: mean %g n %zu", r.f[SQW_MD_F_ETA].mean, r.f[SQW_MD_F_ETA].n);
  s[9].eta = 0.3;
  /* windows of 1e308 each: the mean window is 1e308 (their sum overflows) */
  for (int i = 0; i < N; i++) s[i].dt = 1e308;
  CHECK_OK(sqw_md_summarize(s, N, NULL, &r, NULL));
  CHECK_REL(r.dt, 1e308, 1e-14, "mean window of 1e308 each");
  for (int i = 0; i < N; i++) s[i].dt = 1;
  CHECK_OK(sqw_md_summarize(s, N, NULL, &r, NULL));
  CHECK(r.dt == 1, "mean window of 1 each: %.17g", r.dt);
}

void suite_md_sample(void) {
  record_vs_window(SQW_MD_LEES_EDWARDS);
  record_vs_window(SQW_MD_WALLS);
  record_vs_window(SQW_MD_PERIODIC);
  eos_run();
  summary_synthetic();
  summary_refuses();
  follows_T();
  walls_ratio();
  student_t();
  run_opts();
  callback_stops();
  params_checked();
}

/* ---- suite md_ensemble ---- */

static void ensemble_threads(void) {
  sqw_md_params p;
  small_params(&p, SQW_MD_LEES_EDWARDS);
  sqw_md_run_opts o;
  sqw_md_run_opts_default(&o);
  o.time = 40, o.sample = 1;
  uint64_t seeds[5] = {11, 12, 13, 14, 15};
  static sqw_md_result r1[5], r3[5];
  sqw_md_ensemble e1, e3;
  sqw_error e = {0};
  CHECK(sqw_md_ensemble_run(&p, &o, seeds, 5, 1, r1, &e1, &e) == SQW_OK, "J=1: %s", e.message);
  CHECK(sqw_md_ensemble_run(&p, &o, seeds, 5, 3, r3, &e3, &e) == SQW_OK, "J=3: %s", e.message);
  CHECK(memcmp(r1, r3, sizeof r1) == 0 && memcmp(&e1, &e3, sizeof e1) == 0,
        "bitwise the same for 1 and 3 threads");
  /* a seed of the ensemble is the single run of that seed */
  sqw_md_result one;
  p.seed = 13;
  CHECK_OK(sqw_md_run(&p, &o, NULL, NULL, &one, NULL));
  CHECK(memcmp(&one, &r1[2], sizeof one) == 0, "seed 13 alone");
  CHECK(r1[0].summary.f[SQW_MD_F_T].mean != r1[1].summary.f[SQW_MD_F_T].mean, "seeds differ");
  CHECK(sqw_md_ensemble_run(&p, &o, seeds, 5, 0, r1, &e1, NULL) == SQW_EINVAL, "jobs 0");
  CHECK(sqw_md_ensemble_run(&p, &o, seeds, 1, 1, r1, &e1, NULL) == SQW_EINVAL, "one seed");
  /* a seed twice is one run counted as two (sd = 0, err = 0 with SQW_OK):
   * refused by name before anything runs */
  {
    uint64_t twice[4] = {11, 12, 13, 12};
    sqw_error ee = {0};
    int st = sqw_md_ensemble_run(&p, &o, twice, 4, 2, r1, &e1, &ee);
    CHECK(st == SQW_EINVAL && strcmp(ee.param, "seeds") == 0 && ee.index == 3 &&
              strstr(ee.message, "seeds[3] = 12 is seeds[1] too"),
          "a seed twice: %d %s", st, ee.message);
  }
  /* a failing seed's status comes back: e = 0.05 at phi = 0.3 collapses */
  p.e = 0.05, p.phi = 0.3, p.eps = 0, p.gammadot = 0, p.T0 = 1, p.boundary = SQW_MD_PERIODIC;
  int st = sqw_md_ensemble_run(&p, &o, seeds, 2, 2, r1, &e1, &e);
  CHECK(st == SQW_ENOCONV && strstr(e.message, "seed 11"), "a failing ensemble: %d %s", st, e.message);
}

/* The errors are honest: 4 seeds at e = 0.9, gammadot = 0.3 (T relaxes in
 * ~1/zeta, 5-7 t0), N = 500, chi2/dof of T and eta below the 99 % point
 * (3.78). */
static void calibration(void) {
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = 5, p.e = 0.9, p.gammadot = 0.3;
  sqw_md_run_opts o;
  sqw_md_run_opts_default(&o);
  o.time = 800 * md_test_scale(), o.sample = 0.5, o.clusters = 0;
  uint64_t seeds[4] = {21, 22, 23, 24};
  sqw_md_result r[4];
  sqw_md_ensemble E;
  sqw_error e = {0};
  CHECK(sqw_md_ensemble_run(&p, &o, seeds, 4, 2, r, &E, &e) == SQW_OK, "%s", e.message);
  static const int f[2] = {SQW_MD_F_T, SQW_MD_F_ETA};
  for (int k = 0; k < 2; k++) {
    const sqw_md_ensemble_stat *q = &E.f[f[k]];
    if (verbose())
      fprintf(stderr, "calibration %s: %.5g +- %.3g, chi2/dof %.3g (99 %%: %.3g), %d converged\n",
              sqw_md_field_name(f[k]), q->mean, q->err, q->chi2_dof, q->chi2_dof_99, q->converged);
    /* check-valgrind thins the runs (SQW_MD_SCALE = 0.1): 80 t0 is too
     * short for honest per-seed errors, so there only the machinery */
    if (md_test_scale() >= 1)
      CHECK(q->chi2_dof < q->chi2_dof_99, "%s: chi2/dof %.3g", sqw_md_field_name(f[k]), q->chi2_dof);
    CHECK(isfinite(q->err) && q->err > 0 && isfinite(q->chi2_dof), "%s: ensemble error %g",
          sqw_md_field_name(f[k]), q->err);
  }
}

void suite_md_ensemble(void) { ensemble_threads(); }

void suite_md_calib(void) { calibration(); }
