/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_cluster.c - sqw_cluster_find on configurations with known clusters,
 * against an O(n^2) oracle, on bad input, and its cost. */
#include <gsl/gsl_rng.h>
#include <math.h>
#include <pthread.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "harness.h"
#include "sqwell_cluster.h"

static const sqw_cluster_box cube20 = {{20, 20, 20}, 0, 1};

/* Runs sqw_cluster_find and checks the identities every result must obey:
 * sizes add up to n (M1 = 1), the histogram matches the labels, M2 and
 * largest agree with the histogram, labels appear in first-index order. */
static sqw_cluster_stats run(const double *pos, size_t n,
                             const sqw_cluster_box *box, double cutoff,
                             size_t *labels) {
  size_t *hist = malloc((n + 1) * sizeof *hist);
  size_t *lab = labels ? labels : malloc((n + 1) * sizeof *lab);
  sqw_cluster_stats s = {0, 0, 0, NAN};
  sqw_error err = {0};
  int st = sqw_cluster_find(pos, n, box, cutoff, lab, hist, &s, &err);
  CHECK(st == SQW_OK, "sqw_cluster_find: status %d '%s'", st, err.message);
  size_t m1 = 0, nclu = 0, largest = 0, next = 0;
  double m2 = 0;
  for (size_t k = 0; k <= n; k++) {
    m1 += k * hist[k];
    nclu += hist[k];
    m2 += (double)k * k * hist[k];
    if (hist[k]) largest = k;
  }
  int order_ok = 1;
  for (size_t i = 0; i < n; i++) {
    if (lab[i] > next) order_ok = 0;
    if (lab[i] == next) next++;
  }
  CHECK(m1 == n && nclu == s.n_clusters && largest == s.largest && s.n == n,
        "M1 = %zu/%zu, clusters %zu/%zu, largest %zu/%zu", m1, n, nclu,
        s.n_clusters, largest, s.largest);
  CHECK(next == s.n_clusters && order_ok, "labels not in first-index order");
  CHECK(n == 0 || fabs(s.M2 - m2 / (double)n) <= 1e-15 * s.M2, "M2 %g", s.M2);
  free(hist);
  if (!labels) free(lab);
  return s;
}

/* Number of clusters of a two-particle configuration. */
static size_t pair_clusters(const double a[3], const double b[3],
                            const sqw_cluster_box *box, double cutoff) {
  double p[6] = {a[0], a[1], a[2], b[0], b[1], b[2]};
  return run(p, 2, box, cutoff, NULL).n_clusters;
}

static void known_configurations(void) {
  /* a chain of 5 at spacing 1.4 (joined), 2 monomers, a pair, a monomer;
   * listed interleaved so that the label order is tested */
  const double p[] = {
      1, 1, 1,    10, 10, 10,  2.4, 1, 1,   -5, -5, -5,   3.8, 1, 1,
      6, 6, 6,    6, 7.2, 6,   5.2, 1, 1,   6.6, 1, 1,    0, 8, -8,
  };
  size_t lab[10];
  sqw_cluster_stats s = run(p, 10, &cube20, 1.5, lab);
  const size_t want[10] = {0, 1, 0, 2, 0, 3, 3, 0, 0, 4};
  CHECK(memcmp(lab, want, sizeof want) == 0, "labels %zu %zu %zu %zu %zu %zu",
        lab[0], lab[1], lab[2], lab[3], lab[4], lab[5]);
  CHECK(s.n_clusters == 5 && s.largest == 5, "%zu clusters", s.n_clusters);
  CHECK_REL(s.M2, (25.0 + 4 + 1 + 1 + 1) / 10, 1e-15, "M2 of sizes 5,2,1,1,1");

  /* the same chain at exactly the cutoff: the comparison is strict */
  const double chain[] = {1, 1, 1, 2.5, 1, 1, 4, 1, 1, 5.5, 1, 1};
  s = run(chain, 4, &cube20, 1.5, NULL);
  CHECK(s.n_clusters == 4 && s.M2 == 1, "spacing = cutoff: %zu", s.n_clusters);
  s = run(chain, 4, &cube20, nextafter(1.5, 2), NULL);
  CHECK(s.n_clusters == 1 && s.M2 == 4, "spacing < cutoff: %zu", s.n_clusters);

  /* one cluster of everything, all monomers */
  double line[60];
  for (int i = 0; i < 20; i++) line[3 * i] = i, line[3 * i + 1] = 0, line[3 * i + 2] = 0;
  s = run(line, 20, &cube20, 1.1, NULL); /* closes through the x image */
  CHECK(s.n_clusters == 1 && s.largest == 20 && s.M2 == 20, "ring M2 %g", s.M2);
  s = run(line, 20, &cube20, 0.9, NULL);
  CHECK(s.n_clusters == 20 && s.M2 == 1, "monomers M2 %g", s.M2);

  /* x and z periodic images */
  const double a[3] = {0.5, 0, 3}, bx[3] = {19.6, 0, 3}, bz[3] = {0.5, 0, -16.6};
  CHECK(pair_clusters(a, bx, &cube20, 1.5) == 1, "x image");
  CHECK(pair_clusters(a, bz, &cube20, 1.5) == 1, "z image");
  const double far[3] = {10.5, 0, 3};
  CHECK(pair_clusters(a, far, &cube20, 1.5) == 2, "x half box");
  /* n = 0 */
  s = run(NULL, 0, &cube20, 1.5, NULL);
  CHECK(s.n_clusters == 0 && s.largest == 0 && s.M2 == 0, "empty");
}

