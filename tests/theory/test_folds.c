/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_folds.c - flow curves that fold more than once (docs/physics.md
 * sections 5-7): the multi-fold cases with their independently found
 * values, a scan over (e, lambda, convention) against a dense sampling of
 * gammadot(T) computed here from nu and zeta, the saddle-node at every
 * fold, and the cap/count contract of the list calls. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"

static sqw_model *mk(double e, double lambda, sqw_nu12_convention c) {
  return test_model(e, lambda, 0.01, c, SQW_METHOD_FAST);
}

/* All states at g into a fresh array; *n the count. */
static sqw_steady *states(const sqw_model *m, double g, size_t *n) {
  sqw_error err = {0};
  int st = sqw_steady_find(m, g, NULL, 0, n, &err);
  CHECK(st == SQW_OK, "count states at %g: %s", g, err.message);
  if (st) return NULL;
  sqw_steady *s = calloc(*n + 1, sizeof *s);
  st = sqw_steady_find(m, g, s, *n, n, &err);
  CHECK(st == SQW_OK, "states at %g: %s", g, err.message);
  return s;
}

/* The rows of the issue's table, values found independently (printed
 * convention); the digits given there set the tolerances. */
static void issue_table(void) {
  sqw_model *m = mk(0.9999, 1.2, SQW_NU12_PRINTED);
  size_t n;
  sqw_steady *s = states(m, 1.732e-3, &n);
  CHECK(n == 4, "four states at 1.732e-3 (e 0.9999, lambda 1.2): %zu", n);
  if (n == 4) {
    const double want[4] = {0.14027, 5.0027e-3, 2.098979e-3, 9.99983e-4};
    const double tol[4] = {5e-5, 2e-5, 5e-7, 1e-5};
    const int stable[4] = {1, 0, 1, 0};
    for (int i = 0; i < 4; i++) {
      CHECK_REL(s[i].T, want[i], tol[i], "state %d", i);
      CHECK(s[i].stable == stable[i], "state %d stable %d", i, s[i].stable);
      CHECK(s[i].piece == i, "state %d on piece %d", i, s[i].piece);
      CHECK_REL(s[i].gammadot, 1.732e-3, 1e-13, "state %d reproduces gammadot", i);
    }
  }
  free(s);
  /* the transient from T0 = 3e-3 ends on the third one */
  sqw_evolve_opts o = {.gammadot = 1.732e-3, .T0 = 3e-3, .dP0 = 0, .Pxy0 = 0, .tmax = 1e12, .steady_tol = 0};
  sqw_evolve_point pts[8];
  size_t np = 0;
  sqw_evolve_stop why;
  CHECK(sqw_evolve_run(m, &o, pts, 8, &np, &why, NULL) == SQW_OK && why == SQW_STOP_STEADY,
        "evolve to steady");
  CHECK_REL(LAST_OR_NAN(pts, np, 8, T), 2.098979e-3, 5e-7, "evolve ends on the state of piece 2");
  sqw_model_free(m);

  m = mk(0.999999, 1.1, SQW_NU12_PRINTED);
  sqw_critical c;
  CHECK(sqw_critical_find(m, &c, NULL) == SQW_OK, "critical e 0.999999 lambda 1.1");
  CHECK_REL(c.T_c, 1.10729e-5, 5e-6, "global minimum T_c");
  CHECK_REL(c.gammadot_c, 1.4591374e-4, 5e-8, "global minimum gammadot_c");
  CHECK(c.n_folds == 3, "three folds: %zu", c.n_folds);
  sqw_steady st;
  CHECK(sqw_steady_eval(m, 1.1092035549752613e-05, &st, NULL) == SQW_OK &&
            st.gammadot >= c.gammadot_c && st.stable,
        "the stable state there lies above gammadot_c");
  s = states(m, 1.46e-4, &n);
  CHECK(n == 2, "two states at 1.46e-4: %zu", n);
  if (n == 2) {
    CHECK_REL(s[0].T, 1.735077e-5, 5e-7, "stable state");
    CHECK_REL(s[1].T, 8.28666e-6, 5e-6, "unstable state");
    CHECK(s[0].stable && !s[1].stable, "stabilities");
  }
  free(s);
  sqw_model_free(m);

  /* T_lb below the old hidden floor of 1e-4 */
  m = mk(0.999999, 1.5, SQW_NU12_PRINTED);
  CHECK(sqw_critical_find(m, &c, NULL) == SQW_OK, "critical e 0.999999");
  CHECK_REL(c.T_lb, 1.83511e-6, 5e-6, "T_lb");
  s = states(m, 0.001, &n);
  CHECK(n >= 1 && s && s[0].piece == 0 && s[0].stable, "upper state at 0.001: %zu", n);
  free(s);
  s = states(m, 0.03, &n);
  CHECK(n >= 1 && s && s[0].piece == 0, "upper state at 0.03: %zu", n);
  free(s);
  sqw_model_free(m);

  m = mk(0.999999, 1.05, SQW_NU12_PRINTED); /* exit 3 in 0.1.0 */
  CHECK(sqw_critical_find(m, &c, NULL) == SQW_OK && c.T_c > 0 && c.T_c < 1e-4,
        "critical e 0.999999 lambda 1.05: T_c %g", c.T_c);
  sqw_model_free(m);

  m = mk(0.99999, 1.1, SQW_NU12_PRINTED);
  CHECK(sqw_critical_find(m, &c, NULL) == SQW_OK, "critical e 0.99999 lambda 1.1");
  CHECK(fabs(c.T_c / 1.12e-4 - 1) < 0.01, "minimum near 1.12e-4: %g", c.T_c);
  sqw_model_free(m);

  /* the top of the accepted shear range: both states, gammadot to
   * round-off, the lower one within a few ulp of T_lb */
  m = mk(0.99, 1.5, SQW_NU12_PRINTED);
  const double gs[] = {2000, 4000, 7000, 8602.7, 9000, 12000, 12130};
  for (size_t i = 0; i < sizeof gs / sizeof gs[0]; i++) {
    s = states(m, gs[i], &n);
    CHECK(n == 2, "two states at %g: %zu", gs[i], n);
    for (size_t k = 0; s && k < n; k++)
      CHECK_REL(s[k].gammadot, gs[i], 1e-12, "state %zu at %g", k, gs[i]);
    if (n == 2) {
      sqw_steady up;
      CHECK(sqw_steady_eval(m, s[0].T, &up, NULL) == SQW_OK, "upper state again");
      CHECK_REL(up.gammadot, gs[i], 1e-12, "upper state at its T reproduces %g", gs[i]);
      /* eta = n* T gap/nu^2 must be the one of the shear rate: with the
       * gap from the rates at T_lb, gap = 1.5 nu^2 zeta/gammadot^2 */
      CHECK(s[1].eta > 0 && s[1].eta < 1e-9, "lower state eta %g", s[1].eta);
    }
    free(s);
  }
  sqw_model_free(m);
}

