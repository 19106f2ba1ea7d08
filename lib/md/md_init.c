/* SPDX-License-Identifier: GPL-3.0-or-later */
/* md_init.c - parameters, the FCC start and the simulation's lifetime. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "md_bc.h"

SQW_API void sqw_md_params_default(sqw_md_params *p) {
  if (!p) return;
  memset(p, 0, sizeof *p);
  p->cells = 7;
  p->phi = 0.01;
  p->e = 0.99;
  p->lambda = 1.5;
  p->eps = 1;
  p->gammadot = 0.1;
  p->T0 = NAN;
  p->boundary = SQW_MD_LEES_EDWARDS;
  p->wall = SQW_MD_WALL_BOUNCE_BACK;
  p->seed = 1;
  p->cell_width = 1;
  p->collapse_hits = 1e4;
  p->collapse_time = 1;
}

static double box_side(const sqw_md_params *p) {
  double n = 4.0 * p->cells * p->cells * p->cells;
  return cbrt(n * (M_PI / 6) / p->phi);
}

/* Headroom for the sums of squares built from the velocities (K, S_ab,
 * the stress integrals): each |V|^2 <= 3 N T0 after the rescaling. */
#define MD_HEADROOM 1e-6

/* T0 (given, or resolved from gammadot when `resolved`) must be a normal
 * positive number whose velocities and energies, and those of the imposed
 * flow gammadot L, stay finite: N (3 T0 + (gammadot L)^2) <= 1e-6 DBL_MAX.
 * A given T0 that fails is SQW_EINVAL naming T0; a resolved one SQW_ERANGE
 * naming gammadot (the Bagnold T0 ~ gammadot^2 under- or overflows). */
static int md_scales_check(const sqw_md_params *p, double T0, int resolved,
                           sqw_error *err) {
  double n = 4.0 * p->cells * p->cells * p->cells, gL = p->gammadot * box_side(p);
  double kin = n * 3 * T0, flow = n * gL * gL, top = MD_HEADROOM * DBL_MAX;
  if (!(flow <= top))
    return sqwi_fail_param(err, SQW_EINVAL, "gammadot", -1, (double)(p->gammadot),
                    "gammadot = %.17g is out of range: the flow velocity gammadot L "
                    "= %.6g overflows the energy sums of %.0f particles; need "
                    "N (gammadot L)^2 <= %.3g", p->gammadot, gL, n, top);
  /* the event rate grows as sqrt(T0): a start far hotter than any state
   * of the theory (SQW_T_MAX) would spend any budget before t moves */
  if (!resolved && T0 > SQW_T_MAX)
    return sqwi_fail_param(err, SQW_EINVAL, "T0", -1, T0,
                          "T0 = %.17g is out of range: need T0 <= %g (SQW_T_MAX)", T0,
                          SQW_T_MAX);
  if (T0 >= DBL_MIN && kin <= top) return SQW_OK;
  if (resolved)
    return sqwi_fail_param(err, SQW_ERANGE, "gammadot", -1, (double)(p->gammadot),
                    "gammadot = %.17g: its Bagnold temperature T0 = %.17g is not "
                    "usable (need %.3g <= T0 <= %.3g for %.0f particles); give T0",
                    p->gammadot, T0, DBL_MIN, top / (3 * n), n);
  return sqwi_fail_param(err, SQW_EINVAL, "T0", -1, (double)(T0),
                  "T0 = %.17g is out of range: velocities and energies must stay "
                  "finite, need %.3g <= T0 <= %.3g for %.0f particles", T0, DBL_MIN,
                  top / (3 * n), n);
}

static int resolve_T0(const sqw_md_params *p, double *T0, sqw_error *err);

