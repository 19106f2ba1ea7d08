/* SPDX-License-Identifier: GPL-3.0-or-later */
/* md_bc.h - the engine's boundary conditions (docs/simulation.md section 3;
 * not installed): Lees-Edwards, periodic and moving walls.  Every place where
 * what the engine does depends on the boundary kind is a function here
 * (inline: they sit in the hot loop) or in md_bc.c; the cells, the events
 * and the observables call them and never test the kind.  Each one is a
 * switch over sqw_md_boundary without a default, so a kind added to the
 * enumeration fails to compile (-Wswitch -Werror) at every place it has to
 * be given a rule, here and nowhere else; its name goes into md_boundary.c.
 *
 * The rows of cells: y-row 0 .. nc-1 cover [-L/2, L/2).  A row beyond them
 * is the bottom one again (periodic), the bottom one seen through the
 * sliding image (Lees-Edwards, md_cells.c's image lists), or nothing
 * (walls). */
#ifndef SQW_MD_BC_H
#define SQW_MD_BC_H

#include "md_internal.h"

/* md_bc.c */
/* The boundary's derived state at creation: md->le, md->walls (the kind's
 * flags, kept for the checkpoint's layout), le_speed and wall_speed. */
void md_bc_init(sqw_md *md);
/* What the boundary asks of the parameters before a simulation exists:
 * periodic boxes take no shear; the FCC start's lattice constant a must
 * exceed amin (sqrt 2 d, or 2 d between walls, whose outer layers sit a/4
 * from them).  SQW_EINVAL naming gammadot, or sets *amin and *where. */
int md_bc_params_check(const sqw_md_params *p, double *amin, const char **where,
                       sqw_error *err);
/* Where a start that does not fit is (*where: " between walls" or "", for
 * the message) is set by md_bc_params_check too.  The bulk shear rate:
 * returns 1 when the boundary does not impose the rate on the particles
 * (walls), and sets the slabs [*lo, *hi) of an nslab-slab v_x profile
 * across y whose slope it is; 0 when it does (Lees-Edwards: gammadot;
 * periodic: 0). */
int md_bc_bulk_slabs(const sqw_md *md, int nslab, int *lo, int *hi);
/* Executes i's wall hit at the clock and predicts it again. */
int md_wall_event(sqw_md *md, int32_t i, sqw_error *err);

/* The Lees-Edwards offset D(t) = gammadot L t mod L, from the absolute
 * time; 0 under the other kinds. */
static inline double md_bc_offset(const sqw_md *md, double t) {
  switch (md->p.boundary) {
  case SQW_MD_LEES_EDWARDS: {
    double D = fmod(md->le_speed * t, md->L);
    return D < 0 ? D + md->L : D;
  }
  case SQW_MD_PERIODIC:
  case SQW_MD_WALLS: break;
  }
  return 0;
}

/* x - L rint(x / L), bitwise, with the division only where it can shift:
 * for |x| <= L/2, x / L is at most 1/2 in magnitude (L/2 is exact and
 * division rounds monotonically) and rint of it 0 (ties to even), so the
 * guard changes no result and takes a division off every pair separation. */
static inline double md_bc_wrap_sep(double x, double L, double half_L) {
  return fabs(x) > half_L ? x - L * rint(x / L) : x;
}

/* The separation r and relative velocity v of a pair (raw differences in
 * the box) to the minimum image: across y = +-L/2 the image is shifted by
 * +-D and moves with +-gammadot L under Lees-Edwards (docs/simulation.md
 * s.3), wraps under periodic, and there is none between walls; x and z are
 * periodic under every kind. */