/* Pairs that touch only through the sheared image, and the reverse. */
static void lees_edwards_images(void) {
  sqw_cluster_box le = {{20, 20, 20}, 7, 1}, per = {{20, 20, 20}, 0, 1},
                  walls = {{20, 20, 20}, 7, 0};
  /* B's image above is at (x_B + 7, y_B + 20) = (3, 10.2): 0.4 from A */
  const double A[3] = {3, 9.8, 5}, B[3] = {16, -9.8, 5};
  CHECK(pair_clusters(A, B, &le, 1.5) == 1, "LE image touches");
  CHECK(pair_clusters(B, A, &le, 1.5) == 1, "LE image, order swapped");
  CHECK(pair_clusters(A, B, &per, 1.5) == 2, "naive periodic image does not");
  CHECK(pair_clusters(A, B, &walls, 1.5) == 2, "walls: no y image");
  /* the reverse: straight above in x touches only without the shift */
  const double C[3] = {3, 9.8, 10}, E[3] = {3, -9.8, 10};
  CHECK(pair_clusters(C, E, &per, 1.5) == 1, "periodic touches");
  CHECK(pair_clusters(C, E, &le, 1.5) == 2, "sheared image does not");
  CHECK(pair_clusters(E, C, &le, 1.5) == 2, "sheared image, order swapped");
  /* the shift is taken mod Lx, of either sign */
  for (int m = -3; m <= 3; m++) {
    sqw_cluster_box b = le;
    b.shift = 7 + 20.0 * m;
    CHECK(pair_clusters(A, B, &b, 1.5) == 1 && pair_clusters(C, E, &b, 1.5) == 2,
          "shift 7 %+d Lx", m);
  }
  /* coordinates given as images, up to two boxes away, are the same point:
   * (x, y) ~ (x + k D + a Lx, y + k Ly) */
  for (int k = -2; k <= 2; k++)
    for (int ax = -1; ax <= 1; ax++) {
      const double Bk[3] = {B[0] + 7.0 * k + 20.0 * ax, B[1] + 20.0 * k, B[2] - 40.0 * ax};
      CHECK(pair_clusters(A, Bk, &le, 1.5) == 1, "B as image k=%d a=%d", k, ax);
    }
  /* just below / at the cutoff across the boundary: dx = 0, |dy| = 1.5 */
  const double P[3] = {3, 9.25, 5}, Q[3] = {16, -9.25, 5};
  CHECK(pair_clusters(P, Q, &le, 1.5) == 2, "LE at the cutoff");
  CHECK(pair_clusters(P, Q, &le, 1.5000001) == 1, "LE below the cutoff");
  /* walls: the x image still counts */
  const double W1[3] = {0.2, 9, 0}, W2[3] = {19.5, 9, 0};
  CHECK(pair_clusters(W1, W2, &walls, 1.5) == 1, "walls: x image");
}

/* O(n^2) oracle: a pair touches if one of its images (y image b = -1, 0,
 * 1 shifted by b D in x, then the nearest x and z images) is closer than
 * the cutoff; components by label propagation.  Positions in the box. */
typedef struct oracle_box { double L[3], D; int pery; } oracle_box;

/* d (within two periods of 0) moved to its nearest image, |d| <= L/2 */
static double nearest(double d, double L) {
  while (d > L / 2) d -= L;
  while (d < -L / 2) d += L;
  return d;
}

static int oracle_touch(const double *a, const double *b, const oracle_box *o,
                        double rc) {
  double dz = nearest(a[2] - b[2], o->L[2]);
  if (fabs(dz) >= rc) return 0;
  for (int img = -1; img <= 1; img++) {
    if (img && !o->pery) continue;
    double dy = a[1] - (b[1] + img * o->L[1]);
    if (fabs(dy) >= rc) continue;
    double dx = nearest(a[0] - (b[0] + img * o->D), o->L[0]);
    if (dx * dx + dy * dy + dz * dz < rc * rc) return 1;
  }
  return 0;
}

static void oracle_labels(const double *p, size_t n, const oracle_box *o,
                          double rc, size_t *lab) {
  size_t *edges = NULL, ne = 0, cap = 0;
  for (size_t i = 0; i < n; i++)
    for (size_t j = i + 1; j < n; j++)
      if (oracle_touch(p + 3 * i, p + 3 * j, o, rc)) {
        if (ne == cap) cap = cap ? 2 * cap : 1024, edges = realloc(edges, 2 * cap * sizeof *edges);
        edges[2 * ne] = i, edges[2 * ne + 1] = j, ne++;
      }
  for (size_t i = 0; i < n; i++) lab[i] = i;
  for (int changed = 1; changed;) {
    changed = 0;
    for (size_t e = 0; e < ne; e++) {
      size_t *a = lab + edges[2 * e], *b = lab + edges[2 * e + 1];
      if (*a < *b) *b = *a, changed = 1;
      else if (*b < *a) *a = *b, changed = 1;
    }
  }
  /* minimum member index -> 0, 1, 2 ... in order of first appearance */
  size_t *map = malloc(n * sizeof *map), next = 0;
  for (size_t i = 0; i < n; i++) map[i] = SIZE_MAX;
  for (size_t i = 0; i < n; i++) {
    if (map[lab[i]] == SIZE_MAX) map[lab[i]] = next++;
    lab[i] = map[lab[i]];
  }
  free(map);
  free(edges);
}

