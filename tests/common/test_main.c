/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_main.c - runs every suite; the last line is "N passed, M failed".
 * Each suite runs in its own process under a time limit (below).
 * GSL's default error handler (abort) stays installed throughout: a
 * library path that let gsl_error fire would kill this process. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <errno.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "harness.h"

int h_pass, h_fail, h_self_pass, h_self_fail;

long test_scaled(long n, long least) {
  const char *s = getenv("SQW_TEST_SCALE");
  double k = s ? atof(s) : 1;
  if (!(k >= 0.01 && k <= 1)) k = 1;
  long m = (long)(k * (double)n);
  return m > least ? m : least < n ? least : n;
}

sqw_params test_params(double e, double lambda, double phi,
                       sqw_nu12_convention nu12) {
  sqw_params p;
  sqw_params_default(&p);
  p.e = e;
  p.lambda = lambda;
  p.phi = phi;
  p.nu12 = nu12;
  return p;
}

sqw_model *test_model_of(const sqw_params *p) {
  sqw_model *m = NULL;
  int st = sqw_model_new(p, &m, NULL);
  CHECK(st == SQW_OK, "model e=%g lambda=%g phi=%g method %d hardcore %d density %d: status %d",
        p->e, p->lambda, p->phi, (int)p->method, (int)p->hardcore, (int)p->density, st);
  return m;
}

sqw_model *test_model(double e, double lambda, double phi,
                      sqw_nu12_convention nu12, sqw_method method) {
  sqw_params p = test_params(e, lambda, phi, nu12);
  p.method = method;
  return test_model_of(&p);
}

void suite_series(void); /* test_series.c */
void suite_md_sample(void), suite_md_ensemble(void), suite_md_calib(void); /* test_sample.c */
void suite_md_checkpoint(void); /* test_md_checkpoint.c */

/* Registration: one line per suite. */
static const struct { const char *name; void (*run)(void); } suites[] = {
    {"geometry", suite_geometry},
    {"integrals", suite_integrals},
    {"rates", suite_rates},
    {"hardcore", suite_hardcore},
    {"enskog", suite_enskog},
    {"errors", suite_errors},
    {"error_fields", suite_error_fields},
    {"rheology", suite_rheology},
    {"fastpath", suite_fastpath},
    {"evolve", suite_evolve},
    {"transients", suite_transients},
    {"threads", suite_threads},
    {"extremes", suite_extremes},
    {"folds", suite_folds},
    {"abi", suite_abi},
    {"cluster", suite_cluster},
    {"cluster_theory", suite_cluster_theory},
    {"tables", suite_tables},
    {"fmt", suite_fmt},
    {"md", suite_md},
    {"md_threads", suite_md_threads},
    {"md_stats", suite_md_stats},
    {"series", suite_series},
    {"md_sample", suite_md_sample},
    {"md_ensemble", suite_md_ensemble},
    {"md_calib", suite_md_calib},
    {"md_exact", suite_md_exact},
    {"md_checkpoint", suite_md_checkpoint},
};

/* The suites whose checks all compare the library with itself (fast path
 * against plain, one thread against four, statuses and contracts): counted
 * as self-consistency checks whatever macro they use (tests/harness.h). */
static const char *const self_suites[] = {"errors", "fastpath", "threads", "abi", "tables",
                                          "md_threads", "md_ensemble"};

static int is_self(const char *name) {
  for (size_t i = 0; i < sizeof self_suites / sizeof self_suites[0]; i++)
    if (strcmp(self_suites[i], name) == 0) return 1;
  return 0;
}

/* Each suite runs in a child process under an alarm, so that a crash or a
 * hang in one suite is reported as a failure of that suite while the
 * others still run.  SQW_TEST_TIMEOUT=S sets the limit per suite
 * (default 300 s; x20 under SQW_RUNNER, e.g. valgrind); SQW_TEST_NOFORK=1
 * runs the suites in this process (for a debugger). */
