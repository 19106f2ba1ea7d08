/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * sqwell_cluster.h - cluster analysis of particle configurations
 *
 * Clusters in the sense of docs/simulation.md section 5: two particles belong
 * to one cluster when their centres are closer than a cutoff (the paper:
 * lambda d), with periodic, Lees-Edwards or wall boundaries; clusters are
 * the connected components.  The conventions of sqwell.h hold here too:
 * a status from every function that can fail, outputs written only on
 * success, `sqw_error *err` last (may be NULL), no global state; and its
 * ABI policy: the fit structs end with `double reserved[SQW_RESERVED]`,
 * zero on output, required zero on input (a designated `= {.t_c = ...}`
 * initialiser does it); sqw_cluster_box and sqw_cluster_stats are frozen,
 * like sqwell.h's small structs (callers initialise them positionally).
 *
 * The docs cited here (docs/physics.md, docs/simulation.md) are installed
 * in share/doc/libsqwell under the prefix.
 */
#ifndef SQWELL_CLUSTER_H
#define SQWELL_CLUSTER_H

#include <stddef.h>

#include "sqwell.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Largest box side that sqw_cluster_find accepts (keeps every image shift
 * finite). */
#define SQW_CLUSTER_L_MAX 1e100

/* The simulation box. */
typedef struct sqw_cluster_box {
  double L[3];      /* box sides Lx, Ly, Lz, each > 0                                  */
  double shift;     /* Lees-Edwards: x-offset D(t) of the image box above in y, any real
                       (reduced mod Lx internally); 0 for plain periodic                */
  int periodic_y;   /* 1: periodic / Lees-Edwards in y; 0: walls in y (no wrap in y)    */
} sqw_cluster_box;

/* Summary of one configuration. */
typedef struct sqw_cluster_stats {
  size_t n;           /* particles                                                     */
  size_t n_clusters;  /* connected components                                          */
  size_t largest;     /* size of the largest cluster                                   */
  double M2;          /* sum_k k^2 c_k, c_k = n_k/N  (= sum over clusters s^2 / N)     */
} sqw_cluster_stats;

/* Clusters = connected components of "|r_i - r_j| < cutoff" (minimum image; across y the
 * Lees-Edwards rule of docs/simulation.md s.3: if dy > Ly/2 then dy -= Ly, dx -= shift; if
 * dy < -Ly/2 then dy += Ly, dx += shift; then wrap x and z). pos: 3n doubles x,y,z interleaved,
 * any coordinates (wrapped into the box internally). labels (n entries, may be NULL): cluster
 * index 0..n_clusters-1, numbered in order of each cluster's lowest particle index. size_hist
 * (n+1 entries, may be NULL): size_hist[k] = number of clusters of size k. Cost O(n) with a cell
 * list, memory O(n) (a hashed list when the box holds far more cells than points); allocates its
 * own workspace (SQW_ENOMEM on failure). Needs cutoff > 0 and
 * cutoff < min(L)/2. Thread-safe, no global state.
 *
 * Details of this implementation:
 *  - The comparison is strict: a pair exactly at the cutoff is not joined.
 *    It is made in units scaled by a power of two, so that a cutoff whose
 *    square would underflow (any cutoff > 0 is accepted) keeps its pairs.
 *  - Coincident points join at once; the cells are narrower than
 *    cutoff/sqrt(3), so a cell's points join without pair tests; two
 *    neighbouring cells are tested pair by pair only while not yet joined
 *    and not kept apart by their bounding boxes, and the first touching
 *    pair ends the test.  What remains quadratic: two neighbouring cells
 *    of m points each whose pairs all lie just beyond the cutoff (m^2
 *    tests; no exact method is known to be linear there), and a side of
 *    more than 2^30 cell widths (cutoff below ~1e-9 of the box, or of the
 *    y range with walls), where cells are wider and their points are
 *    tested pair by pair.
 *  - With walls (periodic_y = 0) y is used as given, whatever its range;
 *    box->shift is then ignored (but must still be finite).
 *  - n = 0 is valid (pos may then be NULL): SQW_OK with n = n_clusters =
 *    largest = 0, M2 = 0 (the empty sum) and size_hist[0] = 0.
 *  - out must not be NULL.  Since cluster sizes add up to n, M1 = sum k c_k
 *    = 1 exactly for n > 0.
 *  - SQW_EINVAL, naming the parameter, for: pos NULL with n > 0, a
 *    non-finite coordinate (its index in pos), with periodic_y = 1 a y
 *    farther than 2^50 Ly from 0 (the image would need more digits than
 *    a double has), box or out NULL, L[i] not in (0, SQW_CLUSTER_L_MAX],
 *    a non-finite shift, periodic_y not 0 or 1, cutoff not in
 *    (0, min(L)/2). */
SQW_API int sqw_cluster_find(const double *pos, size_t n, const sqw_cluster_box *box,
                         double cutoff, size_t *labels, size_t *size_hist,
                         sqw_cluster_stats *out, sqw_error *err);