static inline void md_bc_min_image(const sqw_md *md, double r[3], double v[3]) {
  double L = md->L;
  switch (md->p.boundary) {
  case SQW_MD_LEES_EDWARDS:
    if (r[1] > md->half_L) {
      r[1] -= L, r[0] -= md->le_offset, v[0] -= md->le_speed;
    } else if (r[1] < -md->half_L) {
      r[1] += L, r[0] += md->le_offset, v[0] += md->le_speed;
    }
    break;
  case SQW_MD_PERIODIC: r[1] = md_bc_wrap_sep(r[1], L, md->half_L); break;
  case SQW_MD_WALLS: break;
  }
  r[0] = md_bc_wrap_sep(r[0], L, md->half_L);
  r[2] = md_bc_wrap_sep(r[2], L, md->half_L);
}

/* Whether particle p (filed in its cell) is also filed in the image list:
 * the top row under Lees-Edwards. */
static inline int md_bc_has_image(const sqw_md *md, const md_event *p) {
  switch (md->p.boundary) {
  case SQW_MD_LEES_EDWARDS: return p->ci[1] == md->nc - 1;
  case SQW_MD_PERIODIC:
  case SQW_MD_WALLS: break;
  }
  return 0;
}

/* The x-cell of the image x - D(now) below the bottom row of a top-row
 * particle at x (Lees-Edwards). */
static inline int md_bc_image_cell(const sqw_md *md, double x) {
  return md_cell_coord(md, md_wrap_x(md, x - md->le_offset));
}

/* The image below the bottom row of a top-row particle p whose stored
 * position is dt0 old (Lees-Edwards): at x - D(now), moving with
 * v_x - gammadot L. */
static inline double md_bc_image_x(const sqw_md *md, const md_part *p, double dt0) {
  return p->r[0] + p->v[0] * dt0 - md->le_offset;
}
static inline double md_bc_image_vx(const sqw_md *md, const md_part *p) {
  return p->v[0] - md->le_speed;
}

/* Whether the particle at y (velocity v > 0 up, < 0 down) in y-row `row`
 * hits a wall before it leaves the row; then *dt, the time after now at
 * which its centre reaches |y| = L/2 - d/2 (0 when round-off put it past). */
static inline int md_bc_wall_ahead(const sqw_md *md, int row, double y, double v, double *dt) {
  switch (md->p.boundary) {
  case SQW_MD_WALLS:
    if (!((row == md->nc - 1 && v > 0) || (row == 0 && v < 0))) return 0;
    *dt = ((v > 0 ? 1 : -1) * (md->half_L - 0.5) - y) / v;
    if (!(*dt > 0)) *dt = 0;
    return 1;
  case SQW_MD_LEES_EDWARDS:
  case SQW_MD_PERIODIC: break;
  }
  return 0;
}

/* A crossing of particle p (at the clock) out of the grid in dimension d,
 * direction step: wraps its position and coordinate (and, through y under
 * Lees-Edwards, its x and v_x: docs/simulation.md s.3).  icell is its image
 * cell before (-1: none).  Returns the image cell its new place keeps
 * (-1: to be computed from the position). */
static inline int md_bc_wrap(const sqw_md *md, md_part *p, md_event *q, int d, int step,
                             int icell) {
  int nc = md->nc;
  if (d == 1) switch (md->p.boundary) {
    case SQW_MD_LEES_EDWARDS:
      if (step > 0) {
        /* out through y = +L/2: the particle becomes its own image below the
         * bottom row, which was filed in x-cell icell */
        q->ci[1] = 0;
        q->ci[0] = (int16_t)icell;
        p->r[1] -= md->L;
        p->r[0] = md_near_cell(md, p->r[0] - md->le_offset, icell);
        p->v[0] -= md->le_speed;
        return -1;
      } else {
        /* out through y = -L/2: into the top row at x + D; its image there
         * (x + D - D) is where it was, so its image cell is its old cell */
        int keep = q->ci[0];
        q->ci[1] = (int16_t)(nc - 1);
        p->r[1] += md->L;
        p->r[0] = md_wrap_x(md, p->r[0] + md->le_offset);
        p->v[0] += md->le_speed;
        q->ci[0] = (int16_t)md_cell_coord(md, p->r[0]);
        return keep;
      }
    case SQW_MD_PERIODIC:
    case SQW_MD_WALLS: break; /* walls: a wall hit comes first, never this */
    }
  q->ci[d] = (int16_t)md_wrap(q->ci[d] + step, nc); /* periodic */
  p->r[d] -= step * md->L;
  return -1;
}

