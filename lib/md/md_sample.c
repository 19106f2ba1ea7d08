/* SPDX-License-Identifier: GPL-3.0-or-later */
/* md_sample.c - the measurement protocol of the simulation
 * (include/sqwell_md.h "Sampling"): one sampling step (advance, read the
 * window, reset, clusters, one normalised record), the summary of a series
 * of records through the series estimator (sqw_series_stats_eval, one
 * discard detected on T), and the run driver.  Only the public md API is
 * used here, so the engine can change underneath, md_bc.h for where the
 * bulk of the flow is, and md_runs.h for what a run and its series are
 * (the checks the checkpoint's writer and reader share). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "md_bc.h"
#include "md_runs.h"
#include "sqwell_cluster.h"
#include "sqwell_md.h"

_Static_assert(SQW_MD_NFIELDS <= 32, "sqw_md_summary.f holds 32 fields");

/* Events per sampling step: far above any physical run (the paper's
 * system does ~2e5 events per t0 at most), so only a runaway stops here. */
#define EVENTS_PER_SAMPLE 4000000000ULL
/* Slabs of the v_x profile for a bulk shear rate (md_bc_bulk_slabs). */
#define NSLAB 12

/* SQW_OK if p is the parameters c that a simulation runs with (a NAN T0
 * matches any: the default, resolved there), else SQW_EINVAL naming the
 * first field that differs, "X = a contradicts WHOSE X = b". */
static int params_match(const sqw_md_params *p, const sqw_md_params *c, const char *whose,
                        sqw_error *err) {
#define DIFF(name, a, b, fmt)                                                              \
  if ((a) != (b))                                                                          \
    return sqwi_fail_param(err, SQW_EINVAL, name, -1, (double)(a),                          \
                          name " = " fmt " contradicts %s " name " = " fmt, a, whose, b);
  DIFF("cells", p->cells, c->cells, "%d")
  DIFF("phi", p->phi, c->phi, "%.17g")
  DIFF("e", p->e, c->e, "%.17g")
  DIFF("lambda", p->lambda, c->lambda, "%.17g")
  DIFF("eps", p->eps, c->eps, "%.17g")
  DIFF("gammadot", p->gammadot, c->gammadot, "%.17g")
  if (!isnan(p->T0)) DIFF("T0", p->T0, c->T0, "%.17g")
  DIFF("boundary", (int)p->boundary, (int)c->boundary, "%d")
  DIFF("wall", (int)p->wall, (int)c->wall, "%d")
  DIFF("seed", (unsigned long long)p->seed, (unsigned long long)c->seed, "%llu")
  DIFF("cell_width", p->cell_width, c->cell_width, "%.17g")
  DIFF("collapse_hits", p->collapse_hits, c->collapse_hits, "%.17g")
  DIFF("collapse_time", p->collapse_time, c->collapse_time, "%.17g")
#undef DIFF
  return sqwi_check_reserved(err, "p", p->reserved);
}

/* p against the parameters md was made from (the sampling calls take p
 * so that a caller's mistake shows, not to override md's own). */
static int check_md_params(const sqw_md *md, const sqw_md_params *p, sqw_error *err) {
  sqw_md_params c;
  int st = sqw_md_params_get(md, &c, err);
  return st ? st : params_match(p, &c, "the simulation's", err);
}

SQW_API int sqw_md_cluster_find(const sqw_md *md, const sqw_md_params *p, double cutoff,
                            size_t *hist, sqw_cluster_stats *cs, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "md", md)) || (st = sqwi_check_ptr(err, "p", p)) ||
      (st = sqwi_check_ptr(err, "cs", cs)) || (st = check_md_params(md, p, err)))
    return st;
  if (!isfinite(cutoff)) /* not the default: only cutoff <= 0 is */
    return sqwi_fail_param(err, SQW_EINVAL, "cutoff", -1, cutoff,
                           "cutoff = %g is out of range: need a finite cutoff (<= 0: lambda)",
                           cutoff);
  sqw_md_info f;
  if ((st = sqw_md_info_get(md, &f, err))) return st;
  double *pos = malloc(3 * f.n * sizeof *pos);
  if (!pos) return sqwi_fail(err, SQW_ENOMEM, "out of memory for %zu positions", f.n);
  st = sqw_md_state_get(md, pos, NULL, err);
  double L[3] = {f.L, f.L, f.L};
  sqw_cluster_box box;
  if (!st) st = sqw_md_boundary_box(p->boundary, L, f.shift, &box, err);
  if (!st) st = sqw_cluster_find(pos, f.n, &box, cutoff > 0 ? cutoff : p->lambda, NULL, hist, cs, err);
  free(pos);
  return st;
}