/* ------------------------------------------------------------------ */
/* Smoluchowski coagulation with the product kernel (docs/physics.md s.10)  */
/* ------------------------------------------------------------------ */

/* The equation as the paper prints it,
 *   dc_k/dt = (1/2) sum_{i+j=k} K_ij c_i c_j - c_k sum_j K_kj c_j,
 * with K_ij = K0 i j, gives dM2/dt = K0 M2^2.  The paper's
 * M2(0)/(1 - 2 M2(0) K0 t) is this law for the kernel 2 K0 i j: to use
 * the paper's K0, pass 2 K0 here.  (Dropping only the 1/2 of the gain term
 * instead would break the conservation of mass, sum k c_k.)
 *
 * From a monodisperse start, c_1(0) = 1, the exact solution up to the gel
 * time t_g = 1/K0 is the Borel distribution
 *   c_k(t) = k^(k-3) (K0 t)^(k-1) exp(-k K0 t) / (k-1)!,
 * with M1 = 1 and M2 = 1/(1 - K0 t); at t_g, c_k ~ k^(-5/2)/sqrt(2 pi).
 * Writes ck[0] = 0 and ck[k] = c_k(t) for 1 <= k <= kmax (kmax + 1
 * entries), computed in logarithms (lgamma), so that it is accurate to a
 * few 1e-9 relative even at k = 1e6; values below ~1e-308 underflow to 0.
 * Needs K0 > 0 and t >= 0 finite, kmax >= 1.  Past the gel time (K0 t > 1)
 * the pre-gel solution does not apply: SQW_ERANGE; t = t_g is allowed. */
SQW_API int sqw_smol_product_ck(double K0, double t, size_t kmax, double *ck,
                                sqw_error *err);

/* M2(t) = M2_0 / (1 - K0 M2_0 t) of the printed equation from any start
 * with M1 = 1 and M2(0) = M2_0 >= 1 (the monodisperse start: M2_0 = 1).
 * Needs K0 > 0, t >= 0 finite; at or past the gel time t_g = 1/(K0 M2_0)
 * M2 is infinite: SQW_ERANGE, and so before it where M2 is past the
 * largest double, and when t_g itself is not a positive finite number
 * (K0 M2_0 below DBL_MIN or above DBL_MAX).  *t_gel (may be NULL)
 * receives t_g. */
SQW_API int sqw_smol_product_M2(double K0, double M2_0, double t, double *M2,
                                double *t_gel, sqw_error *err);

/* ------------------------------------------------------------------ */
/* Fits to measured cluster statistics                                 */
/* ------------------------------------------------------------------ */

/* Which points of a time series a fit of 1/M2 uses, and how. */
typedef struct sqw_fit_m2_opts {
  double t_c;          /* origin of the time axis of the fit (the paper: 180) */
  double t_lo, t_hi;   /* window: the points with t_lo <= t <= t_hi           */
  int fix_alpha1;      /* 1: alpha1 held at alpha1_value, only alpha2 fitted  */
  double alpha1_value; /* e.g. 1 = 1/M2(0) for 1/M2 = 1 - K0 t, t_c = 0        */
  double reserved[SQW_RESERVED]; /* must be 0 */
} sqw_fit_m2_opts;

typedef struct sqw_fit_m2_result {
  double alpha1, alpha2;         /* 1/M2 = alpha1 - alpha2 (t - t_c)             */
  double alpha1_err, alpha2_err; /* standard errors (alpha1_err = 0 when fixed)  */
  double cov;                    /* covariance of alpha1 and alpha2              */
  double K0;                     /* = alpha2: the printed kernel's K0 (the
                                    paper's K0 is alpha2/2); M2(t_c) = 1/alpha1  */
  double rms;                    /* root-mean-square residual of 1/M2           */
  size_t n_used;                 /* points in the window                         */
  double reserved[SQW_RESERVED]; /* 0 */
} sqw_fit_m2_result;

/* Least squares of 1/M2 = alpha1 - alpha2 (t - t_c) over the points of the
 * window, unweighted (1/M2 is roughly equally noisy along a run), with
 * standard errors from the scatter: s^2 = RSS/(n_used - p), p the number
 * of fitted parameters.  The points of a time series are correlated, so
 * these errors are a lower bound; compare runs (seeds) for the real one.
 * t and M2: n values; every t must be finite; in the window |t - t_c|
 * <= 1e100 and 1e-100 <= M2 <= 1e100 (and |alpha1_value| <= 1e100), so
 * that the sums of squares cannot overflow (SQW_EINVAL otherwise; a fit
 * any of whose outputs still overflows is SQW_ERANGE, the message naming
 * that output and *out left as it was: success comes with finite numbers).
 * Needs n_used >= p + 1 (3 or 2) points with distinct t. */
