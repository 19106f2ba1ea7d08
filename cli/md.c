/* SPDX-License-Identifier: GPL-3.0-or-later */
/* md.c - `sqwell md`: a caller of the library's sampling API
 * (include/sqwell_md.h "Sampling"): one run (sqw_md_run, the series
 * streamed through its callback) or a seed ensemble (sqw_md_ensemble_run);
 * every field's mean, error, autocorrelation time and plateau verdict; the
 * theory's steady states and Bagnold beside them; every input and the
 * version in the output.  Files (--snapshot, frames, --ck) are written
 * under a temporary name and renamed when complete. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "sqwell_cluster.h"
#include "sqwell_md.h"

static const char *const bc_words[] = {SQW_MD_BOUNDARY_NAMES, NULL}; /* index = value */
static const char *const wall_words[] = {"bounce-back", "printed", NULL};
static const char *const eps_words[] = {"0", "1", NULL};

/* The samples the CLI keeps: the library's run keeps a record per sample
 * and the document buffers a series row per sample (a document with
 * several lists renders at the end), about 900 bytes per sample in all. */
#define MD_CLI_MAX_SAMPLES 262144

typedef struct md_args {
  double gammadot, T0, time, discard, sample, snap_every;
  long long cells, seed, seeds, jobs;
  int boundary, wall, eps; /* eps: the index of its word, which is its value */
  const char *snapshot, *ck;
  const char *checkpoint, *restart; /* checkpoint and restart */
  double ck_every;
} md_args;
/* the options that messages quote (their place in md_opts) */
enum { MD_TIME = 5, MD_DISCARD, MD_SAMPLE, MD_SEED, MD_SEEDS, MD_JOBS };
enum { MD_CHECKPOINT = 15, MD_CK_EVERY, MD_RESTART };
static const opt_spec md_opts[] = {
    {.name = "gammadot", OPT_NUM(md_args, gammadot), .lo = SQW_MD_GAMMADOT_MIN, .zero_ok = 1,
     .hi = HUGE_VAL, .meta = "G",
     .help = "shear rate (default 0.1; periodic: 0)"},
    {.name = "cells", OPT_INT(md_args, cells), .lo = 1, .hi = 812, .meta = "K",
     .help = "fcc cells per side, N = 4 K^3 (default 7: 1372)"},
    {.name = "boundary", OPT_ENUM(md_args, boundary, bc_words), .def = "lees-edwards",
     .help = "Lees-Edwards shear, periodic at rest, or moving walls"},
    {.name = "wall", OPT_ENUM(md_args, wall, wall_words), .def = "bounce-back",
     .help = "the walls' collision rule"},
    {.name = "T0", OPT_NUM(md_args, T0), .lo = SQW_T_MIN, .hi = SQW_T_MAX, .meta = "T",
     .help = "start temperature (default the Bagnold one)"},
    [MD_TIME] = {.name = "time", OPT_NUM(md_args, time), .lo = 0, .lo_open = 1, .hi = HUGE_VAL,
                 .def = "5000", .meta = "t", .help = "length of the run"},
    [MD_DISCARD] = {.name = "discard", OPT_NUM(md_args, discard), .lo = 0, .hi = HUGE_VAL, .meta = "t",
                    .help = "transient left out of the means, < time (default: detected from T)"},
    [MD_SAMPLE] = {.name = "sample", OPT_NUM(md_args, sample), .lo = 0, .lo_open = 1, .hi = HUGE_VAL,
                   .def = "1", .meta = "dt", .help = "sample interval, <= time"},
    [MD_SEED] = {.name = "seed", OPT_INT(md_args, seed), .lo = 0, .hi = 9007199254740992.0,
                 .hi_open = 1, .def = "1", .meta = "S", .help = "random seed (the first of --seeds)"},
    [MD_SEEDS] = {.name = "seeds", OPT_INT(md_args, seeds), .lo = 1, .hi = 4096, .def = "1",
                  .meta = "M", .help = "M runs with seeds S, S+1, ...: the ensemble mean"},
    [MD_JOBS] = {.name = "jobs", OPT_INT(md_args, jobs), .lo = 1, .hi = 256, .def = "1", .meta = "J",
                 .help = "threads for --seeds (the results do not depend on J)"},
    {.name = "eps", OPT_ENUM(md_args, eps, eps_words), .def = "1", .meta = "1|0",
     .help = "well depth: 1 the square well, 0 hard spheres"},
    {.name = "snapshot", OPT_STR(md_args, snapshot), .meta = "FILE", .output = 1,
     .help = "extended XYZ frame of the end (docs/clusters.md)"},
    {.name = "snapshot-every", OPT_NUM(md_args, snap_every), .lo = 0, .lo_open = 1,
     .hi = HUGE_VAL, .meta = "dt", .help = "also a frame FILE.000001, ... every dt"},
    {.name = "ck", OPT_STR(md_args, ck), .meta = "FILE", .output = 1,
     .help = "c_k at every sample time, CSV t,k,n_k,c_k"},
    [MD_CHECKPOINT] = {.name = "checkpoint", OPT_STR(md_args, checkpoint), .meta = "FILE", .output = 1,
                       .help = "checkpoint of the run at the end (and every --checkpoint-every)"},
    [MD_CK_EVERY] = {.name = "checkpoint-every", OPT_NUM(md_args, ck_every), .lo = 0, .lo_open = 1,
                     .hi = HUGE_VAL, .meta = "dt", .help = "also a checkpoint every dt on the way"},
    [MD_RESTART] = {.name = "restart", OPT_STR(md_args, restart), .meta = "FILE",
                    .help = "continue the run of a checkpoint (same options; --time may grow)"},
};


/* The run controls besides the library's parameters. */
typedef struct md_run {
  sqw_md_run_opts o;
  double snap_every;
  const char *snapshot, *ck;
  const char *checkpoint, *restart;
  double ck_every; /* 0: at the end only */
  size_t seeds;
  int jobs;
} md_run;

/* "--name = VALUE" as typed, or "--name = VALUE (the default)". */
static void opt_quote(const cli_ctx *cx, int i, char *buf, size_t n) {
  snprintf(buf, n, "--%s = %s%s", md_opts[i].name, OPT_QUOTED(cx, i),
           cx->given[i].name ? "" : " (the default)");
}

/* 1 if ck is (an alias of) a frame "snapshot.NNNNNN" of --snapshot-every. */
static int is_frame_of(const char *ck, const char *snapshot) {
  int oom;
  char *head = cli_frame_head_id(ck, &oom), *snap = head ? cli_file_id(snapshot) : NULL;
  int same = oom || (head && (!snap || strcmp(head, snap) == 0));
  free(head), free(snap);
  return same;
}

