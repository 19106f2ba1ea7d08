/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_tables.c - shared collision tables (sqw_tables): models that share
 * one lambda's tables give bitwise the results of models with their own;
 * the reference counts keep the tables alive exactly as long as needed
 * (ASan and valgrind see the rest); threads that create and free models
 * on shared tables agree with one thread; bad arguments are SQW_EINVAL
 * naming the parameter.  Also the fast path's zeta1 against zeta1.c's
 * closed form. */
#include <pthread.h>
#include <string.h>

#include "harness.h"
#include "internal.h"


/* Rates at a few temperatures and the critical point: what a map uses. */
typedef struct outcome {
  sqw_rates r[5];
  sqw_critical c;
  int st;
} outcome;

static void evaluate(const sqw_model *m, outcome *o) {
  const double Ts[5] = {1e-7, 0.03, 0.91, 40, 3e10};
  memset(o, 0, sizeof *o);
  for (int i = 0; i < 5; i++) o->st |= sqw_rates_eval(m, Ts[i], &o->r[i], NULL);
  o->st |= sqw_critical_find(m, &o->c, NULL);
}

/* Every (e, phi, convention) on one set of tables, against models that
 * build their own. */
static void shared_equals_own(void) {
  sqw_tables *t = NULL;
  CHECK(sqw_tables_new(1.5, &t, NULL) == SQW_OK && t, "tables for lambda = 1.5");
  double lambda = 0;
  CHECK(sqw_tables_lambda_get(t, &lambda, NULL) == SQW_OK && lambda == 1.5, "tables' lambda");
  const double es[3] = {0.99, 0.9, 0.5}, phis[2] = {0.01, 0.3};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 2; j++)
      for (int k = 0; k < 2; k++) {
        sqw_params p = test_params(es[i], 1.5, phis[j], (sqw_nu12_convention)k);
        sqw_model *a = NULL, *b = NULL;
        CHECK(sqw_model_new_with_tables(&p, t, &a, NULL) == SQW_OK, "shared model");
        CHECK(sqw_model_new(&p, &b, NULL) == SQW_OK, "own model");
        outcome oa, ob;
        evaluate(a, &oa);
        evaluate(b, &ob);
        CHECK(oa.st == SQW_OK && ob.st == SQW_OK, "statuses e=%g phi=%g nu12=%d", es[i], phis[j], k);
        CHECK(memcmp(&oa, &ob, sizeof oa) == 0, "bitwise equal e=%g phi=%g nu12=%d", es[i], phis[j], k);
        sqw_model_free(a);
        sqw_model_free(b);
      }
  sqw_tables_free(t);
}

/* The caller's reference can go first: the models keep the tables. */
static void models_outlive_reference(void) {
  sqw_tables *t = NULL;
  CHECK(sqw_tables_new(2.0, &t, NULL) == SQW_OK, "tables");
  sqw_params p1 = test_params(0.9, 2.0, 0.01, SQW_NU12_PRINTED), p2 = test_params(0.7, 2.0, 0.1, SQW_NU12_DERIVED);
  sqw_model *a = NULL, *b = NULL;
  CHECK(sqw_model_new_with_tables(&p1, t, &a, NULL) == SQW_OK, "model a");
  CHECK(sqw_model_new_with_tables(&p2, t, &b, NULL) == SQW_OK, "model b");
  sqw_tables_free(t);
  sqw_rates r;
  CHECK(sqw_rates_eval(a, 0.5, &r, NULL) == SQW_OK, "model a after the caller's free");
  sqw_model_free(a);
  CHECK(sqw_rates_eval(b, 0.5, &r, NULL) == SQW_OK, "model b after a's free");
  sqw_model_free(b); /* the last reference: frees the tables */
  sqw_tables_free(NULL);
}

