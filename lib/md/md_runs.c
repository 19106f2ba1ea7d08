/* SPDX-License-Identifier: GPL-3.0-or-later */
/* md_runs.c - what a sampled run is (include/sqwell_md.h "Sampling"): its
 * options, the samples they make, and the checks a run's options and its
 * series pass.  One function each serves sqw_md_run (its options),
 * sqw_md_summarize (its samples) and the checkpoint, at write and at read
 * (the run it carries against the simulation's clock), so that what one
 * refuses the others refuse; and a sample's fields by index and name.  Only the public md API is used here. */
#include <math.h>
#include <string.h>

#include "md_runs.h"

static const char *const field_names[SQW_MD_NFIELDS] = {
    "T", "eta", "eta_k", "eta_c", "dT", "dT_k", "Pxy", "Pk_xy", "Pc_xy", "p", "p_k", "p_c",
    "Pk_ratio", "inside", "core_rate", "M2", "n_clusters", "events", "gammadot_bulk"};

SQW_API const char *sqw_md_field_name(int field) {
  return field >= 0 && field < SQW_MD_NFIELDS ? field_names[field] : NULL;
}

SQW_API double sqw_md_sample_get(const sqw_md_sample *s, int field) {
  if (!s) return NAN;
  switch (field) {
    case SQW_MD_F_T: return s->T;
    case SQW_MD_F_ETA: return s->eta;
    case SQW_MD_F_ETA_K: return s->eta_k;
    case SQW_MD_F_ETA_C: return s->eta_c;
    case SQW_MD_F_DT: return s->dT;
    case SQW_MD_F_DT_K: return s->dT_k;
    case SQW_MD_F_PXY: return s->Pxy;
    case SQW_MD_F_PK_XY: return s->Pk_xy;
    case SQW_MD_F_PC_XY: return s->Pc_xy;
    case SQW_MD_F_P: return s->p;
    case SQW_MD_F_P_K: return s->p_k;
    case SQW_MD_F_P_C: return s->p_c;
    case SQW_MD_F_PK_RATIO: return s->Pk_ratio;
    case SQW_MD_F_INSIDE: return s->inside;
    case SQW_MD_F_CORE_RATE: return s->core_rate;
    case SQW_MD_F_M2: return s->M2;
    case SQW_MD_F_N_CLUSTERS: return s->n_clusters;
    case SQW_MD_F_EVENTS: return s->events;
    case SQW_MD_F_GAMMADOT_BULK: return s->gammadot_bulk;
    default: return NAN;
  }
}

size_t sqwi_md_run_samples(double time, double sample) {
  return (size_t)ceil(time / sample - 1e-9);
}
size_t sqwi_md_discard_samples(double discard, double sample) {
  return discard > 0 ? (size_t)ceil(discard / sample - 1e-9) : 0;
}

SQW_API void sqw_md_run_opts_default(sqw_md_run_opts *o) {
  if (!o) return;
  memset(o, 0, sizeof *o);
  o->time = 5000;
  o->sample = 1;
  o->discard = NAN;
  o->clusters = 1;
}

SQW_API int sqw_md_run_opts_check(const sqw_md_run_opts *o, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "opts", o)) ||
      (st = sqwi_check_reserved(err, "sqw_md_run_opts", o->reserved)) ||
      (st = sqwi_check_range(err, "time", o->time, 0, SQWI_OPEN, INFINITY, SQWI_OPEN)) ||
      (st = sqwi_check_range(err, "sample", o->sample, 0, SQWI_OPEN, o->time, SQWI_CLOSED)))
    return st;
  if (!isnan(o->discard) && (st = sqwi_check_range(err, "discard", o->discard, 0, SQWI_CLOSED, o->time, SQWI_OPEN)))
    return st;
  if (o->clusters != 0 && o->clusters != 1)
    return sqwi_fail_param(err, SQW_EINVAL, "clusters", -1, (double)(o->clusters), "clusters = %d: need 0 or 1", o->clusters);
  double ns = ceil(o->time / o->sample - 1e-9);
  if (!(ns <= SQW_MD_MAX_SAMPLES))
    return sqwi_fail_param(err, SQW_EINVAL, "sample", -1, o->sample,
                    "time / sample = %.6g samples is out of range: at most %d are kept "
                    "(SQW_MD_MAX_SAMPLES)", ns, SQW_MD_MAX_SAMPLES);
  size_t n = sqwi_md_run_samples(o->time, o->sample);
  /* a last window shorter than sample is left out of the summary */
  if (o->time - (double)(n - 1) * o->sample < (1 - 1e-9) * o->sample) n--;
  if (isnan(o->discard) ? n < 4 : n < sqwi_md_discard_samples(o->discard, o->sample) + 2)
    return sqwi_fail_param(err, SQW_EINVAL, "time", -1, (double)(o->time),
                    isnan(o->discard)
                        ? "time = %.6g with sample = %.6g gives %zu whole samples: need at "
                          "least 4"
                        : "time = %.6g with sample = %.6g gives %zu whole samples: need at "
                          "least 2 after the discard",
                    o->time, o->sample, n);
  return SQW_OK;
}