SQW_API int sqw_md_params_check(const sqw_md_params *p, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "params", p)) ||
      (st = sqwi_check_reserved(err, "params", p->reserved)))
    return st;
  /* 4 k^3 <= 2^31 - 1 particles: int32 indices */
  if (p->cells < 1 || p->cells > 812)
    return sqwi_fail_param(err, SQW_EINVAL, "cells", -1, (double)(p->cells),
                    "cells = %d is out of range: need 1 <= cells <= 812 "
                    "(N = 4 cells^3)", p->cells);
  if ((st = sqwi_check_range(err, "phi", p->phi, SQW_PHI_MIN, SQWI_CLOSED, 0.74, SQWI_OPEN)) ||
      (st = sqwi_check_range(err, "e", p->e, 0, SQWI_OPEN, 1, SQWI_CLOSED)) ||
      (st = sqwi_check_range(err, "lambda", p->lambda, 1, SQWI_OPEN, 2, SQWI_CLOSED)) ||
      (st = sqwi_check_range(err, "gammadot", p->gammadot, 0, SQWI_CLOSED, INFINITY, SQWI_OPEN)) ||
      (st = sqwi_check_range(err, "cell_width", p->cell_width, 1, SQWI_CLOSED, INFINITY, SQWI_OPEN)) ||
      (st = sqwi_check_range(err, "collapse_hits", p->collapse_hits, 1, SQWI_CLOSED, INFINITY, SQWI_OPEN)) ||
      (st = sqwi_check_range(err, "collapse_time", p->collapse_time, 0, SQWI_OPEN, INFINITY, SQWI_OPEN)))
    return st;
  if (!(p->eps == 0 || p->eps == 1))
    return sqwi_fail_param(err, SQW_EINVAL, "eps", -1, (double)(p->eps),
                    "eps = %.17g is out of range: need eps = 1 (square well) "
                    "or 0 (hard spheres)", p->eps);
  /* a given T0 in the theory's range of temperatures: far below it the
   * series of T underflow in their squares (tau came out NaN at 1e-300) */
  if (!isnan(p->T0) &&
      (st = sqwi_check_range(err, "T0", p->T0, SQW_T_MIN, SQWI_CLOSED, INFINITY, SQWI_OPEN)))
    return st;
  /* eta = -P_xy / gammadot must stay a number the series take */
  if (p->gammadot > 0 && p->gammadot < SQW_MD_GAMMADOT_MIN)
    return sqwi_fail_range(
        err, sqwi_fail_param(err, SQW_EINVAL, "gammadot", -1, p->gammadot,
                             "gammadot = %.17g is out of range: need gammadot = 0 or "
                             "gammadot >= %g", p->gammadot, SQW_MD_GAMMADOT_MIN),
        SQW_MD_GAMMADOT_MIN, SQWI_CLOSED, INFINITY, SQWI_OPEN);
  if (!isnan(p->T0) && (st = md_scales_check(p, p->T0, 0, err))) return st;
  if ((st = md_scales_check(p, 1, 0, err))) return st; /* gammadot alone */
  if (!sqw_md_boundary_name(p->boundary))
    return sqwi_fail_param(err, SQW_EINVAL, "boundary", -1, (double)((int)p->boundary), "boundary = %d is not a boundary kind",
                    (int)p->boundary);
  if (p->wall != SQW_MD_WALL_BOUNCE_BACK && p->wall != SQW_MD_WALL_PRINTED)
    return sqwi_fail_param(err, SQW_EINVAL, "wall", -1, (double)((int)p->wall), "wall = %d is not a wall rule", (int)p->wall);
  /* the FCC start: nearest neighbours a/sqrt(2) apart must not overlap,
   * and what the boundary needs of it (md_bc.c) */
  double amin;
  const char *where;
  if ((st = md_bc_params_check(p, &amin, &where, err))) return st;
  double L = box_side(p), a = L / p->cells;
  if (!(a > amin * (1 + 1e-9))) {
    double phimax = 4 * (M_PI / 6) / (amin * amin * amin);
    return sqwi_fail_param(err, SQW_EINVAL, "phi", -1, (double)(p->phi),
                    "phi = %.17g is too high for the FCC start%s: need phi < %.6g",
                    p->phi, where,
                    phimax);
  }
  double range = p->eps > 0 ? p->lambda : 1, cw_max = L / (4 * range);
  /* the box holds 4 cells of the least width: only cell_width is too big */
  if (!(L >= 4 * range * p->cell_width) && cw_max >= 1)
    return sqwi_fail_range(
        err, sqwi_fail_param(err, SQW_EINVAL, "cell_width", -1, p->cell_width,
                             "cell_width = %.17g is out of range: the box (L = %.6g, cells = "
                             "%d) holds 4 cells of width cell_width x %.6g (the interaction "
                             "range) only for 1 <= cell_width <= %.6g", p->cell_width, L,
                             p->cells, range, cw_max),
        1, SQWI_CLOSED, cw_max, SQWI_CLOSED);
  if (!(L >= 4 * range * p->cell_width))
    return sqwi_fail_param(err, SQW_EINVAL, "cells", -1, (double)(p->cells),
                    "cells = %d: the box (L = %.6g) is narrower than 4 cells of "
                    "width %.6g (cell_width x interaction range); use more cells "
                    "or a smaller phi", p->cells, L, range * p->cell_width);
  /* and the default T0, which sqw_md_new would refuse (e = 1, or a
   * Bagnold T past what the scales take): a check that passes is a
   * simulation that can be made */
  double T0;
  return resolve_T0(p, &T0, err);
}

