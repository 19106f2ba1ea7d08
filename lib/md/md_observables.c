/* SPDX-License-Identifier: GPL-3.0-or-later */
/* md_observables.c - the exact time integrals of the kinetic stress, the
 * windows of averages, the state readout and block averaging.
 *
 * Between events lab velocities are constant, so the peculiar velocity
 * V_x = v_x - gammadot y changes at dV_x/dt = -gammadot V_y: with
 * S_ab = sum m V_a V_b, S_xy(t) = S_xy - gammadot S_yy tau,
 * S_xz(t) = S_xz - gammadot S_yz tau and S_xx(t) = S_xx - 2 gammadot S_xy
 * tau + gammadot^2 S_yy tau^2, the rest constant; those polynomials are
 * integrated exactly, O(1) per event.  (Lees-Edwards crossings leave V
 * unchanged: y and v_x jump together.) */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "md_bc.h"

enum { XX, YY, ZZ, XY, XZ, YZ };

void md_obs_flight(sqw_md *md, double t) {
  double tau = t - md->t_obs, g = md->p.gammadot, *S = md->S, *I = md->intS;
  if (!(tau > 0)) return;
  double gt = g * tau;
  I[XX] += tau * (S[XX] - gt * S[XY] + gt * gt * S[YY] / 3);
  I[YY] += tau * S[YY];
  I[ZZ] += tau * S[ZZ];
  I[XY] += tau * (S[XY] - 0.5 * gt * S[YY]);
  I[XZ] += tau * (S[XZ] - 0.5 * gt * S[YZ]);
  I[YZ] += tau * S[YZ];
  S[XX] += gt * (gt * S[YY] - 2 * S[XY]);
  S[XY] -= gt * S[YY];
  S[XZ] -= gt * S[YZ];
  md->int_inside += tau * (double)md->inside;
  md->t_obs = t;
}

void md_peculiar(const sqw_md *md, int32_t i, double V[3]) {
  const md_part *p = &md->part[i];
  double y = p->r[1] + p->v[1] * (md->now - p->t);
  V[0] = p->v[0] - md->p.gammadot * y;
  V[1] = p->v[1];
  V[2] = p->v[2];
}

void md_obs_S(sqw_md *md, int32_t i, double sign) {
  double V[3], *S = md->S;
  md_peculiar(md, i, V);
  S[XX] += sign * V[0] * V[0];
  S[YY] += sign * V[1] * V[1];
  S[ZZ] += sign * V[2] * V[2];
  S[XY] += sign * V[0] * V[1];
  S[XZ] += sign * V[0] * V[2];
  S[YZ] += sign * V[1] * V[2];
}

void md_obs_recompute_S(sqw_md *md) {
  memset(md->S, 0, sizeof md->S);
  for (size_t k = 0; k < md->n; k++) md_obs_S(md, md->slot[k], +1); /* API order */
}

SQW_API int sqw_md_info_get(const sqw_md *md, sqw_md_info *out, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "md", md)) || (st = sqwi_check_ptr(err, "out", out)))
    return st;
  sqw_md_info f;
  memset(&f, 0, sizeof f); /* its padding too: callers compare results bitwise */
  f.n = md->n;
  f.L = md->L;
  f.t = md->now;
  f.shift = md->le_offset;
  f.gammadot = md->p.gammadot;
  f.T0 = md->p.T0;
  f.ncell = md->nc;
  f.cell = md->cell_side;
  f.inside = md->inside;
  memcpy(f.events, md->events, sizeof md->events); /* the rest stays 0 */
  f.bytes = md->bytes;
  *out = f;
  return SQW_OK;
}

SQW_API int sqw_md_params_get(const sqw_md *md, sqw_md_params *out, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "md", md)) || (st = sqwi_check_ptr(err, "out", out)))
    return st;
  *out = md->p;
  return SQW_OK;
}

SQW_API int sqw_md_state_get(const sqw_md *md, double *pos, double *vel,
                             sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "md", md))) return st;
  for (size_t j = 0; j < md->n; j++) {
    const md_part *p = &md->part[j];
    size_t i = (size_t)md->id[j]; /* the API's number */
    double dt = md->now - p->t;
    for (int d = 0; d < 3; d++) {
      if (pos) {
        double x = p->r[d] + p->v[d] * dt;
        if (d != 1) {
          x = fmod(x, md->L);
          if (x < 0) x += md->L;
          if (x >= md->L) x = 0;
        } else {
          x = md_bc_report_y(md, x);
        }
        pos[3 * i + d] = x;
      }
      if (vel) vel[3 * i + d] = p->v[d];
    }
  }
  return SQW_OK;
}

SQW_API int sqw_md_energy_get(const sqw_md *md, sqw_md_energy *out,
                              sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "md", md)) || (st = sqwi_check_ptr(err, "out", out)))
    return st;
  sqw_md_energy E;
  memset(&E, 0, sizeof E);
  for (size_t k = 0; k < md->n; k++) { /* in the API's order: the sums' bits */
    double V[3];
    md_peculiar(md, md->slot[k], V);
    E.K += 0.5 * (V[0] * V[0] + V[1] * V[1] + V[2] * V[2]);
    for (int d = 0; d < 3; d++) E.P[d] += V[d];
  }
  E.U = -md->p.eps * (double)md->inside;
  E.dissipated = md->dissipated;
  E.work = md->p.gammadot * (md->intS[XY] + md->W[XY]);
  E.wall_work = md->wall_dK;
  *out = E;
  return SQW_OK;
}