/* gammadot(T) from nu and zeta, written out here from docs/physics.md s.5 */
static double gdot(const sqw_model *m, double T) {
  sqw_rates r;
  if (sqw_rates_eval(m, T, &r, NULL) != SQW_OK) return NAN;
  double nu = r.nu.value, z = r.zeta.value;
  return sqrt(1.5 * nu * nu * z / (nu - z));
}

/* The folds against a dense sampling (96 points per decade up to T = 1e4,
 * 12 above, in the hard-sphere regime where each sample costs a 1D
 * integral): every local extremum of the samples lies within one sample
 * spacing of a listed fold of the same kind, and there are as many of
 * them as folds. */
static void scan(void) {
  const double es[] = {0.99, 0.999, 0.9999, 0.99999, 0.999999};
  const double ls[] = {1.05, 1.1, 1.2, 1.5, 2, 3};
  int multi = 0;
  /* one table build per lambda, shared by its 10 models (bitwise the same
   * numbers as own tables, suite tables): a sixth of the builds */
  sqw_tables *tab[6] = {0};
  for (size_t il = 0; il < 6; il++)
    CHECK(sqw_tables_new(ls[il], &tab[il], NULL) == SQW_OK, "tables lambda %g", ls[il]);
  for (int conv = 0; conv < 2; conv++)
    for (size_t ie = 0; ie < 5; ie++)
      for (size_t il = 0; il < 6; il++) {
        sqw_params p = test_params(es[ie], ls[il], 0.01, (sqw_nu12_convention)conv);
        sqw_model *m = NULL;
        CHECK(tab[il] && sqw_model_new_with_tables(&p, tab[il], &m, NULL) == SQW_OK,
              "model e %g lambda %g conv %d", es[ie], ls[il], conv);
        if (!m) continue;
        sqw_fold f[32];
        size_t nf = 0;
        sqw_critical c;
        int st = sqw_folds_find(m, f, 32, &nf, NULL);
        CHECK(st == SQW_OK, "folds e %g lambda %g conv %d", es[ie], ls[il], conv);
        CHECK(sqw_critical_find(m, &c, NULL) == SQW_OK, "critical e %g lambda %g", es[ie], ls[il]);
        if (nf > 1) multi++;
        /* samples from just above T_lb to T_MAX */
        double lo = isfinite(c.T_lb) ? c.T_lb * (1 + 1e-3) : SQW_T_MIN;
        double dense = pow(10, 1.0 / 96), sparse = pow(10, 1.0 / 12);
        double prev2 = NAN, prev = NAN, Tprev = NAN, step = dense;
        size_t found = 0, matched = 0;
        for (int i = 0;; i++) {
          double T = i == 0 ? lo : fmin(Tprev * (Tprev < 1e4 ? dense : sparse), SQW_T_MAX);
          double g = gdot(m, T);
          if (i >= 2) {
            int kmin = prev < prev2 && prev < g, kmax = prev > prev2 && prev > g;
            if (kmin || kmax) {
              found++;
              for (size_t k = 0; k < nf; k++)
                if (f[k].T > Tprev / step && f[k].T < Tprev * step &&
                    f[k].kind == (kmin ? SQW_FOLD_MIN : SQW_FOLD_MAX))
                  matched++;
            }
          }
          step = T / Tprev;
          prev2 = prev;
          prev = g;
          Tprev = T;
          if (T == SQW_T_MAX) break;
        }
        CHECK(found == nf && matched == nf,
              "e %g lambda %g conv %d: %zu folds listed, %zu sampled, %zu matched",
              es[ie], ls[il], conv, nf, found, matched);
        /* T_c is the smallest minimum */
        for (size_t k = 0; k < nf; k++) {
          CHECK(f[k].kind == (k % 2 ? SQW_FOLD_MAX : SQW_FOLD_MIN), "kinds alternate");
          if (f[k].kind == SQW_FOLD_MIN)
            CHECK(c.gammadot_c <= f[k].gammadot, "T_c is the global minimum");
          /* the saddle-node: det of the fixed-shear Jacobian (-A3)
           * changes sign across every fold */
          sqw_stability a, b;
          CHECK(sqw_stability_eval(m, f[k].T * (1 + 1e-4), 0, &a, NULL) == SQW_OK &&
                    sqw_stability_eval(m, f[k].T * (1 - 1e-4), 0, &b, NULL) == SQW_OK &&
                    (a.A3 > 0) != (b.A3 > 0),
                "det changes sign at fold %zu (e %g lambda %g)", k, es[ie], ls[il]);
        }
        sqw_model_free(m);
      }
  for (size_t il = 0; il < 6; il++) sqw_tables_free(tab[il]);
  /* the map in README.md: 8 of the 60 fold three times */
  CHECK(multi > 0, "the scan meets multi-fold flow curves (%d)", multi);
}