/* T0 default: the Bagnold temperature of the shear rate (the paper). */
static int resolve_T0(const sqw_md_params *p, double *T0, sqw_error *err) {
  if (!isnan(p->T0)) {
    *T0 = p->T0;
    return SQW_OK;
  }
  /* the parameter that rules the default out is named, with its value */
  if (!(p->e < 1))
    return sqwi_fail_param(err, SQW_EINVAL, "e", -1, p->e,
                          "e = %.17g: the default T0 (the Bagnold temperature) needs e < 1: "
                          "give T0", p->e);
  if (!(p->gammadot > 0))
    return sqwi_fail_param(err, SQW_EINVAL, "gammadot", -1, p->gammadot,
                          "gammadot = %.17g: the default T0 (the Bagnold temperature) needs "
                          "gammadot > 0: give T0", p->gammadot);
  /* the theory's phi range is narrower than md's: say so, naming md's
   * parameter, rather than pass on a range md itself does not have */
  if (!(p->phi < SQWI_PHI_MAX))
    return sqwi_fail_param(err, SQW_EINVAL, "phi", -1, p->phi,
                          "phi = %.17g: the default T0 (the Bagnold temperature of the "
                          "theory) needs phi < %g: give T0", p->phi, SQWI_PHI_MAX);
  sqw_params tp;
  sqw_params_default(&tp);
  /* Bagnold's T is the hard core's alone: lambda does not enter it, so
   * the default one stands in for any md lambda (hard spheres too) */
  tp.e = p->e, tp.phi = p->phi;
  tp.method = SQW_METHOD_PLAIN; /* Bagnold is closed form: no tables */
  sqw_model *m = NULL;
  int st = sqw_model_new(&tp, &m, err);
  if (st) return st;
  sqw_bagnold b;
  st = sqw_bagnold_eval(m, p->gammadot, &b, err);
  sqw_model_free(m);
  if (st) return st;
  *T0 = b.T;
  return md_scales_check(p, b.T, 1, err);
}

static void *alloc(sqw_md *md, size_t n, size_t size) {
  md->bytes += n * size;
  return calloc(n ? n : 1, size); /* pages never written stay unmapped */
}
/* The same for the records of one cache line each, aligned to lines. */
static void *alloc_lines(sqw_md *md, size_t n, size_t size) {
  md->bytes += n * size;
  return md_calloc_lines(n, size);
}

/* Captured pairs from the distances, once (docs/simulation.md s.4). */
static int build_captured(sqw_md *md, int32_t i, int32_t k, void *ctx) {
  sqw_error *err = ctx;
  if (k < i) return 0;
  double r[3], v[3];
  md_pair_sep(md, i, k, r, v);
  if (r[0] * r[0] + r[1] * r[1] + r[2] * r[2] < md->lambda2)
    return md_capture(md, i, k, err) != SQW_OK;
  return 0;
}

