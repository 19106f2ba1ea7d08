/* SPDX-License-Identifier: GPL-3.0-or-later */
/* md_cells.c - the cell list, its crossing events and the neighbour
 * search, valid under Lees-Edwards at O(1) cost per event.
 *
 * Cells are nc^3 cubes of width w >= interaction range; cell (cx, cy, cz)
 * covers x in [cx w, (cx+1) w), y in [cy w - L/2, ...), z likewise.  Under
 * Lees-Edwards the image of the bottom row seen above the top row is
 * shifted by D(t) and slides; instead of scanning the whole shifted row
 * (DynamO's choice, O(N^(1/3)) per event), every particle of the top row
 * is filed a second time, in an image list, by the x-cell of its image
 * x - D(t) below the bottom row, and that image's cell crossings are
 * events like any other.  The pair (i in the bottom row, k in the top
 * row) is then searched by one rule only, |icell(k) - cx(i)| <= 1 (mod
 * nc): the bottom particle scans the image list, the top one scans row 0
 * around its icell, so whichever index changes, the particle whose index
 * changed finds the other.  Needs nc >= 4 (no cell is its own neighbour
 * twice, and the minimum image of a neighbour is unique).
 * Memory is O(N) at any phi: at most 32 cells per particle (one
 * occupancy bit each) and, when the cells outnumber 2 N, one list head
 * for each run of 2, 4, 8 ... consecutive cell numbers (md_bucket in
 * md_internal.h). */
#include <math.h>

#include "md_bc.h"

/* Doubly linked lists through next/prev (or inext/iprev); -1 ends.  The
 * forward link is in N (the hot records for the cells' lists, which every
 * search walks), the back link in P (the events, md_event). */
#define LINK(headp, N, nx, P, pv)                            \
  do {                                                       \
    (P)[i].pv = -1;                                          \
    (N)[i].nx = *(headp);                                    \
    if (*(headp) >= 0) (P)[*(headp)].pv = i;                 \
    *(headp) = i;                                            \
  } while (0)
#define UNLINK(headp, N, nx, P, pv)                          \
  do {                                                       \
    if ((P)[i].pv >= 0) (N)[(P)[i].pv].nx = (N)[i].nx; else *(headp) = (N)[i].nx; \
    if ((N)[i].nx >= 0) (P)[(N)[i].nx].pv = (P)[i].pv;       \
  } while (0)

void md_cell_insert(sqw_md *md, int32_t i) {
  int32_t c = md->part[i].cell = md_cell_index(md, md->ev[i].ci);
  LINK(&md->head[md_bucket(md, c)], md->part, next, md->ev, prev);
  md->occ[c >> 6] |= 1ULL << (c & 63);
}
void md_cell_remove(sqw_md *md, int32_t i) {
  int32_t c = md_cell_of(md, &md->part[i]), *h = &md->head[md_bucket(md, c)];
  UNLINK(h, md->part, next, md->ev, prev);
  /* the cell is empty when its bucket holds no other particle of it */
  int32_t k = *h;
  if (md->bshift)
    while (k >= 0 && md_cell_of(md, &md->part[k]) != c) k = md->part[k].next;
  if (k < 0) md->occ[c >> 6] &= ~(1ULL << (c & 63));
}
void md_image_insert(sqw_md *md, int32_t i) {
  md_event *p = &md->ev[i];
  LINK(&md->ihead[p->ci[2] * md->nc + p->icell], md->ev, inext, md->ev, iprev);
}
void md_image_remove(sqw_md *md, int32_t i) {
  md_event *p = &md->ev[i];
  UNLINK(&md->ihead[p->ci[2] * md->nc + p->icell], md->ev, inext, md->ev, iprev);
  p->icell = -1;
}