static void against_oracle(void) {
  /* shifts in units of Lx; the last case is walls */
  const double shifts[] = {0, 0.179, -0.41, 25.03, 0.5, 1 - 1e-13};
  const double density[] = {0.05, 0.25}; /* below and above percolation */
  size_t n = 2000;
  double *p = malloc(3 * n * sizeof *p), *raw = malloc(3 * n * sizeof *raw);
  size_t *lab = malloc(n * sizeof *lab), *ref = malloc(n * sizeof *ref);
  for (unsigned long seed = 1; seed <= 3; seed++)
    for (int di = 0; di < 2; di++)
      for (int si = 0; si < 7; si++) {
        gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
        gsl_rng_set(r, seed * 100 + (unsigned long)(di * 10 + si));
        double V = (double)n / density[di], c = cbrt(V);
        oracle_box o = {{1.2 * c, c, c / 1.2}, 0, si < 6};
        double D = si < 6 ? shifts[si] * o.L[0] : 3.3;
        o.D = si < 6 ? fmod(D, o.L[0]) : 0;
        if (o.D < 0) o.D += o.L[0];
        sqw_cluster_box box = {{o.L[0], o.L[1], o.L[2]}, D, o.pery};
        for (size_t i = 0; i < n; i++) {
          for (int d = 0; d < 3; d++) p[3 * i + d] = (gsl_rng_uniform(r) - 0.5) * o.L[d];
          /* hand the library an arbitrary image of the same point */
          long k = (long)gsl_rng_uniform_int(r, 5) - 2, a = (long)gsl_rng_uniform_int(r, 3) - 1;
          if (!o.pery) k = 0;
          raw[3 * i] = p[3 * i] + k * o.D + a * o.L[0];
          raw[3 * i + 1] = p[3 * i + 1] + k * o.L[1];
          raw[3 * i + 2] = p[3 * i + 2] - a * o.L[2];
        }
        gsl_rng_free(r);
        oracle_labels(p, n, &o, 1.5, ref);
        sqw_cluster_stats s = run(raw, n, &box, 1.5, lab);
        CHECK(memcmp(lab, ref, n * sizeof *lab) == 0,
              "oracle: seed %lu density %g shift case %d (%zu clusters)", seed,
              density[di], si, s.n_clusters);
        if (seed == 1 && si == 1)
          CHECK(di == 0 ? s.largest < 50 : s.largest > 500,
                "density %g: largest %zu (a non-trivial test needs both regimes)",
                density[di], s.largest);
      }
  free(p), free(raw), free(lab), free(ref);
}

/* st is `want`, and err holds it with a message naming param (shared
 * with test_cluster_theory.c). */
int cluster_status_is(int st, int want, const sqw_error *err, const char *param) {
  return st == want && err->status == want && strstr(err->message, param) != NULL;
}

static int is_einval(int st, const sqw_error *err, const char *param) {
  return cluster_status_is(st, SQW_EINVAL, err, param);
}

static void bad_input(void) {
  double p[6] = {1, 1, 1, 2, 1, 1};
  size_t lab[2] = {77, 77}, hist[3] = {77, 77, 77};
  sqw_cluster_stats s = {77, 77, 77, 77};
  struct { sqw_cluster_box box; double rc; const char *param; } cases[] = {
      {{{0, 20, 20}, 0, 1}, 1.5, "box->L[0]"},
      {{{20, -1, 20}, 0, 1}, 1.5, "box->L[1]"},
      {{{20, 20, NAN}, 0, 1}, 1.5, "box->L[2]"},
      {{{20, 20, INFINITY}, 0, 1}, 1.5, "box->L[2]"},
      {{{20, 20, 1.1e100}, 0, 1}, 1.5, "box->L[2]"},
      {{{20, 20, 20}, NAN, 1}, 1.5, "box->shift"},
      {{{20, 20, 20}, INFINITY, 0}, 1.5, "box->shift"},
      {{{20, 20, 20}, 0, 2}, 1.5, "box->periodic_y"},
      {{{20, 20, 20}, 0, 1}, 0, "cutoff"},
      {{{20, 20, 20}, 0, 1}, -1, "cutoff"},
      {{{20, 20, 20}, 0, 1}, NAN, "cutoff"},
      {{{20, 20, 20}, 0, 1}, 10, "cutoff"},
      {{{20, 2.9, 20}, 0, 0}, 1.5, "cutoff"},
  };
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
    sqw_error err = {0};
    int st = sqw_cluster_find(p, 2, &cases[c].box, cases[c].rc, lab, hist, &s, &err);
    CHECK(is_einval(st, &err, cases[c].param), "case %zu: %d '%s'", c, st, err.message);
  }
  sqw_error err = {0};
  CHECK(is_einval(sqw_cluster_find(NULL, 2, &cube20, 1.5, lab, hist, &s, &err), &err, "pos"), "pos");
  CHECK(is_einval(sqw_cluster_find(p, 2, NULL, 1.5, lab, hist, &s, &err), &err, "box"), "box");
  CHECK(is_einval(sqw_cluster_find(p, 2, &cube20, 1.5, lab, hist, NULL, &err), &err, "out"), "out");
  for (int i = 0; i < 6; i++) {
    double q[6] = {1, 1, 1, 2, 1, 1};
    q[i] = i % 2 ? NAN : -INFINITY;
    char want[32];
    snprintf(want, sizeof want, "pos[%d]", i);
    CHECK(is_einval(sqw_cluster_find(q, 2, &cube20, 1.5, lab, hist, &s, &err), &err, want),
          "non-finite pos[%d]: '%s'", i, err.message);
  }
  double far[6] = {1, 0x1p50 * 20 * 1.01, 1, 2, 1, 1};
  CHECK(is_einval(sqw_cluster_find(far, 2, &cube20, 1.5, lab, hist, &s, &err), &err, "pos[1]"),
        "y beyond 2^50 Ly: '%s'", err.message);
  CHECK(sqw_cluster_find(NULL, 2, &cube20, 1.5, lab, hist, &s, NULL) == SQW_EINVAL, "NULL err");
  CHECK(lab[0] == 77 && lab[1] == 77 && hist[0] == 77 && hist[2] == 77 && s.n == 77 &&
            s.M2 == 77, "outputs written on failure");
  /* labels and size_hist may be NULL */
  CHECK(sqw_cluster_find(p, 2, &cube20, 1.5, NULL, NULL, &s, NULL) == SQW_OK && s.n_clusters == 1,
        "NULL labels and size_hist");
  /* a huge box with a tiny cutoff: the grid stays bounded */
  sqw_cluster_box huge = {{1e100, 1e100, 1e100}, 3e99, 1};
  CHECK(sqw_cluster_find(p, 2, &huge, 1e-300, NULL, NULL, &s, NULL) == SQW_OK && s.n_clusters == 2,
        "huge box");
  /* far images, with walls any y: still the same point */
  sqw_cluster_box walls = {{20, 20, 20}, 0, 0};
  double w[6] = {1e300, 1e300, -1e300, 1e300 + 0, 1e300, -1e300};
  CHECK(sqw_cluster_find(w, 2, &walls, 1.5, NULL, NULL, &s, NULL) == SQW_OK && s.n_clusters == 1,
        "far coordinates with walls");
}