static int setup(sqw_md *md, double T0, sqw_error *err) {
  const sqw_md_params *p = &md->p;
  size_t n = md->n;
  int k = p->cells;
  double a = md->L / k;
  static const double basis[4][3] = {{0, 0, 0}, {.5, .5, 0}, {.5, 0, .5}, {0, .5, .5}};
  size_t i = 0;
  for (int ix = 0; ix < k; ix++)
    for (int iy = 0; iy < k; iy++)
      for (int iz = 0; iz < k; iz++)
        for (int b = 0; b < 4; b++, i++) {
          md_part *q = &md->part[i];
          q->r[0] = (ix + basis[b][0] + 0.25) * a;
          q->r[1] = (iy + basis[b][1] + 0.25) * a - md->half_L;
          q->r[2] = (iz + basis[b][2] + 0.25) * a;
        }
  /* Maxwellian peculiar velocities, zero momentum, rescaled to T0 */
  md_rng rng;
  md_rng_seed(&rng, p->seed);
  double mean[3] = {0, 0, 0}, s2 = 0;
  for (i = 0; i < n; i++)
    for (int d = 0; d < 3; d++) mean[d] += (md->part[i].v[d] = md_rng_normal(&rng));
  for (int d = 0; d < 3; d++) mean[d] /= (double)n;
  for (i = 0; i < n; i++)
    for (int d = 0; d < 3; d++) {
      double V = md->part[i].v[d] -= mean[d];
      s2 += V * V;
    }
  double scale = s2 > 0 ? sqrt(3 * (double)n * T0 / s2) : 0;
  for (i = 0; i < n; i++) {
    md_part *q = &md->part[i];
    for (int d = 0; d < 3; d++) q->v[d] *= scale;
    q->v[0] += p->gammadot * q->r[1];
  }
  for (i = 0; i < n; i++) md_cell_file(md, (int32_t)i);
  for (i = 0; i < n && p->eps > 0; i++)
    if (md_for_neighbours(md, (int32_t)i, build_captured, err)) return SQW_ENOCONV;
  for (i = 0; i < n; i++) {
    int st = md_predict(md, (int32_t)i, err);
    if (st) return st;
  }
  int st = md_heap_build(md, err);
  if (st) return st;
  md->heap_ready = 1;
  md_obs_recompute_S(md);
  return SQW_OK;
}

/* Cells per side: of nc = nc_max, nc_max - 1, ... 4 (every width from the
 * least allowed up to L/4), the one of the least modelled cost per particle
 * and unit time, in units of one neighbour visited and of sqrt(T) (which
 * scales every rate alike):
 *   crossings, 3 sqrt(2/pi) / w of them (<|v_x|> = sqrt(2 T/pi) per wall
 *   pair), each MD_CROSSING_COST + the 9 n w^3 neighbours of the layer it
 *   enters (md_predict_layer), plus pair events, m omega1 of them (omega1
 *   the Enskog core-hit rate; m = 1 for hard spheres, 2 lambda^2 + 1 with a
 *   well: entries and exits at the well's edge, core hits inside), each a
 *   full search of the 27 n w^3 neighbours of the 27 cells.
 * With n the number density: wider cells mean fewer crossings and more
 * neighbours.  The cost a/w + b w^2 + c w^3 is convex in w, so the scan
 * from the narrowest stops where it rises.  Dense gases and the paper's
 * system (lambda 1.5, phi 0.01) keep the least width; hard spheres at
 * phi 0.01 take about 1.9 (5 cells per particle at the lowest densities,
 * where the crossings dominate: fewer cells than MD_CELLS_PER_PARTICLE). */
static int cell_count(const sqw_md *md, int nc_max) {
  double n = (double)md->n / (md->L * md->L * md->L);
  double m = md->p.eps > 0 ? 2 * md->lambda2 + 1 : 1, best = INFINITY;
  int nc_best = nc_max;
  for (int nc = nc_max; nc >= 4; nc--) {
    double w = md->L / nc, nw3 = n * w * w * w;
    double g = 3 * sqrt(2 / M_PI) * (MD_CROSSING_COST + 9 * nw3) / w + m * md->omega1 * 27 * nw3;
    if (!(g < best)) break;
    best = g, nc_best = nc;
  }
  return nc_best;
}

