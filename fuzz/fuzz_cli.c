/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fuzz_cli.c - libFuzzer harness of the sqwell command line.
 *
 * The input is split at NUL and newline bytes into at most 15 arguments
 * and handed to the tool (sqwell_main).  Two NUL bytes in a row end the
 * arguments: what follows is a snapshot file, which the value "@" of
 * --snapshot names (`clusters --snapshot @`: the reader of
 * docs/clusters.md on fuzzed text; any other --snapshot is refused).  Any crash, sanitizer report or
 * leak is a finding; so is an exit status outside 0..3, and so is a slow
 * input (libFuzzer's -timeout).
 *
 * The work per input is capped so that the harness runs thousands of
 * inputs a second: models come from a fixed pool built once (building the
 * fast path's tables is most of a run's cost); other parameters are still
 * parsed and checked (sqw_params_check), then refused as "not in the
 * pool", exit 1.  --points and --time (and their deprecated spellings
 * --n and --tmax) above small caps are refused the same way, after the
 * parsing, and so are md runs without small --cells, --time, --T0 and
 * --gammadot (or with a small --sample: its samples would be many), md
 * snapshot and ck files, and maps of more than one lambda.  Commands that need
 * no model (version, clusters) or one without tables (bagnold) run on
 * whatever the tool makes, which costs microseconds. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

#define CAP_N 64
#define CAP_POINTS 64
#define CAP_TIME 10.0
#define CAP_CELLS 3.0 /* md: N = 4 cells^3 */
#define CAP_MD_TIME 1.0
#define CAP_MD_T0 10.0 /* with the shear rate, bounds the collisions a time unit */
#define CAP_MD_GAMMADOT 0.1
#define MIN_MD_SAMPLE 0.01
#define ARGS_MAX 512
#define FILE_MAX 8192

/* e, lambda, phi of the pool: the paper's, the elastic limit, strong
 * dissipation, a narrow and a wide well, a dense gas */
static const double pool_params[][3] = {
    {0.99, 1.5, 0.01}, {1, 1.5, 0.01}, {0.5, 1.5, 0.01},
    {0.99, 1.05, 0.01}, {0.99, 5, 0.01}, {0.99, 1.5, 0.49}};
#define NPOOL (sizeof pool_params / sizeof pool_params[0])
static sqw_model *pool[NPOOL][2]; /* [i][nu12], built on first use */
static int over_cap;              /* this input asks for more work than the caps */

static int pool_create(const sqw_params *p, sqw_model **out, sqw_error *err) {
  int st = sqw_params_check(p, err);
  if (st) return st;
  if (!over_cap && p->method == SQW_METHOD_FAST)
    for (size_t i = 0; i < NPOOL; i++) {
      if (p->e != pool_params[i][0] || p->lambda != pool_params[i][1] ||
          p->phi != pool_params[i][2])
        continue;
      sqw_model **slot = &pool[i][p->nu12 == SQW_NU12_DERIVED];
      if (!*slot && (st = sqw_model_new(p, slot, err))) return st;
      *out = *slot;
      return SQW_OK;
    }
  if (err) snprintf(err->message, sizeof err->message, "fuzz: not in the model pool");
  return SQW_ENOSOL;
}
static void pool_release(sqw_model *m) { (void)m; /* kept for the next input */ }

/* the caps, for every command (md, map and clusters make no pooled model) */
static int pool_admit(const char *command, sqw_error *err) {
  (void)command;
  if (!over_cap) return SQW_OK;
  if (err) snprintf(err->message, sizeof err->message, "fuzz: over the work caps");
  return SQW_ENOSOL;
}

static const cli_models pooled = {.create = pool_create, .release = pool_release, .admit = pool_admit};

static void remove_snapshot(void);

/* The value of option `name` in argv ("--name v" or "--name=v"), or NULL. */
static const char *value_of(int argc, char **argv, const char *name) {
  size_t l = strlen(name);
  for (int i = 1; i < argc; i++)
    if (strncmp(argv[i], name, l) == 0) {
      if (argv[i][l] == '=') return argv[i] + l + 1;
      if (argv[i][l] == '\0' && i + 1 < argc) return argv[i + 1];
    }
  return NULL;
}

static int above(int argc, char **argv, const char *name, double cap) {
  const char *v = value_of(argc, argv, name);
  double x;
  return v && parse_double(v, &x) == PARSE_OK && !(x <= cap);
}

