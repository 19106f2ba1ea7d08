/* test_threads.c - one model shared by several threads: flow curves,
 * critical points and shear states computed concurrently are bitwise
 * equal to the single-threaded ones.  `make check-tsan` runs this suite
 * under ThreadSanitizer. */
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
  j->ok = sqw_flow_curve(j->m, T, NPTS, out, st, NULL) == SQW_OK;
  for (int i = 0; i < NPTS; i++) {
    j->flow[(i + 37 * j->seed) % NPTS] = out[i];
    j->status[(i + 37 * j->seed) % NPTS] = st[i];
  }
  j->ok &= sqw_critical_point(j->m, &j->crit, NULL) == SQW_OK;
  j->ok &= sqw_shear_states(j->m, 0.04, j->shear, 2, &j->nshear, NULL) == SQW_OK;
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

void suite_threads(void) {
  shared_model(SQW_METHOD_FAST);
}