/* Every evolve to a steady state ends on a state that shear lists. */
static void evolve_lands_on_listed_state(void) {
  sqw_model *m = mk(0.9999, 1.2, SQW_NU12_PRINTED);
  const double T0s[] = {1.2e-3, 1.8e-3, 3e-3, 1e-2, 1};
  const double gs[] = {1.7315e-3, 1.732e-3, 1.74e-3};
  /* 15 runs of up to 1e6 steps, 93% of the suite: valgrind (SQW_TEST_SCALE)
   * keeps `keep` of them, spread over the shear rates and starts (7 k mod 15
   * runs through 0..14 once) */
  size_t keep = (size_t)test_scaled(15, 3);
  for (size_t ig = 0; ig < 3; ig++) {
    size_t n;
    sqw_steady *s = states(m, gs[ig], &n);
    for (size_t j = 0; j < 5; j++) {
      if ((7 * (5 * ig + j)) % 15 >= keep) continue;
      sqw_evolve_opts o = {.gammadot = gs[ig], .T0 = T0s[j], .dP0 = 0, .Pxy0 = 0, .tmax = 1e12, .steady_tol = 0};
      sqw_evolve_point pts[8];
      size_t np = 0;
      sqw_evolve_stop why;
      int st = sqw_evolve_run(m, &o, pts, 8, &np, &why, NULL);
      CHECK(st == SQW_OK, "evolve g %g T0 %g", gs[ig], T0s[j]);
      if (st || why != SQW_STOP_STEADY) continue;
      int hit = 0;
      for (size_t k = 0; s && k < n; k++)
        if (fabs(LAST_OR_NAN(pts, np, 8, T) / s[k].T - 1) < 1e-6 && s[k].stable) hit = 1;
      CHECK(hit, "evolve g %g T0 %g ends at T = %.10g, a listed stable state", gs[ig],
            T0s[j], LAST_OR_NAN(pts, np, 8, T));
    }
    free(s);
  }
  sqw_model_free(m);
}

