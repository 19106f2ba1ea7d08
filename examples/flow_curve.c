/* SPDX-License-Identifier: GPL-3.0-or-later */
/* flow_curve.c - a downstream program: links libsqwell through pkg-config
 * only, and prints the critical point and the flow curve of the paper's
 * parameters as CSV.
 *
 *   cc flow_curve.c $(pkg-config --cflags --libs sqwell)
 */
#include <math.h>
#include <stdio.h>

#include <sqwell.h>

int main(void) {
  sqw_params p;
  sqw_params_default(&p);
  sqw_model *m;
  sqw_error err;
  if (sqw_model_new(&p, &m, &err)) {
    fprintf(stderr, "flow_curve: %s\n", err.message);
    return 1;
  }
  sqw_critical c;
  if (sqw_critical_find(m, &c, &err)) {
    fprintf(stderr, "flow_curve: %s\n", err.message);
    sqw_model_free(m);
    return 1;
  }
  printf("# libsqwell %s: e = %g, lambda = %g, phi = %g\n", sqw_version(), p.e, p.lambda, p.phi);
  printf("# T_c = %.17g gammadot_c = %.17g T_lb = %.17g\n", c.T_c, c.gammadot_c, c.T_lb);
  printf("T,gammadot,eta,branch,stable\n");
  enum { N = 25 };
  double T[N];
  sqw_steady s[N];
  int ps[N];
  for (int i = 0; i < N; i++) T[i] = 1.02 * c.T_lb * pow(1000 / (1.02 * c.T_lb), i / (N - 1.0));
  if (sqw_flow_curve_eval(m, T, N, s, ps, &err)) {
    fprintf(stderr, "flow_curve: %s\n", err.message);
    sqw_model_free(m);
    return 1;
  }
  for (int i = 0; i < N; i++)
    if (ps[i] == SQW_OK)
      printf("%.17g,%.17g,%.17g,%s,%d\n", s[i].T, s[i].gammadot, s[i].eta,
             s[i].branch == SQW_BRANCH_UPPER ? "upper" : "lower", s[i].stable);
  sqw_model_free(m);
  /* a failed write (a full disk) is a failure: ferror, since the C library
   * may drop its buffer after the failure and let fflush succeed */
  if (fflush(stdout) != 0 || ferror(stdout)) {
    fprintf(stderr, "flow_curve: cannot write the output\n");
    return 1;
  }
  return 0;
}
