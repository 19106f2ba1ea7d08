/* SPDX-License-Identifier: GPL-3.0-or-later */
/* md_runs.h - what a sampled run is (md_runs.c): the count of its samples
 * and the checks its options and its series pass, one function each for
 * sqw_md_run, sqw_md_summarize and the checkpoint's writer and reader. */
#ifndef SQWI_MD_RUNS_H
#define SQWI_MD_RUNS_H

#include <stddef.h>

#include "internal.h"
#include "sqwell_md.h"

/* Samples of a run of `time` every `sample`: the k-th (from 1) ends at
 * k sample, the last at time; and the samples a discard time leaves out. */
size_t sqwi_md_run_samples(double time, double sample);
size_t sqwi_md_discard_samples(double discard, double sample);

/* The values of a series s[0..n-1], each as the caller indexes it
 * ("s[3].T = inf is not finite"): t finite and increasing, dt finite and
 * > 0, gammadot finite and >= 0, T finite, no field infinite or above
 * SQW_SERIES_X_MAX in size (NAN is a field that does not exist).  SQW_OK
 * or SQW_EINVAL naming s[i].field. */
int sqwi_md_samples_check(const sqw_md_sample *s, size_t n, sqw_error *err);

/* A run's options o (sqw_md_run_opts_check), its first ns samples s and
 * the clock of the simulation they came from against each other: ns at
 * most the run's sample count, sample k at the run's k-th sample time
 * exactly, the values as sqwi_md_samples_check, and the clock at the last
 * sample's t (0 with none).  SQW_OK or SQW_EINVAL naming the field. */
int sqwi_md_series_check(const sqw_md_run_opts *o, const sqw_md_sample *s, size_t ns,
                         double clock, sqw_error *err);

/* md_checkpoint.c: what sqw_md_checkpoint_write checks of its path, done
 * now (a run checks it before anything is computed): path not empty, not
 * an existing file that is not a regular one, its folder taking the
 * temporary file (created and removed again).  SQW_OK or SQW_EINVAL naming
 * the file and the system's reason; SQW_ENOMEM. */
int sqwi_md_checkpoint_path_check(const char *path, sqw_error *err);

#endif
