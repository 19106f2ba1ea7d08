/* SPDX-License-Identifier: GPL-3.0-or-later */
/* md.c - `sqwell md`: the event-driven simulation (include/sqwell_md.h),
 * a time series of window averages and the steady summary with
 * block-average error bars; optional extended XYZ snapshots in the layout
 * of docs/clusters.md. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "sqwell_cluster.h"
#include "sqwell_md.h"

/* Events allowed per sample interval: far above any physical run (the
 * paper's system does ~2e5 events per t0), so only a runaway stops here. */
#define MD_EVENTS_PER_SAMPLE 4000000000ULL

static const char *const bc_words[] = {"lees-edwards", "walls", "periodic", NULL};
static const char *const wall_words[] = {"bounce-back", "printed", NULL};
static const char *const eps_words[] = {"0", "1", NULL};

typedef struct md_args {
  double gammadot, T0, time, discard, sample, snap_every;
  long long cells, seed;
  int boundary, wall, eps; /* eps: the index of its word, which is its value */
  const char *snapshot, *ck;
} md_args;
/* the options that messages quote (their place in md_opts) */
enum { MD_TIME = 5, MD_DISCARD, MD_SAMPLE };
/* NAN / 0 without a default: gammadot 0.1 (0 periodic), T0 the Bagnold
 * one, discard half the time, cells the library's */
static const opt_spec md_opts[] = {
    {.name = "gammadot", OPT_NUM(md_args, gammadot), .lo = 0, .hi = HUGE_VAL, .meta = "G",
     .help = "shear rate (default 0.1; periodic: 0)"},
    {.name = "cells", OPT_INT(md_args, cells), .lo = 1, .hi = 812, .meta = "K",
     .help = "fcc cells per side, N = 4 K^3 (default 7: 1372)"},
    {.name = "boundary", OPT_ENUM(md_args, boundary, bc_words), .def = "lees-edwards",
     .help = "Lees-Edwards shear, moving walls, or periodic at rest"},
    {.name = "wall", OPT_ENUM(md_args, wall, wall_words), .def = "bounce-back",
     .help = "the walls' collision rule"},
    {.name = "T0", OPT_NUM(md_args, T0), .lo = 0, .lo_open = 1, .hi = HUGE_VAL, .meta = "T",
     .help = "start temperature (default the Bagnold one)"},
    [MD_TIME] = {.name = "time", OPT_NUM(md_args, time), .lo = 0, .lo_open = 1, .hi = HUGE_VAL, .def = "400",
     .meta = "t", .help = "length of the run"},
    [MD_DISCARD] = {.name = "discard", OPT_NUM(md_args, discard), .lo = 0, .hi = HUGE_VAL, .meta = "t",
     .help = "transient left out of the means, < time (default time/2)"},
    [MD_SAMPLE] = {.name = "sample", OPT_NUM(md_args, sample), .lo = 0, .lo_open = 1, .hi = HUGE_VAL,
     .def = "5", .meta = "dt", .help = "sample interval, <= time"},
    [MD_SAMPLE + 1] = {.name = "seed", OPT_INT(md_args, seed), .lo = 0, .hi = 9007199254740992.0, .hi_open = 1,
     .def = "1", .meta = "S", .help = "random seed"},
    {.name = "eps", OPT_ENUM(md_args, eps, eps_words), .def = "1", .meta = "1|0",
     .help = "well depth: 1 the square well, 0 hard spheres"},
    {.name = "snapshot", OPT_STR(md_args, snapshot), .meta = "FILE",
     .help = "extended XYZ frame of the end (docs/clusters.md)"},
    {.name = "snapshot-every", OPT_NUM(md_args, snap_every), .lo = 0, .lo_open = 1,
     .hi = HUGE_VAL, .meta = "dt", .help = "also a frame FILE.000001, ... every dt"},
    {.name = "ck", OPT_STR(md_args, ck), .meta = "FILE",
     .help = "c_k at every sample time, CSV t,k,n_k,c_k"},
};

static const char *bc_name(sqw_md_boundary b) {
  return b == SQW_MD_WALLS ? "walls" : b == SQW_MD_PERIODIC ? "periodic" : "lees-edwards";
}

/* The run controls besides the library's parameters. */
typedef struct md_run {
  double time, discard, sample, snap_every;
  const char *snapshot;
  const char *ck; /* --ck FILE: c_k at every sample time */
} md_run;