/* Mean cluster size of an ideal gas (Poisson points, density rho, cutoff
 * a, eta = rho (4/3) pi a^3): a particle x is in 0's cluster if |x| < a,
 * or, to the next order, if some third point is within a of both, so
 * M2 = 1 + eta + (17/32) eta^2 + O(eta^3), with 17/32 = 1 - (1/V^2)
 * Int_{r<a} V_overlap(r) d^3r.  (M2 - 1 - eta)/eta^2 at eta = 0.2 and
 * 0.3, 16 seeds of n = 5e4 each, extrapolated linearly to eta = 0,
 * gives c2 = 0.479 +- 0.061 (measured: 0.568 +- 0.019 and 0.613 +-
 * 0.010, so the eta^3 coefficient is about 0.25).  The band: 4 standard
 * errors from the seed scatter. */
static void ideal_gas_series(void) {
  const size_t n = 50000;
  const double rc = 1.5, V = 4.0 / 3 * M_PI * rc * rc * rc, etas[2] = {0.2, 0.3};
  double mean[2], var[2];
  double *p = malloc(3 * n * sizeof *p);
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  for (int e = 0; e < 2; e++) {
    double L = cbrt((double)n * V / etas[e]), s = 0, ss = 0;
    const int seeds = 16;
    for (int k = 0; k < seeds; k++) {
      gsl_rng_set(r, 1000 + (unsigned long)k);
      for (size_t i = 0; i < 3 * n; i++) p[i] = gsl_rng_uniform(r) * L;
      sqw_cluster_box box = {{L, L, L}, 0.3 * L, 1};
      sqw_cluster_stats st;
      CHECK(sqw_cluster_find(p, n, &box, rc, NULL, NULL, &st, NULL) == SQW_OK, "ideal gas");
      double c2 = (st.M2 - 1 - etas[e]) / (etas[e] * etas[e]);
      s += c2, ss += c2 * c2;
    }
    mean[e] = s / seeds;
    var[e] = (ss / seeds - mean[e] * mean[e]) / (seeds - 1); /* of the mean */
  }
  gsl_rng_free(r);
  free(p);
  double c2 = 3 * mean[0] - 2 * mean[1], err = sqrt(9 * var[0] + 4 * var[1]);
  if (getenv("SQW_VERBOSE"))
    fprintf(stderr, "ideal gas: c2_eff %.4f +- %.4f, %.4f +- %.4f; c2 = %.4f +- %.4f\n",
            mean[0], sqrt(var[0]), mean[1], sqrt(var[1]), c2, err);
  CHECK(fabs(c2 - 17.0 / 32) < 4 * err && err < 0.1, "c2 = %.3f +- %.3f, want 17/32", c2, err);
}

/* CPU seconds of sqw_cluster_find on n random points at phi = 0.01 (cutoff
 * 1.5, a Lees-Edwards shift), the best of `reps` runs after one untimed
 * run (the first call pays the page faults of fresh memory); M2 through
 * *M2. */
static double cpu_time(size_t n, int reps, double *M2) {
  double L = cbrt((double)n * M_PI / (6 * 0.01)), best = INFINITY;
  double *p = malloc(3 * n * sizeof *p);
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 42);
  for (size_t i = 0; i < 3 * n; i++) p[i] = gsl_rng_uniform(r) * L;
  gsl_rng_free(r);
  sqw_cluster_box box = {{L, L, L}, 0.37 * L, 1};
  for (int k = -1; k < reps; k++) {
    struct timespec t0, t1;
    sqw_cluster_stats s;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t0);
    int st = sqw_cluster_find(p, n, &box, 1.5, NULL, NULL, &s, NULL);
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t1);
    CHECK(st == SQW_OK, "status %d", st);
    *M2 = s.M2;
    if (k >= 0) best = fmin(best, (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec));
  }
  free(p);
  return best;
}