/* Count mode, a cap too small (nothing written), bad arguments. */
static void list_contract(void) {
  sqw_model *m = mk(0.9999, 1.2, SQW_NU12_PRINTED);
  sqw_error err = {0};
  size_t n = 99;
  sqw_steady s[4], guard;
  memset(s, 0x5a, sizeof s);
  memcpy(&guard, &s[0], sizeof guard);
  CHECK(sqw_steady_find(m, 1.732e-3, s, 3, &n, &err) == SQW_ERANGE && n == 99 &&
            strstr(err.message, "cap"),
        "cap 3 for 4 states: %s", err.message);
  CHECK(memcmp(&s[0], &guard, sizeof guard) == 0, "nothing written on ERANGE");
  CHECK(sqw_steady_find(m, 1.732e-3, NULL, 0, &n, NULL) == SQW_OK && n == 4, "count only");
  CHECK(sqw_steady_find(m, 1.732e-3, NULL, 4, &n, &err) == SQW_EINVAL, "NULL out with cap");
  sqw_fold f[3];
  CHECK(sqw_folds_find(m, f, 2, &n, &err) == SQW_ERANGE, "folds cap 2 for 3");
  CHECK(sqw_folds_find(m, NULL, 0, &n, NULL) == SQW_OK && n == 3, "folds count");
  CHECK(sqw_folds_find(NULL, f, 3, &n, &err) == SQW_EINVAL, "folds NULL model");
  CHECK(sqw_folds_find(m, f, 3, NULL, &err) == SQW_EINVAL, "folds NULL n");
  /* a state exactly at a fold is listed once */
  CHECK(sqw_folds_find(m, f, 3, &n, NULL) == SQW_OK, "folds");
  size_t k;
  sqw_steady *at = states(m, f[1].gammadot, &k);
  int near = 0;
  for (size_t i = 0; at && i < k; i++)
    if (fabs(at[i].T / f[1].T - 1) < 1e-3) near++;
  CHECK(near == 1, "the maximum fold's state once (%d of %zu)", near, k);
  free(at);
  /* a flow curve that fails writes nothing : here the
   * second temperature is invalid, found only after the first is valid */
  {
    double Tbad[2] = {1, NAN};
    sqw_steady o[2], og[2];
    int so[2] = {77, 77};
    memset(o, 0x5a, sizeof o);
    memcpy(og, o, sizeof o);
    CHECK(sqw_flow_curve_eval(m, Tbad, 2, o, so, &err) == SQW_EINVAL &&
              strncmp(err.message, "T[1] = nan is out of range", 26) == 0 &&
              strcmp(err.param, "T") == 0 && err.index == 1 && isnan(err.value),
          "flow with a NaN: %s (param %s, index %lld)", err.message, err.param, err.index);
    CHECK(memcmp(o, og, sizeof o) == 0 && so[0] == 77 && so[1] == 77, "flow wrote nothing");
  }
  /* the flow curve labels pieces and zeroes the points without a state */
  double T[3] = {f[0].T * 2, f[1].T * 0.9, 1e-8};
  sqw_steady fc[3];
  int ps[3];
  CHECK(sqw_flow_curve_eval(m, T, 3, fc, ps, NULL) == SQW_OK && ps[0] == SQW_OK &&
            fc[0].piece == 0 && ps[1] == SQW_OK && fc[1].piece == 2 && ps[2] == SQW_ENOSOL,
        "flow pieces");
  sqw_model_free(m);
}