/* --checkpoint, --checkpoint-every, --restart against the rest. */
static int read_ck_options(cli_ctx *cx, const md_run *run) {
  if (run->ck_every > 0 && run->checkpoint && run->o.time / run->ck_every > SQW_MD_MAX_CHECKPOINTS) {
    /* the least dt the test above accepts (the quotient rounds) */
    double lo = run->o.time / SQW_MD_MAX_CHECKPOINTS;
    while (run->o.time / lo > SQW_MD_MAX_CHECKPOINTS) lo = nextafter(lo, INFINITY);
    char range[160];
    opt_range_text(range, sizeof range, "checkpoint-every", lo, 0, HUGE_VAL, 0, 0, 1);
    cli_err(cx, "sqwell: --checkpoint-every = %s is out of range: at most %d checkpoints in "
                "--time = %s, need %s\n",
            OPT_QUOTED(cx, MD_CK_EVERY), SQW_MD_MAX_CHECKPOINTS, OPT_QUOTED(cx, MD_TIME), range);
    return EXIT_USAGE;
  }
  if (run->ck_every > 0 && !run->checkpoint) {
    cli_err(cx, "sqwell: --checkpoint-every needs --checkpoint FILE\n");
    return EXIT_USAGE;
  }
  if (run->seeds > 1 && (run->checkpoint || run->restart)) {
    cli_err(cx, "sqwell: --seeds %s: --checkpoint and --restart belong to one run\n",
            OPT_QUOTED(cx, MD_SEEDS));
    return EXIT_USAGE;
  }
  if (run->checkpoint) {
    /* its folder must take the temporary file: refused before simulating */
    const char *sl = strrchr(run->checkpoint, '/');
    size_t n = sl ? (size_t)(sl - run->checkpoint) + 1 : 0;
    char *dir = malloc(n + 2);
    if (!dir) return EXIT_NUM;
    memcpy(dir, run->checkpoint, n);
    strcpy(dir + n, n ? "" : ".");
    int okdir = access(dir, W_OK | X_OK) == 0;
    free(dir);
    struct stat sb;
    quoted q;
    if (stat(run->checkpoint, &sb) == 0 && !S_ISREG(sb.st_mode)) {
      cli_err(cx, "sqwell: --checkpoint: '%s' exists and is not a regular file\n",
              quote(&q, run->checkpoint));
      return EXIT_USAGE;
    }
    if (!okdir) {
      cli_err(cx, "sqwell: --checkpoint: cannot write '%s' (its folder is missing or not "
              "writable)\n", quote(&q, run->checkpoint));
      return EXIT_USAGE;
    }
  }
  /* no output may be (an alias of) the checkpoint or the file restarted
   * from: the rename at the end would replace it with another kind */
  const char *other[] = {run->snapshot, run->ck}, *oname[] = {"--snapshot", "--ck"};
  const char *cks[] = {run->checkpoint, run->restart}, *ckname[] = {"--checkpoint", "--restart"};
  for (int j = 0; j < 2; j++)
    for (int i = 0; i < 2 && cks[j]; i++)
      if (other[i] && (cli_same_file(other[i], cks[j]) ||
                       (i == 0 && run->snap_every > 0 && is_frame_of(cks[j], other[i])))) {
        quoted q;
        cli_err(cx, "sqwell: %s and %s name the same file '%s'\n", ckname[j], oname[i],
                quote(&q, cks[j]));
        return EXIT_USAGE;
      }
  return EXIT_OK;
}

/* --gammadot, or its default: 0 at rest (periodic), else 0.1 */
static double md_gammadot(const md_args *a) {
  return !isnan(a->gammadot) ? a->gammadot
                              : sqw_md_boundary_shear(a->boundary) == SQW_MD_SHEAR_NONE ? 0 : 0.1;
}

/* Why a run has no theory rows (theory_rows: the steady states of a
 * sheared square-well gas), or NULL if it has them. */
static const char *md_no_theory(const md_args *a) {
  if (sqw_md_boundary_shear(a->boundary) == SQW_MD_SHEAR_NONE) return "--boundary periodic";
  if (!(md_gammadot(a) > 0)) return "--gammadot 0";
  if (a->eps != 1) return "--eps 0";
  return NULL;
}

/* nu12, method, hardcore, density: the theory rows' model, and no more */
static const char *md_unused(const cli_ctx *cx, int g, char *buf, size_t n) {
  const char *why = g == G_NU12 || g == G_METHOD || g == G_HARDCORE || g == G_DENSITY
                        ? md_no_theory(cx->args) : NULL;
  if (why) snprintf(buf, n, "md's theory rows use it, and a run with %s has none", why);
  return why ? buf : NULL;
}

/* The options into p and the run controls, every value checked before
 * anything is computed (the library checks p). */
static int read_options(cli_ctx *cx, sqw_md_params *p, md_run *run) {
  const md_args *a = cx->args;
  static const sqw_md_wall walls[] = {SQW_MD_WALL_BOUNCE_BACK, SQW_MD_WALL_PRINTED};
  sqw_md_params_default(p);
  p->boundary = (sqw_md_boundary)a->boundary; /* bc_words is indexed by value */
  p->wall = walls[a->wall];
  p->gammadot = md_gammadot(a);
  if (a->cells) p->cells = (int)a->cells;
  p->seed = (uint64_t)a->seed;
  p->eps = a->eps;
  p->T0 = a->T0;
  p->e = cx->params.e;
  p->lambda = cx->params.lambda;
  p->phi = cx->params.phi;
  sqw_md_run_opts_default(&run->o);
  run->o.time = a->time;
  run->o.sample = a->sample;
  run->o.discard = a->discard;
  run->snap_every = isnan(a->snap_every) ? 0 : a->snap_every;
  run->snapshot = a->snapshot;
  run->ck = a->ck;
  run->checkpoint = a->checkpoint;
  run->restart = a->restart;
  run->ck_every = isnan(a->ck_every) ? 0 : a->ck_every;
  run->seeds = (size_t)a->seeds;
  run->jobs = (int)a->jobs;
  char qt[128], qs[128];
  opt_quote(cx, MD_TIME, qt, sizeof qt);
  opt_quote(cx, MD_SAMPLE, qs, sizeof qs);
  if (!isnan(a->discard) && !(a->discard < a->time)) {
    char range[160];
    opt_range_text(range, sizeof range, "discard", 0, 0, a->time, 1, 0, 1);
    cli_err(cx, "sqwell: --discard = %s is out of range: need %s (--time = %s)\n",
            OPT_QUOTED(cx, MD_DISCARD), range, OPT_QUOTED(cx, MD_TIME));
    return EXIT_USAGE;
  }
  if (!(a->sample <= a->time)) {
    char range[160];
    opt_range_text(range, sizeof range, "sample", 0, 1, a->time, 0, 0, 1);
    cli_err(cx, "sqwell: %s is out of range: need %s (--time = %s)\n", qs, range,
            OPT_QUOTED(cx, MD_TIME));
    return EXIT_USAGE;
  }
  double ns = ceil(a->time / a->sample - 1e-9);
  if (!(ns <= MD_CLI_MAX_SAMPLES)) {
    cli_err(cx, "sqwell: %s with %s is %.6g samples: at most %d (give a larger --sample)\n",
            qt, qs, ns, MD_CLI_MAX_SAMPLES);
    return EXIT_USAGE;
  }
  sqw_error err = {0};
  if (sqw_md_run_opts_check(&run->o, &err)) {
    /* a --discard given is part of the cause: name it too */
    if (!isnan(a->discard))
      cli_err(cx, "sqwell: %s with %s and --discard = %s: too short for a steady mean (%s)\n",
              qt, qs, OPT_QUOTED(cx, MD_DISCARD), err.message);
    else
      cli_err(cx, "sqwell: %s with %s: too short for a steady mean (%s)\n", qt, qs, err.message);
    return EXIT_USAGE;
  }
  if (run->snap_every > 0 && !run->snapshot) {
    cli_err(cx, "sqwell: --snapshot-every needs --snapshot FILE\n");
    return EXIT_USAGE;
  }
  /* every output's final name (and the frames FILE.NNNNNN of
   * --snapshot-every) must be one the folder takes: the files are written
   * under short temporary names, and a name near NAME_MAX failed only at
   * the rename, after the whole run */
  {
    const char *outs[3] = {run->snapshot, run->ck, run->checkpoint},
               *what[3] = {"--snapshot", "--ck", "--checkpoint"};
    for (int i = 0; i < 3; i++) {
      if (!outs[i]) continue;
      int digits = 0;
      if (i == 0 && run->snap_every > 0) {
        double frames = floor(run->o.time / run->snap_every) + 1;
        digits = frames >= 1e6 ? (int)floor(log10(frames)) + 1 : 6;
      }
      size_t want = 0;
      long nmax = 0;
      if (!cli_name_fits(outs[i], digits ? (size_t)digits + 1 : 0, &want, &nmax)) {
        quoted q;
        if (digits)
          cli_err(cx, "sqwell: --snapshot '%s': its frames (--snapshot-every) would be named "
                  "FILE.%0*d, %zu bytes, more than its folder takes (%ld): give a shorter name\n",
                  quote(&q, outs[i]), digits, 1, want, nmax);
        else
          cli_err(cx, "sqwell: %s '%s': a name of %zu bytes, more than its folder takes (%ld): "
                  "give a shorter name\n", what[i], quote(&q, outs[i]), want, nmax);
        return EXIT_USAGE;
      }
    }
  }
  if (run->seeds > 1 && (run->snapshot || run->ck)) {
    cli_err(cx, "sqwell: --seeds %s: --snapshot and --ck belong to one run\n",
            OPT_QUOTED(cx, MD_SEEDS));
    return EXIT_USAGE;
  }
  const char *outs[3] = {run->snapshot, run->ck, run->checkpoint},
             *what[3] = {"--snapshot", "--ck", "--checkpoint"};
  for (int i = 0; i < 3; i++)
    if (outs[i] && cli_is_document(cx, outs[i])) {
      quoted q;
      cli_err(cx, "sqwell: %s '%s' is the file the output document goes to (stdout): it would "
                  "be lost or mixed\n", what[i], quote(&q, outs[i]));
      return EXIT_USAGE;
    }
  if (run->snapshot && run->snap_every > 0 && cli_frame_is_document(cx, run->snapshot)) {
    quoted q;
    cli_err(cx, "sqwell: --snapshot '%s': one of its frames (--snapshot-every) is the file the "
                "output document goes to (stdout): it would be lost\n", quote(&q, run->snapshot));
    return EXIT_USAGE;
  }
  if (run->snapshot && run->ck && (cli_same_file(run->snapshot, run->ck) ||
                                   (run->snap_every > 0 && is_frame_of(run->ck, run->snapshot)))) {
    quoted q1, q2;
    cli_err(cx, "sqwell: --ck '%s' and --snapshot '%s' name the same file%s\n", quote(&q1, run->ck),
            quote(&q2, run->snapshot), run->snap_every > 0 ? " (or one of its frames)" : "");
    return EXIT_USAGE;
  }
  return read_ck_options(cx, run);
}