SQW_API int sqw_md_new(const sqw_md_params *p, sqw_md **out, sqw_error *err) {
  int st;
  double T0 = NAN;
  if ((st = sqwi_check_ptr(err, "out", out)) || (st = sqw_md_params_check(p, err)) ||
      (st = resolve_T0(p, &T0, err)))
    return st;
  sqw_md *md = calloc(1, sizeof *md);
  if (!md) return sqwi_fail(err, SQW_ENOMEM, "out of memory for the simulation");
  md->bytes = sizeof *md;
  md->p = *p;
  md->p.T0 = T0;
  md->n = (size_t)4 * p->cells * p->cells * p->cells;
  md->L = box_side(p);
  md->half_L = md->L / 2;
  md->range = p->eps > 0 ? p->lambda : 1;
  md->range2 = md->range * md->range;
  md->lambda2 = p->lambda * p->lambda;
  md->omega1 = 4 * sqrt(M_PI) * (double)md->n / (md->L * md->L * md->L) *
               (1 - p->phi / 2) / pow(1 - p->phi, 3);
  /* cells of at least range x cell_width, at most MD_CELLS_PER_PARTICLE per
   * particle (and nc <= MD_NC_MAX), at least 4 per side (checked); of
   * those, the width the cost model prefers (cell_count) */
  double ncw = floor(md->L / (md->range * p->cell_width));
  double ncap = floor(cbrt((double)MD_CELLS_PER_PARTICLE * (double)md->n));
  ncw = fmin(ncw, fmin(fmax(ncap, 4), MD_NC_MAX));
  md->nc = cell_count(md, (int)ncw);
  md->ncells = md->nc * md->nc * md->nc;
  /* hard spheres have no captured lists (128 B per particle): their
   * heads may take 4x more: one per cell at phi >= 0.066 (width 1) */
  md->maxcap = p->eps > 0 ? md_maxcap(p->lambda) : 0;
  double heads = (md->maxcap ? 1 : 4) * (double)MD_BUCKETS_PER_PARTICLE * (double)md->n;
  md->bshift = 0;
  while ((double)(((md->ncells - 1) >> md->bshift) + 1) > heads) md->bshift++;
  md->nbucket = ((md->ncells - 1) >> md->bshift) + 1;
  md->cell_side = md->L / md->nc;
  md->inv_cell_side = 1 / md->cell_side;
  md_bc_init(md);
  size_t n = md->n, nc = (size_t)md->nc;
  md->part = alloc_lines(md, n, sizeof *md->part);
  md->ev = alloc_lines(md, n, sizeof *md->ev);
  md->guard = alloc(md, n, sizeof *md->guard);
  md->head = alloc(md, (size_t)md->nbucket, sizeof *md->head);
  md->ihead = alloc(md, nc * nc, sizeof *md->ihead);
  md->ncap = alloc(md, n, sizeof *md->ncap);
  md->cap = alloc(md, n * (size_t)md->maxcap, sizeof *md->cap);
  md->nring = 1;
  while ((size_t)md->nring < n) md->nring *= 2;
  md->heap_cap = 64;
  md->heap = alloc(md, (size_t)md->heap_cap, sizeof *md->heap);
  md->ring = alloc(md, (size_t)md->nring, sizeof *md->ring);
  md->occ = alloc(md, (nc * nc * nc + 63) / 64, sizeof *md->occ);
  md->id = alloc(md, n, sizeof *md->id);
  md->slot = alloc(md, n, sizeof *md->slot);
  if (!md->id || !md->slot || !md->part || !md->ev || !md->guard || !md->head || !md->ihead || !md->ncap || !md->cap ||
      !md->heap || !md->ring ||
      !md->occ) {
    sqw_md_free(md);
    return sqwi_fail(err, SQW_ENOMEM, "out of memory for %zu particles", n);
  }
  for (size_t c = 0; c < (size_t)md->nbucket; c++) md->head[c] = -1;
  for (size_t c = 0; c < nc * nc; c++) md->ihead[c] = -1;
  for (size_t i = 0; i < n; i++) md->id[i] = md->slot[i] = (int32_t)i;
  md->renumber_every = n >= MD_RENUMBER_MIN_N ? MD_RENUMBER_EVENTS * n : 0;
  md->progress_left = SQW_MD_PROGRESS_EVENTS;
  md->renumber_left = md->renumber_every;
  if ((st = setup(md, T0, err))) {
    sqw_md_free(md);
    return st;
  }
  sqw_md_energy E;
  sqw_md_energy_get(md, &E, NULL);
  md->K0U0 = E.K + E.U;
  *out = md;
  return SQW_OK;
}

SQW_API void sqw_md_free(sqw_md *md) {
  if (!md) return;
  free(md->part);
  free(md->guard);
  free(md->ev);
  free(md->head);
  free(md->ihead);
  free(md->ncap);
  free(md->cap);
  free(md->heap);
  free(md->ring);
  free(md->occ);
  free(md->ck_s);
  free(md->id);
  free(md->slot);
  free(md);
}
