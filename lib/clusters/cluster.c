/* SPDX-License-Identifier: GPL-3.0-or-later */
/* cluster.c - clusters of a configuration: a hashed cell list + union-find
 * (docs/simulation.md section 5), with Lees-Edwards images (section 3).
 *
 * Why it stays O(n): the cells are narrower than cutoff/sqrt(3), so the
 * points of a cell all touch and join without a pair test (where a side
 * would need more than 2^30 such cells, coincident points are merged
 * first, by a hash of their bits); two neighbouring cells are tested pair
 * by pair only if they are not yet joined and their bounding boxes do not
 * keep them apart, and the first touching pair ends the test.  The grid
 * is an array of cells, a bitmap with ranks or a hash table of the
 * occupied cells, whichever stays within O(n) memory. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "sqwell_cluster.h"

/* Cells per periodic side (and y range over the cell width with walls) at
 * most 2^30: a cell index then carries its coordinate to 1e-7 of a cell. */
#define CELLS_MAX 0x1p30

/* The cell grid.  Periodic coordinates are stored wrapped into [0, L);
 * with walls y is kept as given. */
typedef struct grid {
  double L[3], w[3];  /* box sides and cell widths                         */
  double nc[3];       /* cells per periodic side                           */
  double D;           /* Lees-Edwards shift reduced mod Lx                 */
  int pery;           /* periodic / Lees-Edwards in y                      */
  int clique;         /* cell diagonal < cutoff: a cell's points all touch */
  double s1, s2;      /* powers of two with cutoff s1 s2 in [1, 2)        */
  double rs2;         /* (cutoff s1 s2)^2                                  */
  double rc1;         /* cutoff plus a relative margin                     */
  double margin[3];   /* round-off of a coordinate difference along each side */
} grid;

static int check_input(const double *pos, size_t n, const sqw_cluster_box *box,
                       double cutoff, const sqw_cluster_stats *out,
                       sqw_error *err) {
  static const char *const side[3] = {"box->L[0]", "box->L[1]", "box->L[2]"};
  int st;
  if ((st = sqwi_check_ptr(err, "box", box))) return st;
  if ((st = sqwi_check_ptr(err, "out", out))) return st;
  if (n > 0 && (st = sqwi_check_ptr(err, "pos", pos))) return st;
  for (int d = 0; d < 3; d++)
    if ((st = sqwi_check_range(err, side[d], box->L[d], 0, SQWI_OPEN, SQW_CLUSTER_L_MAX, SQWI_CLOSED)))
      return st;
  if ((st = sqwi_check_range(err, "box->shift", box->shift, -INFINITY, SQWI_OPEN,
                            INFINITY, SQWI_OPEN)))
    return st;
  if (box->periodic_y != 0 && box->periodic_y != 1)
    return sqwi_fail_param(err, SQW_EINVAL, "box->periodic_y", -1, (double)(box->periodic_y),
                    "box->periodic_y = %d: need 1 (periodic or Lees-Edwards) "
                    "or 0 (walls)", box->periodic_y);
  double Lmin = fmin(box->L[0], fmin(box->L[1], box->L[2]));
  if ((st = sqwi_check_range(err, "cutoff", cutoff, 0, SQWI_OPEN, Lmin / 2, SQWI_OPEN)))
    return st;
  for (size_t i = 0; i < 3 * n; i++) {
    if (!isfinite(pos[i]))
      return sqwi_fail_param(err, SQW_EINVAL, "pos", (long long)(i), (double)(pos[i]),
                      "pos[%zu] = %g (%c of particle %zu) is not finite", i,
                      pos[i], "xyz"[i % 3], i / 3);
    /* the Lees-Edwards image needs the number of periods in y exactly */
    if (i % 3 == 1 && box->periodic_y && fabs(pos[i]) > 0x1p50 * box->L[1])
      return sqwi_fail_param(err, SQW_EINVAL, "pos", (long long)(i), (double)(pos[i]),
                      "pos[%zu] = %g (y of particle %zu): need |y| <= 2^50 Ly "
                      "with Lees-Edwards images", i, pos[i], i / 3);
  }
  return SQW_OK;
}

/* Cells of width at most cutoff/(sqrt 3 (1 + 1e-6)) (then a cell's
 * diagonal is below the cutoff), fewer when a side would need more than
 * CELLS_MAX of them (a cutoff below 1e-9 of the box: then the cells no
 * longer make cliques).  ymax: the largest |y| with walls. */