/* The least-squares slope of the mean v_x profile over the bulk slabs,
 * where the boundary does not impose the rate (md_bc_bulk_slabs: walls);
 * else the rate imposed, gammadot. */
static int bulk_rate(const sqw_md *md, double L, double *rate, sqw_error *err) {
  int lo, hi;
  if (!md_bc_bulk_slabs(md, NSLAB, &lo, &hi)) return SQW_OK; /* *rate stays gammadot */
  double vx[NSLAB];
  int st = sqw_md_profile_get(md, NSLAB, NULL, vx, err);
  if (st) return st;
  double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
  for (int s = lo; s < hi; s++) {
    if (!isfinite(vx[s])) continue; /* an empty slab */
    double y = (s + 0.5) * L / NSLAB - L / 2;
    sx += y, sy += vx[s], sxx += y * y, sxy += y * vx[s], n += 1;
  }
  double den = n * sxx - sx * sx;
  if (!(n >= 2 && den > 0))
    return sqwi_fail(err, SQW_ENOCONV, "fewer than 2 occupied bulk slabs for the shear rate");
  *rate = (n * sxy - sx * sy) / den;
  return SQW_OK;
}

SQW_API int sqw_md_sample_next(sqw_md *md, const sqw_md_params *p, double t_end, int clusters,
                               size_t *hist, sqw_md_sample *out, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "md", md)) || (st = sqwi_check_ptr(err, "p", p)) ||
      (st = sqwi_check_ptr(err, "out", out)) || (st = check_md_params(md, p, err)))
    return st;
  sqw_md_info f;
  if ((st = sqw_md_info_get(md, &f, err))) return st;
  if (!(t_end > f.t))
    return sqwi_fail_param(err, SQW_EINVAL, "t_end", -1, (double)(t_end), "t_end = %.17g is out of range: need t_end > t = %.17g",
                    t_end, f.t);
  if ((st = sqw_md_advance(md, t_end, EVENTS_PER_SAMPLE, err))) return st;
  sqw_md_window w;
  if ((st = sqw_md_window_get(md, &w, err))) return st;
  sqw_md_window_reset(md);
  sqw_md_info_get(md, &f, NULL);
  sqw_md_sample s;
  memset(&s, 0, sizeof s);
  double nd = (double)f.n / (f.L * f.L * f.L), g = f.gammadot;
  s.t = w.t1;
  s.dt = w.t1 - w.t0;
  s.gammadot = g;
  s.T = w.T;
  /* xx yy zz xy xz yz (sqw_md_window) */
  s.Pk_xy = w.Pk[3] / nd;
  s.Pc_xy = w.Pc[3] / nd;
  /* the totals from the window's own P (so eta is the window's eta to the
   * bit); the parts add up to them to round-off */
  s.Pxy = w.P[3] / nd;
  s.eta_k = g > 0 ? -w.Pk[3] / g : NAN;
  s.eta_c = g > 0 ? -w.Pc[3] / g : NAN;
  s.eta = g > 0 ? w.eta : NAN;
  s.dT = w.dT;
  s.dT_k = (w.Pk[0] - w.Pk[1]) / nd;
  s.p_k = (w.Pk[0] + w.Pk[1] + w.Pk[2]) / (3 * nd);
  s.p_c = (w.Pc[0] + w.Pc[1] + w.Pc[2]) / (3 * nd);
  s.p = w.p / nd;
  s.Pk_ratio = w.Pk_ratio;
  s.inside = w.inside;
  s.core_rate = w.core_rate;
  /* every kind but the recomputed predictions, wherever a new kind goes */
  uint64_t nev = 0;
  for (int k = 0; k < SQW_MD_EV_KINDS; k++)
    if (k != SQW_MD_EV_STALE) nev += w.events[k];
  s.events = (double)nev;
  s.gammadot_bulk = g;
  if ((st = bulk_rate(md, f.L, &s.gammadot_bulk, err))) return st;
  s.M2 = s.n_clusters = NAN;
  if (clusters) {
    sqw_cluster_stats cs;
    if ((st = sqw_md_cluster_find(md, p, 0, hist, &cs, err))) return st;
    s.M2 = cs.M2;
    s.n_clusters = (double)cs.n_clusters;
  }
  *out = s;
  return SQW_OK;
}

