/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bench.c - plain adaptive 2D path against the fast (tabulated) path on
 * the same work, in one run: `make bench`.  Not a test: it reports.
 *
 * Every fast-path figure includes the model creation it needs (the
 * tables are built in sqw_model_new); times are medians over repeats,
 * since these machines are shared and noisy; ratios are what to read.
 * Times are process CPU time, which another tenant's load disturbs less
 * than wall time; the whole-process row is the child's CPU time
 * (getrusage).  Then: a stability diagram with shared tables against
 * independent models, one temperature against the exp/pow it cannot
 * avoid, and `sqwell flow --points 1000` as a whole process (argv[1], default
 * build/sqwell). */
#include <math.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <fcntl.h>

#include "internal.h"

#define NFLOW 1000

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double median(double *v, int n) {
  qsort(v, (size_t)n, sizeof *v, cmp);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static double rel(double a, double b) { return fabs(a - b) / fmax(fabs(b), 1e-300); }

static sqw_model *make(sqw_method method) {
  sqw_params p;
  sqw_params_default(&p);
  p.method = method;
  sqw_model *m = NULL;
  if (sqw_model_new(&p, &m, NULL) != SQW_OK) {
    fprintf(stderr, "bench: cannot create the model\n");
    exit(1);
  }
  return m;
}

/* One operation's work on a model; fills a result vector for the
 * deviation and counts integrand evaluations. */
typedef struct op {
  const char *name;
  int plain_reps;
  double target; /* required ratio plain/fast, 0 if none */
  int (*run)(const sqw_model *m, double *res, int *nres, long *nevals);
} op;

static double flow_T[NFLOW];

static int op_rates(const sqw_model *m, double *res, int *nres, long *nevals) {
  sqw_rates r;
  int st = sqwi_rates_n(m, 0.91, 2, &r, nevals);
  memcpy(res, &r, sizeof r);
  *nres = 6;
  return st;
}

static int op_flow(const sqw_model *m, double *res, int *nres, long *nevals) {
  for (int i = 0; i < NFLOW; i++) {
    sqw_steady s;
    int st = sqwi_steady_n(m, flow_T[i], &s, nevals);
    if (st) return st;
    res[2 * i] = s.gammadot;
    res[2 * i + 1] = s.eta;
  }
  *nres = 2 * NFLOW;
  return SQW_OK;
}

static int op_critical(const sqw_model *m, double *res, int *nres, long *nevals) {
  sqw_critical c;
  int st = sqwi_critical_n(m, &c, nevals);
  double v[] = {c.T_c, c.gammadot_c, c.eta_c, c.C1, c.C2, c.T_lb, c.T_nu0};
  memcpy(res, v, sizeof v);
  *nres = 7;
  return st;
}

static int op_stability(const sqw_model *m, double *res, int *nres, long *nevals) {
  for (int i = 0; i < NFLOW; i++) {
    sqw_rates r;
    sqw_steady s;
    sqw_stability stab;
    int st = sqwi_rates_n(m, flow_T[i], 1, &r, nevals);
    if (st || (st = sqwi_state_from_rates(m, flow_T[i], &r, &s))) return st;
    sqwi_stability_from(&s, &r, SQW_MATRIX_FIXED_SHEAR, &stab);
    /* the leading eigenvalue, the one that decides stability, and the
     * largest modulus, its scale */
    res[2 * i] = stab.eig[0].re;
    res[2 * i + 1] = fabs(stab.eig[2].re);
  }
  *nres = 2 * NFLOW;
  return SQW_OK;
}

static int op_create(const sqw_model *m, double *res, int *nres, long *nevals) {
  (void)m;
  (void)nevals;
  res[0] = 0;
  *nres = 0;
  return SQW_OK;
}

/* The 30 x 4 stability diagram: e log-spaced in 1 - e, the figure's
 * lambdas; shared = one sqw_tables per lambda. */
#define DIAG_NE 30
#define DIAG_NL 4
static double diagram(int shared, double *res) {
  const double lambdas[DIAG_NL] = {1.2, 1.5, 2, 3};
  double t0 = now();
  for (int j = 0; j < DIAG_NL; j++) {
    sqw_tables *t = NULL;
    if (shared && sqw_tables_new(lambdas[j], &t, NULL)) exit(1);
    for (int i = 0; i < DIAG_NE; i++) {
      sqw_params p;
      sqw_params_default(&p);
      p.e = 1 - pow(10, -0.5 - i * 3.0 / (DIAG_NE - 1));
      p.lambda = lambdas[j];
      sqw_model *m = NULL;
      sqw_critical c;
      int st = shared ? sqw_model_new_with_tables(&p, t, &m, NULL) : sqw_model_new(&p, &m, NULL);
      if (st == SQW_OK) st = sqw_critical_find(m, &c, NULL);
      res[2 * (j * DIAG_NE + i)] = st ? NAN : c.T_c;
      res[2 * (j * DIAG_NE + i) + 1] = st ? NAN : c.gammadot_c;
      sqw_model_free(m);
    }
    sqw_tables_free(t);
  }
  return now() - t0;
}

/* CPU time (user + system) of one run of argv, output to /dev/null; -1
 * if it cannot run or fails. */
extern char **environ;
static double child_cpu(char *const argv[]) {
  struct rusage r0, r1;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  getrusage(RUSAGE_CHILDREN, &r0);
  pid_t pid;
  int status = 0, ok = posix_spawn(&pid, argv[0], &fa, NULL, argv, environ) == 0 &&
                       waitpid(pid, &status, 0) == pid && WIFEXITED(status) &&
                       WEXITSTATUS(status) == 0;
  posix_spawn_file_actions_destroy(&fa);
  getrusage(RUSAGE_CHILDREN, &r1);
  if (!ok) return -1;
  double u = (r1.ru_utime.tv_sec - r0.ru_utime.tv_sec) + 1e-6 * (r1.ru_utime.tv_usec - r0.ru_utime.tv_usec);
  double k = (r1.ru_stime.tv_sec - r0.ru_stime.tv_sec) + 1e-6 * (r1.ru_stime.tv_usec - r0.ru_stime.tv_usec);
  return u + k;
}

static double child_median(char *const argv[], int reps) {
  double t[16];
  for (int r = 0; r < reps; r++)
    if ((t[r] = child_cpu(argv)) < 0) return -1;
  return median(t, reps);
}

int main(int argc, char **argv) {
  const char *cli = argc > 1 ? argv[1] : "build/sqwell";
  /* the flow-curve temperatures: 1000 log-spaced over [1.01 T_lb, 100] */
  sqw_model *fm = make(SQW_METHOD_FAST);
  sqw_critical crit;
  if (sqwi_critical_n(fm, &crit, NULL)) return 1;
  sqw_model_free(fm);
  for (int i = 0; i < NFLOW; i++)
    flow_T[i] = 1.01 * crit.T_lb * pow(100 / (1.01 * crit.T_lb), i / (NFLOW - 1.0));

  const op ops[] = {
      {"rates + d1 + d2 at one T", 11, 0, op_rates},
      {"flow curve, 1000 T", 3, 300, op_flow},
      {"critical point", 5, 0, op_critical}, /* plain scans with a fast twin (folds.c) */
      {"stability, 1000 T", 3, 0, op_stability},
      {"model creation", 11, 0, op_create},
  };
  const int nops = (int)(sizeof ops / sizeof ops[0]);
  const int fast_reps = 9;
  static double res_p[2 * NFLOW], res_f[2 * NFLOW];
  double plain_rates_median = 0, creation_median = 0;
  int all_met = 1;

  printf("libsqwell %s bench: e = 0.99, lambda = 1.5, phi = 0.01; medians of repeats\n", sqw_version());
  printf("fast-path times include the model creation they need; CPU time\n\n");
  printf("%-26s %12s %12s %9s %13s %11s %10s %s\n", "operation", "plain", "fast",
         "ratio", "evals plain", "evals fast", "max dev", "target");
  for (int o = 0; o < nops; o++) {
    const op *op = &ops[o];
    double tp[16], tf[16];
    long np = 0, nf = 0;
    int nres = 0;
    sqw_model *pm = make(SQW_METHOD_PLAIN);
    for (int r = 0; r < op->plain_reps; r++) {
      long n = 0;
      double t0 = now();
      if (op->run(pm, res_p, &nres, &n)) return 1;
      tp[r] = now() - t0;
      np = n;
    }
    sqw_model_free(pm);
    if (op->run == op_create) { /* plain creation: the model struct only */
      for (int r = 0; r < op->plain_reps; r++) {
        double t0 = now();
        sqw_model *m = make(SQW_METHOD_PLAIN);
        tp[r] = now() - t0;
        sqw_model_free(m);
      }
    }
    for (int r = 0; r < fast_reps; r++) {
      long n = 0;
      double t0 = now();
      sqw_model *m = make(SQW_METHOD_FAST);
      n += sqwi_fast_build_evals(m->fast);
      if (op->run(m, res_f, &nres, &n)) return 1;
      tf[r] = now() - t0;
      nf = n;
      sqw_model_free(m);
    }
    double dev = 0;
    for (int i = 0; i < nres; i++) {
      /* eigenvalues relative to the largest one at the same T: the
       * leading one crosses zero at T_c */
      double d = op->run == op_stability
                     ? fabs(res_f[i] - res_p[i]) / res_p[i | 1]
                     : rel(res_f[i], res_p[i]);
      if (d > dev) dev = d;
    }
    double mp = median(tp, op->plain_reps), mf = median(tf, fast_reps);
    if (op->run == op_rates) plain_rates_median = mp;
    if (op->run == op_create) creation_median = mf;
    char target[64] = "";
    if (op->target > 0) {
      int met = mp / mf >= op->target;
      all_met &= met;
      snprintf(target, sizeof target, ">= %gx: %s", op->target, met ? "met" : "MISSED");
    }
    if (op->run == op_create) {
      int met = creation_median <= 3 * plain_rates_median;
      all_met &= met;
      snprintf(target, sizeof target, "<= 3 plain rates: %.2f, %s",
               creation_median / plain_rates_median, met ? "met" : "MISSED");
    }
    printf("%-26s %10.3f ms %10.3f ms %9.1f %13ld %11ld %10.1e %s\n", op->name, 1e3 * mp,
           1e3 * mf, mp / mf, np, nf, dev, target);
  }

  /* the stability diagram: 120 models on 4 shared tables against 120
   * models with their own */
  {
    static double ro[2 * DIAG_NE * DIAG_NL], rs[2 * DIAG_NE * DIAG_NL];
    double to[3], ts[3];
    for (int r = 0; r < 3; r++) {
      to[r] = diagram(0, ro);
      ts[r] = diagram(1, rs);
    }
    double mo = median(to, 3), ms = median(ts, 3), dev = 0;
    for (int i = 0; i < 2 * DIAG_NE * DIAG_NL; i++)
      if (!(ro[i] == rs[i]) && !(isnan(ro[i]) && isnan(rs[i]))) dev = fmax(dev, rel(rs[i], ro[i]));
    printf("%-26s %10.3f ms %10.3f ms %9.1f %13s %11s %10.1e %s\n", "diagram 30x4: own/shared", 1e3 * mo,
           1e3 * ms, mo / ms, "120 builds", "4 builds", dev, "(identical results: dev 0)");
  }

  /* what one temperature costs on the fast path, and the exponentials */
  sqw_model *m = make(SQW_METHOD_FAST);
  const int N = 400000;
  double t0 = now(), sink = 0;
  for (int i = 0; i < N; i++) {
    sqw_rates r;
    sqwi_rates_n(m, flow_T[i % NFLOW], 1, &r, NULL);
    sink += r.nu.value;
  }
  double per_T = (now() - t0) / N;
  t0 = now();
  for (int i = 0; i < N; i++) sink += exp(-flow_T[i % NFLOW] * 1.7);
  double per_exp = (now() - t0) / N;
  t0 = now();
  for (int i = 0; i < N; i++) sink += pow(flow_T[i % NFLOW], -3.5);
  double per_pow = (now() - t0) / N;
  sqw_model_free(m);
  double floor_T = per_exp + 3 * per_pow;
  int T_met = per_T <= 3 * floor_T;
  all_met &= T_met;
  printf("\none T, fast (nu, zeta, first derivatives): %.0f ns; one exp(): %.0f ns, one pow(): %.0f ns%s\n",
         1e9 * per_T, 1e9 * per_exp, 1e9 * per_pow, sink == 0 ? " " : "");
  printf("  unavoidable per T: exp(-c_lambda^2/2T) of the zeta1 closed form, pow(T, -7/2), pow(T, -5/2)\n"
         "  and log10(T) for the table lookup: about %.0f ns; one T costs %.1fx that (<= 3x: %s)\n",
         1e9 * floor_T, per_T / floor_T, T_met ? "met" : "MISSED");
  int create_met = creation_median <= 3e-3;
  all_met &= create_met;
  printf("model creation (one lambda): %.2f ms (<= 3 ms: %s)\n", 1e3 * creation_median,
         create_met ? "met" : "MISSED");

  /* the whole process of a 1000-point flow curve, and of doing nothing */
  char Tmin[32];
  snprintf(Tmin, sizeof Tmin, "%.17g", flow_T[0]);
  char *flow_argv[] = {(char *)cli, "flow", "--Tmin", Tmin, "--Tmax", "100", "--points", "1000", NULL};
  char *version_argv[] = {(char *)cli, "version", NULL};
  double tflow = child_median(flow_argv, 9), tver = child_median(version_argv, 9);
  if (tflow < 0 || tver < 0) {
    printf("whole process: %s did not run (make cli)\n", cli);
    all_met = 0;
  } else {
    int met = tflow <= 10e-3;
    all_met &= met;
    printf("whole process, CPU: sqwell flow --Tmin %.4g --Tmax 100 --points 1000: %.2f ms (<= 10 ms: %s);"
           " sqwell version: %.2f ms\n",
           flow_T[0], 1e3 * tflow, met ? "met" : "MISSED", 1e3 * tver);
  }
  printf("\n%s\n", all_met ? "all targets met" : "SOME TARGETS MISSED");
  return 0;
}