static void grid_init(grid *g, const sqw_cluster_box *box, double cutoff,
                      double ymax) {
  double w0 = cutoff / (sqrt(3.0) * (1 + 1e-6));
  g->pery = box->periodic_y;
  g->clique = 1;
  for (int d = 0; d < 3; d++) {
    g->L[d] = box->L[d];
    if (d == 1 && !g->pery) {
      g->nc[d] = 0;
      g->w[d] = fmax(w0, ymax / CELLS_MAX);
      g->margin[d] = 16 * DBL_EPSILON * ymax;
    } else {
      g->nc[d] = fmin(ceil(g->L[d] / w0), CELLS_MAX);
      g->w[d] = g->L[d] / g->nc[d];
      g->margin[d] = 16 * DBL_EPSILON * g->L[d];
    }
    if (g->w[d] > w0 * (1 + 1e-9)) g->clique = 0;
  }
  g->D = g->pery ? fmod(box->shift, g->L[0]) : 0;
  /* exact scaling: cutoff^2 is a normal number in the scaled units
   * whatever the cutoff (a subnormal square would lose the pairs) */
  int e;
  frexp(cutoff, &e); /* cutoff = f 2^e, f in [0.5, 1) */
  int k = 1 - e;     /* cutoff 2^k in [1, 2) */
  g->s1 = ldexp(1.0, k / 2);
  g->s2 = ldexp(1.0, k - k / 2);
  double rs = cutoff * g->s1 * g->s2;
  g->rs2 = rs * rs;
  /* coordinates lie within (-L, 2L) (y within ymax with walls), shifts
   * below Lx: the margins cover their round-off in differences and images,
   * side by side (a side of 1e50 must not widen the others' windows) */
  g->rc1 = cutoff * (1 + 1e-7);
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
 * y moves x by the shift, docs/simulation.md section 3); + 0.0 turns -0
 * into +0, so that equal points have equal bits. */
static void place(const sqw_cluster_box *box, double D, const double *p, double *q) {
  double k = 0, x = p[0];
  if (box->periodic_y) {
    q[1] = wrap(p[1], box->L[1], &k) + 0.0;
    x -= k * D;
  } else {
    q[1] = p[1] + 0.0;
  }
  q[0] = wrap(x, box->L[0], NULL) + 0.0;
  q[2] = wrap(p[2], box->L[2], NULL) + 0.0;
}

/* Cell index along d of coordinate u: within [0, nc) on periodic sides. */
static int64_t cell_of(const grid *g, int d, double u) {
  double f = floor(u / g->w[d]);
  if (g->nc[d] > 0) {
    if (f < 0) f = 0;
    if (f > g->nc[d] - 1) f = g->nc[d] - 1;
  }
  return (int64_t)f;
}

/* The pair rule of docs/simulation.md section 3 on grid coordinates,
 * compared in units scaled by a power of two (exact). */
static int touching(const grid *g, const double *a, const double *b) {
  double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  if (g->pery) {
    if (dy > g->L[1] / 2) dy -= g->L[1], dx -= g->D;
    else if (dy < -g->L[1] / 2) dy += g->L[1], dx += g->D;
  }
  dx -= g->L[0] * nearbyint(dx / g->L[0]);
  dz -= g->L[2] * nearbyint(dz / g->L[2]);
  dx = dx * g->s1 * g->s2, dy = dy * g->s1 * g->s2, dz = dz * g->s1 * g->s2;
  return dx * dx + dy * dy + dz * dz < g->rs2;
}

/* The larger of a and b, inline (fmax is a libm call). */
static inline double maxd(double a, double b) { return a > b ? a : b; }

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

/* An open-addressing hash table from three 64-bit words to an index.
 * Keys differing only in the last 3 bits of the last word share a home
 * block of 8 slots, so that a row of cells along z is looked up in one
 * or two cache lines. */
typedef struct slot {
  uint64_t k[3];
  size_t v; /* SIZE_MAX: empty */
} slot;
typedef struct table {
  slot *s;
  size_t mask;
} table;

static size_t slot_of(const table *t, const uint64_t k[3]) {
  uint64_t h = k[0] * 0x9E3779B97F4A7C15u;
  h = (h ^ (h >> 29) ^ k[1]) * 0xBF58476D1CE4E5B9u;
  h = (h ^ (h >> 32) ^ (k[2] >> 3)) * 0x94D049BB133111EBu;
  return (size_t)(((h ^ (h >> 31)) << 3) + (k[2] & 7)) & t->mask;
}