static double now_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static unsigned time_limit(void) {
  const char *s = getenv("SQW_TEST_TIMEOUT");
  double v = s ? atof(s) : 300;
  if (!(v >= 1 && v <= 1e6)) v = 300;
  const char *r = getenv("SQW_RUNNER");
  if (r && *r) v *= 20;
  return (unsigned)v;
}

typedef struct { int pass, fail, self_pass, self_fail; } counts;

static void run_here(size_t i, counts *c) {
  h_pass = h_fail = h_self_pass = h_self_fail = 0;
  suites[i].run();
  if (is_self(suites[i].name)) h_self_pass = h_pass, h_self_fail = h_fail;
  *c = (counts){h_pass, h_fail, h_self_pass, h_self_fail};
}

/* A suite's child process: its counts come back through a pipe; with a
 * capture file its output goes there, so that suites run side by side
 * (SQW_TEST_JOBS) still print whole and in registration order. */
typedef struct {
  pid_t pid;
  int fd;      /* read end of the counts pipe, -1 when none */
  FILE *out;   /* captured stdout+stderr, NULL when printing directly */
  double t0, dt;
  counts c;
  int how;     /* 0 ran, 1 timed out, 2 crashed; -1 not yet started or running */
} job;

static int start_forked(size_t i, unsigned limit, job *j) {
  int fd[2];
  j->how = -1, j->fd = -1, j->pid = -1;
  j->t0 = now_s();
  if (pipe(fd) != 0) return -1;
  fflush(NULL);
  pid_t pid = fork();
  if (pid < 0) {
    close(fd[0]), close(fd[1]);
    return -1;
  }
  if (pid == 0) {
    close(fd[0]);
    if (j->out) {
      int o = fileno(j->out);
      dup2(o, STDOUT_FILENO), dup2(o, STDERR_FILENO);
    }
    alarm(limit);
    counts c;
    run_here(i, &c);
    ssize_t w = write(fd[1], &c, sizeof c);
    close(fd[1]);
    fflush(NULL);
    exit(w == (ssize_t)sizeof c ? 0 : 3);
  }
  close(fd[1]);
  j->pid = pid, j->fd = fd[0];
  return 0;
}

/* after the child exited: its counts and how it ended */
static void finish_forked(job *j, int ws) {
  ssize_t got = 0, r;
  counts *c = &j->c;
  while (got < (ssize_t)sizeof *c &&
         (r = read(j->fd, (char *)c + got, sizeof *c - (size_t)got)) != 0) {
    if (r < 0) {
      if (errno == EINTR) continue;
      break;
    }
    got += r;
  }
  close(j->fd);
  j->fd = -1;
  j->dt = now_s() - j->t0;
  if (WIFSIGNALED(ws) && WTERMSIG(ws) == SIGALRM) j->how = 1;
  else if (got != (ssize_t)sizeof *c || !WIFEXITED(ws) || WEXITSTATUS(ws) != 0) j->how = 2;
  else j->how = 0;
  if (j->how && got != (ssize_t)sizeof *c) *c = (counts){0, 0, 0, 0};
}

static void report(const char *name, const job *j, unsigned limit, counts *tot,
                   int *timeouts, int *crashes) {
  if (j->out) { /* the suite's own lines first, as they came */
    char buf[4096];
    size_t n;
    fflush(j->out);
    rewind(j->out);
    while ((n = fread(buf, 1, sizeof buf, j->out)) > 0) fwrite(buf, 1, n, stdout);
    fflush(stdout);
  }
  tot->pass += j->c.pass, tot->fail += j->c.fail;
  tot->self_pass += j->c.self_pass, tot->self_fail += j->c.self_fail;
  /* the time too: make check should stay about a minute (docs/reliability.md) */
  if (j->how == 1) {
    (*timeouts)++;
    fprintf(stderr, "FAIL suite %s: TIMEOUT after %u s (the time limit; SQW_TEST_TIMEOUT)\n",
            name, limit);
  } else if (j->how == 2) {
    (*crashes)++;
    fprintf(stderr, "FAIL suite %s: CRASHED (killed by a signal or exited abnormally)\n", name);
  } else {
    fprintf(stderr, "suite %-14s %5d passed, %d failed  (%.1f s)\n", name, j->c.pass,
            j->c.fail, j->dt);
  }
  fflush(stderr);
}