/* Cost: n = 1e5 random points at phi = 0.01 (L = 173.6) take 0.13 s of
 * CPU here (-O2, shared machine), n = 12500 9 ms: 8 times the particles,
 * about 15 times the time (O(n) with the caches missing more at 1e5;
 * O(n^2) would give 64).  The ratio, unlike the time, holds under
 * sanitizers and valgrind. */
static void cost(void) {
  double M2s, M2b;
  double small = cpu_time(12500, 3, &M2s), big = cpu_time(100000, 3, &M2b);
  /* random points: M2 - 1 = the mean number of others in one's cluster,
   * n* (4/3) pi rc^3 = 0.27 to first order in the density */
  CHECK(M2b > 1.2 && M2b < 1.5 && fabs(M2s - M2b) < 0.05, "M2 %g %g", M2s, M2b);
  CHECK(big / small < 24, "8x the particles took %.1fx the CPU time", big / small);
  if (getenv("SQW_VERBOSE"))
    fprintf(stderr, "clusters: n = 1e5 in %.4f s CPU, n = 12500 in %.4f s (ratio %.1f), M2 %.4f\n",
            big, small, big / small, M2b);
}

/* Defined in lib/clusters/cluster.c (not in the API): sqw_cluster_find with
 * the number of cell look-ups and pair tests it made in *ops. */
int sqw_clusters_counted(const double *pos, size_t n, const sqw_cluster_box *box,
                         double cutoff, size_t *labels, size_t *size_hist,
                         sqw_cluster_stats *out, size_t *ops, sqw_error *err);

/* The hostile layouts of cost_hostile: n points, a fixed seed. */
enum { COINCIDENT, BLOB, WALL_LINE, WALL_FAR, TINY_CUTOFF, HUGE_BOX, NARROW_BOX, NLAYOUT };
static const char *const layout_name[NLAYOUT] = {
    "coincident", "one blob", "walls, a line in y", "walls, far in y",
    "cutoff 1e-300", "box 1e9 cutoffs", "box 2.1 cutoffs"};

/* The operation count of one layout; *ncl its number of clusters. */
static size_t layout_ops(int kind, size_t n, size_t *ncl) {
  double *p = malloc(3 * n * sizeof *p), rc = 1.5;
  sqw_cluster_box box = {{20, 20, 20}, 7.3, 1};
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 11);
  for (size_t i = 0; i < n; i++)
    for (int d = 0; d < 3; d++) {
      double u = gsl_rng_uniform(r), *x = p + 3 * i + d;
      switch (kind) {
      case COINCIDENT: *x = 3; break;
      case BLOB: *x = 5 + 0.8 * u; break; /* within 0.8 sqrt(3) < rc */
      case WALL_LINE: *x = d == 1 ? 2.0 * (double)i : 20 * u; break;
      case WALL_FAR: *x = d == 1 ? (i % 2 ? 1e12 : -1e12) + 2.0 * (double)i : 5; break;
      case TINY_CUTOFF: *x = i % 2 ? 4 : 4 + 1e-301 * (double)(i % 7); break;
      case HUGE_BOX: *x = 1e3 * u; break;
      case NARROW_BOX: *x = 3.15 * u; break;
      }
    }
  if (kind == WALL_LINE || kind == WALL_FAR) box.periodic_y = 0;
  if (kind == TINY_CUTOFF) rc = 1e-300;
  if (kind == HUGE_BOX) box = (sqw_cluster_box){{1.5e9, 1.5e9, 1.5e9}, 0, 1};
  if (kind == NARROW_BOX) box = (sqw_cluster_box){{3.15, 3.15, 3.15}, 1, 1};
  gsl_rng_free(r);
  sqw_cluster_stats s = {0, 0, 0, 0};
  sqw_error err = {0};
  size_t ops = 0;
  int st = sqw_clusters_counted(p, n, &box, rc, NULL, NULL, &s, &ops, &err);
  CHECK(st == SQW_OK, "%s: status %d '%s'", layout_name[kind], st, err.message);
  *ncl = s.n_clusters;
  free(p);
  return ops;
}

/* Cost on the inputs where a cell list alone is quadratic (every point in
 * a few cells, or cells far apart in y with walls): the operations per
 * point stay bounded and 4 times the points make about 4 times the
 * operations (a quadratic cost makes 16).  Counted operations, unlike
 * times, do not depend on the machine. */
static void cost_hostile(void) {
  for (int k = 0; k < NLAYOUT; k++) {
    size_t n = 5000, c1, c4;
    size_t o1 = layout_ops(k, n, &c1), o4 = layout_ops(k, 4 * n, &c4);
    CHECK(o4 <= 6 * o1 + 1000 && o4 <= 200 * 4 * n, "%s: %zu operations at n = %zu, %zu at %zu",
          layout_name[k], o1, n, o4, 4 * n);
    /* the number of clusters each layout must have */
    size_t want1 = k == WALL_LINE || k == WALL_FAR ? n : k == TINY_CUTOFF ? 1 : 0;
    if (k <= BLOB || k == NARROW_BOX) want1 = 1;
    if (want1)
      CHECK(c1 == want1 && c4 == (want1 == 1 ? 1 : 4 * n), "%s: %zu and %zu clusters",
            layout_name[k], c1, c4);
    if (getenv("SQW_VERBOSE"))
      fprintf(stderr, "clusters cost, %s: %zu and %zu operations, %zu and %zu clusters\n",
              layout_name[k], o1, o4, c1, c4);
  }
}

/* A cutoff whose square underflows: the comparison keeps the pairs
 * closer than it (strictly) and only those. */