void md_cell_file(sqw_md *md, int32_t i) {
  md_part *p = &md->part[i];
  md_event *q = &md->ev[i];
  q->ci[0] = (int16_t)md_cell_coord(md, p->r[0]);
  q->ci[1] = (int16_t)md_cell_coord(md, p->r[1] + md->half_L);
  q->ci[2] = (int16_t)md_cell_coord(md, p->r[2]);
  md_cell_insert(md, i);
  q->icell = -1;
  if (md_bc_has_image(md, q)) {
    q->icell = md_bc_image_cell(md, p->r[0]);
    md_image_insert(md, i);
  }
}

/* Time after now at which coordinate x (velocity v) leaves [lo, lo + w),
 * clamped at 0 when round-off put it outside already. */
static double leave_time(double x, double v, double lo, double w) {
  double dt = v > 0 ? (lo + w - x) / v : v < 0 ? (lo - x) / v : INFINITY;
  return dt > 0 ? dt : 0;
}

void md_next_crossing(sqw_md *md, int32_t i) {
  const md_part *p = &md->part[i];
  md_event *q = &md->ev[i];
  double dt0 = md->now - p->t, off[3] = {0, -md->half_L, 0}, best = INFINITY;
  int xkind = MD_NONE * 8;
  for (int d = 0; d < 3; d++) {
    double x = p->r[d] + p->v[d] * dt0, v = p->v[d], dt;
    int kind = MD_CELL;
    if (d == 1 && md_bc_wall_ahead(md, q->ci[1], x, v, &dt)) {
      kind = MD_WALL;
    } else {
      dt = leave_time(x, v, q->ci[d] * md->cell_side + off[d], md->cell_side);
    }
    if (dt < best) {
      best = dt;
      xkind = kind * 8 + 2 * d + (v > 0);
    }
  }
  if (q->icell >= 0) {
    double v = md_bc_image_vx(md, p);
    double xm = md_near_cell(md, md_bc_image_x(md, p, dt0), q->icell);
    double dt = leave_time(xm, v, q->icell * md->cell_side, md->cell_side);
    if (dt < best) {
      best = dt;
      xkind = MD_IMAGE * 8 + (v > 0);
    }
  }
  md->ev[i].tx = md->now + best;
  q->xkind = (uint8_t)xkind;
}

int md_do_crossing(sqw_md *md, int32_t i, int32_t what, int image) {
  md_event *p = &md->ev[i];
  int nc = md->nc, d = what >> 1, step = (what & 1) ? 1 : -1;
  int icell = p->icell, new_icell = -1;
  if (image) {
    md_image_remove(md, i);
    p->icell = md_wrap(icell + step, nc);
    md_image_insert(md, i);
    return 0;
  }
  md_cell_remove(md, i);
  if (icell >= 0) md_image_remove(md, i);
  int c = p->ci[d] + step;
  if (c >= 0 && c < nc)
    p->ci[d] = (int16_t)c;
  else
    new_icell = md_bc_wrap(md, &md->part[i], p, d, step, icell);
  md_cell_insert(md, i);
  if (md_bc_has_image(md, p)) {
    p->icell = new_icell >= 0 ? new_icell : md_bc_image_cell(md, md->part[i].r[0]);
    md_image_insert(md, i);
  }
  return md_bc_layer_ok(md, p->ci[1]);
}

/* Visits every particle filed in cell c (a bucket may hold others). */
static inline int visit_list(sqw_md *md, int32_t i, int32_t c, md_visit f, void *ctx) {
  for (int32_t k = md->head[md_bucket(md, c)]; k >= 0; k = md->part[k].next)
    if (k != i && md_cell_of(md, &md->part[k]) == c && f(md, i, k, ctx)) return 1;
  return 0;
}
static inline int visit_cell(sqw_md *md, int32_t i, int32_t c, md_visit f, void *ctx) {
  return ((md->occ[c >> 6] >> (c & 63)) & 1) && visit_list(md, i, c, f, ctx);
}