/* The cost of a run, estimated before it starts (docs/md.md "Cost"): the
 * events per t0 of the gas at the temperature T the run holds (T0, or the
 * Bagnold temperature of the shear rate when higher: shear heats the gas
 * to it), N/2 * 4 n chi sqrt(pi T) pair collisions per t0 (chi the
 * Carnahan-Starling contact value, Enskog's factor of the collision rate;
 * times 1 + 2 lambda^2 with the well: its entries and exits) and N * 3
 * sqrt(2 T / pi) / w cell crossings (w = lambda, the least cell width),
 * times --time and the seeds.  Within a factor 2 of the events counted
 * from phi = 0.01 to 0.49 (tests/md/cli_md.sh; without chi it was 3.4x
 * low at 0.49); the engine does about 2e6 events/s at N = 1372
 * (docs/performance.md). */
#define MD_CLI_MAX_EVENTS 1e12 /* refused: about a week of one core      */
#define MD_CLI_WARN_EVENTS 2e9 /* warned: about 15 minutes or more       */
/* one sample at most: the library gives one sample 4e9 events at most
 * (about 30 minutes here), and the estimate is within a factor 2 */
#define MD_CLI_MAX_SAMPLE_EVENTS 1e9
static double md_events_estimate(const sqw_md_params *p, const md_run *run, double T) {
  double N = 4.0 * p->cells * p->cells * p->cells, n = 6 * p->phi / M_PI;
  double w = p->eps > 0 ? p->lambda : 1;
  double chi = (1 - p->phi / 2) / ((1 - p->phi) * (1 - p->phi) * (1 - p->phi));
  double pair = 0.5 * N * 4 * n * chi * sqrt(M_PI * T) *
                (p->eps > 0 ? 1 + 2 * p->lambda * p->lambda : 1);
  double cross = N * 3 * sqrt(2 * T / M_PI) / w;
  return (pair + cross) * run->o.time * (double)run->seeds;
}

/* The temperature the run holds, for the estimate: T0 as given, the
 * Bagnold T of gammadot when higher (or when T0 is its default). */
static double md_hold_T(const cli_ctx *cx, const sqw_md_params *p) {
  double T = p->T0;
  if (p->gammadot > 0) {
    sqw_params q = cx->params;
    q.method = SQW_METHOD_PLAIN;
    sqw_model *m = NULL;
    sqw_bagnold b;
    if (sqw_model_new(&q, &m, NULL) == SQW_OK && sqw_bagnold_eval(m, p->gammadot, &b, NULL) == SQW_OK &&
        (isnan(T) || b.T > T))
      T = b.T;
    sqw_model_free(m);
  }
  return T;
}

static int check_md(cli_ctx *cx) {
  sqw_md_params p;
  md_run run;
  int rc = read_options(cx, &p, &run);
  if (rc) return rc;
  sqw_error err = {0};
  int st = sqw_md_params_check(&p, &err);
  if (st) return report(cx, st, &err);
  double T = md_hold_T(cx, &p), ev = isfinite(T) && T > 0 ? md_events_estimate(&p, &run, T) : 0;
  double ev1 = ev / (double)run.seeds * (run.o.sample / run.o.time); /* one sample's */
  if (ev1 > MD_CLI_MAX_SAMPLE_EVENTS && ev <= MD_CLI_MAX_EVENTS) {
    char qs[128];
    opt_quote(cx, MD_SAMPLE, qs, sizeof qs);
    cli_err(cx, "sqwell: %s is too long a sample: about %.2g events each (N = %.0f, T ~ %.3g), at "
            "most %.0e (the library runs at most 4e9 events in one sample): give a smaller "
            "--sample\n",
            qs, ev1, 4.0 * p.cells * p.cells * p.cells, T, MD_CLI_MAX_SAMPLE_EVENTS);
    return EXIT_USAGE;
  }
  if (ev > MD_CLI_WARN_EVENTS) {
    char qt[128], why[160];
    opt_quote(cx, MD_TIME, qt, sizeof qt);
    snprintf(why, sizeof why, "N = %.0f, T ~ %.3g (%s)%s%s", 4.0 * p.cells * p.cells * p.cells, T,
             p.gammadot > 0 && !(p.T0 >= T) ? "the Bagnold temperature of the shear rate"
                                             : "T0", run.seeds > 1 ? ", seeds " : "",
             run.seeds > 1 ? OPT_QUOTED(cx, MD_SEEDS) : "");
    if (!(ev <= MD_CLI_MAX_EVENTS)) {
      cli_err(cx, "sqwell: %s is too long a run: about %.2g events (%s), at most %.0e (about a "
              "week of computing at 2e6 events/s): give a shorter --time\n", qt, ev, why,
              MD_CLI_MAX_EVENTS);
      return EXIT_USAGE;
    }
    cli_err(cx, "sqwell md: warning: %s: about %.2g events (%s), some %.2g hours at 2e6 events/s\n",
            qt, ev, why, ev / 2e6 / 3600);
  }
  return EXIT_OK;
}

