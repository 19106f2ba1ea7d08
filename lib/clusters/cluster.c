/* SPDX-License-Identifier: GPL-3.0-or-later */
/* cluster.c - clusters of a configuration: cell list + union-find
 * (docs/simulation.md section 5), with Lees-Edwards images (section 3). */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "internal.h"
#include "sqwell_cluster.h"

/* The cell grid.  Periodic coordinates are stored wrapped into [0, L);
 * with walls y is kept as given and rows are clamped to [0, nc[1]). */
typedef struct grid {
  double L[3], w[3];  /* box sides and cell widths (w >= cutoff)         */
  size_t nc[3];       /* cells per side                                   */
  double D;           /* Lees-Edwards shift reduced mod Lx                */
  int pery;           /* periodic / Lees-Edwards in y                     */
  double rc2;         /* cutoff^2                                         */
  double reach[3];    /* cutoff plus a round-off margin, per side         */
} grid;

static int check_input(const double *pos, size_t n, const sqw_cluster_box *box,
                       double cutoff, const sqw_cluster_stats *out,
                       sqw_error *err) {
  static const char *const side[3] = {"box->L[0]", "box->L[1]", "box->L[2]"};
  int st;
  if ((st = sqw_check_ptr(err, "box", box))) return st;
  if ((st = sqw_check_ptr(err, "out", out))) return st;
  if (n > 0 && (st = sqw_check_ptr(err, "pos", pos))) return st;
  for (int d = 0; d < 3; d++)
    if ((st = sqw_check_range(err, side[d], box->L[d], 0, 0, SQW_CLUSTER_L_MAX, 1)))
      return st;
  if ((st = sqw_check_range(err, "box->shift", box->shift, -INFINITY, 0,
                            INFINITY, 0)))
    return st;
  if (box->periodic_y != 0 && box->periodic_y != 1)
    return sqw_fail_param(err, SQW_EINVAL, "box->periodic_y", -1, (double)(box->periodic_y),
                    "box->periodic_y = %d: need 1 (periodic or Lees-Edwards) "
                    "or 0 (walls)", box->periodic_y);
  double Lmin = fmin(box->L[0], fmin(box->L[1], box->L[2]));
  if ((st = sqw_check_range(err, "cutoff", cutoff, 0, 0, Lmin / 2, 0)))
    return st;
  for (size_t i = 0; i < 3 * n; i++) {
    if (!isfinite(pos[i]))
      return sqw_fail_param(err, SQW_EINVAL, "pos", (long long)(i), (double)(pos[i]),
                      "pos[%zu] = %g (%c of particle %zu) is not finite", i,
                      pos[i], "xyz"[i % 3], i / 3);
    /* the Lees-Edwards image needs the number of periods in y exactly */
    if (i % 3 == 1 && box->periodic_y && fabs(pos[i]) > 0x1p50 * box->L[1])
      return sqw_fail_param(err, SQW_EINVAL, "pos", (long long)(i), (double)(pos[i]),
                      "pos[%zu] = %g (y of particle %zu): need |y| <= 2^50 Ly "
                      "with Lees-Edwards images", i, pos[i], i / 3);
  }
  return SQW_OK;
}

/* Cells no narrower than the cutoff, at most about 2n + 64 of them (a
 * dilute gas would otherwise get mostly empty cells, or a huge box an
 * unbounded grid). */
static void grid_init(grid *g, const sqw_cluster_box *box, double cutoff,
                      size_t n) {
  double nc[3], limit = 2.0 * (double)n + 64;
  for (int d = 0; d < 3; d++) {
    g->L[d] = box->L[d];
    nc[d] = fmin(fmax(floor(box->L[d] / (cutoff * (1 + 1e-6))), 1), 0x1p40);
  }
  while (nc[0] * nc[1] * nc[2] > limit) {
    int d = nc[0] >= nc[1] ? 0 : 1;
    if (nc[2] > nc[d]) d = 2;
    nc[d] = floor(nc[d] / 2);
  }
  for (int d = 0; d < 3; d++) {
    g->nc[d] = (size_t)nc[d];
    g->w[d] = g->L[d] / nc[d];
  }
  g->pery = box->periodic_y;
  g->D = g->pery ? fmod(box->shift, g->L[0]) : 0;
  g->rc2 = cutoff * cutoff;
  /* the cell of a partner is found from coordinates within this reach
   * (coordinates along d lie in (-L[d], 2 L[d]): the margin covers their
   * round-off and stays far below a cell, so a window spans <= 4 cells) */
  for (int d = 0; d < 3; d++)
    g->reach[d] = cutoff + 1e-7 * cutoff + 8 * DBL_EPSILON * g->L[d];
}

