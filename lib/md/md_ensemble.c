/* SPDX-License-Identifier: GPL-3.0-or-later */
/* md_ensemble.c - seed ensembles (include/sqwell_md.h): independent runs
 * of one set of parameters with different seeds on a pool of threads, and
 * the ensemble mean with its Student-t error and the calibration of the
 * seeds' own errors (chi2/dof).  Each seed runs in its own simulation and
 * writes only its own result, so the results do not depend on the number
 * of threads; the statistics are taken afterwards, in seed order. */
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_cdf.h>

#include "internal.h"
#include "sqwell_md.h"

/* Student-t factor of the 68.27 % two-sided interval (one sigma). */
#define ONE_SIGMA 0.8413447460685429

SQW_API int sqw_md_ensemble_eval(const sqw_md_result *r, size_t m, sqw_md_ensemble *out,
                                 sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "results", r)) || (st = sqwi_check_ptr(err, "out", out))) return st;
  if (m < 2) return sqwi_fail_param(err, SQW_EINVAL, "m", -1, (double)(m), "m = %zu seeds: need at least 2", m);
  /* a field a seed has (n > 0) has a mean a series gives: finite, and
   * within the series' range, so that the squares below stay finite (a
   * NaN was dropped in silence, +-1e308 gave sd = inf with SQW_OK) */
  for (size_t i = 0; i < m; i++)
    for (int f = 0; f < SQW_MD_NFIELDS; f++) {
      const sqw_series_stats *s = &r[i].summary.f[f];
      if (s->n > 0 && !(fabs(s->mean) <= SQW_SERIES_X_MAX))
        return sqwi_fail_range(
            err, sqwi_fail_param(err, SQW_EINVAL, "results", (long long)i, s->mean,
                                 "results[%zu].summary.f[%d].mean = %.17g (n = %zu) is out of "
                                 "range: need a finite |mean| <= %g",
                                 i, f, s->mean, s->n, SQW_SERIES_X_MAX),
            -SQW_SERIES_X_MAX, SQWI_CLOSED, SQW_SERIES_X_MAX, SQWI_CLOSED);
    }
  sqw_md_ensemble e;
  memset(&e, 0, sizeof e);
  e.m = m;
  for (int f = 0; f < SQW_MD_NFIELDS; f++) {
    sqw_md_ensemble_stat *q = &e.f[f];
    double sum = 0, k = 0;
    for (size_t i = 0; i < m; i++) {
      const sqw_series_stats *s = &r[i].summary.f[f];
      if (s->n == 0 || !isfinite(s->mean)) continue;
      sum += s->mean, k += 1;
      q->converged += s->converged;
    }
    if (k < 2) {
      q->mean = k == 1 ? sum : NAN;
      q->sd = q->err = q->chi2_dof = q->chi2_dof_99 = NAN;
      continue;
    }
    q->mean = sum / k;
    /* the deviations in units of the largest (means of 1e-200 gave sd = 0
     * with SQW_OK: their squares underflowed), and chi2 as (d/e_i)^2 */
    double ss = 0, chi2 = 0, sc = 0;
    for (size_t i = 0; i < m; i++) {
      const sqw_series_stats *s = &r[i].summary.f[f];
      if (s->n > 0 && isfinite(s->mean)) sc = fmax(sc, fabs(s->mean - q->mean));
    }
    for (size_t i = 0; i < m; i++) {
      const sqw_series_stats *s = &r[i].summary.f[f];
      if (s->n == 0 || !isfinite(s->mean)) continue;
      double d = s->mean - q->mean, u = sc > 0 ? d / sc : 0;
      ss += u * u;
      /* against the error the seed reports: its plateau's, or where it
       * has none the model's estimate (its err is then a lower bound) */
      double e_i = s->converged ? s->err : s->err_estimate;
      chi2 += e_i > 0 ? (d / e_i) * (d / e_i) : NAN;
    }
    q->sd = sc * sqrt(ss / (k - 1));
    q->err = gsl_cdf_tdist_Pinv(ONE_SIGMA, k - 1) * q->sd / sqrt(k);
    q->chi2_dof = chi2 / (k - 1);
    q->chi2_dof_99 = gsl_cdf_chisq_Pinv(0.99, k - 1) / (k - 1);
  }
  *out = e;
  return SQW_OK;
}