static void tiny_cutoff(void) {
  const double rc = 1e-300;
  sqw_cluster_box b = {{10, 10, 10}, 0, 1};
  double near[6] = {1, 1, 1, 1 + 0, 1, 1}, p[6] = {1, 1, 1, 1, 1, 1};
  CHECK(run(near, 2, &b, rc, NULL).n_clusters == 1, "coincident points, cutoff 1e-300");
  /* x = 2^-1000 apart in y: 9.3e-302 < 1e-300 */
  p[4] = 1 + 0; p[1] = 0, p[4] = 0x1p-1000;
  CHECK(run(p, 2, &b, rc, NULL).n_clusters == 1, "9.3e-302 apart at cutoff 1e-300");
  p[4] = 0x1p-990; /* 9.5e-299 */
  CHECK(run(p, 2, &b, rc, NULL).n_clusters == 2, "9.5e-299 apart at cutoff 1e-300");
  p[4] = 1e-300;
  CHECK(run(p, 2, &b, rc, NULL).n_clusters == 2, "exactly at the cutoff 1e-300");
  double sub = 4e-320; /* a subnormal cutoff, a subnormal distance below it */
  p[4] = 3e-320;
  CHECK(run(p, 2, &b, sub, NULL).n_clusters == 1, "3e-320 apart at cutoff 4e-320");
  p[4] = 5e-320;
  CHECK(run(p, 2, &b, sub, NULL).n_clusters == 2, "5e-320 apart at cutoff 4e-320");
  /* sides 1e49 times apart (the fuzzer's find: one side's round-off
   * margin widened the others' windows past int64): pairs along the short
   * sides as in a cube, along the long one only where they are close */
  sqw_cluster_box lng = {{1e50, 10, 10}, 3, 1};
  double q[12] = {1, 1, 1, 1, 2.4, 1, 1, 1, 9.9, 4e49, 5, 5}; /* the third through z */
  size_t lab[4];
  CHECK(run(q, 4, &lng, 1.5, lab).n_clusters == 2 && lab[0] == lab[1] && lab[1] == lab[2] && lab[3] == 1,
        "a box of 1e50 x 10 x 10: labels %zu %zu %zu %zu", lab[0], lab[1], lab[2], lab[3]);
}

/* The fits and the Smoluchowski M2 on inputs whose squares or inverses
 * overflow or underflow: a refusal (EINVAL or ERANGE, the output left as
 * it was), or success with finite numbers only. */
static int all_finite_d(const double *v, size_t n) {
  for (size_t i = 0; i < n; i++)
    if (!isfinite(v[i])) return 0;
  return 1;
}

static void hostile_fits(void) {
  sqw_error err;
  sqw_fit_m2_result f;
  sqw_fit_m2_opts o = {.t_c = 0, .t_lo = -INFINITY, .t_hi = INFINITY};
  const double t5[5] = {0, 1, 2, 3, 4}, big_t[5] = {0, 1e300, 2e300, 3e300, 4e300};
  const double M2a[5] = {1e300, 1e-300, 1, 1, 1}, M2b[5] = {1, 1.1, 1.2, 1.3, 1.4};
  memset(&f, 0x55, sizeof f);
  CHECK(is_einval(sqw_fit_m2(t5, M2a, 5, &o, &f, &err), &err, "M2[0]"), "M2 = 1e300: %s", err.message);
  CHECK(is_einval(sqw_fit_m2(big_t, M2b, 5, &o, &f, &err), &err, "t[1]"), "t = 1e300: %s", err.message);
  o.fix_alpha1 = 1, o.alpha1_value = 1e300;
  CHECK(is_einval(sqw_fit_m2(t5, M2b, 5, &o, &f, &err), &err, "alpha1_value"), "%s", err.message);
  unsigned char ff[sizeof f];
  memset(ff, 0x55, sizeof ff);
  CHECK(memcmp(&f, ff, sizeof f) == 0, "a refused fit wrote its output");
  /* at the edges of the accepted range every number stays finite */
  const double edge_t[5] = {-1e100, -5e99, 0, 5e99, 1e100}, edge_M2[5] = {1e-100, 1e100, 1, 1e-100, 1e100};
  o.fix_alpha1 = 0;
  int st = sqw_fit_m2(edge_t, edge_M2, 5, &o, &f, &err);
  CHECK(st == SQW_ERANGE || (st == SQW_OK && all_finite_d(&f.alpha1, 7)), "edge M2 fit: %d", st);
  sqw_fit_powerlaw_result p;
  double c[6] = {0, 1e308, 5, 3, 2, 1};
  CHECK(is_einval(sqw_fit_powerlaw(c, 6, 1, 5, &p, &err), &err, "counts[1]"), "counts 1e308: %s", err.message);
  c[1] = 1e100, c[2] = 1e-100, c[3] = 1e100;
  st = sqw_fit_powerlaw(c, 6, 1, 5, &p, &err);
  CHECK(st == SQW_ERANGE || (st == SQW_OK && all_finite_d(&p.beta, 6)), "edge counts: %d", st);
  c[2] = 1e-320;
  CHECK(is_einval(sqw_fit_powerlaw(c, 6, 1, 5, &p, &err), &err, "counts[2]"), "subnormal count: %s", err.message);
  double M2 = 77, tg = 77;
  CHECK(cluster_status_is(sqw_smol_product_M2(1e-320, 1, 0, &M2, &tg, &err), SQW_ERANGE, &err, "K0"),
        "K0 = 1e-320: %s", err.message);
  CHECK(M2 == 77 && tg == 77, "a refused M2 wrote %g %g", M2, tg);
  CHECK(sqw_smol_product_M2(1e-300, 1, 1e299, &M2, &tg, &err) == SQW_OK && M2 > 1.11 && M2 < 1.12 &&
            fabs(tg - 1e300) < 1e286,
        "K0 = 1e-300: M2 %g, t_g %g", M2, tg);
}

