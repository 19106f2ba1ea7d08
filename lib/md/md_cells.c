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

#include "md_internal.h"

static inline int wrap(int c, int nc) { return c < 0 ? c + nc : c >= nc ? c - nc : c; }

/* Doubly linked lists through next/prev (or inext/iprev); -1 ends. */
#define LINK(headp, nx, pv)                                  \
  do {                                                       \
    md_part *P = md->part;                                   \
    P[i].pv = -1;                                            \
    P[i].nx = *(headp);                                      \
    if (*(headp) >= 0) P[*(headp)].pv = i;                   \
    *(headp) = i;                                            \
  } while (0)
#define UNLINK(headp, nx, pv)                                \
  do {                                                       \
    md_part *P = md->part;                                   \
    if (P[i].pv >= 0) P[P[i].pv].nx = P[i].nx; else *(headp) = P[i].nx; \
    if (P[i].nx >= 0) P[P[i].nx].pv = P[i].pv;               \
  } while (0)

void md_cell_insert(sqw_md *md, int32_t i) {
  md_part *p = &md->part[i];
  int32_t c = md_cell_of(md, p);
  LINK(&md->head[md_bucket(md, c)], next, prev);
  md->occ[c >> 6] |= 1ULL << (c & 63);
}
void md_cell_remove(sqw_md *md, int32_t i) {
  int32_t c = md_cell_of(md, &md->part[i]), *h = &md->head[md_bucket(md, c)];
  UNLINK(h, next, prev);
  /* the cell is empty when its bucket holds no other particle of it */
  int32_t k = *h;
  if (md->bshift)
    while (k >= 0 && md_cell_of(md, &md->part[k]) != c) k = md->part[k].next;
  if (k < 0) md->occ[c >> 6] &= ~(1ULL << (c & 63));
}
void md_image_insert(sqw_md *md, int32_t i) {
  md_part *p = &md->part[i];
  LINK(&md->ihead[p->ci[2] * md->nc + p->icell], inext, iprev);
}
void md_image_remove(sqw_md *md, int32_t i) {
  md_part *p = &md->part[i];
  UNLINK(&md->ihead[p->ci[2] * md->nc + p->icell], inext, iprev);
  p->icell = -1;
}

static int cell_of(const sqw_md *md, double x) {
  double f = floor(x * md->inv_cell_side); /* compared as a double: no int overflow */
  return f < 0 ? 0 : f >= md->nc ? md->nc - 1 : (int)f;
}

/* x reduced into [0, L). */
static double wrap_x(const sqw_md *md, double x) {
  x = fmod(x, md->L);
  return x < 0 ? x + md->L : x;
}

void md_cell_file(sqw_md *md, int32_t i) {
  md_part *p = &md->part[i];
  p->ci[0] = cell_of(md, p->r[0]);
  p->ci[1] = cell_of(md, p->r[1] + md->half_L);
  p->ci[2] = cell_of(md, p->r[2]);
  md_cell_insert(md, i);
  p->icell = -1;
  if (md->le && p->ci[1] == md->nc - 1) {
    p->icell = cell_of(md, wrap_x(md, p->r[0] - md->le_offset));
    md_image_insert(md, i);
  }
}

/* Time after now at which coordinate x (velocity v) leaves [lo, lo + w),
 * clamped at 0 when round-off put it outside already. */
static double leave_time(double x, double v, double lo, double w) {
  double dt = v > 0 ? (lo + w - x) / v : v < 0 ? (lo - x) / v : INFINITY;
  return dt > 0 ? dt : 0;
}

/* x moved by whole periods to within L/2 of the centre of x-cell c, so
 * that a position and the cell it is filed in never disagree by a period
 * after round-off. */
static double near_cell(const sqw_md *md, double x, int c) {
  return x - md->L * rint((x - (c + 0.5) * md->cell_side) / md->L);
}