/* ---- files written under a temporary name, renamed when complete ---- */

typedef struct out_file {
  const cli_ctx *cx;       /* messages go to its sink */
  const char *path, *what; /* the name asked for, the option */
  char *tmp;               /* the name written (path itself if not regular) */
  FILE *fp;
  int direct;              /* direct: a device or pipe, written in place  */
  int werr;                /* errno of the first failed write, or 0       */
} out_file;

/* Records the errno of f's first failed write (call after writing), so
 * that the message at the end gives the reason (ENOSPC, EFBIG, EIO):
 * the stream's error flag outlives errno.  1 if f has failed. */
static int out_check(out_file *f, int errnum) {
  if (f->fp && ferror(f->fp) && !f->werr) f->werr = errnum ? errnum : EIO;
  return f->werr != 0;
}

/* Opens a temporary sibling of path (cli_tmp_name: "DIR/.sqw-PID-H-TAG.tmp",
 * short whatever path's length) for writing; a path that exists and is not
 * a regular file (/dev/null, a pipe) is written in place, never replaced. */
static int out_open(const cli_ctx *cx, out_file *f, const char *path, const char *what,
                    const char *tag) {
  memset(f, 0, sizeof *f);
  f->cx = cx, f->path = path, f->what = what;
  struct stat sb;
  f->direct = stat(path, &sb) == 0 && !S_ISREG(sb.st_mode);
  if (!(f->tmp = f->direct ? strdup(path) : cli_tmp_name(path, tag))) return EXIT_NUM;
  /* a FIFO without a reader would block the open: refused (ENXIO) */
  int fifo_fd = f->direct && S_ISFIFO(sb.st_mode) ? open(path, O_WRONLY | O_NONBLOCK) : -2;
  if (fifo_fd >= 0) fcntl(fifo_fd, F_SETFL, fcntl(fifo_fd, F_GETFL) & ~O_NONBLOCK);
  if (fifo_fd == -1 || !(f->fp = fifo_fd >= 0 ? fdopen(fifo_fd, "w") : fopen(f->tmp, "w"))) {
    int e = errno;
    if (fifo_fd >= 0) close(fifo_fd);
    quoted q;
    cli_err(cx, "sqwell: %s: cannot write '%s' (%s)\n", what, quote(&q, path), CLI_STRERROR(e));
    free(f->tmp);
    f->tmp = NULL;
    return EXIT_USAGE;
  }
  return EXIT_OK;
}

/* "error writing F (reason)" of a failed write: EXIT_NUM */
static int out_failed(const out_file *f) {
  quoted q;
  cli_err(f->cx, "sqwell: %s: error writing '%s' (%s)\n", f->what, quote(&q, f->path),
          CLI_STRERROR(f->werr ? f->werr : EIO));
  return EXIT_NUM;
}

/* Closes f; renames it to its name if keep and everything was written,
 * removes it otherwise. */
static int out_close(out_file *f, int keep) {
  if (!f->tmp) return EXIT_OK;
  errno = 0;
  out_check(f, errno);
  int bad = f->werr != 0;
  if (f->fp && fclose(f->fp) != 0 && !bad) bad = 1, f->werr = errno ? errno : EIO;
  int rc = EXIT_OK;
  quoted q;
  if (keep && bad) rc = out_failed(f);
  if (keep && !bad && !f->direct && rename(f->tmp, f->path) != 0) {
    cli_err(f->cx, "sqwell: %s: cannot rename to '%s' (%s)\n", f->what, quote(&q, f->path),
            CLI_STRERROR(errno));
    rc = EXIT_NUM;
  }
  if ((!keep || rc) && !f->direct) unlink(f->tmp);
  free(f->tmp);
  f->tmp = NULL;
  f->fp = NULL;
  return rc;
}

/* One extended XYZ frame (docs/clusters.md) into fp. */
static int write_xyz(const sqw_md *md, FILE *fp, const char *bc) {
  sqw_md_info f;
  sqw_md_info_get(md, &f, NULL);
  double *x = malloc(6 * f.n * sizeof *x);
  if (!x) return EXIT_NUM;
  sqw_md_state_get(md, x, x + 3 * f.n, NULL);
  fprintf(fp, "%zu\nLattice=\"%.17g 0 0 0 %.17g 0 0 0 %.17g\" "
          "Properties=species:S:1:pos:R:3:vel:R:3 time=%.17g shift=%.17g "
          "gammadot=%.17g boundary=%s\n", f.n, f.L, f.L, f.L, f.t, f.shift, f.gammadot, bc);
  for (size_t i = 0; i < f.n; i++) {
    const double *r = x + 3 * i, *v = x + 3 * (f.n + i);
    fprintf(fp, "A %.17g %.17g %.17g %.17g %.17g %.17g\n", r[0], r[1], r[2], v[0], v[1], v[2]);
  }
  free(x);
  return EXIT_OK;
}

/* A whole frame file at path (temporary name, then renamed). */
static int write_frame(const cli_ctx *cx, const sqw_md *md, const char *path, const char *bc) {
  out_file f;
  int rc = out_open(cx, &f, path, "--snapshot", "frame");
  if (rc) return rc;
  errno = 0;
  rc = write_xyz(md, f.fp, bc);
  out_check(&f, errno);
  int rc2 = out_close(&f, rc == EXIT_OK);
  return rc ? rc : rc2;
}

/* ---- the run ---- */

typedef struct md_ctx {
  cli_ctx *cx;
  doc *d;
  const sqw_md_params *p;
  const md_run *run;
  size_t *hist;
  out_file ck, *snap; /* snap: the final frame, written at the last sample */
  size_t nsamp;
  double next_snap;
  size_t nsnap;
  int tty, rc; /* rc: a CLI failure inside the callback */
  int final_done; /* the final frame is written */
  size_t frames_from, frames_to; /* the frames this run wrote, by number (none: from > to) */
} md_ctx;

/* The series row of a sample. */
static int series_row(md_ctx *c, const sqw_md_sample *s) {
  row *r = doc_row(c->d);
  if (!r) return SQW_ENOMEM;
  row_num(r, "t", s->t);
  row_num(r, "T", s->T);
  row_num(r, "Pxy", s->Pxy);
  row_num(r, "dP", s->dT); /* the 0.3 series name */
  if (isfinite(s->eta)) row_num(r, "eta", s->eta);
  if (isfinite(s->eta_k)) row_num(r, "eta_k", s->eta_k);
  row_num(r, "p", s->p);
  row_num(r, "Pk_ratio", s->Pk_ratio);
  row_num(r, "M2", s->M2);
  row_num(r, "clusters", s->n_clusters);
  row_num(r, "inside", s->inside);
  row_num(r, "events", s->events);
  if (sqw_md_boundary_shear(c->p->boundary) == SQW_MD_SHEAR_DRIVEN)
    row_num(r, "gammadot_bulk", s->gammadot_bulk);
  return SQW_OK;
}

/* 1 when a frame is due at sample time t (the first sample time at or
 * after each multiple of --snapshot-every), counted and the next one set. */