static void bad_arguments(void) {
  sqw_tables *t = NULL;
  sqw_error err;
  CHECK(sqw_tables_new(0.9, &t, &err) == SQW_EINVAL && !t && strstr(err.message, "lambda"),
        "lambda < 1: %s", err.message);
  CHECK(sqw_tables_new(NAN, &t, &err) == SQW_EINVAL && strstr(err.message, "lambda"), "lambda NaN");
  CHECK(sqw_tables_new(1000, &t, &err) == SQW_EINVAL, "lambda above SQW_LAMBDA_MAX");
  CHECK(sqw_tables_new(1.5, NULL, &err) == SQW_EINVAL && strstr(err.message, "out"), "out NULL");
  CHECK(sqw_tables_new(1.5, &t, NULL) == SQW_OK, "tables");
  sqw_params p = test_params(0.9, 1.5000001, 0.01, SQW_NU12_PRINTED);
  sqw_model *m = NULL;
  CHECK(sqw_model_new_with_tables(&p, t, &m, &err) == SQW_EINVAL && !m &&
            strstr(err.message, "lambda = 1.5000001"),
        "lambda mismatch: %s", err.message);
  p.lambda = 1.5;
  p.e = 1.5;
  CHECK(sqw_model_new_with_tables(&p, t, &m, &err) == SQW_EINVAL && strstr(err.message, "e ="),
        "bad e: %s", err.message);
  p.e = 0.9;
  CHECK(sqw_model_new_with_tables(&p, NULL, &m, &err) == SQW_EINVAL && strstr(err.message, "tables"),
        "tables NULL: %s", err.message);
  CHECK(sqw_model_new_with_tables(NULL, t, &m, &err) == SQW_EINVAL, "params NULL");
  CHECK(sqw_tables_lambda_get(NULL, &p.lambda, &err) == SQW_EINVAL, "tables_lambda NULL");
  /* the plain method does not use (nor reference) the tables */
  p.method = SQW_METHOD_PLAIN;
  p.lambda = 7;
  CHECK(sqw_model_new_with_tables(&p, t, &m, NULL) == SQW_OK && m && !m->fast && !m->tables,
        "plain model ignores the tables");
  sqw_model_free(m);
  sqw_tables_free(t);
}

/* Threads create, use and free models on tables whose creator dropped
 * its reference while they run. */
#define NTHREADS 4
typedef struct job {
  sqw_tables *t;
  int seed;
  outcome o;
} job;

static void *thread_main(void *p) {
  job *j = p;
  sqw_params q = test_params(0.99 - 0.01 * j->seed, 1.5, 0.01, SQW_NU12_PRINTED);
  for (int rep = 0; rep < 3; rep++) {
    sqw_model *m = NULL;
    if (sqw_model_new_with_tables(&q, j->t, &m, NULL)) {
      j->o.st = -1;
      return NULL;
    }
    evaluate(m, &j->o);
    sqw_model_free(m);
  }
  return NULL;
}

static void threads_share_tables(void) {
  sqw_tables *t = NULL;
  CHECK(sqw_tables_new(1.5, &t, NULL) == SQW_OK, "tables");
  static job jobs[NTHREADS], solo[NTHREADS];
  /* one model per thread, made before the threads hold theirs */
  sqw_model *keep[NTHREADS];
  for (int i = 0; i < NTHREADS; i++) {
    sqw_params q = test_params(0.99 - 0.01 * i, 1.5, 0.01, SQW_NU12_PRINTED);
    CHECK(sqw_model_new_with_tables(&q, t, &keep[i], NULL) == SQW_OK, "model %d", i);
    evaluate(keep[i], &solo[i].o);
    jobs[i].t = t;
    jobs[i].seed = i;
  }
  pthread_t th[NTHREADS];
  for (int i = 0; i < NTHREADS; i++)
    CHECK(pthread_create(&th[i], NULL, thread_main, &jobs[i]) == 0, "pthread_create");
  for (int i = 0; i < NTHREADS; i++) sqw_model_free(keep[i]);
  for (int i = 0; i < NTHREADS; i++) pthread_join(th[i], NULL);
  sqw_tables_free(t); /* after the joins: the threads borrowed the caller's */
  for (int i = 0; i < NTHREADS; i++)
    CHECK(jobs[i].o.st == SQW_OK && memcmp(&jobs[i].o, &solo[i].o, sizeof solo[i].o) == 0,
          "thread %d bitwise equal to one thread", i);
}