SQW_API int sqw_fit_m2(const double *t, const double *M2, size_t n,
                       const sqw_fit_m2_opts *opts, sqw_fit_m2_result *out,
                       sqw_error *err);

typedef struct sqw_fit_powerlaw_result {
  double beta, beta_err;   /* counts_k = exp(ln_amp) k^(-beta)                  */
  double ln_amp, ln_amp_err;
  double cov;              /* covariance of ln_amp and beta                     */
  double chi2_dof;         /* chi^2 (least squares) or deviance (ML) per dof     */
  size_t n_used;           /* bins of [kmin, kmax] in the fit                    */
  size_t n_skipped;        /* empty bins of [kmin, kmax] left out (ML: none)     */
  double reserved[SQW_RESERVED]; /* 0 */
} sqw_fit_powerlaw_result;

/* Power law counts_k ~ k^(-beta) over kmin <= k <= kmax by Poisson
 * maximum likelihood: the counts n_k (clusters of size k, summed over the
 * snapshots; counts[0] unused, len entries) are Poisson with mean A
 * k^(-beta), empty bins included (they say the tail is thin).  The
 * maximum over A and beta: A = N / sum k^(-beta) (N = sum n_k), and beta
 * where the model's mean of ln k equals the data's.  beta_err, ln_amp_err
 * and cov (of ln_amp and beta) from the observed Fisher information:
 * var(beta) = 1 / (N var_beta(ln k)).  chi2_dof is the Poisson deviance
 * per degree of freedom (bins - 2), about 1 for Poisson counts that are
 * not small; well above 1, the counts scatter more than Poisson
 * (correlated snapshots) and sqrt(chi2_dof) beta_err is the honest error.
 * n_used = kmax - kmin + 1 (every bin), n_skipped = 0.  Unbiased to
 * well below its error at n_1 = 300 (docs/clusters.md).  Needs counts
 * finite and >= 0, 1 <= kmin, kmin + 2 <= kmax < len, and at least 2
 * non-empty bins; SQW_ENOCONV if the counts leave no finite maximum,
 * SQW_ERANGE (naming the output) if a result overflows, e.g. a deviance
 * past DBL_MAX: success comes with finite numbers. */
SQW_API int sqw_fit_powerlaw_ml(const double *counts, size_t len, size_t kmin,
                                size_t kmax, sqw_fit_powerlaw_result *out, sqw_error *err);

/* The older estimator, kept for comparison with published log-log fits:
 * weighted least squares of ln counts_k against ln k, w_k = n_k (var(ln
 * n_k) = 1/n_k for Poisson counts), empty bins skipped (counted in
 * n_skipped).  Biased where bins hold a handful of counts: ln n_k is
 * biased by about -1/(2 n_k) and the empty bins, dropped, are the thin
 * end of the tail; at beta = 2.67, k = 1..10, n_1 = 300 the bias is -0.085
 * (about one of its own errors).  Prefer sqw_fit_powerlaw_ml.  beta_err
 * is the Poisson error; chi2_dof as above.  Needs each count 0 or in
 * [1e-100, 1e100] (SQW_EINVAL otherwise; SQW_ERANGE if the fit still
 * overflows), 1 <= kmin < kmax < len, and at least 3 non-empty bins. */
SQW_API int sqw_fit_powerlaw(const double *counts, size_t len, size_t kmin,
                             size_t kmax, sqw_fit_powerlaw_result *out, sqw_error *err);

/* ------------------------------------------------------------------ */
/* Effective cluster scaling (docs/physics.md s.10, docs/simulation.md s.7)      */
/* ------------------------------------------------------------------ */

/* A cluster of M2 particles as one sphere of mass M2 m, diameter
 * M2^(1/3) d: the units of eta (sqrt(m eps)/d^2) and gammadot (1/t0)
 * change by the factors M2^(-1/6) and M2^(5/6). */
typedef enum sqw_cluster_scaling {
  /* the paper's plot: eta_eff = eta M2^(-1/6), gammadot_eff = gammadot
   * M2^(-5/6), applied to the measured eta(t) and the imposed gammadot */
  SQW_SCALING_PAPER = 0,
  /* the consistent gas of cluster-spheres (same phi), both in cluster
   * units: eta_eff = eta M2^(+1/6), gammadot_eff = gammadot M2^(+5/6);
   * Bagnold for such a gas, eta = M2^(2/3) eta_B(gammadot), maps onto
   * eta_B(gammadot_eff) under this form and not under the paper's */
  SQW_SCALING_CLUSTER_GAS = 1
} sqw_cluster_scaling;

/* eta and gammadot (finite) in the chosen effective form at mean cluster
 * size M2 >= 1 (finite).  Both outputs must not be NULL. */
SQW_API int sqw_cluster_scale(sqw_cluster_scaling form, double M2, double eta,
                              double gammadot, double *eta_eff,
                              double *gammadot_eff, sqw_error *err);

#ifdef __cplusplus
}
#endif

#endif