static int frame_due(md_ctx *c, double t) {
  if (!(c->run->snap_every > 0 && t >= c->next_snap - 1e-9 * c->run->o.time)) return 0;
  ++c->nsnap;
  /* the next multiple of dt after this sample, in one step: adding a tiny
   * dt until it passes t would not end (--snapshot-every 1e-12) */
  double dt = c->run->snap_every, lim = t + 1e-9 * c->run->o.time;
  c->next_snap = (floor(lim / dt) + 1) * dt;
  if (!(c->next_snap > lim)) c->next_snap = nextafter(lim, INFINITY);
  return 1;
}

/* The progress hook (every SQW_MD_PROGRESS_EVENTS events): a stop signal
 * ends the run there, within a sample, as on_sample does between them. */
static int md_progress(void *vctx, const sqw_md *md) {
  md_ctx *c = vctx;
  (void)md;
  if (!cli_stopped()) return 0;
  c->rc = EXIT_SIGNAL + cli_stopped();
  return SQW_EINVAL;
}

/* The sampling callback: a series row, the c_k rows, frames. */
static int on_sample(void *vctx, const sqw_md *md, const sqw_md_sample *s, size_t k) {
  md_ctx *c = vctx;
  if (cli_stopped()) { /* SIGINT, SIGTERM, SIGHUP: stop here, nothing kept */
    c->rc = EXIT_SIGNAL + cli_stopped();
    return SQW_EINVAL;
  }
  int st0 = series_row(c, s);
  if (st0) return st0;
  if (c->ck.fp) {
    errno = 0;
    sqw_cluster_stats cs;
    sqw_error err = {0};
    int st = sqw_md_cluster_find(md, c->p, 0, c->hist, &cs, &err);
    if (st) return st;
    for (size_t j = 1; j <= cs.n; j++)
      if (c->hist[j])
        fprintf(c->ck.fp, "%.17g,%zu,%zu,%.17g\n", s->t, j, c->hist[j],
                (double)c->hist[j] / (double)cs.n);
    /* a full disk stops the run now, not after the simulation */
    if (out_check(&c->ck, errno)) return c->rc = out_failed(&c->ck), SQW_EIO;
  }
  /* a frame at the first sample time at or after each multiple of dt */
  if (frame_due(c, s->t)) {
    char *name = malloc(strlen(c->run->snapshot) + 16);
    if (!name) return SQW_ENOMEM;
    snprintf(name, strlen(c->run->snapshot) + 16, "%s.%06zu", c->run->snapshot, c->nsnap);
    c->rc = write_frame(c->cx, md, name, sqw_md_boundary_name(c->p->boundary));
    free(name);
    if (c->rc) return SQW_EINVAL;
    if (c->frames_from > c->frames_to) c->frames_from = c->nsnap;
    c->frames_to = c->nsnap;
  }
  if (c->snap && c->snap->fp && k + 1 == c->nsamp) {
    errno = 0;
    if (write_xyz(md, c->snap->fp, sqw_md_boundary_name(c->p->boundary))) return SQW_ENOMEM;
    if (out_check(c->snap, errno)) return c->rc = out_failed(c->snap), SQW_EIO;
    c->final_done = 1;
  }
  if (c->tty)
    fprintf(stderr, "\rsqwell md: t = %.6g of %.6g, T = %.6g, M2 = %.4g   ", s->t,
            c->run->o.time, s->T, s->M2);
  return SQW_OK;
}

/* The inputs, so that a run can be repeated from its own output. */
static void provenance(const cli_ctx *cx, doc *d, const sqw_md_params *p, const md_run *run,
                       double T0) {
  doc_str(d, "version", sqw_version());
  doc_num(d, "e", p->e);
  doc_num(d, "lambda", p->lambda);
  doc_num(d, "phi", p->phi);
  model_words(d, &cx->params); /* the theory rows depend on them */
  doc_num(d, "eps", p->eps);
  doc_num(d, "gammadot", p->gammadot);
  doc_num(d, "cells", p->cells);
  doc_str(d, "boundary", sqw_md_boundary_name(p->boundary));
  doc_str(d, "wall", p->wall == SQW_MD_WALL_PRINTED ? "printed" : "bounce-back");
  doc_num(d, "T0", T0);
  doc_num(d, "seed", (double)p->seed);
  doc_num(d, "seeds", (double)run->seeds);
  doc_num(d, "time", run->o.time);
  doc_num(d, "sample", run->o.sample);
}

/* Where the summary's headline fields go (the 0.3 names). */
static const int headline[] = {SQW_MD_F_T, SQW_MD_F_ETA, SQW_MD_F_DT, SQW_MD_F_PK_RATIO, SQW_MD_F_M2};
static const char *const headline_err[] = {"T_err", "eta_err", "dT_err", "Pk_ratio_err", "M2_err"};
static const char *const headline_est[] = {"T_err_estimate", "eta_err_estimate", "dT_err_estimate",
                                           "Pk_ratio_err_estimate", "M2_err_estimate"};

/* The quantities whose verdict is warned about. */
static const int warned[] = {SQW_MD_F_T, SQW_MD_F_ETA, SQW_MD_F_ETA_K, SQW_MD_F_P, SQW_MD_F_DT};

static int is_warned(int f) {
  for (size_t i = 0; i < sizeof warned / sizeof *warned; i++)
    if (warned[i] == f) return 1;
  return 0;
}

/* Theory beside the simulation: the steady states at gammadot and
 * Bagnold, each with the deviation of the simulation's T, eta and eta_k
 * in units of the honest error (only where that error can be trusted). */
static void theory_rows(cli_ctx *cx, doc *d, const sqw_md_params *p, const double mean[],
                        const double err[], const int judged[]) {
  if (!cx->model || md_no_theory(cx->args)) return;
  sqw_steady st[8];
  size_t ns = 0;
  sqw_bagnold b;
  int have_b = sqw_bagnold_eval(cx->model, p->gammadot, &b, NULL) == SQW_OK;
  /* Enskog's model has one steady state, the hottest, with the
   * collisional parts apart; the dilute one every steady state */
  int enskog = cx->params.density == SQW_DENSITY_ENSKOG;
  sqw_enskog es;
  if (enskog) ns = sqw_enskog_find(cx->model, p->gammadot, &es, NULL) == SQW_OK;
  else if (sqw_steady_find(cx->model, p->gammadot, st, 8, &ns, NULL) != SQW_OK) ns = 0;
  doc_list(d, "theory");
  static const int q[3] = {SQW_MD_F_T, SQW_MD_F_ETA, SQW_MD_F_ETA_K};
  static const char *dev[3] = {"T_dev", "eta_dev", "eta_k_dev"};
  for (size_t i = 0; i < ns + (size_t)have_b; i++) {
    double th[3];
    row *r = doc_row(d);
    if (!r) return;
    if (i < ns && enskog) {
      row_str(r, "state", "enskog");
      th[0] = es.T, th[1] = es.eta, th[2] = es.eta_k;
      row_num(r, "dT_theory", es.dT);
      row_num(r, "eta_k_theory", es.eta_k);
    } else if (i < ns) {
      row_str(r, "state", st[i].stable ? "steady, stable" : "steady, unstable");
      row_num(r, "piece", st[i].piece);
      th[0] = st[i].T, th[1] = st[i].eta, th[2] = st[i].eta;
      row_num(r, "dT_theory", st[i].dT);
    } else {
      row_str(r, "state", "bagnold");
      th[0] = b.T, th[1] = b.eta, th[2] = b.eta;
      row_num(r, "dT_theory", b.dT);
    }
    row_num(r, "T_theory", th[0]);
    row_num(r, "eta_theory", th[1]);
    for (int k = 0; k < 3; k++) {
      if (!isfinite(mean[q[k]])) continue;
      row_num(r, dev[k] + 0, mean[q[k]] / th[k] - 1);
      /* sigmas only where the error is honest; absent otherwise */
      if (judged[q[k]] && err[q[k]] > 0) {
        char *key = k == 0 ? "T_sigmas" : k == 1 ? "eta_sigmas" : "eta_k_sigmas";
        row_num(r, key, (mean[q[k]] - th[k]) / err[q[k]]);
      }
    }
  }
}