static void table_clear(table *t) {
  for (size_t i = 0; i <= t->mask; i++) t->s[i].v = SIZE_MAX;
}

/* The value stored under k, or (when v != SIZE_MAX) v stored there if k is
 * new; SIZE_MAX if k is absent and v is SIZE_MAX. */
static size_t table_get(table *t, const uint64_t k[3], size_t v) {
  for (size_t i = slot_of(t, k);; i = (i + 1) & t->mask) {
    slot *e = t->s + i;
    if (e->v == SIZE_MAX) {
      if (v != SIZE_MAX) e->k[0] = k[0], e->k[1] = k[1], e->k[2] = k[2], e->v = v;
      return v;
    }
    if (e->k[0] == k[0] && e->k[1] == k[1] && e->k[2] == k[2]) return e->v;
  }
}

/* The occupied cells: cell c holds the points start[c] .. start[c+1]-1
 * (indices in cell order); box[6c ..] is the bounding box (lo xyz, hi
 * xyz) of its points. */
typedef struct cells {
  size_t n, *start, *mark;
  double *box;
  table t;
  /* dense: cell ids by index (x, y - ylo, z) when the grid has at most
   * about 8n cells (faster than hashing); NULL: the hash table */
  size_t *dense;
  /* bits: else, if the grid has at most 256n cells (32 bytes a point),
   * one bit per cell, set when it is occupied, and rank[w] the number of
   * bits set before word w: a cell's id is its rank (grid order, compact
   * in cache; NULL while the bits are being set); else the hash table */
  uint64_t *bits, *rank;
  int64_t ylo, dims[3];
} cells;

/* The id of the cell at (x, y, z), or (v != SIZE_MAX) v stored there if
 * it is new; SIZE_MAX if there is none. */
static size_t cell_get(cells *cs, int64_t x, int64_t y, int64_t z, size_t v) {
  if (cs->dense || cs->bits) {
    int64_t yr = y - cs->ylo;
    if (yr < 0 || yr >= cs->dims[1]) return SIZE_MAX; /* walls: outside */
    size_t c = (size_t)((x * cs->dims[1] + yr) * cs->dims[2] + z);
    if (cs->dense) {
      if (cs->dense[c] == SIZE_MAX) cs->dense[c] = v;
      return cs->dense[c];
    }
    uint64_t bit = (uint64_t)1 << (c & 63), *w = cs->bits + (c >> 6);
    if (!(*w & bit)) {
      if (v != SIZE_MAX) *w |= bit;
      return v;
    }
    if (!cs->rank) return 0;
    return (size_t)(cs->rank[c >> 6] + (uint64_t)__builtin_popcountll(*w & (bit - 1)));
  }
  uint64_t k[3] = {(uint64_t)x, (uint64_t)y, (uint64_t)z};
  return table_get(&cs->t, k, v);
}

/* Distance below which no image of a point of box b is from a point of
 * box a, along a periodic side of length L (c: difference of the
 * centres, h: sum of the half-widths) or on a line (L = 0). */
static double side_gap(double c, double h, double L) {
  if (L > 0) c -= L * nearbyint(c / L);
  return fmax(0, fabs(c) - h);
}

/* A gap along side d less its round-off margin: what is certainly there. */
static double sure_gap(const grid *g, int d, double gap) {
  return gap > g->margin[d] ? gap - g->margin[d] : 0;
}

/* No pair of points of cells a and b can touch (bounding boxes farther
 * apart than the reach under every image). */
static int apart(const grid *g, const double *a, const double *b) {
  double c[3], h[3];
  for (int d = 0; d < 3; d++)
    c[d] = (b[d] + b[d + 3] - a[d] - a[d + 3]) / 2,
    h[d] = (a[d + 3] - a[d] + b[d + 3] - b[d]) / 2;
  double gz = sure_gap(g, 2, side_gap(c[2], h[2], g->L[2])), best = INFINITY;
  for (int img = -1; img <= 1; img++) {
    if (img && !g->pery) continue;
    double gy = sure_gap(g, 1, side_gap(c[1] + img * g->L[1], h[1], 0));
    double gx = sure_gap(g, 0, side_gap(c[0] + img * g->D, h[0], g->L[0]));
    best = fmin(best, gx * gx + gy * gy);
  }
  return best + gz * gz > g->rc1 * g->rc1;
}

/* Joins the touching pairs between cells a and b (a == b: within a). With
 * clique cells one touching pair joins the two cells and ends the test. */