/* u wrapped into [0, L) (fmod is exact), and the number of periods k
 * taken off (exact while |u| <= 2^50 L, which check_input ensures where
 * k matters). */
static double wrap(double u, double L, double *k) {
  double r = fmod(u, L);
  if (r < 0) r += L;
  if (r >= L) r = 0; /* r + L rounded up to L: u is a multiple of L */
  if (k) *k = nearbyint((u - r) / L);
  return r;
}

/* Particle i's coordinates in the grid's frame (a Lees-Edwards crossing of
 * y moves x by the shift, docs/simulation.md section 3). */
static void place(const grid *g, const double *p, double *q) {
  double k = 0, x = p[0];
  if (g->pery) {
    q[1] = wrap(p[1], g->L[1], &k);
    x -= k * g->D;
  } else {
    q[1] = p[1];
  }
  q[0] = wrap(x, g->L[0], NULL);
  q[2] = wrap(p[2], g->L[2], NULL);
}

/* Cell index along d of coordinate u, clamped (walls, round-off). */
static size_t cell_of(const grid *g, int d, double u) {
  double f = floor(u / g->w[d]);
  if (f < 0) f = 0;
  if (f > (double)(g->nc[d] - 1)) f = (double)(g->nc[d] - 1);
  return (size_t)f;
}

/* The pair rule of docs/simulation.md section 3 on grid coordinates. */
static int touching(const grid *g, const double *a, const double *b) {
  double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  if (g->pery) {
    if (dy > g->L[1] / 2) dy -= g->L[1], dx -= g->D;
    else if (dy < -g->L[1] / 2) dy += g->L[1], dx += g->D;
  }
  dx -= g->L[0] * nearbyint(dx / g->L[0]);
  dz -= g->L[2] * nearbyint(dz / g->L[2]);
  return dx * dx + dy * dy + dz * dz < g->rc2;
}