void md_next_crossing(sqw_md *md, int32_t i) {
  md_part *p = &md->part[i];
  double dt0 = md->now - p->t, off[3] = {0, -md->half_L, 0}, best = INFINITY;
  int xkind = MD_NONE * 8;
  for (int d = 0; d < 3; d++) {
    double x = p->r[d] + p->v[d] * dt0, v = p->v[d], dt;
    int kind = MD_CELL;
    if (d == 1 && md->walls &&
        ((p->ci[1] == md->nc - 1 && v > 0) || (p->ci[1] == 0 && v < 0))) {
      /* the sphere touches a wall when its centre is at |y| = L/2 - d/2 */
      dt = ((v > 0 ? 1 : -1) * (md->half_L - 0.5) - x) / v;
      if (!(dt > 0)) dt = 0;
      kind = MD_WALL;
    } else {
      dt = leave_time(x, v, p->ci[d] * md->cell_side + off[d], md->cell_side);
    }
    if (dt < best) {
      best = dt;
      xkind = kind * 8 + 2 * d + (v > 0);
    }
  }
  if (p->icell >= 0) {
    /* the image x - D(t) below the bottom row moves with v_x - gammadot L */
    double v = p->v[0] - md->le_speed;
    double xm = near_cell(md, p->r[0] + p->v[0] * dt0 - md->le_offset, p->icell);
    double dt = leave_time(xm, v, p->icell * md->cell_side, md->cell_side);
    if (dt < best) {
      best = dt;
      xkind = MD_IMAGE * 8 + (v > 0);
    }
  }
  md->ev[i].tx = md->now + best;
  p->xkind = (uint8_t)xkind;
}

int md_do_crossing(sqw_md *md, int32_t i, int32_t what, int image) {
  md_part *p = &md->part[i];
  int nc = md->nc, d = what >> 1, step = (what & 1) ? 1 : -1;
  int icell = p->icell, new_icell = -1;
  if (image) {
    md_image_remove(md, i);
    p->icell = wrap(icell + step, nc);
    md_image_insert(md, i);
    return 0;
  }
  md_cell_remove(md, i);
  if (icell >= 0) md_image_remove(md, i);
  int c = p->ci[d] + step;
  if (c >= 0 && c < nc) {
    p->ci[d] = c;
  } else if (d != 1 || !md->le) {
    p->ci[d] = wrap(c, nc); /* periodic */
    p->r[d] -= step * md->L;
  } else if (step > 0) {
    /* out through y = +L/2: the particle becomes its own image below the
     * bottom row, which was filed in x-cell icell */
    p->ci[1] = 0;
    p->ci[0] = icell;
    p->r[1] -= md->L;
    p->r[0] = near_cell(md, p->r[0] - md->le_offset, icell);
    p->v[0] -= md->le_speed;
  } else {
    /* out through y = -L/2: into the top row at x + D; its image there
     * (x + D - D) is where it was, so its image cell is its old cell */
    new_icell = p->ci[0];
    p->ci[1] = nc - 1;
    p->r[1] += md->L;
    p->r[0] = wrap_x(md, p->r[0] + md->le_offset);
    p->v[0] += md->le_speed;
    p->ci[0] = cell_of(md, p->r[0]);
  }
  md_cell_insert(md, i);
  if (md->le && p->ci[1] == nc - 1) {
    p->icell = new_icell >= 0 ? new_icell : cell_of(md, wrap_x(md, p->r[0] - md->le_offset));
    md_image_insert(md, i);
  }
  /* under Lees-Edwards the rows next to y = +-L/2 see shifted images: a
   * layer there is not a plain 3 x 3 block, so only rows 2 .. nc-3 (whose
   * old and new neighbourhoods are plain cells) take the layer scan */
  return !md->le || (p->ci[1] >= 2 && p->ci[1] <= nc - 3);
}