SQW_API void sqw_md_summary_opts_default(sqw_md_summary_opts *o) {
  if (!o) return;
  memset(o, 0, sizeof *o);
  o->discard = SQW_SERIES_DETECT;
}

/* The statistics of one column; a field that does not exist (NAN in any
 * sample) gets NAN and n = 0, a constant one err 0 and converged. */
static int column_stats(const double *x, size_t n, size_t discard, sqw_series_stats *o,
                        sqw_error *err) {
  memset(o, 0, sizeof *o);
  o->discard = discard;
  int exists = 1, constant = 1;
  for (size_t i = 0; i < n; i++) {
    if (!isfinite(x[i])) exists = 0;
    if (i >= discard && x[i] != x[discard]) constant = 0;
  }
  if (!exists) {
    o->mean = o->err = o->err_err = o->err_naive = o->tau = o->tau_err = o->n_eff = NAN;
    o->err_estimate = o->n_eff_model = NAN;
    return SQW_OK;
  }
  if (constant) {
    o->n = n - discard;
    o->mean = x[discard];
    o->tau = 0.5;
    o->n_eff = o->n_eff_model = (double)o->n;
    o->converged = 1;
    return SQW_OK;
  }
  return sqw_series_stats_eval(x, n, discard, o, err);
}

/* The model's estimate of a field that follows T: y = b T + (y - b T),
 * b the slope of y's block means on T's (blocks of 2^k >= 4 tau_y
 * samples, at least 8 of them: the fast noise averaged out, T's slow
 * moves kept), the residual's own estimate and b times T's error in
 * quadrature.  A field's own blocking cannot see T's slow mode when its
 * amplitude in y is small, yet it moves y's mean (eta at gammadot* =
 * 0.05, 16 seeds of 2400 t0: chi2/dof 2.04 against eta's own estimate,
 * 0.82 against this one).  y (n samples, from discard on) is overwritten;
 * T is T's series; eT T's error (its plateau's, or its estimate). */
static int follow_T(double *y, const double *T, size_t n, size_t discard, double eT,
                    sqw_series_stats *q, sqw_error *err) {
  size_t m = n - discard, B = 1;
  while ((double)B < 4 * q->tau && m / (2 * B) >= 8) B *= 2;
  size_t nb = m / B;
  if (nb < 3) return SQW_OK; /* too few blocks for a slope: its own stands */
  double ym = 0, Tm = 0, sxy = 0, sxx = 0;
  for (size_t i = discard; i < discard + nb * B; i++) ym += y[i], Tm += T[i];
  ym /= (double)(nb * B), Tm /= (double)(nb * B);
  for (size_t k = 0; k < nb; k++) {
    double a = 0, c = 0;
    for (size_t i = discard + k * B; i < discard + (k + 1) * B; i++) a += y[i] - ym, c += T[i] - Tm;
    sxy += a * c, sxx += c * c;
  }
  if (!(sxx > 0)) return SQW_OK;
  double b = sxy / sxx;
  for (size_t i = 0; i < n; i++) y[i] -= b * T[i];
  sqw_series_stats z;
  int st = sqw_series_stats_eval(y, n, discard, &z, err);
  if (st == SQW_EINVAL) return SQW_OK; /* a residual out of range: its own stands */
  if (st) return st;
  q->err_estimate = hypot(z.converged ? z.err : z.err_estimate, b * eT);
  return SQW_OK;
}