/* At e = 1 there is no sheared state at all; the accepted-range ends. */
static void edges(void) {
  sqw_model *m = mk(1, 1.5, SQW_NU12_PRINTED);
  size_t n = 7;
  sqw_error err = {0};
  CHECK(sqw_folds_find(m, NULL, 0, &n, &err) == SQW_ENOSOL, "no folds at e = 1");
  CHECK(sqw_steady_find(m, 0.1, NULL, 0, &n, NULL) == SQW_OK && n == 0, "no states at e = 1");
  sqw_model_free(m);
  /* the thinnest accepted well: rates at both ends of the T range, the
   * folds, and both states at a high shear rate (below it: SQW_EINVAL) */
  const double es[] = {0.99, 0.999999};
  for (int i = 0; i < 2; i++) {
    m = test_model(es[i], SQW_LAMBDA_MIN, 0.01, SQW_NU12_PRINTED, SQW_METHOD_FAST);
    sqw_rates r;
    CHECK(sqw_rates_eval(m, SQW_T_MIN, &r, &err) == SQW_OK, "lambda_min T_min: %s", err.message);
    CHECK(sqw_rates_eval(m, SQW_T_MAX, &r, &err) == SQW_OK, "lambda_min T_max: %s", err.message);
    sqw_critical c;
    CHECK(sqw_critical_find(m, &c, &err) == SQW_OK, "lambda_min critical e %g: %s", es[i], err.message);
    CHECK(sqw_steady_find(m, 100, NULL, 0, &n, &err) == SQW_OK && n >= 2, "lambda_min states: %s",
          err.message);
    sqw_model_free(m);
  }
}

/* gammadot(T) of the steady state from nu and zeta (docs/physics.md s.5:
 * dT/dt = 0 and dPxy/dt = 0 give gammadot^2 = (3/2) zeta nu^2/(nu - zeta)) */
static double g_of_T(const sqw_model *m, double T) {
  sqw_rates r;
  if (sqw_rates_eval(m, T, &r, NULL)) return NAN;
  double nu = r.nu.value, z = r.zeta.value;
  return sqrt(1.5 * z * nu * nu / (nu - z));
}