/* The red team's case (issue 20): alpha1 held at 1e100, two times 1e-100
 * apart: alpha2 = 1e200 is finite but its error sqrt(s^2 / sxx) is not. */
static void fit_error_overflow(void) {
  sqw_error err;
  sqw_fit_m2_result f;
  memset(&f, 0x55, sizeof f);
  unsigned char ff[sizeof f];
  memset(ff, 0x55, sizeof ff);
  const double t[2] = {0, 1e-100}, M2[2] = {3, 0.75};
  sqw_fit_m2_opts o = {.t_c = 0, .t_lo = -1, .t_hi = 1, .fix_alpha1 = 1, .alpha1_value = 1e100};
  int st = sqw_fit_m2(t, M2, 2, &o, &f, &err);
  CHECK(cluster_status_is(st, SQW_ERANGE, &err, "alpha2_err") && strstr(err.message, "overflows"),
        "alpha2_err overflow: status %d, %s (alpha2 %g, alpha2_err %g)", st, err.message, f.alpha2,
        f.alpha2_err);
  CHECK(memcmp(&f, ff, sizeof f) == 0, "an overflowing fit wrote its output");
}

/* 10^u, u uniform in [lo, hi], with a random sign if sign. */
static double log_uniform(gsl_rng *r, double lo, double hi, int sign) {
  double v = pow(10, lo + (hi - lo) * gsl_rng_uniform(r));
  return sign && gsl_rng_uniform(r) < 0.5 ? -v : v;
}

/* Random inputs inside the documented ranges of the three fits (seeded):
 * every call is SQW_OK with finite outputs, or a refusal (SQW_ERANGE for
 * an overflow, SQW_EINVAL only for the documented degenerate windows,
 * SQW_ENOCONV for a likelihood without a maximum) that leaves its output
 * as it was and says so in err.  Both outcomes must occur, so that the
 * test reaches the overflow paths. */
static void fit_fuzz(void) {
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 20);
  sqw_error err;
  int n_ok = 0, n_range = 0, bad = 0;
  unsigned char ff[sizeof(sqw_fit_m2_result)];
  memset(ff, 0x55, sizeof ff);
  for (int c = 0; c < 4000; c++) {
    double t[8], M2[8];
    size_t n = 2 + gsl_rng_uniform_int(r, 7);
    sqw_fit_m2_opts o = {0};
    o.t_c = gsl_rng_uniform(r) < 0.5 ? 0 : log_uniform(r, -100, 99, 1);
    o.t_lo = -INFINITY, o.t_hi = INFINITY;
    o.fix_alpha1 = gsl_rng_uniform(r) < 0.5;
    o.alpha1_value = gsl_rng_uniform(r) < 0.1 ? 0 : log_uniform(r, -100, 100, 1);
    double scale = log_uniform(r, -100, 99, 0); /* the times' spread, often tiny */
    for (size_t i = 0; i < n; i++) {
      /* |t - t_c| <= 2 scale < 1e100; now and then a repeated time */
      double x = i > 0 && gsl_rng_uniform(r) < 0.1 ? t[i - 1] - o.t_c : scale * (2 * gsl_rng_uniform(r) - 1);
      t[i] = o.t_c + x;
      M2[i] = log_uniform(r, -100, 100, 0);
    }
    size_t p = o.fix_alpha1 ? 1 : 2, distinct = 0;
    for (size_t i = 0; i < n; i++) {
      size_t j = 0;
      while (j < i && t[j] - o.t_c != t[i] - o.t_c) j++;
      distinct += j == i;
    }
    sqw_fit_m2_result f;
    memset(&f, 0x55, sizeof f);
    int st = sqw_fit_m2(t, M2, n, &o, &f, &err);
    if (st == SQW_OK) {
      n_ok++;
      if (!(all_finite_d(&f.alpha1, 7) && f.n_used == n && f.K0 == f.alpha2 &&
            (o.fix_alpha1 ? f.alpha1 == o.alpha1_value && f.alpha1_err == 0 : 1))) {
        if (bad++ < 5)
          fprintf(stderr, "fit_fuzz m2 case %d: OK with alpha1 %g alpha2 %g errs %g %g cov %g rms %g\n",
                  c, f.alpha1, f.alpha2, f.alpha1_err, f.alpha2_err, f.cov, f.rms);
      }
    } else {
      n_range += st == SQW_ERANGE;
      /* EINVAL: too few points, or (for 2 and more) every x the same */
      int einval_ok = st == SQW_EINVAL && (n < p + 1 || distinct < 2);
      if (!((st == SQW_ERANGE || einval_ok) && err.status == st && memcmp(&f, ff, sizeof f) == 0)) {
        if (bad++ < 5) fprintf(stderr, "fit_fuzz m2 case %d: status %d: %s\n", c, st, err.message);
      }
    }
  }
  CHECK(bad == 0 && n_ok > 1000 && n_range > 100, "sqw_fit_m2 fuzz: %d bad, %d OK, %d ERANGE", bad,
        n_ok, n_range);
  /* the power laws: counts 0 or in [1e-100, 1e100] (least squares), any
   * finite count >= 0 (maximum likelihood) */
  int ok_ls = 0, ok_ml = 0;
  bad = 0;
  for (int c = 0; c < 3000; c++) {
    double counts[12];
    size_t len = 5 + gsl_rng_uniform_int(r, 8), kmin = 1 + gsl_rng_uniform_int(r, 2);
    size_t kmax = kmin + 2 + gsl_rng_uniform_int(r, len - kmin - 2);
    int ml = c % 2;
    counts[0] = 0;
    for (size_t k = 1; k < len; k++)
      counts[k] = gsl_rng_uniform(r) < 0.2 ? 0 : ml ? log_uniform(r, -320, 308, 0) : log_uniform(r, -100, 100, 0);
    sqw_fit_powerlaw_result f;
    memset(&f, 0x55, sizeof f);
    unsigned char pf[sizeof f];
    memset(pf, 0x55, sizeof pf);
    int st = ml ? sqw_fit_powerlaw_ml(counts, len, kmin, kmax, &f, &err)
                : sqw_fit_powerlaw(counts, len, kmin, kmax, &f, &err);
    if (st == SQW_OK) {
      ok_ls += !ml, ok_ml += ml;
      if (!all_finite_d(&f.beta, 6) && bad++ < 5)
        fprintf(stderr, "fit_fuzz powerlaw%s case %d: OK with beta %g err %g ln_amp %g err %g\n",
                ml ? "_ml" : "", c, f.beta, f.beta_err, f.ln_amp, f.ln_amp_err);
    } else if (!((st == SQW_ERANGE || st == SQW_EINVAL || st == SQW_ENOCONV) && err.status == st &&
                 memcmp(&f, pf, sizeof f) == 0) && bad++ < 5)
      fprintf(stderr, "fit_fuzz powerlaw%s case %d: status %d: %s\n", ml ? "_ml" : "", c, st,
              err.message);
  }
  CHECK(bad == 0 && ok_ls > 500 && ok_ml > 500, "power-law fuzz: %d bad, %d + %d OK", bad, ok_ls,
        ok_ml);
  gsl_rng_free(r);
}