SQW_API size_t sqw_md_run_samples(const sqw_md_run_opts *o) {
  return sqw_md_run_opts_check(o, NULL) ? 0 : sqwi_md_run_samples(o->time, o->sample);
}

/* s[i].name = x refused: why */
static int bad_sample(sqw_error *err, size_t i, const char *name, double x, const char *why) {
  return sqwi_fail_param(err, SQW_EINVAL, "s", (long long)i, x, "s[%zu].%s = %.17g %s", i, name,
                         x, why);
}

int sqwi_md_samples_check(const sqw_md_sample *s, size_t n, sqw_error *err) {
  for (size_t i = 0; i < n; i++) {
    const sqw_md_sample *q = &s[i];
    if (!isfinite(q->t)) return bad_sample(err, i, "t", q->t, "is not finite");
    if (i && !(q->t > s[i - 1].t))
      return sqwi_fail_param(err, SQW_EINVAL, "s", (long long)i, q->t,
                             "s[%zu].t = %.17g is not after s[%zu].t = %.17g", i, q->t, i - 1,
                             s[i - 1].t);
    if (!(q->dt > 0) || !isfinite(q->dt))
      return bad_sample(err, i, "dt", q->dt, "is out of range: need a finite dt > 0");
    if (!(q->gammadot >= 0) || !isfinite(q->gammadot))
      return bad_sample(err, i, "gammadot", q->gammadot,
                        "is out of range: need a finite gammadot >= 0");
    if (!isfinite(q->T)) return bad_sample(err, i, "T", q->T, "is not finite");
    for (int f = 0; f < SQW_MD_NFIELDS; f++) { /* NAN: a field that does not exist */
      double x = sqw_md_sample_get(q, f);
      if (isinf(x)) return bad_sample(err, i, sqw_md_field_name(f), x, "is not finite");
      if (fabs(x) > SQW_SERIES_X_MAX)
        return sqwi_fail_param(err, SQW_EINVAL, "s", (long long)i, x,
                               "s[%zu].%s = %.17g is out of range: need |s[%zu].%s| <= %g "
                               "(SQW_SERIES_X_MAX, the series estimator's)",
                               i, sqw_md_field_name(f), x, i, sqw_md_field_name(f),
                               SQW_SERIES_X_MAX);
    }
  }
  return SQW_OK;
}

int sqwi_md_series_check(const sqw_md_run_opts *o, const sqw_md_sample *s, size_t ns,
                         double clock, sqw_error *err) {
  int st;
  if ((st = sqw_md_run_opts_check(o, err))) return st;
  size_t n = sqwi_md_run_samples(o->time, o->sample);
  if (ns > n)
    return sqwi_fail_param(err, SQW_EINVAL, "ns", -1, (double)ns,
                           "ns = %zu samples is out of range: the run of time = %.17g with "
                           "sample = %.17g has %zu", ns, o->time, o->sample, n);
  for (size_t k = 0; k < ns; k++) {
    double want = k + 1 == n ? o->time : (double)(k + 1) * o->sample;
    if (s[k].t != want)
      return sqwi_fail_param(err, SQW_EINVAL, "s", (long long)k, s[k].t,
                             "s[%zu].t = %.17g is not the run's sample time %.17g (time = "
                             "%.17g, sample = %.17g)", k, s[k].t, want, o->time, o->sample);
  }
  if ((st = sqwi_md_samples_check(s, ns, err))) return st;
  double last = ns ? s[ns - 1].t : 0;
  if (clock != last)
    return sqwi_fail_param(err, SQW_EINVAL, "md", -1, clock,
                           ns ? "the simulation's clock t = %.17g is not its series' last "
                                "sample time %.17g"
                              : "the simulation's clock t = %.17g is not %.17g: a run with "
                                "no samples yet starts at t = 0",
                           clock, last);
  return SQW_OK;
}