typedef struct pool {
  const sqw_md_params *p;
  const sqw_md_run_opts *o;
  const uint64_t *seeds;
  size_t m, next;
  sqw_md_result *res;
  int *status;
  sqw_error *errs;
  pthread_mutex_t lock;
} pool;

static void *worker(void *arg) {
  pool *P = arg;
  for (;;) {
    pthread_mutex_lock(&P->lock);
    size_t i = P->next++;
    pthread_mutex_unlock(&P->lock);
    if (i >= P->m) return NULL;
    sqw_md_params q = *P->p;
    q.seed = P->seeds[i];
    P->status[i] = sqw_md_run(&q, P->o, NULL, NULL, &P->res[i], &P->errs[i]);
  }
}

typedef struct seed_at { uint64_t seed; size_t i; } seed_at;
static int seed_cmp(const void *a, const void *b) {
  const seed_at *x = a, *y = b;
  return x->seed != y->seed ? (x->seed < y->seed ? -1 : 1) : x->i < y->i ? -1 : x->i > y->i;
}

/* One seed twice is one run counted as two: a zero scatter, err = 0 with
 * SQW_OK.  O(m log m) on a sorted copy. */
static int distinct_seeds(const uint64_t *seeds, size_t m, sqw_error *err) {
  seed_at *v = malloc(m * sizeof *v);
  if (!v) return sqwi_fail(err, SQW_ENOMEM, "out of memory for %zu seeds", m);
  for (size_t i = 0; i < m; i++) v[i] = (seed_at){seeds[i], i};
  qsort(v, m, sizeof *v, seed_cmp);
  int st = SQW_OK;
  for (size_t k = 1; k < m && !st; k++)
    if (v[k].seed == v[k - 1].seed)
      st = sqwi_fail_param(err, SQW_EINVAL, "seeds", (long long)v[k].i, (double)v[k].seed,
                           "seeds[%zu] = %llu is seeds[%zu] too: an ensemble needs m different "
                           "seeds (a run twice is not two seeds)",
                           v[k].i, (unsigned long long)v[k].seed, v[k - 1].i);
  free(v);
  return st;
}

SQW_API int sqw_md_ensemble_run(const sqw_md_params *p, const sqw_md_run_opts *o,
                                const uint64_t *seeds, size_t m, int jobs,
                                sqw_md_result *results, sqw_md_ensemble *out,
                                sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "params", p)) || (st = sqwi_check_ptr(err, "seeds", seeds)) ||
      (st = sqwi_check_ptr(err, "results", results)) || (st = sqwi_check_ptr(err, "out", out)) ||
      (st = sqw_md_run_opts_check(o, err)) || (st = sqw_md_params_check(p, err)))
    return st;
  if (m < 2 || m > 100000)
    return sqwi_fail_param(err, SQW_EINVAL, "m", -1, (double)(m), "m = %zu seeds is out of range: need 2 <= m <= 100000", m);
  if (jobs < 1 || jobs > 256)
    return sqwi_fail_param(err, SQW_EINVAL, "jobs", -1, (double)(jobs), "jobs = %d is out of range: need 1 <= jobs <= 256", jobs);
  if ((st = distinct_seeds(seeds, m, err))) return st;
  if ((size_t)jobs > m) jobs = (int)m;
  pool P = {p, o, seeds, m, 0, results, calloc(m, sizeof(int)), calloc(m, sizeof(sqw_error)),
            PTHREAD_MUTEX_INITIALIZER};
  pthread_t *th = calloc((size_t)jobs, sizeof *th);
  if (!P.status || !P.errs || !th) {
    free(P.status), free(P.errs), free(th);
    return sqwi_fail(err, SQW_ENOMEM, "out of memory for %zu seeds", m);
  }
  int started = 0;
  for (; started < jobs - 1; started++)
    if (pthread_create(&th[started], NULL, worker, &P)) break;
  worker(&P); /* this thread works too; with jobs = 1 it does it all */
  for (int j = 0; j < started; j++) pthread_join(th[j], NULL);
  pthread_mutex_destroy(&P.lock);
  st = SQW_OK;
  for (size_t i = 0; i < m && !st; i++)
    if (P.status[i]) {
      st = sqwi_fail(err, P.status[i], "seed %llu: %s", (unsigned long long)seeds[i],
                    P.errs[i].message);
    }
  if (!st) st = sqw_md_ensemble_eval(results, m, out, err);
  free(P.status), free(P.errs), free(th);
  return st;
}
