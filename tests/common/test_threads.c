/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_threads.c - one model shared by several threads: flow curves,
 * critical points and shear states computed concurrently are bitwise
 * equal to the single-threaded ones.  `make check-tsan` runs this suite
 * under ThreadSanitizer. */
#include <limits.h>
#include <pthread.h>
#include <string.h>

#include "harness.h"
#include "internal.h"

#define NTHREADS 4
#define NPTS 120

typedef struct job {
  const sqw_model *m;
  int seed; /* which slice of work, so threads do different things first */
  sqw_steady flow[NPTS];
  int status[NPTS];
  sqw_critical crit;
  sqw_steady shear[2];
  size_t nshear;
  int ok;
} job;

static double T_of(int i) { return 0.02 * pow(5000.0, i / (NPTS - 1.0)); }

/* Each thread walks the temperatures in its own order (a rotation),
 * then puts the results back in the canonical one. */
static void work(job *j) {
  double T[NPTS];
  sqw_steady out[NPTS];
  int st[NPTS];
  memset(out, 0, sizeof out);
  for (int i = 0; i < NPTS; i++) T[i] = T_of((i + 37 * j->seed) % NPTS);
  j->ok = sqw_flow_curve_eval(j->m, T, NPTS, out, st, NULL) == SQW_OK;
  for (int i = 0; i < NPTS; i++) {
    j->flow[(i + 37 * j->seed) % NPTS] = out[i];
    j->status[(i + 37 * j->seed) % NPTS] = st[i];
  }
  j->ok &= sqw_critical_find(j->m, &j->crit, NULL) == SQW_OK;
  j->ok &= sqw_steady_find(j->m, 0.04, j->shear, 2, &j->nshear, NULL) == SQW_OK;
}

static void *thread_main(void *p) {
  work(p);
  return NULL;
}

static void shared_model(sqw_method method) {
  sqw_params p;
  sqw_params_default(&p);
  p.method = method;
  sqw_model *m;
  CHECK(sqw_model_new(&p, &m, NULL) == SQW_OK, "model");
  static job solo, jobs[NTHREADS];
  memset(&solo, 0, sizeof solo);
  solo.m = m;
  work(&solo);
  CHECK(solo.ok, "single-threaded run");
  pthread_t th[NTHREADS];
  for (int i = 0; i < NTHREADS; i++) {
    memset(&jobs[i], 0, sizeof jobs[i]);
    jobs[i].m = m;
    jobs[i].seed = i;
    CHECK(pthread_create(&th[i], NULL, thread_main, &jobs[i]) == 0, "pthread_create");
  }
  for (int i = 0; i < NTHREADS; i++) pthread_join(th[i], NULL);
  for (int i = 0; i < NTHREADS; i++) {
    CHECK(jobs[i].ok, "thread %d ran", i);
    CHECK(memcmp(jobs[i].flow, solo.flow, sizeof solo.flow) == 0, "flow bitwise equal, thread %d", i);
    CHECK(memcmp(jobs[i].status, solo.status, sizeof solo.status) == 0, "statuses equal");
    CHECK(memcmp(&jobs[i].crit, &solo.crit, sizeof solo.crit) == 0, "critical point bitwise equal");
    CHECK(jobs[i].nshear == solo.nshear &&
              memcmp(jobs[i].shear, solo.shear, sizeof solo.shear) == 0,
          "shear states bitwise equal");
  }
  sqw_model_free(m);
}

/* The deepest paths (table building, nested plain quadrature, the fold
 * scan with its fast twin, a transient) in a thread with a 16 KB stack:
 * an overflow would crash the test.  Sanitizers inflate every frame, so
 * their builds get four times as much. */
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SMALL_STACK (64 * 1024)
#else
#define SMALL_STACK (16 * 1024)
#endif

static void *small_stack_work(void *p) {
  int *ok = p;
  sqw_params q;
  sqw_params_default(&q);
  sqw_model *f = NULL, *pl = NULL;
  *ok = sqw_model_new(&q, &f, NULL) == SQW_OK;
  q.method = SQW_METHOD_PLAIN;
  q.lambda = 1.2;
  *ok &= sqw_model_new(&q, &pl, NULL) == SQW_OK;
  sqw_rates r;
  sqw_critical c;
  sqw_steady s[2];
  size_t n;
  *ok &= sqw_rates_eval(pl, 0.05, &r, NULL) == SQW_OK;
  *ok &= sqw_critical_find(f, &c, NULL) == SQW_OK;
  *ok &= sqw_steady_find(f, 7000, s, 2, &n, NULL) == SQW_OK && n == 2;
  sqw_evolve_opts o = {.gammadot = 0.03, .T0 = 1, .tmax = 1e3};
  sqw_evolve_point pts[8];
  sqw_evolve_stop why;
  *ok &= sqw_evolve_run(f, &o, pts, 8, &n, &why, NULL) == SQW_OK;
  sqw_model_free(f);
  sqw_model_free(pl);
  return NULL;
}

static void small_stack(void) {
  pthread_attr_t a;
  pthread_t t;
  int ok = 0;
  size_t size = SMALL_STACK < PTHREAD_STACK_MIN ? PTHREAD_STACK_MIN : SMALL_STACK;
  CHECK(pthread_attr_init(&a) == 0 && pthread_attr_setstacksize(&a, size) == 0, "stack attr");
  CHECK(pthread_create(&t, &a, small_stack_work, &ok) == 0, "small-stack thread");
  pthread_join(t, NULL);
  pthread_attr_destroy(&a);
  CHECK(ok, "every call succeeded on a %zu-byte stack", size);
}

void suite_threads(void) {
  shared_model(SQW_METHOD_FAST);
  small_stack();
}