/* Thread safety: four threads on their own configurations at once give
 * what one thread gives (run under check-tsan's build by hand:
 * build/tsan/tests/test_sqwell cluster). */
typedef struct job { double *p; size_t n; sqw_cluster_box box; size_t *lab; int st; } job;

static void *job_run(void *arg) {
  job *j = arg;
  sqw_cluster_stats s;
  j->st = sqw_cluster_find(j->p, j->n, &j->box, 1.5, j->lab, NULL, &s, NULL);
  return NULL;
}

static void threads(void) {
  enum { NT = 4 };
  size_t n = 3000;
  job jobs[NT];
  pthread_t th[NT];
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 99);
  for (int k = 0; k < NT; k++) {
    double L = cbrt((double)n / 0.15);
    job j = {malloc(3 * n * sizeof(double)), n, {{L, L, L}, 0.3 * k * L, k < 3},
             malloc(n * sizeof(size_t)), -1};
    for (size_t i = 0; i < 3 * n; i++) j.p[i] = gsl_rng_uniform(r) * L;
    jobs[k] = j;
  }
  gsl_rng_free(r);
  for (int k = 0; k < NT; k++) pthread_create(&th[k], NULL, job_run, &jobs[k]);
  for (int k = 0; k < NT; k++) pthread_join(th[k], NULL);
  size_t *lab = malloc(n * sizeof *lab);
  for (int k = 0; k < NT; k++) {
    sqw_cluster_stats s;
    int st = sqw_cluster_find(jobs[k].p, n, &jobs[k].box, 1.5, lab, NULL, &s, NULL);
    CHECK(jobs[k].st == SQW_OK && st == SQW_OK && memcmp(lab, jobs[k].lab, n * sizeof *lab) == 0,
          "thread %d differs from the sequential run", k);
    free(jobs[k].p);
    free(jobs[k].lab);
  }
  free(lab);
}

/* The layouts of sqwell_cluster.h, pinned as tests/test_abi.c pins
 * sqwell.h's (LP64): box and stats frozen, the fit structs with reserved
 * space at the end. */
static void abi_layout(void) {
  const size_t D = 8, R = SQW_RESERVED * 8;
  CHECK(sizeof(sqw_cluster_box) == 4 * D + 8, "box %zu", sizeof(sqw_cluster_box));
  CHECK(sizeof(sqw_cluster_stats) == 4 * D, "stats %zu", sizeof(sqw_cluster_stats));
  CHECK(sizeof(sqw_fit_m2_opts) == 5 * D + R && offsetof(sqw_fit_m2_opts, reserved) == 5 * D,
        "m2 opts %zu", sizeof(sqw_fit_m2_opts));
  CHECK(sizeof(sqw_fit_m2_result) == 8 * D + R && offsetof(sqw_fit_m2_result, reserved) == 8 * D,
        "m2 fit %zu", sizeof(sqw_fit_m2_result));
  CHECK(sizeof(sqw_fit_powerlaw_result) == 8 * D + R && offsetof(sqw_fit_powerlaw_result, reserved) == 8 * D,
        "power-law fit %zu", sizeof(sqw_fit_powerlaw_result));
}

void suite_cluster(void) {
  abi_layout();
  known_configurations();
  lees_edwards_images();
  against_oracle();
  bad_input();
  threads();
  ideal_gas_series();
  cost();
  cost_hostile();
  tiny_cutoff();
  hostile_fits();
  fit_error_overflow();
  fit_fuzz();
}