/* The summary: provenance, headline scalars (the 0.3 names), a row per
 * field, the seeds, the theory; warnings for what is not converged. */
static int summary_doc(cli_ctx *cx, doc *d, const sqw_md_params *p, const md_run *run,
                       const sqw_md_result *res, size_t m, const sqw_md_ensemble *ens) {
  const sqw_md_summary *s0 = &res[0].summary;
  double mean[SQW_MD_NFIELDS], err[SQW_MD_NFIELDS];
  int judged[SQW_MD_NFIELDS];
  for (int f = 0; f < SQW_MD_NFIELDS; f++) {
    if (ens) {
      mean[f] = ens->f[f].mean, err[f] = ens->f[f].err;
      judged[f] = isfinite(err[f]);
    } else {
      mean[f] = s0->f[f].mean, err[f] = s0->f[f].err;
      judged[f] = s0->f[f].converged && s0->f[f].n > 0;
    }
  }
  /* a run in which nothing happened (every sample 0 events: a window far
   * shorter than a collision time) is the start, not a steady mean: its
   * constant series would say "converged, err 0" */
  int still = 0;
  for (size_t i = 0; i < m; i++) still |= res[i].summary.f[SQW_MD_F_EVENTS].mean == 0;
  if (still) {
    for (int f = 0; f < SQW_MD_NFIELDS; f++) judged[f] = 0;
    cli_err(cx, "sqwell md: warning: %s no event in the run (each window far shorter than a "
            "collision time): these are the starting state's values, with no error bar\n",
            m > 1 ? "a seed had" : "there was");
  }
  /* the discard as time: the first seed's for the ensemble's rows */
  double discard_t = 0;
  for (size_t i = 0; i < s0->discard; i++) discard_t += run->o.sample;
  if (discard_t > run->o.time) discard_t = run->o.time;
  provenance(cx, d, p, run, res[0].info.T0);
  if (isnan(run->o.discard)) doc_null(d, "discard"); else doc_num(d, "discard", run->o.discard);
  doc_num(d, "discard_used", discard_t);
  doc_bool(d, "discard_detected", isnan(run->o.discard));
  doc_num(d, "N", (double)res[0].info.n);
  doc_num(d, "L", res[0].info.L);
  doc_num(d, "steady_samples", (double)s0->f[SQW_MD_F_T].n); /* used, after the discard */
  if (sqw_md_boundary_shear(p->boundary) == SQW_MD_SHEAR_DRIVEN)
    doc_num(d, "gammadot_bulk", mean[SQW_MD_F_GAMMADOT_BULK]);
  else doc_null(d, "gammadot_bulk");
  for (size_t i = 0; i < sizeof headline / sizeof *headline; i++) {
    int f = headline[i];
    const char *name = sqw_md_field_name(f), *key = headline_err[i];
    if (isfinite(mean[f])) doc_num(d, name, mean[f]); else doc_null(d, name);
    if (judged[f] && isfinite(err[f])) doc_num(d, key, err[f]); else doc_null(d, key);
    if (!ens) { /* one run: the model's estimate, for any length */
      double x = s0->f[f].err_estimate;
      if (isfinite(mean[f]) && isfinite(x)) doc_num(d, headline_est[i], x);
      else doc_null(d, headline_est[i]);
    }
  }
  if (run->snapshot) doc_str(d, "snapshot", run->snapshot); else doc_null(d, "snapshot");
  if (run->ck) doc_str(d, "ck", run->ck); else doc_null(d, "ck");
  doc_list(d, "summary");
  int rc = EXIT_OK;
  for (int f = 0; f < SQW_MD_NFIELDS; f++) {
    const sqw_series_stats *q = &s0->f[f];
    if (!isfinite(mean[f])) continue; /* does not exist in this run */
    row *r = doc_row(d);
    if (!r) break;
    row_str(r, "field", sqw_md_field_name(f));
    row_num(r, "value", mean[f]);
    if (judged[f]) row_num(r, "err", err[f]);
    else if (isfinite(q->err)) row_num(r, "err_lower_bound", q->err);
    /* the model's 68 % half-width: what one run can say without a plateau */
    if (!ens && !judged[f] && isfinite(q->err_estimate)) {
      row_num(r, "err_estimate", q->err_estimate);
      row_num(r, "n_eff_model", q->n_eff_model);
    }
    if (ens) {
      row_num(r, "sd", ens->f[f].sd);
      if (isfinite(ens->f[f].chi2_dof)) row_num(r, "chi2_dof", ens->f[f].chi2_dof);
      row_num(r, "chi2_dof_99", ens->f[f].chi2_dof_99);
      row_num(r, "seeds_converged", ens->f[f].converged);
      row_bool(r, "converged", 1);
    } else {
      row_num(r, "tau", q->tau * s0->dt);
      row_bool(r, "converged", q->converged && !still);
    }
  }
  /* warnings: a detected discard at its cap (half the run: T still
   * drifting at the middle, so the start's bias may remain and no error
   * bar covers it); one run whose error found no plateau; an ensemble
   * whose seeds scatter beyond their own errors */
  if (isnan(run->o.discard)) {
    size_t capped = 0;
    for (size_t i = 0; i < m; i++) {
      const sqw_md_summary *s = &res[i].summary;
      size_t used = s->f[SQW_MD_F_T].n + s->discard; /* the samples summarised */
      capped += s->discard > 0 && 2 * s->discard + 1 >= used;
    }
    char who[64] = "the";
    if (m > 1) snprintf(who, sizeof who, "in %zu of %zu seeds the", capped, m);
    if (capped)
      cli_err(cx, "sqwell md: warning: %s detected discard is half the run (T still drifting "
              "at its middle): the start's bias may remain, in no error bar; run longer than "
              "%.3g t0\n", who, 2 * run->o.time);
  }
  for (int f = 0; f < SQW_MD_NFIELDS; f++) {
    if (!is_warned(f) || !isfinite(mean[f])) continue;
    if (!ens && !s0->f[f].converged) {
      double need = discard_t + s0->f[f].n_needed * s0->dt;
      cli_err(cx, "sqwell md: warning: %s: %s (tau = %.3g t0); model estimate +- %.2g "
              "(%.3g effective samples); run >= %.2g t0 or use --seeds 8\n",
              sqw_md_field_name(f), f != SQW_MD_F_T && !s0->f[SQW_MD_F_T].converged
              ? "no plateau to trust while T's has none" : "no plateau of its error",
              s0->f[f].tau * s0->dt, s0->f[f].err_estimate, s0->f[f].n_eff_model,
              need > run->o.time ? need : 2 * run->o.time);
    }
    if (ens && ens->f[f].chi2_dof > ens->f[f].chi2_dof_99)
      cli_err(cx, "sqwell md: warning: %s: the seeds scatter beyond their own errors "
              "(chi2/dof = %.3g > %.3g, the 99 %% point); the ensemble error stands\n",
              sqw_md_field_name(f), ens->f[f].chi2_dof, ens->f[f].chi2_dof_99);
  }
  if (ens) {
    doc_list(d, "seed_runs");
    for (size_t i = 0; i < m; i++) {
      row *r = doc_row(d);
      if (!r) break;
      const sqw_md_summary *s = &res[i].summary;
      row_num(r, "seed", (double)(p->seed + i));
      static const int cols[] = {SQW_MD_F_T, SQW_MD_F_ETA, SQW_MD_F_ETA_K, SQW_MD_F_P};
      static const char *errs[] = {"T_err", "eta_err", "eta_k_err", "p_err"};
      static const char *ests[] = {"T_err_estimate", "eta_err_estimate",
                                   "eta_k_err_estimate", "p_err_estimate"};
      for (size_t k = 0; k < sizeof cols / sizeof *cols; k++) {
        const sqw_series_stats *q = &s->f[cols[k]];
        if (!isfinite(q->mean)) continue;
        row_num(r, sqw_md_field_name(cols[k]), q->mean);
        /* a seed's error as one run would print it: its plateau's, else
         * none, and the model's estimate beside (the one chi2_dof uses) */
        if (q->converged) row_num(r, errs[k], q->err); else row_null(r, errs[k]);
        row_num(r, ests[k], q->err_estimate);
      }
      row_bool(r, "converged", s->f[SQW_MD_F_T].converged);
      row_num(r, "discard_used", (double)s->discard * run->o.sample);
    }
  }
  theory_rows(cx, d, p, mean, err, judged);
  return rc;
}