/* Visits every particle filed in x-cells cx-1..cx+1, z-cells cz-1..cz+1 of
 * row y (regular) or of the image list (y < 0). */
static int visit_row(sqw_md *md, int32_t i, int cx, int y, int cz, md_visit f,
                     void *ctx) {
  int nc = md->nc;
  for (int dz = -1; dz <= 1; dz++) {
    int z = md_wrap(cz + dz, nc);
    for (int dx = -1; dx <= 1; dx++) {
      int x = md_wrap(cx + dx, nc);
      if (y >= 0) {
        if (visit_cell(md, i, (y * nc + z) * nc + x, f, ctx)) return 1;
      } else {
        for (int32_t k = md->ihead[z * nc + x]; k >= 0; k = md->ev[k].inext)
          if (f(md, i, k, ctx)) return 1;
      }
    }
  }
  return 0;
}

/* The occupancy bits of cells c .. c + 2 (bits 0 .. 2). */
static inline uint64_t occ3(const sqw_md *md, int32_t c) {
  int32_t b = c & 63;
  uint64_t bits = md->occ[c >> 6] >> b;
  if (b > 61) bits |= md->occ[(c >> 6) + 1] << (64 - b);
  return bits & 7;
}

/* From this N on the neighbour search prefetches (visit_mask): below, the
 * records are in cache and the extra pass costs 2 % (N = 1372). */
#define MD_PREFETCH_MIN_N 65536

/* The occupancy bit of cell c. */
static inline uint32_t occ1(const sqw_md *md, int32_t c) {
  return (uint32_t)(md->occ[c >> 6] >> (c & 63)) & 1;
}

/* Visits the cells of a 3 x 3 x 3 block around cell c whose bits are set in
 * mask, lowest bit first: bit b = 9 j2 + 3 j1 + j0 is the cell
 * c + (j2 - 1) s2 + (j1 - 1) s1 + (j0 - 1) s0.  The occupancy is read into
 * the mask first, without a branch per cell (a branch on an occupancy bit
 * is one no predictor guesses), and the loop runs once per occupied cell. */
static inline int32_t mask_cell(uint32_t mask, int32_t c, int32_t s2, int32_t s1, int32_t s0) {
  int b = __builtin_ctz(mask); /* the lowest set bit */
  return c + (b / 9 - 1) * s2 + (b / 3 % 3 - 1) * s1 + (b % 3 - 1) * s0;
}
static int visit_mask(sqw_md *md, int32_t i, uint32_t mask, int32_t c, int32_t s2, int32_t s1,
                      int32_t s0, md_visit f, void *ctx) {
  /* at large N (the working set beyond the caches) the lists' first
   * records are fetched together, not one miss after another */
  for (uint32_t m = md->n >= MD_PREFETCH_MIN_N ? mask : 0; m; m &= m - 1) {
    int32_t k = md->head[md_bucket(md, mask_cell(m, c, s2, s1, s0))];
    if (k >= 0) __builtin_prefetch(&md->part[k]);
  }
  for (; mask; mask &= mask - 1)
    if (visit_list(md, i, mask_cell(mask, c, s2, s1, s0), f, ctx)) return 1;
  return 0;
}

/* md_for_neighbours and md_for_layer away from every edge of the grid (most
 * searches): no coordinate wraps and no row lies beyond a wall, so the
 * cells are the centre cell c plus fixed strides, visited in the order of
 * the general loops (y, then z, then x).  The layer entered across
 * dimension d is the 3 x 3 block of the other two (bits 9 .. 17: j2 = 1). */