/* The options into p and the run controls, checked (the library checks
 * p); called by the check before the run, and by the run. */
static int read_options(cli_ctx *cx, sqw_md_params *p, md_run *run) {
  const md_args *a = cx->args;
  static const sqw_md_boundary bcs[] = {SQW_MD_LEES_EDWARDS, SQW_MD_WALLS, SQW_MD_PERIODIC};
  static const sqw_md_wall walls[] = {SQW_MD_WALL_BOUNCE_BACK, SQW_MD_WALL_PRINTED};
  sqw_md_params_default(p);
  p->boundary = bcs[a->boundary];
  p->wall = walls[a->wall];
  p->gammadot = !isnan(a->gammadot) ? a->gammadot : p->boundary == SQW_MD_PERIODIC ? 0 : 0.1;
  if (a->cells) p->cells = (int)a->cells;
  p->seed = (uint64_t)a->seed;
  p->eps = a->eps;
  p->T0 = a->T0;
  p->e = cx->params.e;
  p->lambda = cx->params.lambda;
  p->phi = cx->params.phi;
  run->time = a->time;
  run->sample = a->sample;
  run->snap_every = isnan(a->snap_every) ? 0 : a->snap_every;
  run->discard = isnan(a->discard) ? a->time / 2 : a->discard;
  run->snapshot = a->snapshot;
  run->ck = a->ck;
  /* the values as typed: %.17g would show 0.1 as 0.10000000000000001
   * (discard has no default, so it fails only when given) */
  if (!(run->discard < run->time)) {
    fprintf(stderr, "sqwell: --discard = %s is out of range: need 0 <= discard < time = %s\n",
            opt_text(cx, MD_DISCARD), opt_text(cx, MD_TIME));
    return EXIT_USAGE;
  }
  if (!(run->sample <= run->time)) {
    fprintf(stderr, "sqwell: --sample = %s is out of range: need 0 < sample <= time = %s\n",
            opt_text(cx, MD_SAMPLE), opt_text(cx, MD_TIME));
    return EXIT_USAGE;
  }
  if (run->snap_every > 0 && !run->snapshot) {
    fprintf(stderr, "sqwell: --snapshot-every needs --snapshot FILE\n");
    return EXIT_USAGE;
  }
  return EXIT_OK;
}

static int check_md(cli_ctx *cx) {
  sqw_md_params p;
  md_run run;
  int rc = read_options(cx, &p, &run);
  if (rc) return rc;
  sqw_error err = {0};
  int st = sqw_md_params_check(&p, &err);
  return st ? report(cx, st, &err) : EXIT_OK;
}

/* One extended XYZ frame (docs/clusters.md). */
static int write_snapshot(const sqw_md *md, const char *path, const char *bc) {
  sqw_md_info f;
  sqw_md_get_info(md, &f, NULL);
  double *x = malloc(6 * f.n * sizeof *x);
  FILE *fp = x ? fopen(path, "w") : NULL;
  if (!fp) {
    free(x);
    fprintf(stderr, "sqwell: --snapshot: cannot write '%s'\n", path);
    return EXIT_USAGE;
  }
  sqw_md_get_state(md, x, x + 3 * f.n, NULL);
  fprintf(fp, "%zu\nLattice=\"%.17g 0 0 0 %.17g 0 0 0 %.17g\" "
          "Properties=species:S:1:pos:R:3:vel:R:3 time=%.17g shift=%.17g "
          "gammadot=%.17g boundary=%s\n", f.n, f.L, f.L, f.L, f.t, f.shift, f.gammadot, bc);
  for (size_t i = 0; i < f.n; i++) {
    const double *r = x + 3 * i, *v = x + 3 * (f.n + i);
    fprintf(fp, "A %.17g %.17g %.17g %.17g %.17g %.17g\n", r[0], r[1], r[2], v[0], v[1], v[2]);
  }
  int bad_write = ferror(fp);
  bad_write |= fclose(fp) != 0;
  free(x);
  if (bad_write) {
    fprintf(stderr, "sqwell: --snapshot: error writing '%s'\n", path);
    return EXIT_NUM;
  }
  return EXIT_OK;
}