/* sqwi_zeta1_fast against zeta1.c's sqwi_zeta1_closed over the whole
 * accepted T range: value and d1 to 4e-15 (a few ulp), d2, which crosses
 * zero, to 4e-15 of its family's size. */
static void zeta1_fast_vs_closed(void) {
  const double lambdas[] = {1.001, 1.05, 1.5, 5, 100};
  double worst = 0;
  for (int l = 0; l < 5; l++) {
    sqw_params p = test_params(0.9, lambdas[l], 0.01, SQW_NU12_PRINTED);
    p.method = SQW_METHOD_PLAIN; /* the model only carries lambda here */
    sqw_model *m = NULL;
    CHECK(sqw_model_new(&p, &m, NULL) == SQW_OK, "model");
    for (int i = 0; i <= 400; i++) {
      double T = SQW_T_MIN * pow(SQW_T_MAX / SQW_T_MIN, (i + 0.31) / 401.31);
      sqw_fn3 a, b;
      for (int nd = 0; nd <= 2; nd++) {
        sqwi_zeta1_fast(m, T, nd, &a);
        /* the contract: what nderiv leaves out is NaN (only those cases) */
        if (nd == 0) CHECK_SELF(isnan(a.d1), "d1 not computed at nderiv 0");
        if (nd <= 1) CHECK_SELF(isnan(a.d2), "d2 not computed below nderiv 2");
      }
      sqwi_zeta1_closed(m, T, &b);
      double size = fmax(fabs(b.d2), fmax(fabs(b.d1) / T, fabs(b.value) / (T * T)));
      double d[3] = {rel_diff(a.value, b.value), rel_diff(a.d1, b.d1), fabs(a.d2 - b.d2) / size};
      for (int k = 0; k < 3; k++) {
        if (d[k] > worst) worst = d[k];
        CHECK(d[k] <= 4e-15, "zeta1 fast vs closed lambda=%g T=%g d^%d: %.2e", lambdas[l], T, k, d[k]);
      }
    }
    sqw_model_free(m);
  }
  fprintf(stderr, "  zeta1 fast vs closed: max deviation %.2e\n", worst);
}

/* The thinnest accepted well has tables too, as accurate as elsewhere
 * (worst 5.5e-13 against plain over [1e-8, 1e12], measured). */
static void thinnest_well(void) {
  sqw_tables *t = NULL;
  CHECK(sqw_tables_new(SQW_LAMBDA_MIN, &t, NULL) == SQW_OK, "tables at SQW_LAMBDA_MIN");
  sqw_params p = test_params(0.99, SQW_LAMBDA_MIN, 0.01, SQW_NU12_PRINTED);
  sqw_model *f = NULL, *q = NULL;
  CHECK(sqw_model_new_with_tables(&p, t, &f, NULL) == SQW_OK, "fast model");
  p.method = SQW_METHOD_PLAIN;
  CHECK(sqw_model_new(&p, &q, NULL) == SQW_OK, "plain model");
  const double Ts[] = {0.5, 7e6};
  for (int i = 0; i < 2 && f && q; i++) {
    sqw_rates a, b;
    CHECK(sqw_rates_eval(f, Ts[i], &a, NULL) == SQW_OK && sqw_rates_eval(q, Ts[i], &b, NULL) == SQW_OK,
          "status T=%g", Ts[i]);
    CHECK_REL(a.nu.value, b.nu.value, 2e-12, "nu T=%g", Ts[i]);
    CHECK_REL(a.nu.d1, b.nu.d1, 2e-12, "nu' T=%g", Ts[i]);
  }
  sqw_model_free(f);
  sqw_model_free(q);
  sqw_tables_free(t);
}

void suite_tables(void) {
  shared_equals_own();
  models_outlive_reference();
  bad_arguments();
  threads_share_tables();
  zeta1_fast_vs_closed();
  thinnest_well();
}