/* Root of i, halving the path on the way (amortised near O(1)). */
static size_t find(size_t *parent, size_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

static void unite(size_t *parent, size_t *rank, size_t i, size_t j) {
  size_t a = find(parent, i), b = find(parent, j);
  if (a == b) return;
  if (rank[a] < rank[b]) { size_t t = a; a = b; b = t; }
  parent[b] = a;
  if (rank[a] == rank[b]) rank[a]++;
}

/* The candidate cells along a periodic side d around u: [*lo, *hi] as
 * unwrapped indices, or the whole side when the window covers it. */
static void window(const grid *g, int d, double u, long long *lo,
                   long long *hi) {
  *lo = (long long)floor((u - g->reach[d]) / g->w[d]);
  *hi = (long long)floor((u + g->reach[d]) / g->w[d]);
  if (*hi - *lo + 1 >= (long long)g->nc[d]) *lo = 0, *hi = (long long)g->nc[d] - 1;
}

static size_t wrap_index(long long k, size_t nc) {
  long long m = k % (long long)nc;
  return (size_t)(m < 0 ? m + (long long)nc : m);
}

/* Joins particle s (in cell order) with every t > s it touches, looking
 * only in the cells that can hold a partner (or one of its images):
 * cell c holds the particles start[c] .. start[c+1]-1. */
static void join_neighbours(const grid *g, const double *q, const size_t *start,
                            size_t s, size_t *parent, size_t *rank) {
  const double *qs = q + 3 * s;
  long long ylo, yhi, zlo, zhi;
  if (g->pery) {
    ylo = (long long)floor((qs[1] - g->reach[1]) / g->w[1]);
    yhi = (long long)floor((qs[1] + g->reach[1]) / g->w[1]);
  } else {
    ylo = (long long)cell_of(g, 1, qs[1] - g->reach[1]);
    yhi = (long long)cell_of(g, 1, qs[1] + g->reach[1]);
  }
  window(g, 2, qs[2], &zlo, &zhi);
  for (long long ry = ylo; ry <= yhi; ry++) {
    /* b = images up (+1) or down (-1) in y: their x is offset by b D */
    long long nyl = (long long)g->nc[1];
    long long b = ry >= 0 ? ry / nyl : -((-ry + nyl - 1) / nyl);
    size_t row = (size_t)(ry - b * nyl);
    long long xlo, xhi;
    window(g, 0, qs[0] - (double)b * g->D, &xlo, &xhi);
    for (long long rx = xlo; rx <= xhi; rx++)
      for (long long rz = zlo; rz <= zhi; rz++) {
        size_t c = (wrap_index(rx, g->nc[0]) * g->nc[1] + row) * g->nc[2] +
                   wrap_index(rz, g->nc[2]);
        for (size_t t = start[c] > s ? start[c] : s + 1; t < start[c + 1]; t++)
          if (touching(g, qs, q + 3 * t)) unite(parent, rank, s, t);
      }
  }
}

/* Labels by first appearance in the caller's order (sorted index of
 * particle i: inv[i]), sizes, histogram and M2 from the forest. */
static void summarise(size_t n, size_t *parent, const size_t *inv, size_t *label,
                      size_t *size, size_t *labels, size_t *size_hist,
                      sqw_cluster_stats *out) {
  size_t nclu = 0, largest = 0;
  for (size_t i = 0; i < n; i++) label[i] = SIZE_MAX;
  for (size_t i = 0; i < n; i++) {
    size_t r = find(parent, inv[i]);
    if (label[r] == SIZE_MAX) size[nclu] = 0, label[r] = nclu++;
    size[label[r]]++;
    if (labels) labels[i] = label[r];
  }
  double s2 = 0;
  if (size_hist)
    for (size_t k = 0; k <= n; k++) size_hist[k] = 0;
  for (size_t c = 0; c < nclu; c++) {
    s2 += (double)size[c] * (double)size[c];
    if (size[c] > largest) largest = size[c];
    if (size_hist) size_hist[size[c]]++;
  }
  out->n = n;
  out->n_clusters = nclu;
  out->largest = largest;
  out->M2 = n ? s2 / (double)n : 0;
}

SQW_API int sqw_clusters(const double *pos, size_t n, const sqw_cluster_box *box,
                         double cutoff, size_t *labels, size_t *size_hist,
                         sqw_cluster_stats *out, sqw_error *err) {
  int st = check_input(pos, n, box, cutoff, out, err);
  if (st) return st;
  grid g;
  grid_init(&g, box, cutoff, n);
  size_t ncell = g.nc[0] * g.nc[1] * g.nc[2];
  if (n > SIZE_MAX / 128) /* ncell <= 2n + 64: both blocks below 80n + 1100 bytes */
    return sqw_fail_param(err, SQW_ENOMEM, "n", -1, (double)(n), "n = %zu particles: workspace too large", n);
  /* cell, inv, parent, rank, label, size: 6n; start: ncell + 1; fill:
   * ncell.  The particles are sorted by cell (a stable counting sort) so
   * that a cell's neighbours lie close in memory (at n = 1e5, 1.3-1.5
   * times faster than a linked cell list, single calls). */
  size_t *ws = malloc((6 * n + 2 * ncell + 1) * sizeof *ws);
  double *q = malloc((6 * n + 1) * sizeof *q);
  if (!ws || !q) {
    free(ws);
    free(q);
    return sqw_fail(err, SQW_ENOMEM, "sqw_clusters: no memory for %zu particles", n);
  }
  size_t *cell = ws, *inv = ws + n, *parent = ws + 2 * n, *rank = ws + 3 * n,
         *label = ws + 4 * n, *size = ws + 5 * n, *start = ws + 6 * n,
         *fill = start + ncell + 1;
  double *qs = q + 3 * n; /* the coordinates in cell order */
  for (size_t c = 0; c <= ncell; c++) start[c] = 0;
  for (size_t i = 0; i < n; i++) {
    double *qi = q + 3 * i;
    place(&g, pos + 3 * i, qi);
    cell[i] = (cell_of(&g, 0, qi[0]) * g.nc[1] + cell_of(&g, 1, qi[1])) * g.nc[2] +
              cell_of(&g, 2, qi[2]);
    start[cell[i] + 1]++;
  }
  for (size_t c = 0; c < ncell; c++) start[c + 1] += start[c], fill[c] = start[c];
  for (size_t i = 0; i < n; i++) {
    size_t s = fill[cell[i]]++;
    inv[i] = s;
    for (size_t d = 0; d < 3; d++) qs[3 * s + d] = q[3 * i + d];
    parent[s] = s;
    rank[s] = 0;
  }
  for (size_t s = 0; s < n; s++) join_neighbours(&g, qs, start, s, parent, rank);
  summarise(n, parent, inv, label, size, labels, size_hist, out);
  free(ws);
  free(q);
  return SQW_OK;
}
