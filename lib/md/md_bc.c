/* SPDX-License-Identifier: GPL-3.0-or-later */
/* md_bc.c - the cold half of the engine's boundary conditions (md_bc.h):
 * their derived state at creation and the moving walls' collision rule
 * (docs/simulation.md section 3, Appendix A of the paper). */
#include <math.h>

#include "md_bc.h"

void md_bc_init(sqw_md *md) {
  const sqw_md_params *p = &md->p;
  md->le = p->boundary == SQW_MD_LEES_EDWARDS;
  md->walls = p->boundary == SQW_MD_WALLS;
  md->le_speed = md->wall_speed = 0;
  switch (p->boundary) {
  case SQW_MD_LEES_EDWARDS: md->le_speed = p->gammadot * md->L; break;
  case SQW_MD_WALLS: md->wall_speed = p->gammadot * md->half_L; break;
  case SQW_MD_PERIODIC: break;
  }
}

int md_bc_params_check(const sqw_md_params *p, double *amin, const char **where,
                       sqw_error *err) {
  *where = "";
  switch (p->boundary) {
  case SQW_MD_PERIODIC:
    if (p->gammadot != 0)
      return sqwi_fail_param(err, SQW_EINVAL, "gammadot", -1, (double)(p->gammadot),
                             "gammadot = %.17g with periodic boundaries: need gammadot = 0 "
                             "(shear needs lees-edwards or walls)", p->gammadot);
    *amin = M_SQRT2;
    return SQW_OK;
  case SQW_MD_LEES_EDWARDS: *amin = M_SQRT2; return SQW_OK;
  case SQW_MD_WALLS:
    *amin = 2;
    *where = " between walls";
    return SQW_OK;
  }
  return sqwi_fail_param(err, SQW_EINVAL, "boundary", -1, (double)((int)p->boundary),
                         "boundary = %d is not a boundary kind", (int)p->boundary);
}

/* Next to a wall the flow slips (Appendix A takes the rate from the bulk):
 * the slabs that many from each wall are left out of the fit. */
#define MD_BC_WALL_SLABS 2

int md_bc_bulk_slabs(const sqw_md *md, int nslab, int *lo, int *hi) {
  switch (md->p.boundary) {
  case SQW_MD_WALLS:
    *lo = MD_BC_WALL_SLABS, *hi = nslab - MD_BC_WALL_SLABS;
    return 1;
  case SQW_MD_LEES_EDWARDS:
  case SQW_MD_PERIODIC: break;
  }
  return 0;
}

/* The wall at y = +L/2 moves at +U, the one at -L/2 at -U.  Bounce-back
 * (the default) reverses the velocity in the wall's frame, v_x -> 2 (+-U) -
 * v_x; the paper's printed rule adds +-U to v_x; v_y -> -v_y either way.
 * The peculiar kinetic energy and the x-momentum each wall gives are summed
 * for the energy balance and the wall stress (md_bc_wall_Pxy). */
int md_wall_event(sqw_md *md, int32_t i, sqw_error *err) {
  md_to_now(md, i);
  md_part *p = &md->part[i];
  int top = p->v[1] > 0;
  double Uw = top ? md->wall_speed : -md->wall_speed, vx0 = p->v[0];
  double V[3];
  md_peculiar(md, i, V);
  double K0 = 0.5 * (V[0] * V[0] + V[1] * V[1] + V[2] * V[2]);
  md_obs_S(md, i, -1);
  if (md->p.wall == SQW_MD_WALL_PRINTED)
    p->v[0] += Uw;
  else
    p->v[0] = 2 * Uw - p->v[0];
  p->v[1] = -p->v[1];
  md_obs_S(md, i, +1);
  md_peculiar(md, i, V);
  md->wall_dK += 0.5 * (V[0] * V[0] + V[1] * V[1] + V[2] * V[2]) - K0;
  md->wall_px[top] += p->v[0] - vx0;
  md_count(md, MD_OUT_WALL);
  md->ev[i].coll++;
  return md_predict(md, i, err);
}
