/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bench_ckpt.c - time to write and to read a checkpoint of the paper's
 * system at N = 4 K^3 (default K = 63: N = 1000188), e = 0.99, lambda =
 * 1.5, phi = 0.01, Lees-Edwards, gammadot* = 0.1 after 1 t0 of run: the
 * wall time of sqw_md_checkpoint_write (fsync included) and of
 * sqw_md_checkpoint_read, best and median of 5, and the file's size.
 * `make bench-ckpt [CK=path] [K=63]`.  Not a test. */
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "sqwell_md.h"

static double wall(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

int main(int argc, char **argv) {
  const char *path = argc > 1 ? argv[1] : "build/bench/ck.bin";
  int k = argc > 2 ? atoi(argv[2]) : 63;
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = k;
  sqw_md *md = NULL;
  sqw_error err = {0};
  if (sqw_md_new(&p, &md, &err) || sqw_md_advance(md, 1, 4000000000ULL, &err)) {
    fprintf(stderr, "bench_ckpt: %s\n", err.message);
    return 1;
  }
  double tw[5], tr[5];
  for (int i = 0; i < 5; i++) {
    double t0 = wall();
    if (sqw_md_checkpoint_write(md, NULL, NULL, 0, path, &err)) {
      fprintf(stderr, "bench_ckpt: %s\n", err.message);
      return 1;
    }
    double t1 = wall();
    sqw_md *r = NULL;
    if (sqw_md_checkpoint_read(path, &r, &err)) {
      fprintf(stderr, "bench_ckpt: %s\n", err.message);
      return 1;
    }
    double t2 = wall();
    sqw_md_free(r);
    tw[i] = t1 - t0, tr[i] = t2 - t1;
  }
  struct stat sb;
  stat(path, &sb);
  sqw_md_info f;
  sqw_md_info_get(md, &f, NULL);
  qsort(tw, 5, sizeof *tw, cmp);
  qsort(tr, 5, sizeof *tr, cmp);
  printf("N = %zu, file %.1f MB (%s)\n", f.n, sb.st_size / 1e6, path);
  printf("write (fsync included): best %.3f s, median %.3f s\n", tw[0], tw[2]);
  printf("read: best %.3f s, median %.3f s\n", tr[0], tr[2]);
  unlink(path);
  sqw_md_free(md);
  return 0;
}