/* M2 and the number of clusters (lambda criterion, docs/simulation.md s.5). */
static int clusters(const sqw_md *md, const sqw_md_params *p, double *pos,
                    size_t *hist, sqw_cluster_stats *cs, sqw_error *err) {
  sqw_md_info f;
  sqw_md_get_info(md, &f, NULL);
  sqw_md_get_state(md, pos, NULL, NULL);
  sqw_cluster_box box = {{f.L, f.L, f.L}, f.shift, p->boundary != SQW_MD_WALLS};
  return sqw_clusters(pos, f.n, &box, p->lambda, NULL, hist, cs, err);
}

/* The size distribution at time t as rows "t,k,n_k,c_k" (c_k = n_k/N),
 * sizes with n_k > 0 only. */
static void write_ck(FILE *fp, double t, const size_t *hist, size_t n) {
  for (size_t k = 1; k <= n; k++)
    if (hist[k])
      fprintf(fp, "%.17g,%zu,%zu,%.17g\n", t, k, hist[k], (double)hist[k] / (double)n);
}

/* Walls: the bulk shear rate, the least-squares slope of the mean v_x
 * profile over the central NSLAB - 4 slabs (two slabs next to each wall
 * slip and are left out; Appendix A takes the rate from the bulk). */
#define NSLAB 12
static double bulk_rate(const double *vx_sum, double L) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
  for (int s = 2; s < NSLAB - 2; s++) {
    double y = (s + 0.5) * L / NSLAB - L / 2, v = vx_sum[s];
    sx += y, sy += v, sxx += y * y, sxy += y * v, n += 1;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

/* The steady-window series, the quantities of the summary. */
enum { Q_T, Q_ETA, Q_DT, Q_PXY, Q_PKR, Q_P, Q_M2, Q_INSIDE, NQ };
static const char *qname[NQ] = {"T", "eta", "dT", "Pxy", "Pk_ratio", "p", "M2", "inside"};
static const char *qerr[NQ] = {"T_err", "eta_err", "dT_err", "Pxy_err", "Pk_ratio_err",
                               "p_err", "M2_err", "inside_err"};

static int cmd_md(cli_ctx *cx, doc *d) {
  sqw_md_params p;
  md_run run = {0};
  int rc = read_options(cx, &p, &run);
  if (rc) return rc;
  sqw_error err = {0};
  sqw_md *md = NULL;
  int st = sqw_md_new(&p, &md, &err);
  if (st) return report(cx, st, &err);
  sqw_md_info info;
  sqw_md_get_info(md, &info, NULL);
  size_t nsamp = (size_t)ceil(run.time / run.sample - 1e-9);
  double *pos = malloc(3 * info.n * sizeof *pos);
  double *series = malloc(NQ * nsamp * sizeof *series);
  char *snapname = run.snapshot ? malloc(strlen(run.snapshot) + 16) : NULL;
  size_t *hist = run.ck ? malloc((info.n + 1) * sizeof *hist) : NULL;
  FILE *ckfp = NULL;
  if (run.ck && !(ckfp = fopen(run.ck, "w"))) {
    fprintf(stderr, "sqwell: --ck: cannot write '%s'\n", run.ck);
    rc = EXIT_NUM;
    goto done;
  }
  if (ckfp) fputs("t,k,n_k,c_k\n", ckfp);
  if (!pos || !series || (run.snapshot && !snapname) || (run.ck && !hist)) {
    rc = report(cx, SQW_ENOMEM, &(sqw_error){.status = SQW_ENOMEM, .message = "out of memory"});
    goto done;
  }
  int tty = isatty(2);
  double vx_sum[NSLAB] = {0}, vx[NSLAB];
  size_t nsteady = 0, nsnap = 0;
  double next_snap = run.snap_every > 0 ? run.snap_every : INFINITY;
  doc_list(d, "series");
  for (size_t k = 1; k <= nsamp; k++) {
    double t = k == nsamp ? run.time : k * run.sample, t0 = info.t;
    /* stop at every snapshot time inside this interval */
    while (next_snap <= t) {
      if ((st = sqw_md_advance(md, next_snap, MD_EVENTS_PER_SAMPLE, &err))) break;
      snprintf(snapname, strlen(run.snapshot) + 16, "%s.%06zu", run.snapshot, ++nsnap);
      if ((rc = write_snapshot(md, snapname, bc_name(p.boundary)))) goto done;
      next_snap += run.snap_every;
    }
    if (st || (st = sqw_md_advance(md, t, MD_EVENTS_PER_SAMPLE, &err))) {
      rc = report(cx, st, &err);
      goto done;
    }
    sqw_md_window w;
    sqw_cluster_stats cs;
    sqw_md_get_window(md, &w, NULL);
    sqw_md_window_reset(md);
    sqw_md_get_info(md, &info, NULL);
    if ((st = clusters(md, &p, pos, hist, &cs, &err))) {
      rc = report(cx, st, &err);
      goto done;
    }
    if (ckfp) write_ck(ckfp, t, hist, info.n);
    double nd = (double)info.n / (info.L * info.L * info.L);
    uint64_t nev = 0;
    for (int j = 0; j < SQW_MD_EV_STALE; j++) nev += w.events[j];
    row *r = doc_row(d);
    if (!r) break;
    row_num(r, "t", t);
    row_num(r, "T", w.T);
    row_num(r, "Pxy", w.P[3] / nd);
    row_num(r, "dP", w.dT);
    row_num(r, "eta", w.eta);
    row_num(r, "Pk_ratio", w.Pk_ratio);
    row_num(r, "M2", cs.M2);
    row_num(r, "clusters", (double)cs.n_clusters);
    row_num(r, "inside", w.inside);
    row_num(r, "events", (double)nev);
    if (t0 >= run.discard - 1e-9 * run.time) {
      double q[NQ] = {w.T, w.eta, w.dT, w.P[3] / nd, w.Pk_ratio, w.p / nd, cs.M2, w.inside};
      for (int j = 0; j < NQ; j++) series[j * nsamp + nsteady] = q[j];
      nsteady++;
      sqw_md_profile(md, NSLAB, NULL, vx, NULL);
      for (int s = 0; s < NSLAB; s++) vx_sum[s] += isfinite(vx[s]) ? vx[s] : 0;
    }
    if (tty)
      fprintf(stderr, "\rsqwell md: t = %.6g of %.6g, T = %.6g, eta = %.6g, M2 = %.4g   ",
              t, run.time, w.T, w.eta, cs.M2);
  }
  if (tty) fputc('\n', stderr);
  if (run.snapshot && (rc = write_snapshot(md, run.snapshot, bc_name(p.boundary)))) goto done;
  doc_num(d, "N", (double)info.n);
  doc_num(d, "L", info.L);
  doc_str(d, "boundary", bc_name(p.boundary));
  doc_num(d, "gammadot", p.gammadot);
  doc_num(d, "T0", info.T0);
  doc_num(d, "steady_samples", (double)nsteady);
  /* walls: eta from the wall stress over the measured bulk shear rate */
  double gb = NAN;
  if (p.boundary == SQW_MD_WALLS && nsteady > 0) {
    for (int s = 0; s < NSLAB; s++) vx_sum[s] /= (double)nsteady;
    gb = bulk_rate(vx_sum, info.L);
  }
  doc_num(d, "gammadot_bulk", gb);
  for (int j = 0; j < NQ; j++) {
    double m = NAN, e = NAN;
    if (nsteady >= 2) sqw_md_block_mean(series + j * nsamp, nsteady, &m, &e, NULL);
    if (j == Q_ETA && isfinite(gb)) m *= p.gammadot / gb, e *= p.gammadot / gb;
    doc_num(d, qname[j], m);
    doc_num(d, qerr[j], e);
  }
  /* the file names last: the other columns keep their 0.2.0 places */
  if (run.snapshot) doc_str(d, "snapshot", run.snapshot); else doc_null(d, "snapshot");
  if (run.ck) doc_str(d, "ck", run.ck); else doc_null(d, "ck");
done:
  if (ckfp && (ferror(ckfp) | fclose(ckfp)) && rc == EXIT_OK) {
    fprintf(stderr, "sqwell: --ck: error writing '%s'\n", run.ck);
    rc = EXIT_NUM;
  }
  free(hist);
  free(pos);
  free(series);
  free(snapname);
  sqw_md_free(md);
  return rc;
}

const command cmd_md_def = {
    "md", "event-driven MD: time series and steady T, eta, dT with error bars",
    CMD_OPTS(md_opts, md_args), FMT_TEXT, MODEL_NONE, check_md, cmd_md};