/* option `name` missing, or given above cap */
static int not_below(int argc, char **argv, const char *name, double cap) {
  return !value_of(argc, argv, name) || above(argc, argv, name, cap);
}

static int below(int argc, char **argv, const char *name, double min) {
  const char *v = value_of(argc, argv, name);
  double x;
  return v && parse_double(v, &x) == PARSE_OK && !(x >= min);
}

static int has_word(int argc, char **argv, const char *w) {
  for (int i = 1; i < argc; i++)
    if (strcmp(argv[i], w) == 0) return 1;
  return 0;
}

/* md and map: the work grows with N, the run time, the speeds, the
 * samples and the lambdas; files: only the fuzzed snapshot "@" */
static int md_map_over_cap(int argc, char **argv, const char *snapshot) {
  const char *snap = value_of(argc, argv, "--snapshot");
  if ((snap && (strcmp(snap, "@") || !snapshot || has_word(argc, argv, "md"))) ||
      value_of(argc, argv, "--snapshot-every") || value_of(argc, argv, "--ck"))
    return 1;
  if (has_word(argc, argv, "md") &&
      (not_below(argc, argv, "--cells", CAP_CELLS) || not_below(argc, argv, "--time", CAP_MD_TIME) ||
       not_below(argc, argv, "--T0", CAP_MD_T0) || not_below(argc, argv, "--gammadot", CAP_MD_GAMMADOT) ||
       below(argc, argv, "--sample", MIN_MD_SAMPLE)))
    return 1;
  const char *l = value_of(argc, argv, "--lambda-list");
  return has_word(argc, argv, "map") && (!l || strchr(l, ','));
}

static void remove_snapshot(void) {
  char path[64];
  snprintf(path, sizeof path, "/tmp/sqwell-fuzz-%ld.xyz", (long)getpid());
  remove(path);
}

/* The snapshot file of this process (created once), holding the input's
 * file part; NULL when it cannot be made. */
static const char *snapshot_file(const uint8_t *text, size_t n) {
  static char path[64];
  if (!path[0]) {
    snprintf(path, sizeof path, "/tmp/sqwell-fuzz-%ld.xyz", (long)getpid());
    atexit(remove_snapshot);
  }
  FILE *fp = fopen(path, "wb");
  if (!fp) return NULL;
  int ok = fwrite(text, 1, n, fp) == n;
  if (fclose(fp) != 0 || !ok) return NULL;
  return path;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  static int ready;
  if (!ready) { /* the tool's output goes nowhere, but its writes succeed */
    if (!freopen("/dev/null", "w", stdout)) abort();
    ready = 1;
  }
  /* the arguments, up to two NULs in a row; the file part after them */
  size_t nargs = size;
  for (size_t i = 0; i + 1 < size; i++)
    if (!data[i] && !data[i + 1]) {
      nargs = i;
      break;
    }
  const uint8_t *file = nargs < size ? data + nargs + 2 : NULL;
  size_t nfile = file ? size - nargs - 2 : 0;
  if (nargs > ARGS_MAX || nfile > FILE_MAX) return 0;
  char buf[ARGS_MAX + 8];
  memcpy(buf, data, nargs);
  buf[nargs] = '\0';
  char *argv[17] = {"sqwell"};
  int argc = 1;
  char *p = buf, *end = buf + nargs;
  while (p < end && argc < 16) {
    argv[argc++] = p;
    while (p < end && *p && *p != '\n') p++;
    *p++ = '\0';
  }
  argv[argc] = NULL;
  const char *snap = file ? snapshot_file(file, nfile) : NULL;
  over_cap = above(argc, argv, "--n", CAP_N) || above(argc, argv, "--points", CAP_POINTS) ||
             above(argc, argv, "--tmax", CAP_TIME) || above(argc, argv, "--time", CAP_TIME) ||
             md_map_over_cap(argc, argv, snap);
  /* "@" names the snapshot (after the caps, which read the arguments) */
  for (int i = 1; snap && i + 1 < argc; i++)
    if (strcmp(argv[i], "--snapshot") == 0 && strcmp(argv[i + 1], "@") == 0)
      argv[i + 1] = (char *)snap;
  clearerr(stdout);
  int rc = sqwell_main(argc, argv, &pooled);
  if (rc < 0 || rc > 3) abort();
  return 0;
}