/* The option of md_opts (or the global --e, --lambda, --phi) that
 * carries the library's field `param`; NULL for none. */
static const char *option_of(const char *param) {
  static const char *const same[] = {"cells", "gammadot", "T0", "boundary", "wall", "seed",
                                     "eps", "time", "sample", "discard", "e", "lambda", "phi"};
  for (size_t i = 0; i < sizeof same / sizeof *same; i++)
    if (strcmp(param, same[i]) == 0) return same[i];
  return NULL;
}

/* A restart the library refused because an option contradicts the
 * checkpoint (or its clock is off this run's sample grid): the option's
 * name, the file, the library's reason; else report's message. */
/* The value of a numeric option of md (or a global one) in a checkpoint:
 * its text into buf ("not given (detected from T)" for a NAN discard, the
 * Bagnold one for a NAN T0); 0 if opt is none of them. */
static int ck_value(const char *opt, const sqw_md_params *c, const sqw_md_run_opts *o, char *buf,
                    size_t n) {
  static const char *const names[] = {"time", "sample", "discard", "gammadot", "T0", "e",
                                      "lambda", "phi", "eps", "cells", "seed"};
  double v[] = {o->time, o->sample, o->discard, c->gammadot, c->T0, c->e, c->lambda, c->phi,
                c->eps, (double)c->cells, (double)c->seed};
  for (size_t i = 0; i < sizeof names / sizeof *names; i++) {
    if (strcmp(opt, names[i]) != 0) continue;
    char num[32];
    opt_num_text(v[i], num, sizeof num); /* as short as reads back: 0.9, not 0.90000000000000002 */
    if (!isnan(v[i])) snprintf(buf, n, "%s = %s", opt, num);
    else snprintf(buf, n, "%s %s", opt, i == 2 ? "not given (detected from T)" : "the Bagnold one");
    return 1;
  }
  return 0;
}

/* This run's value of option opt as the user gave it: "--opt = TYPED",
 * "--opt = DEF (the default)", "--opt not given (...)"; a global option
 * (e, lambda, phi) with the number this run uses. */
static void run_value(const cli_ctx *cx, const char *opt, const sqw_md_params *p, char *buf,
                      size_t n) {
  int alias, i = opt_find(md_opts, (int)(sizeof md_opts / sizeof *md_opts), opt, &alias);
  if (i >= 0 && (cx->given[i].name || md_opts[i].def)) opt_quote(cx, i, buf, n);
  else if (i >= 0)
    snprintf(buf, n, "--%s not given (%s)", opt, strcmp(opt, "discard") == 0 ? "detected from T"
                                                : strcmp(opt, "T0") == 0 ? "the Bagnold one"
                                                                         : "the default");
  else {
    /* a global option: as typed, else the value this run uses */
    int g = strcmp(opt, "e") == 0 ? G_E : strcmp(opt, "lambda") == 0 ? G_LAMBDA : G_PHI;
    char num[32];
    opt_num_text(g == G_E ? p->e : g == G_LAMBDA ? p->lambda : p->phi, num, sizeof num);
    if (cx->global_given[g].name)
      snprintf(buf, n, "--%s = %s", cx->global_given[g].name,
               quote(&(quoted){{0}}, cx->global_given[g].value));
    else
      snprintf(buf, n, "--%s = %s (unset)", opt, num);
  }
}

static int restart_refused(cli_ctx *cx, const md_run *run, const sqw_md_params *p,
                           const sqw_md *from, int st, const sqw_error *err) {
  const char *opt = st == SQW_EINVAL ? option_of(err->param) : NULL;
  sqw_md_params c;
  sqw_md_run_opts o;
  size_t ns = 0;
  char there[128], here[160];
  quoted q;
  sqw_md_params_get(from, &c, NULL);
  sqw_md_checkpoint_series_get(from, &o, NULL, &ns, NULL);
  sqw_md_info info;
  uint64_t nev = 0;
  sqw_md_info_get(from, &info, NULL);
  for (int k = 0; k < SQW_MD_EV_MAX; k++) nev += info.events[k];
  /* advanced with no run (a fresh one is a run's start): the library's
   * words name its C calls */
  if (st == SQW_EINVAL && !(o.time > 0) && (info.t > 0 || nev > 0)) {
    cli_err(cx, "sqwell: --restart '%s': the checkpoint holds a simulation at t = %.6g without "
            "an md run (written through the API, e.g. Python's Simulation.checkpoint): "
            "--restart continues the checkpoints of md --checkpoint only\n",
            quote(&q, run->restart), info.t);
    return EXIT_USAGE;
  }
  if (!opt) return report(cx, st, err);
  /* another boundary is the cause whatever field the library met first:
   * --gammadot's default depends on it (0 for periodic) */
  if (c.boundary != p->boundary) opt = "boundary";
  if (strcmp(opt, "boundary") == 0 || strcmp(opt, "wall") == 0)
    cli_err(cx, "sqwell: --%s contradicts the checkpoint '%s' (%s = %s there); give the "
            "options of the checkpointed run\n", opt, quote(&q, run->restart), opt,
            opt[0] == 'b' ? sqw_md_boundary_name(c.boundary)
                          : c.wall == SQW_MD_WALL_PRINTED ? "printed" : "bounce-back");
  else if (strcmp(opt, "time") != 0 && ck_value(opt, &c, &o, there, sizeof there)) {
    /* (the library's grid message names time: it goes to the last branch) */
    /* the two values, each as its run gave it (the library's message
     * printed a NAN discard, "detected", as "nan") */
    run_value(cx, opt, p, here, sizeof here);
    cli_err(cx, "sqwell: %s contradicts the checkpoint '%s' (%s there); give the options of "
            "the checkpointed run\n", here, quote(&q, run->restart), there);
  } else
    cli_err(cx, "sqwell: --%s: %s (checkpoint '%s'); give the options of the "
            "checkpointed run\n", opt, err->message, quote(&q, run->restart));
  return EXIT_USAGE;
}

