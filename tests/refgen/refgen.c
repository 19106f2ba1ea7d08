/* SPDX-License-Identifier: GPL-3.0-or-later */
/* refgen.c - independent reference values of the reduced integrals.
 *
 * A second method, sharing no code with the library: composite
 * Gauss-Legendre quadrature in long double (64-bit mantissa), the spec's
 * formulas of docs/physics.md sections 2-3 exactly as written (no rewriting,
 * no hard-sphere subtraction), the b-range mapped by b = bmax sin(theta)
 * and geometrically graded panels towards every endpoint kink (theta =
 * pi/2 in b, c = c_lambda in c).  Every value is computed twice, with 32
 * and 40 nodes per panel and different grading, and the relative
 * difference is printed as the self-consistency of the reference.
 *
 *   build/tests/refgen > tests/reference_integrals.txt     (make reference)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

typedef long double ld;
#define PI 3.141592653589793238462643383279502884L

typedef struct { int n; ld x[64], w[64]; } gl_rule;

/* Gauss-Legendre nodes on [-1, 1] by Newton iteration on P_n. */
static void gl_init(gl_rule *r, int n) {
  r->n = n;
  for (int i = 0; i < n; i++) {
    ld x = cosl(PI * (i + 0.75L) / (n + 0.5L)), dp = 0;
    for (int it = 0; it < 100; it++) {
      ld p0 = 1, p1 = x;
      for (int k = 2; k <= n; k++) {
        ld p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1);
      ld dx = p1 / dp;
      x -= dx;
      if (fabsl(dx) < 1e-21L) break;
    }
    r->x[i] = x;
    r->w[i] = 2 / ((1 - x * x) * dp * dp);
  }
}

/* Breakpoints of [a, b]: graded geometrically towards `to` (a or b, ratio
 * q, K panels) after `uniform` equal panels on the other part. */
static int grade(ld a, ld b, int toward_b, int K, ld q, ld *bp) {
  int n = 0;
  ld len = b - a;
  if (toward_b) {
    bp[n++] = a;
    for (int k = 1; k <= K; k++) bp[n++] = b - len * powl(q, k);
    bp[n++] = b;
  } else {
    bp[n++] = a;
    for (int k = K; k >= 1; k--) bp[n++] = a + len * powl(q, k);
    bp[n++] = b;
  }
  return n;
}

typedef struct { ld lambda, cl2, cl; } model;

/* The four b-kernels at speed c: zeta1, nu0, nu11, nu12 (without the
 * outer prefactors). */
static void inner(const model *m, const gl_rule *g, int K, ld q, ld c,
                  ld out[4]) {
  ld l = m->lambda, N2 = 1 + 2 / (c * c), N = sqrtl(N2);
  int grazing = c * c > m->cl2;
  ld bmax = grazing ? N : l;
  ld bp[80];
  for (int i = 0; i < 4; i++) out[i] = 0;
  int nb = grade(0, PI / 2, 1, K, q, bp);
  for (int p = 0; p + 1 < nb; p++) {
    ld mid = (bp[p] + bp[p + 1]) / 2, half = (bp[p + 1] - bp[p]) / 2;
    for (int i = 0; i < g->n; i++) {
      ld th = mid + half * g->x[i], wt = half * g->w[i];
      ld cs = cosl(th), b = bmax * sinl(th), jac = bmax * cs;
      /* x^2 - b^2 = (x^2 - bmax^2) + bmax^2 cos^2: the same numbers, kept
       * finite at the endpoint where x = bmax */
      ld bc2 = bmax * bmax * cs * cs;
      ld l2mb2 = (grazing ? l * l - N2 : 0) + bc2;
      ld N2mb2 = (grazing ? 0 : N2 - l * l) + bc2;
      ld N2l2mb2 = (grazing ? N2 * (l * l - 1) : l * l * (N2 - 1)) + bc2;
      /* b/bmax may round above 1: clamp before asin */
      ld chi = PI - 2 * asinl(fminl(1, b / l)) - 2 * asinl(fminl(1, b / N)) +
               2 * asinl(b / (N * l));
      ld chi1 = -(b * N2 / sqrtl(l2mb2) + b / sqrtl(N2mb2) -
                  b / sqrtl(N2l2mb2)) * (N2mb2 / N2);
      ld ch = cosl(chi / 2), f = wt * jac * b;
      out[0] += f * N2mb2;
      out[1] += f * sinl(chi) * sinl(chi);
      out[2] += f * N2mb2 * (1 - 3 * ch * ch);
      out[3] += f * chi1 * sinl(2 * chi);
    }
  }
  if (!grazing) return;
  ld th0 = asinl(N / l);
  nb = grade(th0, PI / 2, 1, K, q, bp);
  for (int p = 0; p + 1 < nb; p++) {
    ld mid = (bp[p] + bp[p + 1]) / 2, half = (bp[p + 1] - bp[p]) / 2;
    for (int i = 0; i < g->n; i++) {
      ld th = mid + half * g->x[i], wt = half * g->w[i];
      ld b = l * sinl(th), jac = l * cosl(th);
      ld chi = 2 * asinl(b / (N * l)) - 2 * asinl(fminl(1, b / l));
      out[1] += wt * jac * b * sinl(chi) * sinl(chi);
    }
  }
}