static int block_inner(sqw_md *md, int32_t i, int32_t c, md_visit f, void *ctx) {
  int32_t nc = md->nc, nc2 = nc * nc;
  uint32_t mask = 0;
  for (int y = 0; y < 3; y++)
    for (int z = 0; z < 3; z++)
      mask |= (uint32_t)occ3(md, c + (y - 1) * nc2 + (z - 1) * nc - 1) << (9 * y + 3 * z);
  return visit_mask(md, i, mask, c, nc2, nc, 1, f, ctx);
}
static int layer_inner(sqw_md *md, int32_t i, int d, int step, md_visit f, void *ctx) {
  int32_t nc = md->nc, nc2 = nc * nc;
  /* the stride of d, and those of the layer's (j1, j0): (y, z), (z, x), (y, x) */
  int32_t sd = d == 0 ? 1 : d == 1 ? nc2 : nc, s1 = d == 1 ? nc : nc2, s0 = d ? 1 : nc;
  int32_t c = md_cell_of(md, &md->part[i]) + step * sd;
  uint32_t mask = 0;
  if (d) /* the layer's rows run along x: three consecutive bits each */
    for (int a = 0; a < 3; a++) mask |= (uint32_t)occ3(md, c + (a - 1) * s1 - 1) << (9 + 3 * a);
  else
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++)
        mask |= occ1(md, c + (a - 1) * s1 + (b - 1) * s0) << (9 + 3 * a + b);
  return visit_mask(md, i, mask, c, 0, s1, s0, f, ctx);
}

/* Whether particle p's cell is off every edge of the grid (1 .. nc-2 in
 * each dimension), tested without a branch per comparison. */
static inline int cell_inner(const sqw_md *md, const md_event *p) {
  uint32_t w = (uint32_t)md->nc - 2;
  return ((uint32_t)(p->ci[0] - 1) < w) & ((uint32_t)(p->ci[1] - 1) < w) &
         ((uint32_t)(p->ci[2] - 1) < w);
}

int md_for_layer(sqw_md *md, int32_t i, int d, int step, md_visit f, void *ctx) {
  const md_event *p = &md->ev[i];
  int nc = md->nc, n[3], c[3][3];
  if (cell_inner(md, p)) return layer_inner(md, i, d, step, f, ctx);
  /* the wrapped coordinates of the layer: 1 in dimension d, 3 in the others */
  for (int a = 0; a < 3; a++) {
    if (a == d) {
      int x = p->ci[a] + step;
      n[a] = 1, c[a][0] = a == 1 ? md_bc_plain_row(md, x) : md_wrap(x, nc);
      if (c[a][0] < 0) return 0; /* beyond a wall */
      continue;
    }
    n[a] = 0;
    for (int o = -1; o <= 1; o++) {
      int x = p->ci[a] + o, y = a == 1 ? md_bc_plain_row(md, x) : md_wrap(x, nc);
      if (y >= 0) c[a][n[a]++] = y; /* no cells beyond a wall */
    }
  }
  /* three x-neighbours without a wrap are three consecutive bits of the
   * occupancy map: one read skips an empty row (most rows at low phi) */
  int run = n[0] == 3 && c[0][2] == c[0][0] + 2;
  for (int y = 0; y < n[1]; y++)
    for (int z = 0; z < n[2]; z++) {
      int32_t base = (c[1][y] * nc + c[2][z]) * nc;
      if (run && !occ3(md, base + c[0][0])) continue;
      for (int x = 0; x < n[0]; x++)
        if (visit_cell(md, i, base + c[0][x], f, ctx)) return 1;
    }
  return 0;
}

int md_for_neighbours(sqw_md *md, int32_t i, md_visit f, void *ctx) {
  const md_event *p = &md->ev[i];
  int nc = md->nc;
  if (cell_inner(md, p)) return block_inner(md, i, md_cell_of(md, &md->part[i]), f, ctx);
  for (int dy = -1; dy <= 1; dy++) {
    int y = p->ci[1] + dy;
    int cx = p->ci[0], row = y;
    if ((y >= 0 && y < nc) || md_bc_row_beyond(md, p, y, &cx, &row))
      if (visit_row(md, i, cx, row, p->ci[2], f, ctx)) return 1;
  }
  return 0;
}