SQW_API int sqw_md_summarize(const sqw_md_sample *s, size_t n, const sqw_md_summary_opts *opts,
                             sqw_md_summary *out, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "s", s)) || (st = sqwi_check_ptr(err, "out", out))) return st;
  sqw_md_summary_opts o;
  sqw_md_summary_opts_default(&o);
  if (opts) {
    if ((st = sqwi_check_reserved(err, "sqw_md_summary_opts", opts->reserved))) return st;
    o = *opts;
  }
  /* every value before anything is computed, named as the caller indexes
   * it: a success comes with finite numbers only */
  if ((st = sqwi_md_samples_check(s, n, err))) return st;
  /* a last window shorter than the one before it (time not a multiple of
   * the sample interval) is left out: the estimator weighs every sample
   * alike, and that window's mean has the larger variance */
  size_t given = n;
  if (n >= 3 && s[n - 1].dt < (1 - 1e-9) * s[n - 2].dt) n--;
  int detect = o.discard == SQW_SERIES_DETECT;
  if (detect ? n < 4 : (n < 2 || o.discard > n - 2))
    return sqwi_fail_param(err, SQW_EINVAL, detect || n < 2 ? "n" : "discard", -1,
                           detect || n < 2 ? (double)n : (double)o.discard,
                    detect ? "%zu samples: need at least 4 to detect the discard"
                           : "%zu samples with discard = %zu: need at least 2 after the discard",
                    n, o.discard);
  double *x = malloc(n * sizeof *x);
  if (!x) return sqwi_fail(err, SQW_ENOMEM, "out of memory for %zu samples", n);
  sqw_md_summary r;
  memset(&r, 0, sizeof r);
  r.n = given;
  for (size_t i = 0; i < n; i++) x[i] = s[i].T;
  size_t discard = o.discard;
  if (detect && (st = sqw_series_discard_find(x, n, &discard, err))) goto done;
  r.discard = discard;
  double dtsum = 0, m = (double)(n - discard);
  for (size_t i = discard; i < n; i++) dtsum += s[i].dt;
  r.dt = dtsum / m;
  if (!isfinite(r.dt)) { /* the sum overflowed: terms of at most DBL_MAX / m */
    r.dt = 0;
    for (size_t i = discard; i < n; i++) r.dt += s[i].dt / m;
  }
  for (int f = 0; f < SQW_MD_NFIELDS && !st; f++) {
    for (size_t i = 0; i < n; i++) x[i] = sqw_md_sample_get(&s[i], f);
    st = column_stats(x, n, discard, &r.f[f], err);
  }
  if (st) goto done;
  /* Walls: eta over the bulk rate, R = A / B with A = mean(eta gammadot)
   * and B = mean(gammadot_bulk); the error of R from the linearised
   * series (a_i - R b_i) / B, which carries B's error, its covariance with
   * A and their autocorrelation. */
  const sqw_series_stats *gb = &r.f[SQW_MD_F_GAMMADOT_BULK];
  r.walls = gb->n > 0 && gb->err > 0;
  for (int f = SQW_MD_F_ETA; r.walls && f <= SQW_MD_F_ETA_C && !st; f++) {
    if (!isfinite(r.f[f].mean)) continue;
    double B = gb->mean, R = 0;
    for (size_t i = discard; i < n; i++) R += sqw_md_sample_get(&s[i], f) * s[i].gammadot;
    R /= (double)(n - discard) * B;
    for (size_t i = 0; i < n; i++)
      x[i] = (sqw_md_sample_get(&s[i], f) * s[i].gammadot - R * s[i].gammadot_bulk) / B;
    sqw_series_stats z;
    if ((st = sqw_series_stats_eval(x, n, discard, &z, err))) break;
    z.mean = R;
    r.f[f] = z;
  }
  /* T is the slowest mode (1/zeta) and every field of the gas follows it:
   * a field's own autocorrelation can show a plateau while T's slow
   * fluctuations still move its mean (eta at gammadot* = 0.05: converged
   * one-run errors, chi2/dof 4.9 over 8 seeds).  So no field is more
   * converged than T. */
  const sqw_series_stats *T = &r.f[SQW_MD_F_T];
  if (T->n > 0 && T->err > 0) {
    double *Tx = malloc(n * sizeof *Tx), eT = T->converged ? T->err : T->err_estimate;
    if (!Tx) {
      st = sqwi_fail(err, SQW_ENOMEM, "out of memory for %zu samples", n);
      goto done;
    }
    for (size_t i = 0; i < n; i++) Tx[i] = s[i].T;
    const double gB = r.f[SQW_MD_F_GAMMADOT_BULK].mean;
    for (int f = 0; f < SQW_MD_NFIELDS && !st; f++) {
      sqw_series_stats *q = &r.f[f];
      if (f == SQW_MD_F_T || f == SQW_MD_F_GAMMADOT_BULK || q->n == 0 || !(q->err > 0)) continue;
      int ratio = r.walls && f >= SQW_MD_F_ETA && f <= SQW_MD_F_ETA_C;
      for (size_t i = 0; i < n; i++) /* the series q's error came from */
        x[i] = ratio ? (sqw_md_sample_get(&s[i], f) * s[i].gammadot - q->mean * s[i].gammadot_bulk) / gB
                     : sqw_md_sample_get(&s[i], f);
      st = follow_T(x, Tx, n, discard, eT, q, err);
    }
    free(Tx);
    if (st) goto done;
  }
  for (int f = 0; f < SQW_MD_NFIELDS && !st && !T->converged; f++) {
    sqw_series_stats *q = &r.f[f];
    if (q->n == 0 || !q->converged || f == SQW_MD_F_GAMMADOT_BULK) continue;
    if (q->err == 0 && f != SQW_MD_F_T) continue; /* a constant field */
    q->converged = 0;
    if (q->n_needed < T->n_needed) q->n_needed = T->n_needed;
  }