/* The restored run's samples as series rows and counted frames (written
 * by the run that made the checkpoint; the --ck file and frames of this
 * run begin after the restart). */
static int replay(md_ctx *c, const sqw_md *from) {
  const sqw_md_sample *s = NULL;
  size_t ns = 0;
  sqw_md_checkpoint_series_get(from, NULL, &s, &ns, NULL);
  for (size_t k = 0; k < ns; k++) {
    if (series_row(c, &s[k])) return SQW_ENOMEM;
    frame_due(c, s[k].t);
  }
  return SQW_OK;
}

/* What a stop signal leaves: no document, --snapshot or --ck (their
 * temporaries removed), but the frames written before it and the last
 * checkpoint of --checkpoint-every, each whole (docs/md.md). */
static void stopped_message(const cli_ctx *cx, const md_ctx *c) {
  const md_run *run = c->run;
  char frames[200] = "", ck[200] = "";
  quoted q;
  struct stat sb;
  if (c->frames_from == c->frames_to)
    snprintf(frames, sizeof frames, "the frame '%s.%06zu' (--snapshot-every)",
             quote(&q, run->snapshot), c->frames_from);
  else if (c->frames_from < c->frames_to)
    snprintf(frames, sizeof frames, "the frames '%s.%06zu' to .%06zu (--snapshot-every)",
             quote(&q, run->snapshot), c->frames_from, c->frames_to);
  if (run->checkpoint && run->ck_every > 0 && stat(run->checkpoint, &sb) == 0)
    snprintf(ck, sizeof ck, "the checkpoint '%s' as last written (--checkpoint-every; "
             "--restart continues it)", quote(&q, run->checkpoint));
  cli_err(cx, "sqwell md: stopped by %s: no document, --snapshot or --ck written (their "
              "temporary files removed)%s%s%s%s\n", cli_stop_name(cli_stopped()),
          frames[0] || ck[0] ? "; kept, each whole: " : "", frames,
          frames[0] && ck[0] ? " and " : "", ck);
}

static int cmd_md(cli_ctx *cx, doc *d) {
  sqw_md_params p;
  md_run run;
  int rc = read_options(cx, &p, &run);
  if (rc) return rc;
  sqw_error err = {0};
  /* progress on a terminal, never inside a sweep (messages captured) */
  md_ctx c = {.cx = cx, .d = d, .p = &p, .run = &run, .tty = !cx->errf && isatty(2),
              .frames_from = 1, .frames_to = 0};
  c.next_snap = run.snap_every > 0 ? run.snap_every : INFINITY;
  out_file snap = {0};
  /* SIGINT, SIGTERM, SIGHUP stop the run within SQW_MD_PROGRESS_EVENTS
   * events (md_progress) or at its next sample (cli.h): the
   * handlers are the process's, so a command run in-process (a sweep's
   * task, on threads) installs none and sees the sweep's; an ensemble has
   * no callback to stop it and writes no file, so it keeps the default
   * action (killed at once) */
  int own = !cx->errf && run.seeds == 1;
  cli_stop stop;
  if (own) cli_stop_begin(&stop);
  sqw_md_result *res = NULL;
  uint64_t *seeds = NULL;
  sqw_md_ensemble ens;
  /* every output file can be created before anything is simulated */
  if (run.snapshot && (rc = out_open(cx, &snap, run.snapshot, "--snapshot", "snapshot"))) goto done;
  if (run.ck) {
    if ((rc = out_open(cx, &c.ck, run.ck, "--ck", "ck"))) goto done;
    errno = 0;
    fputs("t,k,n_k,c_k\n", c.ck.fp);
    if (out_check(&c.ck, errno)) {
      rc = out_failed(&c.ck);
      goto done;
    }
    if (!(c.hist = malloc(((size_t)4 * p.cells * p.cells * p.cells + 1) * sizeof *c.hist))) {
      rc = report(cx, SQW_ENOMEM, &(sqw_error){.status = SQW_ENOMEM, .message = "out of memory"});
      goto done;
    }
  }
  c.snap = &snap;
  c.nsamp = sqw_md_run_samples(&run.o);
  int st;
  size_t m = run.seeds;
  if (!(res = calloc(m, sizeof *res)) || !(seeds = calloc(m, sizeof *seeds))) {
    rc = report(cx, SQW_ENOMEM, &(sqw_error){.status = SQW_ENOMEM, .message = "out of memory"});
    goto done;
  }
  for (size_t i = 0; i < m; i++) seeds[i] = p.seed + i;
  if (m == 1) {
    sqw_md *from = NULL;
    if (run.restart && (st = sqw_md_checkpoint_read(run.restart, &from, &err))) {
      rc = report(cx, st, &err);
      goto done;
    }
    doc_list(d, "series");
    if (from && replay(&c, from)) {
      sqw_md_free(from);
      rc = report(cx, SQW_ENOMEM, &(sqw_error){.status = SQW_ENOMEM, .message = "out of memory"});
      goto done;
    }
    /* the run's simulation carries the progress hook: a fresh one (the
     * same run as from NULL, bitwise) or the restored one */
    sqw_md *fresh = NULL, *sim = from;
    if (!from && (st = sqw_md_new(&p, &fresh, &err))) {
      rc = report(cx, st, &err);
      goto done;
    }
    if (!from) sim = fresh;
    sqw_md_progress_set(sim, md_progress, &c, NULL);
    st = sqw_md_run_from(sim, &p, &run.o, run.checkpoint, run.ck_every, on_sample, &c, &res[0],
                         &err);
    sqw_md_free(fresh);
    if (c.tty) fputc('\n', stderr);
    /* a checkpoint of the run's end leaves no sample to run: its state
     * is the final frame (it was written empty) */
    if (!st && from && c.snap && c.snap->fp && !c.final_done &&
        write_xyz(from, c.snap->fp, sqw_md_boundary_name(p.boundary)))
      st = SQW_ENOMEM, err = (sqw_error){.status = SQW_ENOMEM, .message = "out of memory"};
    if (st && from && !c.rc) rc = restart_refused(cx, &run, &p, from, st, &err);
    sqw_md_free(from);
    if (st && (c.rc || rc)) {
      if (c.rc) rc = c.rc;
      goto done;
    }
  } else {
    st = sqw_md_ensemble_run(&p, &run.o, seeds, m, run.jobs, res, &ens, &err);
  }
  if (st) {
    rc = report(cx, st, &err);
    goto done;
  }
  rc = summary_doc(cx, d, &p, &run, res, m, m > 1 ? &ens : NULL);
done:
  if (cli_stopped() && (own || cx->errf)) { /* whatever was under way: nothing is kept */
    rc = EXIT_SIGNAL + cli_stopped();
    if (!cx->errf) stopped_message(cx, &c);
  }
  if (snap.tmp) {
    int r2 = out_close(&snap, rc == EXIT_OK);
    if (!rc) rc = r2;
  }
  if (c.ck.tmp) {
    int r2 = out_close(&c.ck, rc == EXIT_OK);
    if (!rc) rc = r2;
  }
  if (own) cli_stop_end(&stop);
  free(c.hist);
  free(res);
  free(seeds);
  return rc;
}

const command cmd_md_def = {
    "md", "event-driven MD: time series, steady means with honest errors, theory beside",
    CMD_OPTS(md_opts, md_args), FMT_TEXT, MODEL_FULL, check_md, cmd_md,
    .globals = GU_ALL, .unused = md_unused};