/* res[k][j]: Int c^p d^j w/dT^j B_k dc, k = 0..3, j = 0..2. */
static void outer(const model *m, const gl_rule *g, int K, ld q, ld T,
                  ld res[4][3]) {
  ld cmax = sqrtl(2 * 80 * T), sT = sqrtl(T);
  ld bp[2][1024];
  int nb[2] = {0, 0};
  for (int k = 0; k < 4; k++)
    for (int j = 0; j < 3; j++) res[k][j] = 0;
  /* side 0: [0, min(cl, cmax)], side 1: [cl, cmax] */
  ld top = cmax < m->cl ? cmax : m->cl;
  int nu = (int)ceill(top / (0.5L * sT));
  if (nu > 600) nu = 600;
  for (int i = 0; i <= nu; i++) bp[0][nb[0]++] = top * i / nu;
  if (cmax > m->cl) {
    /* replace the last uniform panel by panels graded towards cl */
    nb[0]--;
    ld a = bp[0][nb[0] - 1];
    ld tmp[80];
    int nt = grade(a, m->cl, 1, K, q, tmp);
    for (int i = 1; i < nt; i++) bp[0][nb[0]++] = tmp[i];
    ld H = fminl(1.0L, cmax - m->cl);
    nt = grade(m->cl, m->cl + H, 0, K, q, tmp);
    for (int i = 0; i < nt; i++) bp[1][nb[1]++] = tmp[i];
    ld rest = cmax - m->cl - H;
    if (rest > 0) {
      int n2 = (int)ceill(rest / (0.5L * sT));
      if (n2 > 600) n2 = 600;
      for (int i = 1; i <= n2; i++) bp[1][nb[1]++] = m->cl + H + rest * i / n2;
    }
  }
  int pw[4] = {5, 7, 7, 7};
  for (int s = 0; s < 2; s++)
    for (int p = 0; p + 1 < nb[s]; p++) {
      ld mid = (bp[s][p] + bp[s][p + 1]) / 2, half = (bp[s][p + 1] - bp[s][p]) / 2;
      for (int i = 0; i < g->n; i++) {
        ld c = mid + half * g->x[i], wt = half * g->w[i];
        ld B[4];
        inner(m, g, K, q, c, B);
        ld c2 = c * c, w = expl(-c2 / (2 * T));
        ld P[3] = {1, c2 / (2 * T * T),
                   c2 * c2 / (4 * T * T * T * T) - c2 / (T * T * T)};
        for (int k = 0; k < 4; k++)
          for (int j = 0; j < 3; j++)
            res[k][j] += wt * powl(c, pw[k]) * w * P[j] * B[k];
      }
    }
}

int main(int argc, char **argv) {
  /* `refgen edges`: the points outside the core box (lambda in [1.05, 5],
   * T in [1e-3, 1e4]), for tests/reference_edges.txt */
  int edges = argc > 1 && argv[1][0] == 'e';
  static const double core_l[] = {1.05, 1.2, 1.5, 2.0, 3.0, 5.0};
  static const double core_T[] = {1e-3, 1e-2, 0.1, 0.5, 0.91, 2.0, 10.0, 100.0, 1e4};
  static const double edge_l[] = {1.01, 1.02, 8.0, 20.0};
  static const double edge_T[] = {1e-5, 1e-4, 0.3, 1e5, 1e6};
  const double *lambdas = edges ? edge_l : core_l, *Ts = edges ? edge_T : core_T;
  size_t nl = edges ? sizeof edge_l / sizeof *edge_l : sizeof core_l / sizeof *core_l;
  size_t nT = edges ? sizeof edge_T / sizeof *edge_T : sizeof core_T / sizeof *core_T;
  static const char *names[4] = {"zeta1", "nu0", "nu11", "nu12_noK"};
  ld pref[4] = {4.0L / 3, 1.0L / 5, 4.0L / 15, 1};
  gl_rule g1, g2;
  gl_init(&g1, 32);
  gl_init(&g2, 40);
  printf("# libsqwell reference values of the reduced integrals (docs/physics.md s.3)\n"
         "# generator: tests/refgen/refgen.c (make reference), independent of lib/:\n"
         "#   long double composite Gauss-Legendre, spec formulas as written,\n"
         "#   b = bmax sin(theta), panels graded towards theta = pi/2 and c = c_lambda.\n"
         "# nu12_noK is the nu12 integral WITHOUT its prefactor K12 (2/5 printed, 1/5 derived).\n"
         "# value, d1 = d/dT, d2 = d2/dT2; selfcheck = max relative difference of the\n"
         "#   three between the 32-node/ratio-0.35 and 40-node/ratio-0.5 runs.\n"
         "# lambda T name value d1 d2 selfcheck\n");
  for (size_t a = 0; a < nl; a++) {
    model m;
    m.lambda = lambdas[a];
    m.cl2 = 2 / ((m.lambda - 1) * (m.lambda + 1));
    m.cl = sqrtl(m.cl2);
    for (size_t t = 0; t < nT; t++) {
      ld r1[4][3], r2[4][3];
      outer(&m, &g1, 22, 0.35L, Ts[t], r1);
      outer(&m, &g2, 33, 0.5L, Ts[t], r2);
      for (int k = 0; k < 4; k++) {
        ld worst = 0;
        for (int j = 0; j < 3; j++) {
          ld d = fabsl(r1[k][j] - r2[k][j]) / fabsl(r2[k][j]);
          if (d > worst) worst = d;
        }
        printf("%.17g %.17g %s %.21Lg %.21Lg %.21Lg %.2Le\n", lambdas[a], Ts[t],
               names[k], pref[k] * r2[k][0], pref[k] * r2[k][1],
               pref[k] * r2[k][2], worst);
        fflush(stdout);
      }
    }
  }
  return 0;
}