SQW_API int sqw_md_window_get(const sqw_md *md, sqw_md_window *out,
                              sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "md", md)) || (st = sqwi_check_ptr(err, "out", out)))
    return st;
  double dt = md->now - md->w_t0;
  if (!(dt > 0))
    return sqwi_fail_param(err, SQW_EINVAL, "md", -1, NAN,
                    "the averaging window is empty (t = %.17g): advance first",
                    md->now);
  sqw_md_window w;
  memset(&w, 0, sizeof w); /* reserved, events past the kinds, padding */
  double V = md->L * md->L * md->L, nd = (double)md->n / V;
  w.t0 = md->w_t0;
  w.t1 = md->now;
  for (int a = 0; a < 6; a++) {
    w.Pk[a] = (md->intS[a] - md->w_intS[a]) / (V * dt);
    w.Pc[a] = (md->W[a] - md->w_W[a]) / (V * dt);
    w.P[a] = w.Pk[a] + w.Pc[a];
  }
  w.T = (w.Pk[XX] + w.Pk[YY] + w.Pk[ZZ]) / (3 * nd);
  w.p = (w.P[XX] + w.P[YY] + w.P[ZZ]) / 3;
  w.Pk_ratio = (w.Pk[XX] + w.Pk[YY] + w.Pk[ZZ]) / (3 * w.p);
  w.dT = (w.P[XX] - w.P[YY]) / nd;
  w.Pxy_wall = NAN;
  double Pxy = w.P[XY];
  if (md_bc_wall_Pxy(md, dt, &w.Pxy_wall)) Pxy = w.Pxy_wall; /* with walls */
  w.eta = md->p.gammadot > 0 ? -Pxy / md->p.gammadot : NAN;
  w.inside = (md->int_inside - md->w_int_inside) / dt;
  for (int k = 0; k < SQW_MD_EV_KINDS; k++) w.events[k] = md->events[k] - md->w_events[k];
  w.core_rate = 2.0 * (double)w.events[SQW_MD_EV_CORE] / ((double)md->n * dt);
  *out = w;
  return SQW_OK;
}

SQW_API void sqw_md_window_reset(sqw_md *md) {
  if (!md) return;
  md->w_t0 = md->now;
  memcpy(md->w_intS, md->intS, sizeof md->intS);
  memcpy(md->w_W, md->W, sizeof md->W);
  memcpy(md->w_wall_px, md->wall_px, sizeof md->wall_px);
  md->w_int_inside = md->int_inside;
  memcpy(md->w_events, md->events, sizeof md->events);
}

SQW_API int sqw_md_profile_get(const sqw_md *md, int nslab, double *density,
                           double *vx, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "md", md))) return st;
  if (nslab < 1)
    return sqwi_fail_param(err, SQW_EINVAL, "nslab", -1, (double)(nslab), "nslab = %d is out of range: need nslab >= 1",
                    nslab);
  double *cnt = calloc((size_t)nslab * 2, sizeof *cnt);
  if (!cnt) return sqwi_fail(err, SQW_ENOMEM, "out of memory for %d slabs", nslab);
  double *sv = cnt + nslab, h = md->L / nslab;
  for (size_t k = 0; k < md->n; k++) { /* in the API's order: the sums' bits */
    const md_part *p = &md->part[md->slot[k]];
    double y = p->r[1] + p->v[1] * (md->now - p->t) + md->half_L;
    int s = (int)floor(y / h);
    s = s < 0 ? 0 : s >= nslab ? nslab - 1 : s;
    cnt[s] += 1;
    sv[s] += p->v[0];
  }
  for (int s = 0; s < nslab; s++) {
    if (density) density[s] = cnt[s] / (h * md->L * md->L);
    if (vx) vx[s] = cnt[s] > 0 ? sv[s] / cnt[s] : NAN;
  }
  free(cnt);
  return SQW_OK;
}

SQW_API int sqw_md_block_mean(const double *x, size_t n, double *mean,
                              double *err_out, sqw_error *err) {
  int st;
  /* the series' own check: a NaN, an inf or a 1e300 (whose squares
   * overflow) gave SQW_OK with a mean or error of nan or inf */
  if ((st = sqwi_check_ptr(err, "mean", mean)) || (st = sqwi_check_ptr(err, "err_out", err_out)) ||
      (st = sqwi_check_series(x, n, 2, err)))
    return st;
  double *b = malloc(n * sizeof *b);
  if (!b) return sqwi_fail(err, SQW_ENOMEM, "out of memory for %zu samples", n);
  double m = 0, sc = 0;
  for (size_t i = 0; i < n; i++) m += x[i];
  m /= (double)n;
  /* the deviations in units of the largest, so that their squares do not
   * underflow (samples of 1e-200 gave err = 0 with SQW_OK); the blocks'
   * means of the scaled deviations have mean 0 */
  for (size_t i = 0; i < n; i++) sc = fmax(sc, fabs(x[i] - m));
  for (size_t i = 0; i < n; i++) b[i] = sc > 0 ? (x[i] - m) / sc : 0;
  double best = 0;
  for (size_t nb = n; nb >= 2; nb /= 2) {
    double v = 0;
    for (size_t i = 0; i < nb; i++) v += b[i] * b[i];
    double e = sc * sqrt(v / ((double)nb * (double)(nb - 1)));
    /* with fewer blocks the estimate is itself too noisy (relative
     * 1/sqrt(2 (nb - 1))) to take the maximum over levels */
    if (e > best && (nb >= 16 || best == 0)) best = e;
    if (nb < 32) break;
    for (size_t i = 0; i < nb / 2; i++) b[i] = 0.5 * (b[2 * i] + b[2 * i + 1]);
  }
  free(b);
  *mean = m;
  *err_out = best;
  return SQW_OK;
}