/* Visits every particle filed in cell c (a bucket may hold others). */
static inline int visit_cell(sqw_md *md, int32_t i, int32_t c, md_visit f, void *ctx) {
  if (!((md->occ[c >> 6] >> (c & 63)) & 1)) return 0;
  for (int32_t k = md->head[md_bucket(md, c)]; k >= 0; k = md->part[k].next)
    if (k != i && md_cell_of(md, &md->part[k]) == c && f(md, i, k, ctx)) return 1;
  return 0;
}

/* Visits every particle filed in x-cells cx-1..cx+1, z-cells cz-1..cz+1 of
 * row y (regular) or of the image list (y < 0). */
static int visit_row(sqw_md *md, int32_t i, int cx, int y, int cz, md_visit f,
                     void *ctx) {
  int nc = md->nc;
  for (int dz = -1; dz <= 1; dz++) {
    int z = wrap(cz + dz, nc);
    for (int dx = -1; dx <= 1; dx++) {
      int x = wrap(cx + dx, nc);
      if (y >= 0) {
        if (visit_cell(md, i, (y * nc + z) * nc + x, f, ctx)) return 1;
      } else {
        for (int32_t k = md->ihead[z * nc + x]; k >= 0; k = md->part[k].inext)
          if (f(md, i, k, ctx)) return 1;
      }
    }
  }
  return 0;
}

int md_for_layer(sqw_md *md, int32_t i, int d, int step, md_visit f, void *ctx) {
  const md_part *p = &md->part[i];
  int nc = md->nc, n[3], c[3][3];
  /* the wrapped coordinates of the layer: 1 in dimension d, 3 in the others */
  for (int a = 0; a < 3; a++) {
    if (a == d) {
      n[a] = 1, c[a][0] = p->ci[a] + step;
      if (!(a == 1 && md->walls)) c[a][0] = wrap(c[a][0], nc);
      continue;
    }
    n[a] = 0;
    for (int o = -1; o <= 1; o++) {
      int x = p->ci[a] + o;
      /* no cells beyond a wall; under Lees-Edwards rows 1 .. nc-2 only */
      if (a == 1 && md->walls && (x < 0 || x >= nc)) continue;
      c[a][n[a]++] = wrap(x, nc);
    }
  }
  if (d == 1 && md->walls && (c[1][0] < 0 || c[1][0] >= nc)) return 0;
  /* three x-neighbours without a wrap are three consecutive bits of the
   * occupancy map: one read skips an empty row (most rows at low phi) */
  int run = n[0] == 3 && c[0][2] == c[0][0] + 2;
  for (int y = 0; y < n[1]; y++)
    for (int z = 0; z < n[2]; z++) {
      int32_t base = (c[1][y] * nc + c[2][z]) * nc;
      if (run) {
        int32_t c0 = base + c[0][0], b = c0 & 63;
        uint64_t bits = md->occ[c0 >> 6] >> b;
        if (b > 61) bits |= md->occ[(c0 >> 6) + 1] << (64 - b);
        if (!(bits & 7)) continue;
      }
      for (int x = 0; x < n[0]; x++)
        if (visit_cell(md, i, base + c[0][x], f, ctx)) return 1;
    }
  return 0;
}

int md_for_neighbours(sqw_md *md, int32_t i, md_visit f, void *ctx) {
  const md_part *p = &md->part[i];
  int nc = md->nc;
  for (int dy = -1; dy <= 1; dy++) {
    int y = p->ci[1] + dy;
    if (y >= 0 && y < nc) {
      if (visit_row(md, i, p->ci[0], y, p->ci[2], f, ctx)) return 1;
    } else if (md->walls) {
      continue;
    } else if (!md->le) {
      if (visit_row(md, i, p->ci[0], wrap(y, nc), p->ci[2], f, ctx)) return 1;
    } else if (y == nc) {
      /* top row: the bottom row around this particle's image cell */
      if (visit_row(md, i, p->icell, 0, p->ci[2], f, ctx)) return 1;
    } else {
      /* bottom row: the images of the top row */
      if (visit_row(md, i, p->ci[0], -1, p->ci[2], f, ctx)) return 1;
    }
  }
  return 0;
}