/* Whether a particle now in y-row `row`, whose old and new neighbourhoods
 * differ by one layer of cells, may take the layer scan (md_for_layer):
 * under Lees-Edwards the rows next to y = +-L/2 see shifted images, so a
 * layer there is not a plain 3 x 3 block; only rows 2 .. nc-3 qualify. */
static inline int md_bc_layer_ok(const sqw_md *md, int row) {
  switch (md->p.boundary) {
  case SQW_MD_LEES_EDWARDS: return row >= 2 && row <= md->nc - 3;
  case SQW_MD_PERIODIC:
  case SQW_MD_WALLS: break;
  }
  return 1;
}

/* The plain row that y-row y (possibly -1 or nc) is, or -1 when there is
 * none (beyond a wall).  For the layer scan only, which md_bc_layer_ok keeps
 * away from the Lees-Edwards boundary (there y is always inside). */
static inline int md_bc_plain_row(const sqw_md *md, int y) {
  switch (md->p.boundary) {
  case SQW_MD_WALLS: return y >= 0 && y < md->nc ? y : -1;
  case SQW_MD_LEES_EDWARDS:
  case SQW_MD_PERIODIC: break;
  }
  return md_wrap(y, md->nc);
}

/* The row a particle p in row 0 or nc-1 sees across y = -+L/2 (y = -1 or
 * nc): returns 0 when there is none (walls), else 1 with the row to visit
 * (*row, -1: the image list of the top row) around x-cell *cx. */
static inline int md_bc_row_beyond(const sqw_md *md, const md_event *p, int y, int *cx,
                                   int *row) {
  switch (md->p.boundary) {
  case SQW_MD_WALLS: return 0;
  case SQW_MD_PERIODIC:
    *cx = p->ci[0], *row = md_wrap(y, md->nc);
    return 1;
  case SQW_MD_LEES_EDWARDS:
    if (y == md->nc) /* top row: the bottom row around this particle's image cell */
      *cx = p->icell, *row = 0;
    else /* bottom row: the images of the top row */
      *cx = p->ci[0], *row = -1;
    return 1;
  }
  return 0;
}

/* A position's y as reported (sqw_md_state_get): through a periodic
 * boundary round-off at the crossing leaves at most a sliver outside
 * [-L/2, L/2), which is clamped; between walls y never gets there. */
static inline double md_bc_report_y(const sqw_md *md, double y) {
  switch (md->p.boundary) {
  case SQW_MD_LEES_EDWARDS:
  case SQW_MD_PERIODIC:
    if (y >= md->half_L) y = nextafter(md->half_L, 0);
    if (y < -md->half_L) y = -md->half_L;
    break;
  case SQW_MD_WALLS: break;
  }
  return y;
}

/* The shear stress from the momentum the walls gave the gas over the
 * window's dt (the top one at the rate -P_xy L^2, the bottom one at
 * +P_xy L^2): 1 and *Pxy with walls, else 0. */
static inline int md_bc_wall_Pxy(const sqw_md *md, double dt, double *Pxy) {
  switch (md->p.boundary) {
  case SQW_MD_WALLS:
    *Pxy = ((md->wall_px[0] - md->w_wall_px[0]) - (md->wall_px[1] - md->w_wall_px[1])) /
           (2 * md->L * md->L * dt);
    return 1;
  case SQW_MD_LEES_EDWARDS:
  case SQW_MD_PERIODIC: break;
  }
  return 0;
}

#endif