/* SQW_TEST_JOBS=J (1..64, default 1): up to J suites at once */
static int test_jobs(void) {
  const char *s = getenv("SQW_TEST_JOBS");
  int v = s ? atoi(s) : 1;
  return v >= 1 && v <= 64 ? v : 1;
}

int main(int argc, char **argv) {
  unsigned limit = time_limit();
  const char *nf = getenv("SQW_TEST_NOFORK");
  int nofork = nf && *nf && strcmp(nf, "0") != 0;
  int jobs = nofork ? 1 : test_jobs();
  enum { NS = sizeof suites / sizeof suites[0] };
  if (argc > 1 && strcmp(argv[1], "--list") == 0) { /* the names a run takes */
    for (size_t i = 0; i < NS; i++) printf("%s\n", suites[i].name);
    return 0;
  }
  job js[NS];
  size_t todo[NS], nt = 0;
  for (size_t i = 0; i < NS; i++)
    if (argc <= 1 || strcmp(argv[1], suites[i].name) == 0) todo[nt++] = i;
  counts tot = {0, 0, 0, 0};
  int timeouts = 0, crashes = 0, ran = (int)nt;
  size_t next = 0, shown = 0;
  int running = 0;
  while (shown < nt) {
    /* start what the pool allows */
    while (next < nt && running < jobs) {
      job *j = &js[next];
      memset(j, 0, sizeof *j);
      j->out = jobs > 1 ? tmpfile() : NULL;
      size_t i = todo[next++];
      if (nofork || start_forked(i, limit, j) != 0) { /* here, in this process */
        if (j->out) fclose(j->out), j->out = NULL;
        j->t0 = now_s();
        run_here(i, &j->c);
        j->dt = now_s() - j->t0;
        j->how = 0;
      } else {
        running++;
      }
    }
    /* reap one child if any runs, then show every finished suite in order */
    if (running > 0) {
      int ws;
      pid_t pid = waitpid(-1, &ws, 0);
      if (pid < 0) {
        if (errno == EINTR) continue;
        /* no child left to wait for: what still runs is lost, a crash each */
        for (size_t k = shown; k < next; k++)
          if (js[k].how < 0) js[k].how = 2, js[k].c = (counts){0, 0, 0, 0}, close(js[k].fd);
        running = 0;
        continue;
      }
      for (size_t k = shown; k < next; k++)
        if (js[k].pid == pid && js[k].how < 0) {
          finish_forked(&js[k], ws);
          running--;
          break;
        }
    }
    while (shown < next && js[shown].how >= 0) {
      report(suites[todo[shown]].name, &js[shown], limit, &tot, &timeouts, &crashes);
      if (js[shown].out) fclose(js[shown].out);
      shown++;
    }
  }
  if (argc > 1 && !ran) {
    fprintf(stderr, "test_sqwell: no suite named '%s'\n", argv[1]);
    crashes++;
  }
  /* the split first, then the line CI reads; a timed-out or crashed suite
   * counts as one failure there, and is named apart here */
  printf("independent checks: %d passed, %d failed; self-consistency checks: %d passed, %d failed\n",
         tot.pass - tot.self_pass, tot.fail - tot.self_fail, tot.self_pass, tot.self_fail);
  printf("assertion failures: %d; suites timed out: %d; suites crashed: %d\n", tot.fail,
         timeouts, crashes);
  printf("%d passed, %d failed\n", tot.pass, tot.fail + timeouts + crashes);
  return tot.fail + timeouts + crashes ? 1 : 0;
}