static void join_cells(const grid *g, const cells *cs, const double *q, size_t a,
                       size_t b, size_t *parent, size_t *rank, size_t *ops) {
  if (g->clique && find(parent, cs->start[a]) == find(parent, cs->start[b])) return;
  if (a != b && apart(g, cs->box + 6 * a, cs->box + 6 * b)) return;
  for (size_t i = cs->start[a]; i < cs->start[a + 1]; i++)
    for (size_t j = a == b ? i + 1 : cs->start[b]; j < cs->start[b + 1]; j++) {
      (*ops)++;
      if (touching(g, q + 3 * i, q + 3 * j)) {
        unite(parent, rank, i, j);
        if (g->clique) return;
      }
    }
}

/* The cells along side d that can hold a partner of a point in [lo, hi]:
 * unwrapped indices [*first, *last], or the whole periodic side. */
static void window(const grid *g, int d, double lo, double hi, int64_t *first,
                   int64_t *last) {
  double reach = g->rc1 + g->margin[d];
  *first = (int64_t)floor((lo - reach) / g->w[d]);
  *last = (int64_t)floor((hi + reach) / g->w[d]);
  /* not in y: a row's image number sets the x window */
  if (d != 1 && g->nc[d] > 0 && (double)(*last - *first + 1) >= g->nc[d])
    *first = 0, *last = (int64_t)g->nc[d] - 1;
}

static int64_t wrap_index(int64_t k, double nc) {
  if (nc <= 0) return k; /* walls: y as it is */
  int64_t m = (int64_t)nc, r = k % m;
  return r < 0 ? r + m : r;
}

/* Cell a against every occupied cell b > a whose cells may hold a partner
 * (or an image of one) of its points. */
static void join_neighbours(const grid *g, cells *cs, const double *q, size_t a,
                            size_t *parent, size_t *rank, size_t *ops) {
  const double *bx = cs->box + 6 * a;
  double R2 = g->rc1 * g->rc1;
  int64_t y0, y1, z0, z1;
  window(g, 1, bx[1], bx[4], &y0, &y1);
  window(g, 2, bx[2], bx[5], &z0, &z1);
  for (int64_t ry = y0; ry <= y1; ry++) {
    /* img = images up (+1) or down (-1) in y: their x is offset by img D */
    int64_t row = wrap_index(ry, g->nc[1]);
    double img = g->nc[1] > 0 ? (double)((ry - row) / (int64_t)g->nc[1]) : 0;
    /* gaps from the box to a cell's slab (0 when the window is the
     * whole side): cells beyond the reach are not looked up */
    double gy = sure_gap(g, 1, maxd((double)ry * g->w[1] - bx[4], bx[1] - (double)(ry + 1) * g->w[1]));
    if (gy * gy > R2) continue;
    double xl = bx[0] - img * g->D, xh = bx[3] - img * g->D;
    int64_t x0, x1;
    window(g, 0, xl, xh, &x0, &x1);
    int xall = g->nc[0] > 0 && (double)(x1 - x0 + 1) >= g->nc[0] && x0 == 0;
    int zall = g->nc[2] > 0 && (double)(z1 - z0 + 1) >= g->nc[2] && z0 == 0;
    for (int64_t rx = x0; rx <= x1; rx++) {
      double gx = xall ? 0 : sure_gap(g, 0, maxd((double)rx * g->w[0] - xh, xl - (double)(rx + 1) * g->w[0]));
      if (gx * gx + gy * gy > R2) continue;
      int64_t cx = wrap_index(rx, g->nc[0]);
      for (int64_t rz = z0; rz <= z1; rz++) {
        double gz = zall ? 0 : sure_gap(g, 2, maxd((double)rz * g->w[2] - bx[5], bx[2] - (double)(rz + 1) * g->w[2]));
        if (gx * gx + gy * gy + gz * gz > R2) continue;
        (*ops)++;
        size_t b = cell_get(cs, cx, row, wrap_index(rz, g->nc[2]), SIZE_MAX);
        if (b == SIZE_MAX || b <= a || cs->mark[b] == a) continue;
        cs->mark[b] = a;
        join_cells(g, cs, q, a, b, parent, rank, ops);
      }
    }
  }
}

/* Labels by first appearance in the caller's order, sizes, histogram and
 * M2 from each point's root (root[i] < n). */
