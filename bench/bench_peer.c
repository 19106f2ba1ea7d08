/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bench_peer.c - the C side of `make bench-peer` (bench/bench_peer.sh).
 *
 *   bench_peer sqwell CELLS PHI T1 T2   elastic hard spheres at rest (T0 = 1,
 *       periodic, eps = 0, e = 1, gammadot = 0) through the library: runs
 *       to T1, then one sqw_md_advance call from T1 to T2 is timed (process
 *       CPU time); prints "N collisions cpu_seconds" of that call.
 *   bench_peer exec PROGRAM            runs PROGRAM (a peer binary) in the
 *       current folder, reads the last "Collisions: C" of its output and
 *       prints "C cpu_seconds" from its rusage (user + system).
 *
 * The script runs the peer twice (a short and a long TIME) and takes the
 * difference, so the peer's start is excluded as sqwell's is.  Not a test. */
#define _DEFAULT_SOURCE
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "sqwell_md.h"

static double cpu(void) {
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int run_sqwell(int cells, double phi, double t1, double t2) {
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = cells, p.phi = phi, p.eps = 0, p.e = 1, p.gammadot = 0, p.T0 = 1;
  p.boundary = SQW_MD_PERIODIC;
  sqw_md *md = NULL;
  sqw_error err = {0};
  if (sqw_md_new(&p, &md, &err)) {
    fprintf(stderr, "bench_peer: %s\n", err.message);
    return 1;
  }
  sqw_md_info a, f;
  int st = sqw_md_advance(md, t1, UINT64_MAX, &err);
  sqw_md_info_get(md, &a, NULL);
  double c0 = cpu();
  if (!st) st = sqw_md_advance(md, t2, UINT64_MAX, &err);
  double dt = cpu() - c0;
  sqw_md_info_get(md, &f, NULL);
  sqw_md_free(md);
  if (st) {
    fprintf(stderr, "bench_peer: %s\n", err.message);
    return 1;
  }
  printf("%zu %llu %.6f\n", f.n,
         (unsigned long long)(f.events[SQW_MD_EV_CORE] - a.events[SQW_MD_EV_CORE]), dt);
  return 0;
}

static int run_exec(const char *prog) {
  int fd[2];
  if (pipe(fd)) return perror("bench_peer: pipe"), 1;
  pid_t pid = fork();
  if (pid < 0) return perror("bench_peer: fork"), 1;
  if (pid == 0) {
    dup2(fd[1], 1);
    close(fd[0]);
    close(fd[1]);
    execl(prog, prog, (char *)NULL);
    _exit(127);
  }
  close(fd[1]);
  FILE *in = fdopen(fd[0], "r");
  char line[512];
  unsigned long long coll = 0;
  int seen = 0;
  while (in && fgets(line, sizeof line, in)) {
    const char *c = strstr(line, "Collisions: ");
    if (c && sscanf(c + 12, "%llu", &coll) == 1) seen = 1;
  }
  if (in) fclose(in);
  int status = 0;
  struct rusage ru;
  if (wait4(pid, &status, 0, &ru) < 0) return perror("bench_peer: wait4"), 1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !seen) {
    fprintf(stderr, "bench_peer: %s failed (status %d, %s)\n", prog, status,
            seen ? "counted" : "no Collisions line");
    return 1;
  }
  double t = (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec +
             (double)ru.ru_stime.tv_sec + 1e-6 * (double)ru.ru_stime.tv_usec;
  printf("%llu %.6f\n", coll, t);
  return 0;
}

int main(int argc, char **argv) {
  if (argc == 6 && strcmp(argv[1], "sqwell") == 0)
    return run_sqwell(atoi(argv[2]), atof(argv[3]), atof(argv[4]), atof(argv[5]));
  if (argc == 3 && strcmp(argv[1], "exec") == 0) return run_exec(argv[2]);
  fprintf(stderr, "usage: bench_peer sqwell CELLS PHI T1 T2 | bench_peer exec PROGRAM\n");
  return 2;
}
