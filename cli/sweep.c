/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sweep.c - `sqwell sweep --plan FILE`: every task of a plan (plan.c), one
 * sqwell command line each, run in-process on --jobs threads or across the
 * ranks of an MPI job (sqwell-mpi), handed out one at a time since tasks
 * differ in cost by 10x or more.  One row per task (its inputs, status and
 * the command's scalar outputs) and, per parameter point, the mean over
 * its seeds with a Student-t error and the seeds' chi2/dof against their
 * own errors (docs/sweep.md).  With --output, every finished row is
 * appended to OUTPUT.journal at once, so a killed sweep re-run with the
 * same plan and output goes on from what is done. */
#include <errno.h>
#include <stdint.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gsl/gsl_cdf.h>

#include "cli.h"
#include "jrow.h"
#include "plan.h"

typedef struct sweep_args {
  const char *plan, *output;
  long long jobs;
  double progress, ck_every;
} sweep_args;

static const opt_spec sweep_opts[] = {
    {.name = "plan", OPT_STR(sweep_args, plan), .required = 1, .meta = "FILE",
     .help = "the plan: 'command = md' and 'key = v1, v2, ...' lines (docs/sweep.md)"},
    {.name = "jobs", OPT_INT(sweep_args, jobs), .lo = 1, .hi = 1024, .def = "1", .meta = "J",
     .help = "tasks run at once on threads (sqwell-mpi: one per rank)"},
    {.name = "output", OPT_STR(sweep_args, output), .meta = "FILE",
     .help = "write the result here (else stdout) and journal to FILE.journal: "
             "a re-run resumes"},
    {.name = "progress", OPT_NUM(sweep_args, progress), .lo = 0, .hi = 86400, .def = "0",
     .meta = "S", .help = "a progress line on stderr at most every S seconds (0: none)"},
    {.name = "checkpoint-every", OPT_NUM(sweep_args, ck_every), .lo = 0, .lo_open = 1,
     .hi = HUGE_VAL, .meta = "dt", .help = "md tasks checkpoint every dt t0 to FILE.task-N.ck: "
     "a re-run continues them (needs --output)"},
};

/* Message tags of the distributed sweep. */
enum { TAG_READY = 1, TAG_TASK, TAG_RESULT, TAG_STOP };

typedef struct sweep {
  const plan *p;
  const char *plan_path, *output;
  const cli_models *models;
  jrow *rows;          /* per task; n == 0: not done                        */
  size_t done, failed, reused, next;
  FILE *journal;
  const char *jpath;   /* the journal's name, for messages                */
  int jerr;            /* errno of a failed journal write, or 0             */
  char fp[17];         /* the plan's fingerprint (hex), in the journal      */
  pthread_mutex_t lock;
  double t0, progress, last;
  double ck_every; /* > 0: md tasks checkpoint (OUTPUT.task-N.ck) */
  int oom;
} sweep;

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The task's parameters into its row, as typed: the command word and
 * every option, the seed left out when skip_seed (a point's row). */
static int add_params(jrow *r, char **argv, int argc, int skip_seed) {
  int bad = 0;
  for (int k = 1; k < argc && !bad; k++) {
    const char *w = argv[k];
    if (strncmp(w, "--", 2) != 0) {
      bad = jrow_add_str(r, "command", w);
      continue;
    }
    char name[72];
    const char *eq = strchr(w + 2, '='), *val;
    size_t n = eq ? (size_t)(eq - w - 2) : strlen(w + 2);
    if (n >= sizeof name) continue; /* refused by the checks before */
    memcpy(name, w + 2, n);
    name[n] = 0;
    if (eq) val = eq + 1;
    else if (k + 1 < argc) val = argv[++k];
    else continue;
    if (skip_seed && strcmp(name, "seed") == 0) continue;
    bad = jrow_is_number(val) ? jrow_add(r, name, val) : jrow_add_str(r, name, val);
  }
  return bad;
}

/* The command's scalars into the row (keys already there, the plan's
 * values as typed, win). */
typedef struct take_ctx {
  jrow *r;
  const char *out; /* the task's file for its whole document, or NULL */
  size_t task;
  int oom, failed;
  int werr; /* errno of the task file's failed write */
} take_ctx;
static void take_scalars(doc *d, out_format fmt, void *vctx) {
  take_ctx *t = vctx;
  for (int i = 0; i < d->nscalars; i++) {
    const field *f = &d->scalars[i];
    int rc = 0;
    switch (f->type) {
    case F_NUM: rc = jrow_add_num(t->r, f->key, f->num); break;
    case F_STR: rc = jrow_add_str(t->r, f->key, f->str ? f->str : ""); break;
    case F_BOOL: rc = jrow_add(t->r, f->key, f->flag ? "true" : "false"); break;
    default: rc = jrow_add(t->r, f->key, "null");
    }
    if (rc) t->oom = 1;
  }
  if (!t->out) return;
  /* the whole document, in the task's --format, under a temporary name
   * renamed on success (a killed sweep leaves no file that looks whole) */
  char tag[32];
  snprintf(tag, sizeof tag, "task-%zu", t->task);
  char *part = cli_tmp_name(t->out, tag);
  errno = 0;
  FILE *fp = part ? fopen(part, "w") : NULL;
  int bad = !fp || doc_render(d, fmt, fp) != 0, e = bad ? errno : 0;
  if (fp && fclose(fp) != 0 && !bad) bad = 1, e = errno;
  if (!bad && !cli_stopped() && rename(part, t->out)) bad = 1, e = errno;
  if (bad || cli_stopped()) {
    if (part) unlink(part);
    t->failed = 1;
    t->werr = e ? e : !part ? ENOMEM : EIO;
  }
  free(part);
}

/* A message's last line, without "sqwell: ", the newline and a closing
 * "(see sqwell --help)". */
static void last_message(char *buf, size_t n, char *out, size_t cap) {
  char *s;
  for (;;) {
    while (n && (buf[n - 1] == '\n' || buf[n - 1] == '\r')) buf[--n] = 0;
    s = strrchr(buf, '\n');
    s = s ? s + 1 : buf;
    if (s == buf || strncmp(s, "(see ", 5) != 0) break;
    n = (size_t)(s - buf);
    buf[n] = 0;
  }
  if (strncmp(s, "sqwell: ", 8) == 0) s += 8;
  snprintf(out, cap, "%s", s);
}

/* The index of a command line's command word (the one word that is not an
 * option nor an option's value), or -1 when there is not exactly one;
 * *nwords (if not NULL): how many such words there are. */
static int command_word(char **argv, int argc, int *nwords) {
  int at = -1, words = 0;
  for (int k = 1; k < argc; k++) {
    if (strncmp(argv[k], "--", 2) == 0) continue;
    int value = k > 1 && strncmp(argv[k - 1], "--", 2) == 0 && !strchr(argv[k - 1], '=');
    if (!value) words++, at = k;
  }
  if (nwords) *nwords = words;
  return words == 1 ? at : -1;
}

/* Whether task i runs as a checkpointed md run: an md command of one run
 * (no --seeds but 1) that names no checkpoint of its own and writes no
 * per-sample file (--ck, --snapshot-every): a restart writes those from
 * the restart point on, so a resumed task would leave them short. */
static int checkpointed(const sweep *s, char **argv, int argc) {
  int c = command_word(argv, argc, NULL);
  if (!(s->ck_every > 0) || !s->output || c < 0 || strcmp(argv[c], "md") != 0) return 0;
  for (int k = 1; k < argc; k++) {
    if (strcmp(argv[k], "--checkpoint") == 0 || strcmp(argv[k], "--restart") == 0 ||
        strcmp(argv[k], "--checkpoint-every") == 0 || strncmp(argv[k], "--checkpoint=", 13) == 0 ||
        strncmp(argv[k], "--restart=", 10) == 0 || strcmp(argv[k], "--ck") == 0 ||
        strncmp(argv[k], "--ck=", 5) == 0 || strcmp(argv[k], "--snapshot-every") == 0 ||
        strncmp(argv[k], "--snapshot-every=", 17) == 0)
      return 0;
    if (strcmp(argv[k], "--seeds") == 0 && k + 1 < argc && strcmp(argv[k + 1], "1") != 0) return 0;
    if (strncmp(argv[k], "--seeds=", 8) == 0 && strcmp(argv[k] + 8, "1") != 0) return 0;
  }
  return 1;
}

/* The md tasks not done whose checkpoint OUTPUT.task-N.ck is on disk: what
 * a stopped or killed sweep left part-way, to be continued from there. */
static size_t unfinished_cks(const sweep *s) {
  size_t k = 0, n = strlen(s->output) + 48;
  char *ck = malloc(n);
  struct stat sb;
  for (size_t i = 0; ck && i < s->p->ntasks; i++) {
    snprintf(ck, n, "%s.task-%zu.ck", s->output, i);
    k += !s->rows[i].n && stat(ck, &sb) == 0;
  }
  free(ck);
  return k;
}

/* Task i's md command line with --checkpoint CK --checkpoint-every dt and,
 * when CK exists (an earlier, killed sweep), --restart CK: a restarted md
 * run prints the uninterrupted run's bytes, so the row is the same.
 * Returns the exit code; a checkpoint refused on restart (exit 2: another
 * plan's, or damaged) is dropped and the task run from its start. */
static int run_checkpointed(const sweep *s, size_t i, char **argv, int argc, FILE *devnull,
                            FILE *errf, cli_take *take, take_ctx *t) {
  size_t n = strlen(s->output) + 48;
  char *ck = malloc(n), every[40], **av = malloc(((size_t)argc + 7) * sizeof *av);
  if (!ck || !av) {
    free(ck), free(av);
    return EXIT_NUM;
  }
  snprintf(ck, n, "%s.task-%zu.ck", s->output, i);
  snprintf(every, sizeof every, "%.17g", s->ck_every);
  memcpy(av, argv, (size_t)argc * sizeof *av);
  int ac = argc;
  av[ac++] = "--checkpoint", av[ac++] = ck, av[ac++] = "--checkpoint-every", av[ac++] = every;
  struct stat sb;
  int restart = stat(ck, &sb) == 0;
  if (restart) av[ac++] = "--restart", av[ac++] = ck;
  av[ac] = NULL;
  int rc = cli_run_line(ac, av, s->models, devnull, errf, take, 0);
  if (restart && rc == EXIT_USAGE) { /* not this task's: from the start */
    unlink(ck);
    jrow_free(t->r);
    t->failed = t->oom = 0;
    rc = cli_run_line(ac - 2, av, s->models, devnull, errf, take, 0);
  }
  if (rc == EXIT_OK) unlink(ck); /* done: its row is the record */
  free(ck);
  free(av);
  return rc;
}

/* Runs task i and renders its row as one JSON line (malloc'd), the form in
 * which it is journalled and sent; every driver reads it back from there,
 * so rows are the same bytes whichever way they travelled. */
static char *run_task(const sweep *s, size_t i, FILE *devnull) {
  char **argv;
  int argc;
  const char *out;
  if (plan_argv(s->p, i, &argv, &argc, &out)) return NULL;
  jrow r = {0};
  char *key = plan_key(s->p, i);
  int bad = !key || jrow_add_num(&r, "task", (double)i) || jrow_add_str(&r, "key", key);
  free(key);
  char *ebuf = NULL;
  size_t en = 0;
  FILE *errf = open_memstream(&ebuf, &en);
  jrow res = {0};
  take_ctx t = {.r = &res, .out = out, .task = i};
  cli_take take = {take_scalars, &t};
  int rc = !errf ? EXIT_NUM
           : checkpointed(s, argv, argc)
               ? run_checkpointed(s, i, argv, argc, devnull, errf, &take, &t)
               : cli_run_line(argc, argv, s->models, devnull, errf, &take, 0);
  if (errf) fclose(errf);
  char msg[512] = "";
  if (ebuf) last_message(ebuf, strlen(ebuf), msg, sizeof msg);
  if (rc == EXIT_OK && t.failed)
    snprintf(msg, sizeof msg, "cannot write '%s' (%s)", out, CLI_STRERROR(t.werr)), rc = EXIT_NUM;
  free(ebuf);
  bad |= jrow_add_str(&r, "status", rc == EXIT_OK && !t.oom ? "ok" : "failed") ||
         jrow_add_num(&r, "exit", rc) || jrow_add_str(&r, "message", rc ? msg : "") ||
         add_params(&r, argv, argc, 0) || (out && jrow_add_str(&r, "output", out));
  for (size_t k = 0; k < res.n && !bad; k++) bad = jrow_add(&r, res.key[k], res.val[k]);
  jrow_free(&res);
  plan_argv_free(argv);
  char *line = NULL;
  size_t ln = 0;
  FILE *fp = bad ? NULL : open_memstream(&line, &ln);
  if (fp) {
    jrow_write_json(&r, fp);
    if (fclose(fp)) free(line), line = NULL;
  }
  jrow_free(&r);
  return line;
}

static void fmt_time(char *buf, size_t n, double s) {
  long t = (long)(s + 0.5);
  if (t >= 3600) snprintf(buf, n, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  else snprintf(buf, n, "%ld:%02ld", t / 60, t % 60);
}

/* Under the lock: the progress line, rate-limited (the last always). */
static void progress(sweep *s) {
  double t = now_s();
  if (!(s->progress > 0) || (t - s->last < s->progress && s->done < s->p->ntasks)) return;
  s->last = t;
  double el = t - s->t0, run = (double)(s->done - s->reused);
  char a[32], b[32] = "?";
  fmt_time(a, sizeof a, el);
  if (run > 0) fmt_time(b, sizeof b, el / run * (double)(s->p->ntasks - s->done));
  fprintf(stderr, "sqwell sweep: %zu/%zu tasks done (%zu failed), elapsed %s, ETA %s\n",
          s->done, s->p->ntasks, s->failed, a, b);
  fflush(stderr);
}

/* ---- the journal: a header, then one checksummed row a line ----------- */

/* FNV-1a, 64 bits, over n bytes, from h. */
static uint64_t fnv(uint64_t h, const void *p, size_t n) {
  const unsigned char *c = p;
  for (size_t i = 0; i < n; i++) h = (h ^ c[i]) * 0x100000001b3ULL;
  return h;
}
#define FNV0 0xcbf29ce484222325ULL

/* A row's checksum: its bytes under the plan's fingerprint, so that a row
 * edited, cut and mended, or copied from another plan's journal fails. */
static uint64_t row_sum(const char *fp, const char *line) {
  return fnv(fnv(FNV0, fp, strlen(fp)), line, strlen(line));
}

/* The plan's fingerprint: every task's command line and output file, in
 * order; a plan changed in any task (its options, its output name, the
 * tasks' order or number) has another. */
static int plan_fingerprint(const plan *p, char out[17]) {
  uint64_t h = fnv(FNV0, &p->ntasks, sizeof p->ntasks);
  for (size_t i = 0; i < p->ntasks; i++) {
    char *key = plan_key(p, i);
    if (!key) return -1;
    const char *o = p->nlines && p->lines[i].out ? p->lines[i].out : "";
    h = fnv(fnv(fnv(h, key, strlen(key) + 1), "\x01", 1), o, strlen(o) + 1);
    free(key);
  }
  snprintf(out, 17, "%016llx", (unsigned long long)h);
  return 0;
}

#define JOURNAL_FORMAT 1

/* Files a finished row (a JSON line): journal, store, count.  Under the lock. */
static void file_row(sweep *s, size_t i, const char *line) {
  jrow r;
  if (!line || jrow_parse(line, &r)) {
    s->oom = 1;
    return;
  }
  if (s->journal) { /* the row is on disk before it counts as done */
    errno = 0;
    fprintf(s->journal, "%016llx %s\n", (unsigned long long)row_sum(s->fp, line), line);
    if (ferror(s->journal) || fflush(s->journal) || fsync(fileno(s->journal))) {
      s->oom = 1;
      s->jerr = errno ? errno : EIO;
      jrow_free(&r);
      return;
    }
  }
  s->rows[i] = r;
  s->done++;
  const char *st = jrow_get(&r, "status");
  if (!st || strcmp(st, "\"ok\"")) s->failed++;
  progress(s);
}

/* The next task not done, or ntasks. Under the lock. */
static size_t next_task(sweep *s) {
  while (s->next < s->p->ntasks && s->rows[s->next].n) s->next++;
  return s->next < s->p->ntasks ? s->next++ : s->p->ntasks;
}

static void *worker(void *vs) {
  sweep *s = vs;
  FILE *devnull = fopen("/dev/null", "w");
  for (;;) {
    pthread_mutex_lock(&s->lock);
    size_t i = s->oom || cli_stopped() ? s->p->ntasks : next_task(s);
    pthread_mutex_unlock(&s->lock);
    if (i == s->p->ntasks) break;
    char *line = run_task(s, i, devnull);
    pthread_mutex_lock(&s->lock);
    /* a task under way when a signal came stopped part-way: no row (a
     * re-run does it again, from its checkpoint if it has one) */
    if (!cli_stopped()) file_row(s, i, line);
    pthread_mutex_unlock(&s->lock);
    free(line);
  }
  if (devnull) fclose(devnull);
  return NULL;
}

static int run_threads(sweep *s, int jobs) {
  pthread_t th[1024];
  int started = 0;
  for (; started < jobs; started++)
    if (pthread_create(&th[started], NULL, worker, s)) break;
  if (started == 0) worker(s);
  for (int k = 0; k < started; k++) pthread_join(th[k], NULL);
  return s->oom ? -1 : 0;
}

/* Rank 0 hands out task numbers and files the rows the others send. */
static int run_master(sweep *s, const cli_transport *t) {
  int active = t->size - 1;
  while (active > 0) {
    int from, tag;
    char *buf;
    size_t n;
    if (t->recv(-1, &from, &tag, &buf, &n)) return -1;
    if (tag == TAG_RESULT) {
      size_t i;
      char *sp = strchr(buf, ' ');
      if (sp && sscanf(buf, "%zu", &i) == 1 && i < s->p->ntasks) file_row(s, i, sp + 1);
      else s->oom = 1;
    }
    free(buf);
    size_t i = s->oom ? s->p->ntasks : next_task(s);
    char msg[32];
    snprintf(msg, sizeof msg, "%zu", i);
    if (i == s->p->ntasks) {
      if (t->send(from, TAG_STOP, "", 0)) return -1;
      active--;
    } else if (t->send(from, TAG_TASK, msg, strlen(msg))) {
      return -1;
    }
  }
  return s->oom ? -1 : 0;
}

static int run_worker(sweep *s, const cli_transport *t) {
  FILE *devnull = fopen("/dev/null", "w");
  int rc = t->send(0, TAG_READY, "", 0);
  while (rc == 0) {
    int from, tag;
    char *buf;
    size_t n, i;
    if ((rc = t->recv(0, &from, &tag, &buf, &n))) break;
    int stop = tag != TAG_TASK || sscanf(buf, "%zu", &i) != 1 || i >= s->p->ntasks;
    free(buf);
    if (stop) break;
    char *line = run_task(s, i, devnull);
    char *msg = NULL;
    size_t mn = 0;
    FILE *fp = open_memstream(&msg, &mn);
    if (fp) fprintf(fp, "%zu %s", i, line ? line : "");
    if (!fp || fclose(fp)) rc = -1;
    else rc = t->send(0, TAG_RESULT, msg, strlen(msg));
    free(msg);
    free(line);
  }
  if (devnull) fclose(devnull);
  return rc;
}

/* A message about the journal's line ln: "sqwell sweep: J:LN: ignored: WHY",
 * for the first JNOTES; resume counts the rest in one line. */
#define JNOTES 3
static void jnote(const char *path, long ln, const char *why, size_t *nnotes) {
  quoted q;
  if ((*nnotes)++ < JNOTES) fprintf(stderr, "sqwell sweep: %s:%ld: ignored: %s\n", quote(&q, path), ln, why);
}

/* The journal's header line for this plan (no newline). */
static void header_line(const sweep *s, char *buf, size_t n) {
  snprintf(buf, n, "{\"journal\": \"sqwell sweep\", \"format\": %d, \"version\": \"%s\", "
                   "\"plan\": \"%s\", \"tasks\": %zu}", JOURNAL_FORMAT, sqw_version(), s->fp,
           s->p->ntasks);
}

/* Rows of an earlier run of the same plan from the journal at path: a
 * header naming this format, version and plan fingerprint, then lines
 * "CHECKSUM ROW" whose checksum, task number, key and output match, with
 * status ok (failed ones run again).  Every other line is ignored with a
 * message; a last line cut by a kill silently.  EXIT_OK (*fresh: no usable
 * journal, start a new one; *cut: where the complete lines end when the
 * last line is cut, else -1), or
 * EXIT_USAGE: the journal belongs to another plan or version, refused. */
static int resume(sweep *s, const char *path, int *fresh, off_t *cut) {
  *fresh = 1, *cut = -1;
  FILE *fp = fopen(path, "r");
  if (!fp) return EXIT_OK;
  char *line = NULL, want_h[512];
  size_t cap = 0, nnotes = 0;
  quoted q;
  ssize_t len;
  long ln = 0;
  int rc = EXIT_OK;
  header_line(s, want_h, sizeof want_h);
  off_t good = 0;
  struct stat jst;
  if (fstat(fileno(fp), &jst) == 0 && jst.st_size == 0) /* killed before its header */
    fprintf(stderr, "sqwell sweep: %s is empty (a sweep stopped before it wrote its header): "
            "starting afresh\n", quote(&q, path));
  while ((len = getline(&line, &cap, fp)) > 0) {
    ln++;
    if (line[len - 1] != '\n') { /* cut by a kill: not a row */
      *cut = good;
      break;
    }
    good += len;
    line[--len] = 0;
    if (ln == 1) {
      jrow h = {0};
      if (strcmp(line, want_h) == 0) {
        *fresh = 0;
        continue;
      }
      if (jrow_parse(line, &h) != 0) h = (jrow){0};
      if (jrow_get(&h, "journal")) {
        /* the fields that differ, each as written there and here */
        jrow w = {0};
        char diff[480] = "";
        size_t k = 0;
        static const char *const keys[] = {"journal", "format", "version", "plan", "tasks"};
        if (jrow_parse(want_h, &w) == 0)
          for (size_t j = 0; j < sizeof keys / sizeof *keys && k < sizeof diff; j++) {
            const char *x = jrow_get(&h, keys[j]), *y = jrow_get(&w, keys[j]);
            if (x && y && strcmp(x, y) == 0) continue;
            int m = snprintf(diff + k, sizeof diff - k, "%s%s %s there, %s here", k ? "; " : "",
                             keys[j], x ? quote(&(quoted){{0}}, x) : "(none)", y ? y : "(none)");
            if (m > 0) k += (size_t)m;
          }
        jrow_free(&w);
        if (!diff[0]) /* the same fields, another line: keys added or spaced otherwise */
          snprintf(diff, sizeof diff, "its header line is not the one sqwell %s writes",
                   sqw_version());
        fprintf(stderr, "sqwell: --output: the journal %s belongs to another sweep (%s): finish "
                        "it with that plan and version, or remove the journal to start "
                        "again\n", quote(&q, path), diff);
      } else {
        fprintf(stderr, "sqwell: --output: %s is not a journal of sqwell %s (no header line): "
                        "remove it to start again\n", quote(&q, path), sqw_version());
      }
      jrow_free(&h);
      rc = EXIT_USAGE;
      break;
    }
    char *sp = strchr(line, ' '), *end;
    unsigned long long sum = sp && sp - line == 16 ? strtoull(line, &end, 16) : 0;
    if (!sp || sp - line != 16 || end != sp || sum != row_sum(s->fp, sp + 1)) {
      jnote(path, ln, "its checksum does not match the row (edited, or from another plan)",
            &nnotes);
      continue;
    }
    jrow r;
    if (jrow_parse(sp + 1, &r)) {
      jnote(path, ln, "not a row", &nnotes);
      continue;
    }
    const char *ti = jrow_get(&r, "task"), *st = jrow_get(&r, "status");
    double x = ti && jrow_is_number(ti) ? strtod(ti, NULL) : -1;
    size_t i = x >= 0 && x < (double)s->p->ntasks && x == floor(x) ? (size_t)x : s->p->ntasks;
    char *key = i < s->p->ntasks ? plan_key(s->p, i) : NULL;
    const char *k = jrow_get(&r, "key"), *o = jrow_get(&r, "output");
    const char *want_o = i < s->p->ntasks && s->p->nlines ? s->p->lines[i].out : NULL;
    char *want = NULL, *wo = NULL;
    size_t wn = 0, won = 0;
    FILE *m = key ? open_memstream(&want, &wn) : NULL;
    if (m) out_json_str(key, m), fclose(m);
    m = want_o ? open_memstream(&wo, &won) : NULL;
    if (m) out_json_str(want_o, m), fclose(m);
    const char *why = i == s->p->ntasks ? "no task of this plan has its number"
                      : !want || !k || strcmp(k, want) ? "its command line is not its task's"
                      : (want_o ? !wo || !o || strcmp(o, wo) : o != NULL)
                          ? "its output file is not its task's"
                      : s->rows[i].n ? "its task is done already"
                                     : NULL;
    if (!why && st && strcmp(st, "\"ok\"") == 0) {
      s->rows[i] = r;
      s->done++, s->reused++;
    } else {
      if (why) jnote(path, ln, why, &nnotes);
      jrow_free(&r);
    }
    free(key);
    free(want);
    free(wo);
  }
  if (nnotes > JNOTES)
    fprintf(stderr, "sqwell sweep: %s: %zu lines ignored in all (the first %d above)\n",
            quote(&q, path), nnotes, JNOTES);
  free(line);
  fclose(fp);
  return rc;
}

/* ---- the result: tasks and ensemble means ------------------------------ */

static int ok_row(const jrow *r) {
  const char *st = jrow_get(r, "status");
  return st && strcmp(st, "\"ok\"") == 0;
}

static int num(const jrow *r, const char *key, double *x) {
  const char *t = jrow_get(r, key);
  if (!t || !jrow_is_number(t)) return 0;
  *x = strtod(t, NULL);
  return 1;
}

/* A task's parameter point: its command line without the seed. */
static char *point_key(const plan *p, size_t i) {
  char **argv;
  int argc;
  const char *out;
  if (plan_argv(p, i, &argv, &argc, &out)) return NULL;
  jrow r = {0};
  char *buf = NULL;
  size_t n = 0;
  FILE *fp = add_params(&r, argv, argc, 1) ? NULL : open_memstream(&buf, &n);
  if (fp) jrow_write_json(&r, fp), fclose(fp);
  jrow_free(&r);
  plan_argv_free(argv);
  return buf;
}

typedef struct pk { const char *key; size_t i; } pk;
static int pk_cmp(const void *a, const void *b) {
  const pk *x = a, *y = b;
  int c = strcmp(x->key, y->key);
  return c ? c : x->i < y->i ? -1 : x->i > y->i;
}

/* One point over tasks idx[0..m-1] (in task order): its parameters, the
 * count of seeds, and each output X with an X_err: the mean, X_err =
 * t(68 %, M-1) s / sqrt(M) from the seeds' scatter, and X_chi2 =
 * sum (x - mean)^2 / err^2 / (M - 1), the seeds against their own error
 * bars (X_err, or X_err_estimate where X_err is null; near 1 when those
 * are honest). */
static int point_row(const sweep *s, const size_t *idx, size_t m, jrow *out) {
  char **argv;
  int argc;
  const char *o;
  if (plan_argv(s->p, idx[0], &argv, &argc, &o)) return -1;
  int bad = add_params(out, argv, argc, 1);
  plan_argv_free(argv);
  size_t ok = 0;
  const jrow *proto = NULL;
  for (size_t j = 0; j < m; j++)
    if (ok_row(&s->rows[idx[j]])) ok++, proto = proto ? proto : &s->rows[idx[j]];
  bad = bad || jrow_add_num(out, "seeds", (double)ok) ||
        jrow_add_num(out, "failed", (double)(m - ok));
  static const char *const own[] = {"task", "key", "status", "exit", "message", "seed", NULL};
  for (size_t k = 0; proto && k < proto->n && !bad; k++) {
    const char *key = proto->key[k];
    int skip = strlen(key) > 140;
    for (int q = 0; own[q]; q++) skip |= strcmp(key, own[q]) == 0;
    char ekey[160], ckey[160], mkey[160];
    snprintf(ekey, sizeof ekey, "%s_err", key);
    snprintf(ckey, sizeof ckey, "%s_chi2", key);
    snprintf(mkey, sizeof mkey, "%s_err_estimate", key);
    double x, e;
    /* an output with an error bar, even when this run's is null (md: no
     * plateau): the seeds' scatter still gives the point's error */
    if (skip || !num(proto, key, &x) || !jrow_get(proto, ekey)) continue;
    double sum = 0, sum2 = 0, chi = 0;
    size_t n = 0, nchi = 0;
    for (size_t j = 0; j < m; j++)
      if (ok_row(&s->rows[idx[j]]) && num(&s->rows[idx[j]], key, &x)) sum += x, n++;
    double mean = n ? sum / (double)n : NAN, err = NAN, chi2 = NAN;
    /* two passes: a one-pass sum of squares cancels for large means */
    for (size_t j = 0; j < m; j++)
      if (ok_row(&s->rows[idx[j]]) && num(&s->rows[idx[j]], key, &x)) sum2 += (x - mean) * (x - mean);
    if (n >= 2) {
      double var = sum2 / (double)(n - 1);
      err = gsl_cdf_tdist_Pinv(0.841344746068543, (double)(n - 1)) * sqrt(var > 0 ? var : 0) /
            sqrt((double)n);
      for (size_t j = 0; j < m; j++) {
        const jrow *r = &s->rows[idx[j]];
        /* each seed against the error it reports: its plateau's, or
         * without one the model's estimate (md: X_err_estimate) */
        if (ok_row(r) && num(r, key, &x) && (num(r, ekey, &e) || num(r, mkey, &e)) && e > 0)
          chi += (x - mean) * (x - mean) / (e * e), nchi++;
      }
      chi2 = nchi == n ? chi / (double)(n - 1) : NAN;
    } else if (n == 1 && !num(proto, ekey, &err)) {
      err = NAN;
    }
    bad = jrow_add_num(out, key, mean) || jrow_add_num(out, ekey, err) ||
          jrow_add_num(out, ckey, chi2);
  }
  return bad ? -1 : 0;
}

typedef struct run { size_t task, start; } run; /* a point's first task, its place */
static int run_cmp(const void *a, const void *b) {
  const run *x = a, *y = b;
  return x->task < y->task ? -1 : x->task > y->task;
}

/* The points in the order of their first task. */
static jrow *points(const sweep *s, size_t *np) {
  size_t n = s->p->ntasks;
  pk *keys = calloc(n, sizeof *keys);
  size_t *idx = calloc(n, sizeof *idx), *first = calloc(n, sizeof *first);
  jrow *pts = calloc(n, sizeof *pts);
  int bad = !keys || !idx || !first || !pts;
  for (size_t i = 0; i < n && !bad; i++) bad = !(keys[i].key = point_key(s->p, i)), keys[i].i = i;
  size_t g = 0;
  if (!bad) {
    qsort(keys, n, sizeof *keys, pk_cmp);
    /* groups are runs of equal keys, each starting with its smallest task
     * number (the tie-break of pk_cmp); order the runs by it */
    for (size_t a = 0, b; a < n; a = b) {
      for (b = a; b < n && strcmp(keys[a].key, keys[b].key) == 0; b++) idx[b] = keys[b].i;
      first[g++] = a;
    }
    run *order = calloc(g, sizeof *order);
    if (!order) bad = 1;
    for (size_t k = 0; k < g && !bad; k++) order[k] = (run){idx[first[k]], first[k]};
    if (!bad) qsort(order, g, sizeof *order, run_cmp);
    for (size_t k = 0; k < g && !bad; k++) {
      size_t a = order[k].start, b = a;
      while (b < n && strcmp(keys[a].key, keys[b].key) == 0) b++;
      bad = point_row(s, idx + a, b - a, &pts[k]);
    }
    free(order);
  }
  for (size_t i = 0; keys && i < n; i++) free((char *)keys[i].key);
  free(keys), free(idx), free(first);
  if (bad) {
    for (size_t k = 0; pts && k < n; k++) jrow_free(&pts[k]);
    free(pts);
    return NULL;
  }
  *np = g;
  return pts;
}

/* Writes the whole result: JSON (tasks and points) or CSV/text (one table
 * with a "list" column, as every sqwell document with two lists). */
static int write_result(const sweep *s, out_format fmt, FILE *fp) {
  const plan *p = s->p;
  size_t np = 0;
  jrow *pts = points(s, &np);
  if (!pts) return -1;
  if (fmt == FMT_JSON) {
    fprintf(fp, "{\"plan\": ");
    out_json_str(s->plan_path, fp);
    fprintf(fp, ", \"command\": ");
    out_json_str(p->command ? p->command : "", fp);
    fprintf(fp, ", \"version\": \"%s\", \"tasks_total\": %zu, \"failed\": %zu,\n\"tasks\": [\n",
            sqw_version(), p->ntasks, s->failed);
    for (size_t i = 0; i < p->ntasks; i++) {
      jrow_write_json(&s->rows[i], fp);
      fputs(i + 1 < p->ntasks ? ",\n" : "\n", fp);
    }
    fputs("],\n\"points\": [\n", fp);
    for (size_t i = 0; i < np; i++) {
      jrow_write_json(&pts[i], fp);
      fputs(i + 1 < np ? ",\n" : "\n", fp);
    }
    fputs("]}\n", fp);
  } else {
    /* the columns: every key of the tasks, then of the points, in order */
    jrow cols = {0};
    int bad = jrow_add(&cols, "list", "");
    for (size_t i = 0; i < p->ntasks; i++)
      for (size_t k = 0; k < s->rows[i].n; k++) bad |= jrow_add(&cols, s->rows[i].key[k], "");
    for (size_t i = 0; i < np; i++)
      for (size_t k = 0; k < pts[i].n; k++) bad |= jrow_add(&cols, pts[i].key[k], "");
    const char *sep = fmt == FMT_CSV ? "," : " ";
    for (size_t c = 0; c < cols.n; c++) fprintf(fp, "%s%s", c ? sep : "", cols.key[c]);
    fputc('\n', fp);
    for (int l = 0; l < 2; l++) {
      const jrow *rs = l ? pts : s->rows;
      size_t n = l ? np : p->ntasks;
      for (size_t i = 0; i < n; i++) {
        fputs(l ? "points" : "tasks", fp);
        for (size_t c = 1; c < cols.n; c++) {
          fputs(sep, fp);
          const char *t = jrow_get(&rs[i], cols.key[c]);
          if (fmt == FMT_TEXT && (!t || strcmp(t, "null") == 0)) fputs("-", fp);
          else jrow_write_cell(t, fp);
        }
        fputc('\n', fp);
      }
    }
    jrow_free(&cols);
    if (bad) {
      for (size_t k = 0; k < np; k++) jrow_free(&pts[k]);
      free(pts);
      return -1;
    }
  }
  for (size_t k = 0; k < np; k++) jrow_free(&pts[k]);
  free(pts);
  return ferror(fp) ? -1 : 0;
}

static int str_cmp(const void *a, const void *b) {
  return strcmp(*(const char *const *)a, *(const char *const *)b);
}

/* A path that exists and is not a regular file (a device, a folder): never
 * renamed over, so refused as an output. */
static int not_regular(const char *path) {
  struct stat st;
  return stat(path, &st) == 0 && !S_ISREG(st.st_mode);
}

/* The files task i writes: its whole document's, and the values of its
 * command's output options (md --snapshot, --ck); appended to *outs (n,
 * cap) as "who" strings for messages, with their identities. */
/* family: the output is a --snapshot whose task has --snapshot-every, so
 * its frames "name.NNNNNN" are outputs too */
typedef struct out_ref { char *id, *name; size_t task; int family; } out_ref;
static int add_out(out_ref **v, size_t *n, size_t *cap, const char *name, size_t task) {
  if (*n == *cap) {
    size_t c = *cap ? 2 * *cap : 16;
    out_ref *nv = realloc(*v, c * sizeof *nv);
    if (!nv) return -1;
    *v = nv, *cap = c;
  }
  out_ref *r = &(*v)[*n];
  r->task = task, r->family = 0;
  r->name = strdup(name);
  r->id = cli_file_id(name);
  (*n)++;
  return r->name && r->id ? 0 : -1;
}
static int task_outputs(const plan *p, size_t i, out_ref **v, size_t *n, size_t *cap) {
  char **argv;
  int argc;
  const char *out;
  if (plan_argv(p, i, &argv, &argc, &out)) return -1;
  int bad = out ? add_out(v, n, cap, out, i) : 0;
  const command *cmd = NULL;
  for (int k = 1; k < argc && !cmd; k++) /* the command word (refused if not one) */
    if (strncmp(argv[k], "--", 2) != 0 && !(k > 1 && strncmp(argv[k - 1], "--", 2) == 0 &&
                                             !strchr(argv[k - 1], '=')))
      for (int c = 0; c < ncommands; c++)
        if (strcmp(argv[k], commands[c]->name) == 0) cmd = commands[c];
  long snap = -1; /* this task's --snapshot in v, and whether it has frames */
  int frames = 0;
  for (int k = 1; cmd && k < argc && !bad; k++) {
    if (strncmp(argv[k], "--", 2) != 0) continue;
    const char *name = argv[k] + 2, *eq = strchr(name, '='), *val = eq ? eq + 1 : k + 1 < argc ? argv[k + 1] : NULL;
    char nm[72];
    size_t len = eq ? (size_t)(eq - name) : strlen(name);
    if (len >= sizeof nm || !val) continue;
    memcpy(nm, name, len), nm[len] = 0;
    int alias, o = opt_find(cmd->opts, cmd->nopts, nm, &alias);
    if (o >= 0 && strcmp(cmd->opts[o].name, "snapshot-every") == 0) frames = 1;
    if (o >= 0 && cmd->opts[o].output) {
      if (strcmp(cmd->opts[o].name, "snapshot") == 0) snap = (long)*n;
      bad = add_out(v, n, cap, val, i);
    }
    if (!eq) k++;
  }
  if (!bad && frames && snap >= 0) (*v)[snap].family = 1;
  plan_argv_free(argv);
  return bad;
}

static int ref_cmp(const void *a, const void *b) {
  const out_ref *x = a, *y = b;
  int c = strcmp(x->id, y->id);
  return c ? c : x->task < y->task ? -1 : x->task > y->task;
}

/* Plans whose tasks clash: the same command line twice (the same run
 * counted as two seeds), two tasks writing one file (under any names: a
 * link, "./x" and "x"), a task output that is the plan, the result, its
 * journal, or not a regular file. */
/* 1 if name is a file the sweep itself writes beside the outputs: a
 * temporary ".sqw-PID-H-TAG.tmp" (cli_tmp_name), or a checkpoint
 * "OUTPUT.task-N.ck" (an output so named was deleted or renamed over by
 * the sweep). */
static int sweep_own_name(const sweep *s, const char *name) {
  size_t n = strlen(name);
  if (cli_is_tmp_name(name)) return 1;
  if (s->output) {
    size_t m = strlen(s->output);
    if (n > m + 9 && strncmp(name, s->output, m) == 0 && strncmp(name + m, ".task-", 6) == 0 &&
        strcmp(name + n - 3, ".ck") == 0)
      return 1;
  }
  return 0;
}

/* A task's identity for the check of tasks given twice: its command word
 * and its options sorted by name, each number as the double it is, so
 * that 0.9 and 0.90, 1e-1 and 0.1, "--a 1 --b 2" and "--b 2 --a 1" are one
 * task (malloc'd; NULL when out of memory). */
static char *task_identity(const plan *p, size_t i) {
  char **argv;
  int argc;
  const char *out;
  if (plan_argv(p, i, &argv, &argc, &out)) return NULL;
  char **tok = calloc((size_t)argc + 1, sizeof *tok), *id = NULL;
  size_t nt = 0, len = 1;
  int bad = !tok;
  for (int k = 1; k < argc && !bad; k++) {
    const char *w = argv[k], *val;
    char *t, num[40];
    if (strncmp(w, "--", 2) != 0) {
      t = strdup(w);
    } else {
      const char *eq = strchr(w, '=');
      size_t nl = eq ? (size_t)(eq - w) : strlen(w);
      val = eq ? eq + 1 : k + 1 < argc ? argv[++k] : "";
      double x;
      if (parse_double(val, &x) == PARSE_OK && isfinite(x))
        snprintf(num, sizeof num, "%.17g", x), val = num;
      if ((t = malloc(nl + strlen(val) + 2))) sprintf(t, "%.*s=%s", (int)nl, w, val);
    }
    if (!(tok[nt++] = t)) bad = 1;
    else len += strlen(t) + 1;
  }
  if (!bad && (id = malloc(len))) {
    qsort(tok, nt, sizeof *tok, str_cmp);
    id[0] = 0;
    for (size_t k = 0; k < nt; k++) strcat(strcat(id, k ? "\x1f" : ""), tok[k]);
  }
  for (size_t k = 0; tok && k < nt; k++) free(tok[k]);
  free(tok);
  plan_argv_free(argv);
  return id;
}

/* The frames "F.NNNNNN" of a --snapshot F with --snapshot-every are files
 * the task writes: no other output, nor the plan, the result or its
 * journal, may be one of them.  Each name's frame head is resolved once
 * (a file id is a stat or a realpath), then held against every family. */
static int frame_clashes(const sweep *s, const out_ref *outs, size_t no, const char *jname) {
  int families = 0;
  for (size_t f = 0; f < no; f++) families |= outs[f].family;
  if (!families) return EXIT_OK;
  const char *other[3] = {s->plan_path, s->output, jname};
  static const char *const what[3] = {"the plan", "the result", "the result's journal"};
  int rc = EXIT_OK;
  for (size_t k = 0; k < no + 3 && !rc; k++) {
    const char *name = k < no ? outs[k].name : other[k - no];
    if (!name) continue;
    int oom;
    char *head = cli_frame_head_id(name, &oom);
    if (oom) return EXIT_NUM;
    for (size_t f = 0; head && f < no && !rc; f++) {
      if (!outs[f].family || f == k || strcmp(head, outs[f].id) != 0) continue;
      quoted q1, q2;
      if (k < no)
        fprintf(stderr, "sqwell: %s: task %zu: output '%s' is a frame of task %zu's --snapshot "
                "'%s' (--snapshot-every)\n", quote(&(quoted){{0}}, s->plan_path), outs[k].task,
                quote(&q1, name), outs[f].task, quote(&q2, outs[f].name));
      else
        fprintf(stderr, "sqwell: %s: %s '%s' is a frame of task %zu's --snapshot '%s' "
                "(--snapshot-every)\n", quote(&(quoted){{0}}, s->plan_path), what[k - no],
                quote(&q1, name), outs[f].task, quote(&q2, outs[f].name));
      rc = EXIT_USAGE;
    }
    free(head);
  }
  return rc;
}

/* Every name the sweep writes must be one its folder takes, checked before
 * anything runs: the result, its journal and the md tasks' checkpoints
 * are named from --output, and a task's output is renamed into place only
 * after the task's whole run. */
static int names_fit(const sweep *s, const out_ref *outs, size_t no) {
  size_t len;
  long max;
  quoted q;
  if (s->output) {
    long last = -1; /* the last checkpointed md task: the longest FILE.task-N.ck */
    for (size_t i = 0; s->ck_every > 0 && i < s->p->ntasks; i++) {
      char **argv;
      int argc;
      const char *out;
      if (plan_argv(s->p, i, &argv, &argc, &out)) return EXIT_NUM;
      if (checkpointed(s, argv, argc)) last = (long)i;
      plan_argv_free(argv);
    }
    char ck[48];
    snprintf(ck, sizeof ck, ".task-%ld.ck", last);
    const char *suffix[3] = {"", ".journal", ck},
               *what[3] = {"", "its journal FILE.journal would have ",
                           "its md tasks' checkpoints FILE.task-N.ck would have "};
    for (int k = 0; k < (last >= 0 ? 3 : 2); k++)
      if (!cli_name_fits(s->output, strlen(suffix[k]), &len, &max)) {
        fprintf(stderr, "sqwell: --output '%s': %sa name of %zu bytes, more than its folder "
                        "takes (%ld): give a shorter name\n", quote(&q, s->output), what[k], len, max);
        return EXIT_USAGE;
      }
  }
  for (size_t i = 0; i < no; i++) {
    int e = 0;
    if (!cli_name_fits(outs[i].name, 0, &len, &max)) {
      fprintf(stderr, "sqwell: %s: task %zu: output '%s': a name of %zu bytes, more than its "
                      "folder takes (%ld): give a shorter name\n",
              quote(&(quoted){{0}}, s->plan_path), outs[i].task, quote(&q, outs[i].name), len, max);
      return EXIT_USAGE;
    }
    if ((e = cli_can_create(outs[i].name))) { /* no such folder, no permission */
      fprintf(stderr, "sqwell: %s: task %zu: output '%s': cannot write there (%s)\n",
              quote(&(quoted){{0}}, s->plan_path), outs[i].task, quote(&q, outs[i].name),
              CLI_STRERROR(e));
      return EXIT_USAGE;
    }
  }
  return EXIT_OK;
}

/* Tasks of one point whose md seed ensembles share a seed: --seed S
 * --seeds M runs S, ..., S+M-1, so "--seed 1 --seeds 2" and "--seed 2
 * --seeds 2" both run seed 2, and their means are no independent samples
 * of the point (a run twice is not two seeds). */
typedef struct seed_span { char *key; double lo, hi; size_t i; } seed_span;
static int span_cmp(const void *a, const void *b) {
  const seed_span *x = a, *y = b;
  int c = strcmp(x->key, y->key);
  return c ? c : x->lo < y->lo ? -1 : x->lo > y->lo ? 1 : x->i < y->i ? -1 : x->i > y->i;
}
static int seed_overlaps(const sweep *s) {
  const plan *p = s->p;
  seed_span *v = calloc(p->ntasks ? p->ntasks : 1, sizeof *v);
  size_t n = 0;
  int rc = v ? EXIT_OK : EXIT_NUM;
  for (size_t i = 0; i < p->ntasks && !rc; i++) {
    char **argv;
    int argc;
    const char *out;
    if (plan_argv(p, i, &argv, &argc, &out)) {
      rc = EXIT_NUM;
      break;
    }
    int c = command_word(argv, argc, NULL);
    double seed = 1, seeds = 1; /* md's defaults */
    for (int k = 1; c >= 0 && k < argc; k++) {
      const char *w = argv[k], *eq = strchr(w, '=');
      size_t nl = eq ? (size_t)(eq - w) : strlen(w);
      const char *val = eq ? eq + 1 : k + 1 < argc ? argv[k + 1] : "";
      double x;
      if (nl == 6 && strncmp(w, "--seed", 6) == 0 && parse_double(val, &x) == PARSE_OK) seed = x;
      if (nl == 7 && strncmp(w, "--seeds", 7) == 0 && parse_double(val, &x) == PARSE_OK) seeds = x;
    }
    if (c >= 0 && strcmp(argv[c], "md") == 0) {
      v[n] = (seed_span){.key = point_key(p, i), .lo = seed, .hi = seed + seeds - 1, .i = i};
      if (!v[n++].key) rc = EXIT_NUM;
    }
    plan_argv_free(argv);
  }
  if (!rc && n > 1) qsort(v, n, sizeof *v, span_cmp);
  for (size_t k = 1; k < n && !rc; k++)
    if (strcmp(v[k].key, v[k - 1].key) == 0 && v[k].lo <= v[k - 1].hi) {
      fprintf(stderr, "sqwell: %s: tasks %zu and %zu both run seed %.17g (--seed S --seeds M "
                      "runs S, ..., S+M-1): their means would count as independent seeds of "
                      "one point\n", quote(&(quoted){{0}}, s->plan_path),
              v[k - 1].i < v[k].i ? v[k - 1].i : v[k].i, v[k - 1].i < v[k].i ? v[k].i : v[k - 1].i,
              v[k].lo);
      rc = EXIT_USAGE;
    }
  for (size_t k = 0; k < n; k++) free(v[k].key);
  free(v);
  return rc;
}

static int clashes(const sweep *s, const cli_ctx *cx) {
  const plan *p = s->p;
  pk *keys = calloc(p->ntasks, sizeof *keys);
  out_ref *outs = NULL;
  size_t nk = 0, no = 0, cap = 0;
  int rc = keys ? EXIT_OK : EXIT_NUM;
  for (size_t i = 0; i < p->ntasks && !rc; i++) {
    keys[nk].i = i;
    if (!(keys[nk++].key = task_identity(p, i))) rc = EXIT_NUM;
    else if (task_outputs(p, i, &outs, &no, &cap)) rc = EXIT_NUM;
  }
  char *plan_id = cli_file_id(s->plan_path), *res_id = s->output ? cli_file_id(s->output) : NULL;
  char *jname = NULL, *j_id = NULL;
  if (s->output && (jname = malloc(strlen(s->output) + 16))) {
    sprintf(jname, "%s.journal", s->output);
    j_id = cli_file_id(jname);
  }
  if (!plan_id || (s->output && (!res_id || !j_id))) rc = rc ? rc : EXIT_NUM;
  if (!rc && j_id && (strcmp(j_id, plan_id) == 0 || not_regular(jname))) {
    quoted q;
    fprintf(stderr, "sqwell: --output: its journal '%s' %s\n", quote(&q, jname),
            strcmp(j_id, plan_id) == 0 ? "is the plan" : "exists and is not a regular file");
    rc = EXIT_USAGE;
  }
  if (!rc) {
    qsort(keys, nk, sizeof *keys, pk_cmp);
    if (no) qsort(outs, no, sizeof *outs, ref_cmp);
    for (size_t i = 1; i < nk && !rc; i++)
      if (strcmp(keys[i].key, keys[i - 1].key) == 0) {
        char *a = plan_key(p, keys[i - 1].i), *b = plan_key(p, keys[i].i);
        fprintf(stderr, "sqwell: %s: tasks %zu '%s' and %zu '%s' are one task (the same "
                        "options and values; a run twice is not two seeds)\n",
                quote(&(quoted){{0}}, s->plan_path), keys[i - 1].i,
                quote(&(quoted){{0}}, a ? a : ""), keys[i].i, quote(&(quoted){{0}}, b ? b : ""));
        free(a), free(b);
        rc = EXIT_USAGE;
      }
    for (size_t i = 0; i < no && !rc; i++) {
      const out_ref *o = &outs[i];
      int twice = i > 0 && strcmp(o->id, outs[i - 1].id) == 0;
      const char *why = twice && o->task != outs[i - 1].task ? "is written by two tasks"
                        : twice                               ? "is written twice by one task"
                        : strcmp(o->id, plan_id) == 0         ? "is the plan"
                        : res_id && strcmp(o->id, res_id) == 0 ? "is the result"
                        : j_id && strcmp(o->id, j_id) == 0     ? "is the result's journal"
                        : !s->output && cli_is_document(cx, o->name) ? "is the standard output"
                        : sweep_own_name(s, o->name) ? "is a name the sweep writes itself "
                                                                 "(a temporary or checkpoint file)"
                        : not_regular(o->name) ? "exists and is not a regular file" : NULL;
      if (why) {
        quoted q;
        fprintf(stderr, "sqwell: %s: task %zu: output '%.80s' %s%s%.80s%s\n", quote(&(quoted){{0}}, s->plan_path),
                o->task, quote(&q, o->name), why, twice ? " (also as '" : "",
                twice ? outs[i - 1].name : "", twice ? "')" : "");
        rc = EXIT_USAGE;
      }
    }
    if (!rc) rc = frame_clashes(s, outs, no, jname);
    if (!rc) rc = names_fit(s, outs, no);
    if (!rc) rc = seed_overlaps(s);
  }
  for (size_t i = 0; keys && i < nk; i++) free((char *)keys[i].key);
  for (size_t i = 0; i < no; i++) free(outs[i].id), free(outs[i].name);
  free(keys);
  free(outs);
  free(plan_id), free(res_id), free(j_id), free(jname);
  return rc;
}

/* Every task's checks before anything runs: a bad value in the plan is
 * named with its task, and nothing is computed. */
static int check_tasks(const sweep *s, const cli_ctx *cx) {
  const plan *p = s->p;
  /* the first note of a task (an option its command's result does not
   * depend on: check_globals), said once for the plan, not lost in the
   * task's captured messages */
  char note[512] = "";
  size_t noted = 0, first = 0;
  for (size_t i = 0; i < p->ntasks; i++) {
    char **argv;
    int argc;
    const char *out;
    if (plan_argv(p, i, &argv, &argc, &out)) return EXIT_NUM;
    int refused = 0, nw, c = command_word(argv, argc, &nw);
    for (int k = 1; k < argc; k++)
      if (strcmp(argv[k], "-h") == 0 || strcmp(argv[k], "--help") == 0) refused = 1;
    /* no command word: the main job; more than one: the command's own
     * parse names the stray word */
    refused |= c < 0 ? nw == 0
                     : strcmp(argv[c], "sweep") == 0 || strcmp(argv[c], "version") == 0 ||
                           strcmp(argv[c], commands[0]->name) == 0;
    char *ebuf = NULL;
    size_t en = 0;
    FILE *errf = refused ? NULL : open_memstream(&ebuf, &en);
    int rc = refused ? EXIT_USAGE : !errf ? EXIT_NUM
             : cli_run_line(argc, argv, s->models, NULL, errf, NULL, 1);
    if (errf) fclose(errf);
    plan_argv_free(argv);
    if (rc) {
      char *key = plan_key(p, i), msg[512] = "";
      if (ebuf) last_message(ebuf, strlen(ebuf), msg, sizeof msg);
      fprintf(stderr, "sqwell: %s: task %zu (%s): %s\n", quote(&(quoted){{0}}, s->plan_path), i,
              quote(&(quoted){{0}}, key ? key : ""),
              refused ? "this command cannot be swept: give one that computes (md, shear, "
                        "steady, bagnold, ...)"
              : msg[0] ? msg : "refused (the option named above)");
      free(key);
      free(ebuf);
      return rc;
    }
    const char *n = ebuf ? strstr(ebuf, "sqwell: note: ") : NULL;
    if (n && !noted++) {
      size_t k = strcspn(n + 14, "\n");
      snprintf(note, sizeof note, "%.*s", (int)(k < sizeof note - 1 ? k : sizeof note - 1), n + 14);
      first = i;
    }
    free(ebuf);
  }
  if (noted) {
    char *key = plan_key(p, first);
    fprintf(stderr, "sqwell: %s: task %zu (%s): note: %s%s\n", quote(&(quoted){{0}}, s->plan_path),
            first, quote(&(quoted){{0}}, key ? key : ""), note,
            noted > 1 ? " (and the like in other tasks)" : "");
    free(key);
  }
  return clashes(s, cx);
}

static int check_sweep(cli_ctx *cx) {
  (void)cx;
  return EXIT_OK;
}

static int cmd_sweep(cli_ctx *cx, doc *d) {
  (void)d;
  const sweep_args *a = cx->args;
  const cli_transport *t = cx->models->transport;
  const char *g = cli_global_given(cx, "format");
  struct stat ps, os;
  const char *bad_out = !a->output ? NULL
                        : not_regular(a->output) ? "exists and is not a regular file"
                        : stat(a->output, &os) == 0 && stat(a->plan, &ps) == 0 &&
                                  os.st_dev == ps.st_dev && os.st_ino == ps.st_ino
                            ? "is the plan"
                            : NULL;
  if (g || bad_out) {
    if (g) fprintf(stderr, "sqwell: --%s before sweep would be ignored: give it in the plan "
                           "('%s = ...')\n", g, g);
    else fprintf(stderr, "sqwell: --output '%s' %s\n", quote(&(quoted){{0}}, a->output), bad_out);
    if (t && t->size > 1) t->all_ok(0);
    return EXIT_USAGE;
  }
  plan p;
  if (plan_read(a->plan, &p)) {
    if (t && t->size > 1) t->all_ok(0); /* every rank says once whether it goes on */
    return EXIT_USAGE;
  }
  sweep s;
  memset(&s, 0, sizeof s);
  s.p = &p;
  s.plan_path = a->plan;
  s.output = a->output;
  s.models = cx->models;
  s.progress = a->progress;
  s.ck_every = isnan(a->ck_every) ? 0 : a->ck_every;
  s.t0 = s.last = now_s();
  if (s.ck_every > 0 && !a->output) {
    cli_err(cx, "sqwell: --checkpoint-every needs --output FILE (the checkpoints go "
                    "beside it)\n");
    if (t && t->size > 1) t->all_ok(0);
    plan_free(&p);
    return EXIT_USAGE;
  }
  int rc = check_tasks(&s, cx), started = 0, own_stop = 0;
  cli_stop stop;
  char *jpath = NULL, *tmp = NULL;
  if (rc) goto out;
  if (!(s.rows = calloc(p.ntasks, sizeof *s.rows)) || pthread_mutex_init(&s.lock, NULL)) {
    rc = report(cx, SQW_ENOMEM, &(sqw_error){.status = SQW_ENOMEM, .message = "out of memory"});
    goto out;
  }
  int master = !t || t->rank == 0;
  if (a->output && master) {
    size_t n = strlen(a->output) + 40;
    jpath = malloc(n), tmp = malloc(n);
    if (!jpath || !tmp) {
      rc = EXIT_NUM;
      goto out;
    }
    snprintf(jpath, n, "%s.journal", a->output);
    free(tmp);
    if (!(tmp = cli_tmp_name(a->output, "sweep"))) {
      rc = EXIT_NUM;
      goto out;
    }
    int fresh;
    off_t cut;
    if (plan_fingerprint(&p, s.fp)) {
      rc = EXIT_NUM;
      goto out;
    }
    if ((rc = resume(&s, jpath, &fresh, &cut))) goto out;
    if (!fresh) /* a journal of this plan, even with no row yet (header only) */
      fprintf(stderr, "sqwell sweep: resuming: %zu of %zu tasks done in %s%s\n", s.reused,
              p.ntasks, quote(&(quoted){{0}}, jpath), s.reused ? "" : " (nothing done yet)");
    if (s.ck_every > 0) { /* the md tasks a killed sweep left part-way */
      size_t k = unfinished_cks(&s);
      if (k)
        cli_err(cx, "sqwell sweep: %zu unfinished md task%s continue%s from %s.task-N.ck\n",
                k, k > 1 ? "s" : "", k > 1 ? "" : "s", quote(&(quoted){{0}}, a->output));
    }
    /* a new journal starts with its header; a line cut by a kill goes */
    if ((!fresh && cut >= 0 && truncate(jpath, cut)) ||
        !(s.journal = fopen(jpath, fresh ? "w" : "a"))) {
      fprintf(stderr, "sqwell: --output: cannot write '%s' (%s)\n", quote(&(quoted){{0}}, jpath),
              CLI_STRERROR(errno));
      rc = EXIT_USAGE;
      goto out;
    }
    char h[512];
    header_line(&s, h, sizeof h);
    s.jpath = jpath;
    errno = 0;
    if (fresh) fprintf(s.journal, "%s\n", h);
    if (ferror(s.journal) || fflush(s.journal) || fsync(fileno(s.journal))) {
      fprintf(stderr, "sqwell: --output: cannot write the journal '%s' (%s)\n",
              quote(&(quoted){{0}}, jpath), CLI_STRERROR(errno ? errno : EIO));
      rc = EXIT_NUM;
      goto out;
    }
  }
  started = 1;
  if (t && t->size > 1 && !t->all_ok(1)) { /* another rank gave up */
    rc = EXIT_NUM;
    goto out;
  }
  /* SIGINT, SIGTERM, SIGHUP (cli.h): no new task starts, the md tasks under
   * way stop at their next sample, nothing is filed for them; the journal
   * keeps what was done (an MPI job is stopped by its launcher) */
  own_stop = !t || t->size == 1;
  if (own_stop) cli_stop_begin(&stop);
  int st = !t || t->size == 1 ? run_threads(&s, (int)a->jobs)
           : master          ? run_master(&s, t)
                             : run_worker(&s, t);
  if (own_stop && cli_stopped()) {
    size_t k = s.ck_every > 0 && s.output ? unfinished_cks(&s) : 0;
    char cks[160] = "";
    if (k)
      snprintf(cks, sizeof cks, "; the md tasks under way (%zu) keep their checkpoints "
               "FILE.task-N.ck, which it continues", k);
    fprintf(stderr, "sqwell sweep: stopped by %s: %zu of %zu tasks done%s%s%s%s\n",
            cli_stop_name(cli_stopped()), s.done, p.ntasks, jpath ? " and kept in " : "",
            jpath ? jpath : " (nothing written: without --output nothing is kept)",
            jpath ? ": the same command resumes" : "", cks);
    rc = EXIT_SIGNAL + cli_stopped();
    goto out;
  }
  if (st && s.jerr) {
    fprintf(stderr, "sqwell: sweep: cannot write the journal '%s' (%s): the rows before are in "
            "it, the same command resumes from them\n", quote(&(quoted){{0}}, jpath),
            CLI_STRERROR(s.jerr));
    rc = EXIT_NUM;
    goto out;
  }
  if (st) {
    fprintf(stderr, "sqwell: sweep: %s\n", s.oom ? "out of memory" : "the ranks lost contact");
    rc = EXIT_NUM;
    goto out;
  }
  if (!master) { /* the others' rows went to rank 0 */
    rc = EXIT_SUMMARY_PRINTED;
    goto out;
  }
  FILE *fp = a->output ? fopen(tmp, "w") : (cx->out ? cx->out : stdout);
  if (!fp) {
    fprintf(stderr, "sqwell: --output: cannot write '%s' (%s)\n", quote(&(quoted){{0}}, tmp),
            CLI_STRERROR(errno));
    rc = EXIT_USAGE;
    goto out;
  }
  errno = 0;
  int bad = write_result(&s, cx->format, fp), werr = bad ? errno : 0;
  if (a->output) {
    if (!bad && (fflush(fp) != 0 || fsync(fileno(fp)) != 0)) bad = 1, werr = errno;
    if (fclose(fp) != 0 && !bad) bad = 1, werr = errno;
    if (!bad && !cli_stopped() && rename(tmp, a->output)) bad = 1, werr = errno;
    if (bad || cli_stopped()) {
      unlink(tmp);
      if (cli_stopped()) {
        fprintf(stderr, "sqwell sweep: stopped by %s: the result is not written; the journal "
                "%s keeps every row: the same command writes it\n", cli_stop_name(cli_stopped()),
                jpath);
        rc = EXIT_SIGNAL + cli_stopped();
        goto out;
      }
      quoted q;
      fprintf(stderr, "sqwell: --output: error writing '%s' (%s)\n", quote(&q, a->output),
              CLI_STRERROR(werr ? werr : EIO));
      rc = EXIT_NUM;
      goto out;
    }
    fclose(s.journal), s.journal = NULL;
    unlink(jpath); /* the output holds every row now */
  } else if (bad) { /* stdout: said here (a late flush's failure is said by finish) */
    rc = cli_write_failed(cx, werr);
    goto out;
  }
  rc = s.failed ? EXIT_NUM : EXIT_OK;
  if (s.failed)
    fprintf(stderr, "sqwell sweep: %zu of %zu tasks failed (their rows say why)\n", s.failed,
            p.ntasks);
  if (rc == EXIT_OK) rc = EXIT_SUMMARY_PRINTED;
out:
  if (own_stop) cli_stop_end(&stop);
  if (t && t->size > 1 && !started) t->all_ok(0);
  if (s.journal) fclose(s.journal);
  if (s.rows) {
    for (size_t i = 0; i < p.ntasks; i++) jrow_free(&s.rows[i]);
    free(s.rows);
    pthread_mutex_destroy(&s.lock);
  }
  free(jpath);
  free(tmp);
  plan_free(&p);
  return rc;
}

const command cmd_sweep_def = {
    "sweep", "every task of a plan (a grid of options x seeds) on threads or MPI ranks",
    CMD_OPTS(sweep_opts, sweep_args), FMT_JSON, MODEL_NONE, check_sweep, cmd_sweep,
    /* the model's options belong to the plan: cmd_sweep refuses them
     * ("give it in the plan"), on every rank of an MPI run at once */
    .globals = GU_ALL};