done:
  free(x);
  if (!st) *out = r;
  return st;
}

/* A restarted run: p against the checkpoint's parameters and o against
 * its run, field by field; the checkpoint's samples into s (n of them
 * fit) and their number into *k0. */
static int resume_check(const sqw_md *md, const sqw_md_params *p, const sqw_md_run_opts *o,
                        size_t n, sqw_md_sample *s, size_t *k0, sqw_error *err) {
  sqw_md_params c;
  sqw_md_run_opts r;
  const sqw_md_sample *cs = NULL;
  size_t ns = 0;
  sqw_md_info f;
  int st;
  if ((st = sqw_md_params_get(md, &c, err)) ||
      (st = sqw_md_checkpoint_series_get(md, &r, &cs, &ns, err)) || (st = sqw_md_info_get(md, &f, err)))
    return st;
  if ((st = params_match(p, &c, r.time > 0 ? "the checkpoint's" : "the simulation's", err)))
    return st;
#define DIFF(name, a, b, fmt)                                                              \
  if ((a) != (b))                                                                          \
    return sqwi_fail_param(err, SQW_EINVAL, name, -1, (double)(a),                          \
                          name " = " fmt " contradicts the checkpoint's " name " = " fmt,  \
                          a, b);
  if (!(r.time > 0)) {
    /* a fresh simulation (sqw_md_new's, a hook set on it): the run starts
     * from it, as from p */
    uint64_t nev = 0;
    for (int k = 0; k < SQW_MD_EV_KINDS; k++) nev += f.events[k];
    if (f.t == 0 && nev == 0) {
      *k0 = 0;
      return SQW_OK;
    }
    return sqwi_fail_param(err, SQW_EINVAL, "md", -1, NAN, "the simulation carries no run (a checkpoint written "
                    "without one, or advanced since sqw_md_new: t = %.17g, %llu events): "
                    "continue it with sqw_md_sample_next", f.t, (unsigned long long)nev);
  }
  DIFF("sample", o->sample, r.sample, "%.17g")
  DIFF("clusters", o->clusters, r.clusters, "%d")
  if (!(isnan(o->discard) && isnan(r.discard)))
    DIFF("discard", o->discard, r.discard, "%.17g")
#undef DIFF
  /* the clock on o's grid: the k0-th sample of o ends at k0 sample (the
   * last one at time) */
  if (f.t > o->time)
    return sqwi_fail_param(err, SQW_EINVAL, "time", -1, o->time,
                          "time = %.17g is before the checkpoint's clock t = %.17g", o->time,
                          f.t);
  double want = ns == 0 ? 0 : ns < n ? (double)ns * o->sample : o->time;
  /* the clock past the run it carries: advanced since the checkpoint (a
   * continued run is not recorded back into it), not a grid mismatch */
  if (ns > 0 && ns <= n && cs[ns - 1].t != f.t && f.t > cs[ns - 1].t)
    return sqwi_fail_param(err, SQW_EINVAL, "md", -1, NAN,
                          "the simulation advanced since its checkpoint (clock t = %.17g; the "
                          "run it carries has %zu samples, to t = %.17g): a checkpoint's run "
                          "is continued once; read the checkpoint again, or write one of this "
                          "state with its run", f.t, ns, cs[ns - 1].t);
  if (ns > n || f.t != want || (ns > 0 && cs[ns - 1].t != f.t))
    return sqwi_fail_param(err, SQW_EINVAL, "time", -1, o->time,
                          "time = %.17g: the checkpoint's clock t = %.17g after %zu samples is "
                          "not on this run's sample grid (its run had time = %.17g; a run "
                          "continues when its time is a multiple of sample)",
                          o->time, f.t, ns, r.time);
  if (ns) memcpy(s, cs, ns * sizeof *s);
  *k0 = ns;
  return SQW_OK;
}

