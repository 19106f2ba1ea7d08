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

int cmd_md(cli_ctx *cx, doc *d);

/* Events allowed per sample interval: far above any physical run (the
 * paper's system does ~2e5 events per t0), so only a runaway stops here. */
#define MD_EVENTS_PER_SAMPLE 4000000000ULL

static const char *bc_name(sqw_md_boundary b) {
  return b == SQW_MD_WALLS ? "walls" : b == SQW_MD_PERIODIC ? "periodic" : "lees-edwards";
}

static int bad(const char *name, double v, const char *need) {
  fprintf(stderr, "sqwell: --%s = %.17g is out of range: need %s\n", name, v, need);
  return EXIT_USAGE;
}

/* Reads the options into p and the run controls. */
typedef struct md_run {
  double time, discard, sample, snap_every;
  const char *snapshot;
} md_run;

static int read_options(cli_ctx *cx, sqw_md_params *p, md_run *run) {
  int rc, given;
  double cells = p->cells, seed = 1, g = 0.1, eps = 1;
  const char *bc = "lees-edwards", *wall = "bounce-back";
  opt_string(cx, "boundary", &bc);
  opt_string(cx, "wall", &wall);
  opt_string(cx, "snapshot", &run->snapshot);
  if (strcmp(bc, "lees-edwards") == 0) p->boundary = SQW_MD_LEES_EDWARDS;
  else if (strcmp(bc, "walls") == 0) p->boundary = SQW_MD_WALLS;
  else if (strcmp(bc, "periodic") == 0) p->boundary = SQW_MD_PERIODIC, g = 0;
  else {
    fprintf(stderr, "sqwell: --boundary: '%s' is not one of lees-edwards, walls, periodic\n", bc);
    return EXIT_USAGE;
  }
  if (strcmp(wall, "bounce-back") == 0) p->wall = SQW_MD_WALL_BOUNCE_BACK;
  else if (strcmp(wall, "printed") == 0) p->wall = SQW_MD_WALL_PRINTED;
  else {
    fprintf(stderr, "sqwell: --wall: '%s' is not one of bounce-back, printed\n", wall);
    return EXIT_USAGE;
  }
  run->time = 400;
  run->sample = 5;
  run->snap_every = 0;
  if ((rc = opt_double(cx, "gammadot", &g, NULL)) || (rc = opt_double(cx, "cells", &cells, NULL)) ||
      (rc = opt_double(cx, "T0", &p->T0, NULL)) || (rc = opt_double(cx, "time", &run->time, NULL)) ||
      (rc = opt_double(cx, "sample", &run->sample, NULL)) ||
      (rc = opt_double(cx, "seed", &seed, NULL)) || (rc = opt_double(cx, "eps", &eps, NULL)) ||
      (rc = opt_double(cx, "snapshot-every", &run->snap_every, &given)))
    return rc;
  if (!(cells >= 1 && cells <= 812 && cells == floor(cells)))
    return bad("cells", cells, "an integer 1 <= cells <= 812 (N = 4 cells^3)");
  if (!(seed >= 0 && seed < 9007199254740992.0 && seed == floor(seed)))
    return bad("seed", seed, "an integer 0 <= seed < 2^53");
  if (!(g >= 0 && isfinite(g))) return bad("gammadot", g, "gammadot >= 0");
  if (!(run->time > 0 && isfinite(run->time))) return bad("time", run->time, "time > 0");
  run->discard = run->time / 2;
  if ((rc = opt_double(cx, "discard", &run->discard, NULL))) return rc;
  if (!(run->discard >= 0 && run->discard < run->time))
    return bad("discard", run->discard, "0 <= discard < time");
  if (!(run->sample > 0 && run->sample <= run->time))
    return bad("sample", run->sample, "0 < sample <= time");
  if (given && !(run->snap_every > 0 && isfinite(run->snap_every)))
    return bad("snapshot-every", run->snap_every, "snapshot-every > 0");
  if (given && !run->snapshot) {
    fprintf(stderr, "sqwell: --snapshot-every needs --snapshot FILE\n");
    return EXIT_USAGE;
  }
  p->cells = (int)cells;
  p->seed = (uint64_t)seed;
  p->gammadot = g;
  p->eps = eps;
  p->e = cx->params.e;
  p->lambda = cx->params.lambda;
  p->phi = cx->params.phi;
  return EXIT_OK;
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
                    sqw_cluster_stats *cs, sqw_error *err) {
  sqw_md_info f;
  sqw_md_get_info(md, &f, NULL);
  sqw_md_get_state(md, pos, NULL, NULL);
  sqw_cluster_box box = {{f.L, f.L, f.L}, f.shift, p->boundary != SQW_MD_WALLS};
  return sqw_clusters(pos, f.n, &box, p->lambda, NULL, NULL, cs, err);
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

int cmd_md(cli_ctx *cx, doc *d) {
  sqw_md_params p;
  sqw_md_params_default(&p);
  md_run run = {0};
  int rc = read_options(cx, &p, &run);
  if (rc) return rc;
  sqw_error err = {0, ""};
  sqw_md *md = NULL;
  int st = sqw_md_new(&p, &md, &err);
  if (st) return report(st, &err);
  sqw_md_info info;
  sqw_md_get_info(md, &info, NULL);
  size_t nsamp = (size_t)ceil(run.time / run.sample - 1e-9);
  double *pos = malloc(3 * info.n * sizeof *pos);
  double *series = malloc(NQ * nsamp * sizeof *series);
  char *snapname = run.snapshot ? malloc(strlen(run.snapshot) + 16) : NULL;
  if (!pos || !series || (run.snapshot && !snapname)) {
    rc = report(SQW_ENOMEM, &(sqw_error){SQW_ENOMEM, "out of memory"});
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
      rc = report(st, &err);
      goto done;
    }
    sqw_md_window w;
    sqw_cluster_stats cs;
    sqw_md_get_window(md, &w, NULL);
    sqw_md_window_reset(md);
    sqw_md_get_info(md, &info, NULL);
    if ((st = clusters(md, &p, pos, &cs, &err))) {
      rc = report(st, &err);
      goto done;
    }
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
done:
  free(pos);
  free(series);
  free(snapname);
  sqw_md_free(md);
  return rc;
}