static void summarise(size_t n, const size_t *root, size_t *label, size_t *size,
                      size_t *labels, size_t *size_hist, sqw_cluster_stats *out) {
  size_t nclu = 0, largest = 0;
  for (size_t i = 0; i < n; i++) label[i] = SIZE_MAX;
  for (size_t i = 0; i < n; i++) {
    size_t r = root[i];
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

/* The cells of the distinct points q + 3 rep[r], r < nrep: cs->n, the
 * boxes, cell[r] (each cell's id) and start[id] = its number of points.
 * The dense grid numbers the cells in grid order, so that neighbours lie
 * close in memory. */
static void fill_cells(const grid *g, cells *cs, const double *q, const size_t *rep,
                       size_t nrep, size_t *cell) {
  int ordered = cs->dense || cs->bits;
  /* the grid's size, which only the ordered forms bound (<= 256n + 65536) */
  size_t ncell = ordered ? (size_t)cs->dims[0] * (size_t)cs->dims[1] * (size_t)cs->dims[2] : 0;
  if (ordered) {
    for (size_t r = 0; r < nrep; r++) {
      const double *qi = q + 3 * rep[r];
      cell_get(cs, cell_of(g, 0, qi[0]), cell_of(g, 1, qi[1]), cell_of(g, 2, qi[2]), 0);
    }
    if (cs->dense) { /* ids in grid order, stored inverted until the end */
      for (size_t c = 0; c < ncell; c++)
        if (cs->dense[c] != SIZE_MAX) cs->dense[c] = SIZE_MAX - 1 - cs->n++;
    } else {
      cs->rank = cs->bits + ncell / 64 + 1;
      for (size_t w = 0; w <= ncell / 64; w++)
        cs->rank[w] = cs->n, cs->n += (size_t)__builtin_popcountll(cs->bits[w]);
    }
  }
  size_t next = 0;
  for (size_t r = 0; r < nrep; r++) {
    const double *qi = q + 3 * rep[r];
    size_t id = cell_get(cs, cell_of(g, 0, qi[0]), cell_of(g, 1, qi[1]),
                         cell_of(g, 2, qi[2]), next);
    if (cs->dense) id = SIZE_MAX - 1 - id;
    double *b = cs->box + 6 * id;
    if (ordered ? !cs->start[id] : id == next) {
      for (int d = 0; d < 3; d++) b[d] = b[d + 3] = qi[d];
      next += !ordered;
    }
    for (int d = 0; d < 3; d++) b[d] = fmin(b[d], qi[d]), b[d + 3] = fmax(b[d + 3], qi[d]);
    cell[r] = id;
    cs->start[id]++;
  }
  if (!ordered) cs->n = next;
  if (cs->dense)
    for (size_t c = 0; c < ncell; c++)
      if (cs->dense[c] != SIZE_MAX) cs->dense[c] = SIZE_MAX - 1 - cs->dense[c];
}

/* sqw_cluster_find, and in *ops (may be NULL) the number of cell look-ups and
 * pair tests it made: the cost that tests/clusters/test_cluster.c checks
 * is linear (the test declares it too; it is not part of the API). */
int sqw_clusters_counted(const double *pos, size_t n, const sqw_cluster_box *box,
                         double cutoff, size_t *labels, size_t *size_hist,
                         sqw_cluster_stats *out, size_t *ops, sqw_error *err);
int sqw_clusters_counted(const double *pos, size_t n, const sqw_cluster_box *box,
                         double cutoff, size_t *labels, size_t *size_hist,
                         sqw_cluster_stats *out, size_t *ops, sqw_error *err) {
  int st = check_input(pos, n, box, cutoff, out, err);
  if (st) return st;
  if (n > SIZE_MAX / 256)
    return sqwi_fail_param(err, SQW_ENOMEM, "n", -1, (double)(n), "n = %zu particles: workspace too large", n);
  size_t cap = 16;
  while (cap < 2 * n) cap *= 2;
  /* first (the rep of each point), rep, cell, inv, parent, rank, label,
   * size: 8n; start: n + 1, mark: n; table: cap slots (cap <= 4n + 16);
   * q: 3n, the points in cell order: 3n, boxes: 6n */
  size_t *ws = calloc(10 * n + 1, sizeof *ws);
  slot *keys = malloc(cap * sizeof *keys);
  double *q = malloc((12 * n + 1) * sizeof *q);
  if (!ws || !keys || !q) {
    free(ws), free(keys), free(q);
    return sqwi_fail(err, SQW_ENOMEM, "sqw_cluster_find: no memory for %zu particles", n);
  }
  size_t *first = ws, *rep = ws + n, *cell = ws + 2 * n, *inv = ws + 3 * n,
         *parent = ws + 4 * n, *rank = ws + 5 * n, *label = ws + 6 * n,
         *size = ws + 7 * n;
  double *qs = q + 3 * n;
  cells cs = {0, ws + 8 * n, ws + 9 * n + 1, q + 6 * n,
              {keys, cap - 1}, NULL, NULL, NULL, 0, {0, 0, 0}};
  double D = box->periodic_y ? fmod(box->shift, box->L[0]) : 0, ymax = 0;
  for (size_t i = 0; i < n; i++) {
    place(box, D, pos + 3 * i, q + 3 * i);
    ymax = fmax(ymax, fabs(q[3 * i + 1]));
  }
  grid g;
  grid_init(&g, box, cutoff, ymax);
  /* without clique cells coincident points join first, by a hash of their
   * bits, and only the distinct ones (reps) go into cells; clique cells
   * join them anyway, at no cost */
  size_t nrep = 0;
  if (!g.clique) table_clear(&cs.t);
  for (size_t i = 0; i < n; i++) {
    uint64_t k[3];
    memcpy(k, q + 3 * i, sizeof k);
    first[i] = g.clique ? i : table_get(&cs.t, k, i);
    if (first[i] == i) rep[nrep++] = i;
  }
  /* the rows in use (walls: y as given) and the grid's size */
  int64_t yhi = 0;
  if (g.pery) {
    yhi = (int64_t)g.nc[1] - 1;
  } else if (nrep) {
    cs.ylo = INT64_MAX, yhi = INT64_MIN;
    for (size_t r = 0; r < nrep; r++) {
      int64_t c = cell_of(&g, 1, q[3 * rep[r] + 1]);
      cs.ylo = c < cs.ylo ? c : cs.ylo, yhi = c > yhi ? c : yhi;
    }
  }
  double ncell = g.nc[0] * ((double)yhi - (double)cs.ylo + 1) * g.nc[2];
  cs.dims[0] = (int64_t)g.nc[0], cs.dims[1] = yhi - cs.ylo + 1, cs.dims[2] = (int64_t)g.nc[2];
  /* (without memory for them, the hash table serves alone) */
  if (ncell <= 8 * (double)n + 4096) {
    cs.dense = malloc((size_t)ncell * sizeof *cs.dense);
    if (cs.dense)
      for (size_t c = 0; c < (size_t)ncell; c++) cs.dense[c] = SIZE_MAX;
  } else if (ncell <= 256 * (double)n + 65536) {
    cs.bits = calloc(2 * ((size_t)ncell / 64 + 1), sizeof *cs.bits);
  }
  if (!cs.dense && !cs.bits) table_clear(&cs.t);
  fill_cells(&g, &cs, q, rep, nrep, cell);
  /* a counting sort of the reps by cell (mark: the fill pointers) */
  for (size_t c = 0, sum = 0; c <= cs.n; c++) {
    size_t k = c < cs.n ? cs.start[c] : 0;
    cs.start[c] = sum, sum += k;
    if (c < cs.n) cs.mark[c] = cs.start[c];
  }
  for (size_t r = 0; r < nrep; r++) {
    size_t j = cs.mark[cell[r]]++;
    inv[rep[r]] = j;
    for (int d = 0; d < 3; d++) qs[3 * j + d] = q[3 * rep[r] + d];
    parent[j] = j;
  }
  size_t count = 0;
  for (size_t c = 0; c < cs.n; c++) cs.mark[c] = SIZE_MAX;
  for (size_t c = 0; c < cs.n; c++) {
    if (g.clique)
      for (size_t j = cs.start[c] + 1; j < cs.start[c + 1]; j++) unite(parent, rank, cs.start[c], j);
    else
      join_cells(&g, &cs, qs, c, c, parent, rank, &count);
  }
  for (size_t c = 0; c < cs.n; c++) join_neighbours(&g, &cs, qs, c, parent, rank, &count);
  /* each point's root (in cell order) through its rep */
  for (size_t i = 0; i < n; i++) cell[i] = find(parent, inv[first[i]]);
  summarise(n, cell, label, size, labels, size_hist, out);
  if (ops) *ops = count;
  free(ws), free(keys), free(q), free(cs.dense), free(cs.bits);
  return SQW_OK;
}

SQW_API int sqw_cluster_find(const double *pos, size_t n, const sqw_cluster_box *box,
                         double cutoff, size_t *labels, size_t *size_hist,
                         sqw_cluster_stats *out, sqw_error *err) {
  return sqw_clusters_counted(pos, n, box, cutoff, labels, size_hist, out, NULL, err);
}