SQW_API int sqw_md_run_from(sqw_md *from, const sqw_md_params *p, const sqw_md_run_opts *o,
                            const char *checkpoint, double every, sqw_md_sample_fn on_sample,
                            void *ctx, sqw_md_result *out, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "out", out)) || (st = sqwi_check_ptr(err, "params", p)) ||
      (st = sqw_md_run_opts_check(o, err)) || (st = sqw_md_params_check(p, err)))
    return st;
  if (!(every >= 0))
    return sqwi_fail_param(err, SQW_EINVAL, "every", -1, every,
                          "every = %.17g is out of range: need every >= 0", every);
  /* each checkpoint holds the series so far: a bounded count keeps the
   * writing linear in the run, not quadratic */
  if (checkpoint && every > 0 && o->time / every > SQW_MD_MAX_CHECKPOINTS)
    return sqwi_fail_range(
        err,
        sqwi_fail_param(err, SQW_EINVAL, "every", -1, every,
                        "every = %.17g is out of range: at most %d checkpoints in a run of "
                        "time %.17g, need every >= %.17g", every, SQW_MD_MAX_CHECKPOINTS,
                        o->time, o->time / SQW_MD_MAX_CHECKPOINTS),
        o->time / SQW_MD_MAX_CHECKPOINTS, SQWI_CLOSED, INFINITY, SQWI_OPEN);
  /* the checkpoint's path too, before anything is computed: the writer's
   * own checks, which would otherwise first run after the first sample */
  if (checkpoint && (st = sqwi_md_checkpoint_path_check(checkpoint, err))) return st;
  size_t n = sqwi_md_run_samples(o->time, o->sample), k0 = 0;
  sqw_md_sample *s = malloc(n * sizeof *s);
  if (!s) return sqwi_fail(err, SQW_ENOMEM, "out of memory for %zu samples", n);
  sqw_md *md = from;
  sqw_md_result r;
  memset(&r, 0, sizeof r);
  if (from) st = resume_check(from, p, o, n, s, &k0, err);
  else st = sqw_md_new(p, &md, err);
  if (st) goto done;
  /* checkpoints at the first sample at or after each multiple of every */
  double tol = 1e-9 * o->time, next_ck = INFINITY;
  int on_way = checkpoint && every > 0 && isfinite(every);
  if (on_way) {
    double t = k0 ? s[k0 - 1].t + tol : 0;
    next_ck = (floor(t / every) + 1) * every;
  }
  for (size_t k = k0; k < n && !st; k++) {
    double t = k + 1 == n ? o->time : (double)(k + 1) * o->sample;
    if ((st = sqw_md_sample_next(md, p, t, o->clusters, NULL, &s[k], err))) break;
    if (on_sample && (st = on_sample(ctx, md, &s[k], k))) {
      st = sqwi_fail(err, st, "stopped by the sample callback at t = %.17g", t);
      break;
    }
    if (checkpoint && (k + 1 == n || s[k].t >= next_ck - tol)) {
      if ((st = sqw_md_checkpoint_write(md, o, s, k + 1, checkpoint, err))) break;
      if (on_way) {
        /* the next multiple after this sample, in one step */
        double lim = s[k].t + tol;
        next_ck = (floor(lim / every) + 1) * every;
        if (!(next_ck > lim)) next_ck = nextafter(lim, INFINITY);
      }
    }
  }
  if (st) goto done;
  sqw_md_summary_opts so;
  sqw_md_summary_opts_default(&so);
  if (!isnan(o->discard)) so.discard = sqwi_md_discard_samples(o->discard, o->sample);
  if ((st = sqw_md_summarize(s, n, &so, &r.summary, err))) goto done;
  sqw_md_info_get(md, &r.info, NULL);
  *out = r;
done:
  if (!from) sqw_md_free(md);
  free(s);
  return st;
}

SQW_API int sqw_md_run(const sqw_md_params *p, const sqw_md_run_opts *o, sqw_md_sample_fn on_sample,
                       void *ctx, sqw_md_result *out, sqw_error *err) {
  return sqw_md_run_from(NULL, p, o, NULL, 0, on_sample, ctx, out, err);
}
