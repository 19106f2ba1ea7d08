/* SPDX-License-Identifier: GPL-3.0-or-later */
/* paper_stress: what `sqwell md` does not print, for scripts/paper.sh:
 * the kinetic shares of the stress per window (Appendix C: P^k/P,
 * P^k_xy/P_xy, dP^k/dP, as ratios of one window's means, where md gives
 * eta_k, p_k and the totals as run means) and, with walls, the time-averaged
 * density and v_x profiles (Appendix A).  Each row is one sqw_md_sample
 * (include/sqwell_md.h), the step md itself takes.
 *
 *   paper_stress E GAMMADOT CELLS TIME WINDOW SEED BOUNDARY [NSLAB DISCARD]
 *     BOUNDARY: lees-edwards | bounce-back | printed (the last two: flat walls)
 *   stdout: one row per window of length WINDOW,
 *     "t T eta_k eta Pk_P Pkxy_Pxy dPk_dP M2"
 *     (eta_k = -P^k_xy/gammadot, the paper's eta; eta = -P_xy/gammadot with the
 *     collisional part, or the wall stress with walls; ratios of window means;
 *     M2 of the lambda-d clusters at the window end, sqw_cluster_find);
 *   with NSLAB: then "# profile" and NSLAB rows "y density vx", the mean of the
 *     instantaneous profiles at the window ends with t > DISCARD.
 * Exit 0 on success, 2 on bad input, 3 if the MD fails (message on stderr). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sqwell_md.h"

int main(int argc, char **argv) {
  if (argc != 8 && argc != 10) {
    fprintf(stderr, "usage: paper_stress E GAMMADOT CELLS TIME WINDOW SEED "
                    "lees-edwards|bounce-back|printed [NSLAB DISCARD]\n");
    return 2;
  }
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.e = atof(argv[1]);
  p.gammadot = atof(argv[2]);
  p.cells = atoi(argv[3]);
  double tend = atof(argv[4]), win = atof(argv[5]);
  p.seed = (uint64_t)strtoull(argv[6], NULL, 10);
  if (strcmp(argv[7], "lees-edwards")) {
    p.boundary = SQW_MD_WALLS;
    p.wall = strcmp(argv[7], "printed") ? SQW_MD_WALL_BOUNCE_BACK : SQW_MD_WALL_PRINTED;
  }
  int nslab = argc == 10 ? atoi(argv[8]) : 0;
  double discard = argc == 10 ? atof(argv[9]) : 0;
  if (!(win > 0) || !(tend >= win) || nslab < 0 || nslab > 1000) {
    fprintf(stderr, "paper_stress: need 0 < WINDOW <= TIME and 0 <= NSLAB <= 1000\n");
    return 2;
  }
  sqw_error err;
  sqw_md *md = NULL;
  int st = sqw_md_new(&p, &md, &err);
  if (st) {
    fprintf(stderr, "paper_stress: %s\n", err.message);
    return st == SQW_EINVAL ? 2 : 3;
  }
  double *rho = calloc((size_t)nslab + 1, sizeof *rho), *vx = calloc((size_t)nslab + 1, sizeof *vx);
  double *rs = calloc((size_t)nslab + 1, sizeof *rs), *vs = calloc((size_t)nslab + 1, sizeof *vs);
  double *vn = calloc((size_t)nslab + 1, sizeof *vn);
  sqw_md_info f;
  sqw_md_info_get(md, &f, NULL);
  size_t nprof = 0;
  if (!rho || !vx || !rs || !vs || !vn) st = SQW_ENOMEM, snprintf(err.message, sizeof err.message, "out of memory");
  for (double t = win; !st && t <= tend + 1e-9 * tend; t += win) {
    /* the library's sampling step: window, reset, clusters (lambda) */
    sqw_md_sample s;
    if ((st = sqw_md_sample_next(md, &p, t, 1, NULL, &s, &err))) break;
    printf("%.6g %.8g %.8g %.8g %.8g %.8g %.8g %.8g\n", t, s.T, s.eta_k, s.eta, s.Pk_ratio,
           s.Pk_xy / s.Pxy, s.dT_k / s.dT, s.M2);
    fflush(stdout); /* a run stopped by a CPU limit keeps its rows */
    if (nslab && t > discard) {
      if ((st = sqw_md_profile_get(md, nslab, rho, vx, &err))) break;
      for (int k = 0; k < nslab; k++) {
        rs[k] += rho[k];
        if (isfinite(vx[k])) vs[k] += vx[k], vn[k] += 1;
      }
      nprof++;
    }
  }
  if (!st && nslab) {
    printf("# profile\n");
    for (int s = 0; s < nslab; s++)
      printf("%.6g %.8g %.8g\n", (s + 0.5) * f.L / nslab - f.L / 2,
             nprof ? rs[s] / (double)nprof : NAN, vn[s] > 0 ? vs[s] / vn[s] : NAN);
  }
  if (st) fprintf(stderr, "paper_stress: %s\n", err.message);
  free(rho), free(vx), free(rs), free(vs), free(vn);
  sqw_md_free(md);
  return st ? 3 : 0;
}