/* The extremum of gammadot on [a, b] by golden section (max if sign > 0) */
static double golden(const sqw_model *m, double a, double b, double sign) {
  const double q = (sqrt(5) - 1) / 2;
  double c = b - q * (b - a), d = a + q * (b - a);
  double fc = sign * g_of_T(m, c), fd = sign * g_of_T(m, d);
  for (int i = 0; i < 200 && b - a > 1e-15 * b; i++) {
    if (fc > fd) b = d, d = c, fd = fc, c = b - q * (b - a), fc = sign * g_of_T(m, c);
    else a = c, c = d, fc = fd, d = a + q * (b - a), fd = sign * g_of_T(m, d);
  }
  return 0.5 * (a + b);
}

/* A constructed close pair: at e = 0.9999, lambda = 1.253 (just below the
 * lambda = 1.2530404 where the maximum and the colder minimum of the
 * paper's S meet) the two folds lie 2 % apart in T, inside ONE interval
 * of the 24-per-decade grid, where F has the same sign at both ends: only
 * the scan's hidden-pair branch (F' changes sign, F at its extremum has
 * the other sign) finds them.  Oracle: the extrema of gammadot(T)
 * computed here by golden section. */
static void hidden_pair(void) {
  sqw_model *m = mk(0.9999, 1.253, SQW_NU12_PRINTED);
  if (!m) return;
  sqw_fold f[8];
  size_t n = 0;
  sqw_error err = {0};
  int st = sqw_folds_find(m, f, 8, &n, &err);
  CHECK(st == SQW_OK && n == 3, "hidden pair: st %d, %zu folds (want 3): %s", st, n, err.message);
  if (st == SQW_OK && n == 3) {
    /* the case is what it claims: the pair within one grid interval */
    double i1 = log10(SQW_T_MAX / f[1].T) * 24, i2 = log10(SQW_T_MAX / f[2].T) * 24;
    CHECK(floor(i1) == floor(i2) && f[1].T / f[2].T < 1.05,
          "hidden pair: the folds at T %.10g, %.10g are in grid intervals %.3f %.3f", f[1].T,
          f[2].T, i1, i2);
    CHECK(f[0].kind == SQW_FOLD_MIN && f[1].kind == SQW_FOLD_MAX && f[2].kind == SQW_FOLD_MIN,
          "hidden pair: kinds %d %d %d", f[0].kind, f[1].kind, f[2].kind);
    CHECK(f[0].T > f[1].T && f[1].T > f[2].T, "hidden pair: hottest first");
    /* bracket each fold by the other and by 10 %: max above, min below */
    double lo = f[2].T / 1.1, mid = sqrt(f[1].T * f[2].T), hi = f[1].T * 1.1;
    double Tmax = golden(m, mid, hi, +1), Tmin = golden(m, lo, mid, -1);
    /* the extremum is flat: gammadot to round-off, T to ~sqrt(eps) */
    CHECK_REL(f[1].T, Tmax, 1e-6, "hidden pair: maximum's T against golden section");
    CHECK_REL(f[2].T, Tmin, 1e-6, "hidden pair: minimum's T against golden section");
    CHECK_REL(f[1].gammadot, g_of_T(m, Tmax), 1e-13, "hidden pair: gammadot at the maximum");
    CHECK_REL(f[2].gammadot, g_of_T(m, Tmin), 1e-13, "hidden pair: gammadot at the minimum");
    CHECK(f[1].gammadot > f[2].gammadot * (1 + 1e-9), "hidden pair: not flat (%.17g %.17g)",
          f[1].gammadot, f[2].gammadot);
  }
  sqw_model_free(m);
}

void suite_folds(void) {
  issue_table();
  list_contract();
  edges();
  evolve_lands_on_listed_state();
  scan();
  hidden_pair();
}
