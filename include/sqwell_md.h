/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sqwell_md.h - event-driven molecular dynamics of the sheared cohesive
 * gas (docs/simulation.md): N = 4 k^3 equal spheres (m = d = 1) with a square
 * well of depth eps and range lambda, inelastic cores (restitution e),
 * elastic well edges, under Lees-Edwards shear, flat moving walls or plain
 * periodic boundaries.  Units of docs/physics.md: m = d = eps = 1, t0.
 * The docs cited here (docs/physics.md, docs/simulation.md) are installed
 * in share/doc/libsqwell under the prefix.
 *
 * Conventions shared by every call here (as in sqwell.h): functions
 * return an sqw_status; the last argument `sqw_error *err` may be NULL;
 * outputs are written only on success; no global state, so simulations in
 * different threads do not interfere (one simulation is not thread-safe).
 *
 * ABI policy (as in sqwell.h): every struct here ends with `double
 * reserved[SQW_RESERVED]`; a new field takes reserved entries, so layouts
 * stay; reserved entries of inputs must be 0 (start from the _default
 * function or `= {0}`), those of outputs are set to 0.  Enumerations only
 * gain values; arrays indexed by one have a fixed length (SQW_MD_EV_MAX).
 *
 * Coordinates: x, z in [0, L), y in [-L/2, L/2) (gradient direction);
 * the imposed flow is u_x = gammadot y.  Peculiar velocity
 * V = v - gammadot y e_x; every observable uses V.
 *
 * The engine is exact event-driven dynamics (no time step): a cell list
 * valid under Lees-Edwards (the cells of the top row are also filed by
 * their image shifted by -D(t), so the work of an event does not depend
 * on N), with O(N) memory at every phi; a bucketed calendar (Paul 2007)
 * of one entry per particle (its earliest pair event, kept across cell
 * crossings, and its next crossing) with invalidation counters; a
 * crossing searches only the layer of cells it enters; Bannerman et al.
 * (2014) stable event prediction, and an explicit set of captured
 * (inside-the-well) pairs. */
#ifndef SQWELL_MD_H
#define SQWELL_MD_H

#include <stddef.h>
#include <stdint.h>

#include "sqwell.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Boundary conditions (docs/simulation.md section 3). */
typedef enum sqw_md_boundary {
  SQW_MD_LEES_EDWARDS = 0, /* sheared periodic images (the paper's choice) */
  SQW_MD_PERIODIC = 1,     /* plain periodic; needs gammadot = 0            */
  SQW_MD_WALLS = 2         /* flat walls at y = -+L/2 moving with -+U,
                              U = gammadot L/2; x and z periodic            */
} sqw_md_boundary;

/* The kinds' names, indexed by value: the words of the CLI (--boundary),
 * of snapshot files (boundary=) and of Python.  A list for a static
 * initialiser (`{SQW_MD_BOUNDARY_NAMES, NULL}`), so that a front end's
 * word list is this one table; sqw_md_boundary_name and
 * sqw_md_boundary_parse read it. */
#define SQW_MD_BOUNDARY_NAMES "lees-edwards", "periodic", "walls"
#define SQW_MD_BOUNDARY_KINDS 3

/* The name of b; NULL for a value that is not a kind. */
SQW_API const char *sqw_md_boundary_name(sqw_md_boundary b);

/* The kind `name` is (one of SQW_MD_BOUNDARY_NAMES, exactly); SQW_EINVAL
 * naming `boundary` otherwise (NULL too). */
SQW_API int sqw_md_boundary_parse(const char *name, sqw_md_boundary *out,
                                  sqw_error *err);

/* How a boundary kind shears the gas: not at all (gammadot must be 0),
 * by imposing the rate on every particle (the images move with it), or by
 * driving it from outside (the walls: the rate the gas takes is measured,
 * sqw_md_sample.gammadot_bulk).  What a front end needs to know of a kind
 * besides its name, kept beside the name table. */
typedef enum sqw_md_shear {
  SQW_MD_SHEAR_NONE = 0,    /* periodic                                      */
  SQW_MD_SHEAR_IMPOSED = 1, /* Lees-Edwards                                  */
  SQW_MD_SHEAR_DRIVEN = 2   /* walls                                         */
} sqw_md_shear;
/* The sqw_md_shear of b; -1 for a value that is not a kind. */
SQW_API int sqw_md_boundary_shear(sqw_md_boundary b);

/* The cluster box (sqwell_cluster.h) of a box of sides L[3] under
 * boundary b: Lees-Edwards images offset by `shift` in x across y,
 * plain periodic, or walls in y (no image across them).  The one place
 * where a boundary kind becomes cluster geometry.  SQW_EINVAL for a b
 * that is not a kind or a NULL argument (the box's own ranges are
 * sqw_cluster_find's to check). */
struct sqw_cluster_box; /* include/sqwell_cluster.h */
SQW_API int sqw_md_boundary_box(sqw_md_boundary b, const double L[3], double shift,
                                struct sqw_cluster_box *out, sqw_error *err);

/* Collision rule of the moving walls (only with SQW_MD_WALLS). */
typedef enum sqw_md_wall {
  SQW_MD_WALL_BOUNCE_BACK = 0, /* default: in the wall frame w_x, w_y -> -w_x,
                                  -w_y, i.e. v_x -> 2 U_wall - v_x        */
  SQW_MD_WALL_PRINTED = 1      /* the paper's rule as printed (Appendix A):
                                  v_x -> v_x + U_wall, v_y -> -v_y; not
                                  Galilean invariant (heats the gas)      */
} sqw_md_wall;

/* Everything a simulation is made from.  Fill with sqw_md_params_default
 * and change fields. */
typedef struct sqw_md_params {
  int cells;          /* k: N = 4 k^3 particles on an FCC lattice, k >= 1
                         (default 7: N = 1372, the paper's system)         */
  double phi;         /* packing fraction N (pi/6) / L^3, SQW_PHI_MIN <=
                         phi (default 0.01)                                */
  double e;           /* core restitution, 0 < e <= 1 (default 0.99)       */
  double lambda;      /* well range in d, 1 < lambda <= 2 (default 1.5)    */
  double eps;         /* well depth: 1 (the square well, default) or 0 (hard
                         spheres: no well, lambda ignored)                 */
  double gammadot;    /* shear rate: 0 or >= SQW_MD_GAMMADOT_MIN (default
                         0.1)                                              */
  double T0;          /* initial temperature; NAN (default): the Bagnold
                         temperature of gammadot (sqw_bagnold_eval, needs
                         e < 1 and gammadot > 0).  Given, SQW_T_MIN <=
                         T0 <= SQW_T_MAX; resolved, >= DBL_MIN; either
                         way N (3 T0 + (gammadot L)^2) <= 1e-6 DBL_MAX,
                         so velocities and energies stay finite:
                         SQW_EINVAL naming T0 (given) or SQW_ERANGE naming
                         gammadot (its Bagnold T0 under- or overflows
                         those bounds).  The default needs phi < 0.5 and
                         a Bagnold T0 <= SQW_T_MAX (the theory's ranges;
                         lambda does not enter it): SQW_EINVAL naming phi
                         or gammadot otherwise (give T0)                   */
  sqw_md_boundary boundary; /* default SQW_MD_LEES_EDWARDS                 */
  sqw_md_wall wall;   /* default SQW_MD_WALL_BOUNCE_BACK                   */
  uint64_t seed;      /* seed of xoshiro256** (via splitmix64), default 1  */
  double cell_width;  /* minimum cell width in units of the interaction
                         range (lambda, or 1 for hard spheres), >= 1
                         and <= L / (4 range), SQW_EINVAL naming it
                         otherwise (4 cells per side); default 1.  The
                         engine may take wider cells than this minimum
                         where a cost model of crossings against
                         neighbours says they are faster (dilute hard
                         spheres; docs/md.md "Cells")                     */
  double collapse_hits; /* inelastic-collapse guard (only at e < 1: an
                           elastic gas cannot collapse): more core hits
                           than this by one particle within collapse_time
                           stops the run with SQW_ENOCONV (default 1e4)    */
  double collapse_time; /* in mean core-hit times 1/omega_E at the
                           temperature of the moment (Enskog, omega_E =
                           4 sqrt(pi) n chi_CS sqrt(T)), so the guard
                           follows the gas's own collision rate at any
                           T and phi; default 1                           */
  double reserved[SQW_RESERVED]; /* must be 0 (sqw_md_params_default)      */
} sqw_md_params;

/* The least nonzero shear rate: below it eta = -P_xy/gammadot leaves the
 * range of the series statistics.  A given T0 is at least SQW_T_MIN. */
#define SQW_MD_GAMMADOT_MIN 1e-8

/* The defaults documented field by field above. */
SQW_API void sqw_md_params_default(sqw_md_params *p);

/* Checks every field (and that the FCC start fits: no overlap, at least
 * 4 cells of the interaction range per side); SQW_OK or SQW_EINVAL naming
 * the field. */
SQW_API int sqw_md_params_check(const sqw_md_params *p, sqw_error *err);

/* An opaque simulation: particles, cells, calendar, running sums.  Not
 * safe to use from two threads at once; distinct simulations are
 * independent. */
typedef struct sqw_md sqw_md;

/* Creates a simulation at t = 0: FCC positions, Maxwellian peculiar
 * velocities with zero total momentum rescaled to exactly T0, lab
 * velocity V + gammadot y e_x, captured pairs from the distances.
 * SQW_EINVAL (bad parameters), SQW_ENOMEM. */
SQW_API int sqw_md_new(const sqw_md_params *p, sqw_md **out, sqw_error *err);

/* Frees a simulation (NULL is allowed). */
SQW_API void sqw_md_free(sqw_md *md);

/* Runs events in time order until time t_end (the clock is then t_end
 * exactly) or until max_events events have been executed (the clock is
 * then the time of the last one), whichever comes first.
 * SQW_OK: t_end reached, or t_end = INFINITY and max_events executed;
 * SQW_ERANGE: t_end finite but the event budget ran out first;
 * SQW_ENOCONV: inelastic collapse (see collapse_hits), an overlap or a
 * non-finite event time (the message says which; the state is then
 * unusable); SQW_EINVAL: t_end before the clock, or NaN. */
SQW_API int sqw_md_advance(sqw_md *md, double t_end, uint64_t max_events,
                           sqw_error *err);

/* A progress hook: called within the calls that advance md
 * (sqw_md_advance, sqw_md_sample_next, sqw_md_run_from on it) after every
 * SQW_MD_PROGRESS_EVENTS events md executes, counted from its creation
 * across calls (a run of many short samples calls it too; a checkpoint
 * keeps the count), between two events (the state is consistent: the
 * clock is the last event's time).  A
 * nonzero return stops the advance there with that status (use an
 * sqw_status) and the message "stopped by the progress hook at t = ..."; md
 * stays usable (advancing it again goes on from its clock, the events those
 * of one uninterrupted call).  It must not change md; reading it
 * (sqw_md_info_get, ...) is allowed.  It is what makes a long call
 * interruptible: a Ctrl-C handler's flag, a deadline, another thread's
 * request. */
typedef int (*sqw_md_progress_fn)(void *ctx, const sqw_md *md);
#define SQW_MD_PROGRESS_EVENTS 65536
/* Sets md's hook (fn NULL: none, as after sqw_md_new and
 * sqw_md_checkpoint_read; a checkpoint does not carry it) and the ctx it is
 * given.  SQW_EINVAL for a NULL md. */
SQW_API int sqw_md_progress_set(sqw_md *md, sqw_md_progress_fn fn, void *ctx, sqw_error *err);

/* Kinds of events, the indices of sqw_md_info.events. */
typedef enum sqw_md_event_kind {
  SQW_MD_EV_CORE = 0,   /* core hit                                      */
  SQW_MD_EV_ENTRY = 1,  /* well entry (capture)                          */
  SQW_MD_EV_ESCAPE = 2, /* well exit with escape                         */
  SQW_MD_EV_BOUNCE = 3, /* well exit refused: bounce off the well edge   */
  SQW_MD_EV_CELL = 4,   /* cell crossing (Lees-Edwards wraps included)   */
  SQW_MD_EV_WALL = 5,   /* wall hit                                      */
  SQW_MD_EV_STALE = 6,  /* invalidated prediction, recomputed (not an
                           event of the dynamics)                        */
  SQW_MD_EV_KINDS = 7   /* the kinds there are now; may grow up to
                           SQW_MD_EV_MAX without changing a layout       */
} sqw_md_event_kind;

/* The length of the events[] arrays below: fixed, so that a new event
 * kind changes no struct; the entries from SQW_MD_EV_KINDS on are 0. */
#define SQW_MD_EV_MAX 16

/* The simulation's size, clock and counters. */
typedef struct sqw_md_info {
  size_t n;            /* particles                                      */
  double L;            /* box side                                       */
  double t;            /* clock                                          */
  double shift;        /* Lees-Edwards offset D(t) in [0, L) (0 otherwise) */
  double gammadot, T0; /* as used (T0 resolved from the default)         */
  int ncell;           /* cells per side                                 */
  double cell;         /* cell width                                     */
  size_t inside;       /* pairs inside the well now                      */
  uint64_t events[SQW_MD_EV_MAX]; /* since creation, by kind              */
  size_t bytes;        /* heap memory held by the simulation             */
  double reserved[SQW_RESERVED]; /* 0                                     */
} sqw_md_info;

/* Fills out; SQW_EINVAL for a NULL argument. */
SQW_API int sqw_md_info_get(const sqw_md *md, sqw_md_info *out,
                            sqw_error *err);

/* Positions (x, z in [0, L), y in [-L/2, L/2)) and lab velocities at the
 * clock, 3n doubles each, x y z interleaved; either may be NULL. */
SQW_API int sqw_md_state_get(const sqw_md *md, double *pos, double *vel,
                             sqw_error *err);

/* Exact conserved and balanced quantities at the clock, for tests and
 * diagnostics.  All since creation. */
typedef struct sqw_md_energy {
  double K;          /* peculiar kinetic energy sum m V^2 / 2, summed now  */
  double U;          /* potential energy -eps * (pairs inside)             */
  double P[3];       /* total peculiar momentum sum m V                    */
  double dissipated; /* energy lost in core hits, sum (1-e^2) m vn^2 / 4   */
  double work;       /* gammadot (Int S_xy dt + sum dp_x r_y): the shear
                        work taken out; so K + U - (K0 + U0) =
                        -work - dissipated + wall_work to round-off        */
  double wall_work;  /* change of K by wall hits (walls only, else 0)      */
} sqw_md_energy;

/* Sums K and P over the particles now (O(N)); SQW_EINVAL for NULL. */
SQW_API int sqw_md_energy_get(const sqw_md *md, sqw_md_energy *out,
                              sqw_error *err);

/* Time-weighted averages over the window from the last
 * sqw_md_window_reset (or creation) to the clock.  Tensors are ordered
 * xx, yy, zz, xy, xz, yz and in units of eps/d^3 (not divided by n). */
typedef struct sqw_md_window {
  double t0, t1;   /* the window                                          */
  double T;        /* kinetic temperature sum m V^2 / (3 N) (N, not N-1)  */
  double Pk[6];    /* kinetic stress (1/L^3) sum m V V                    */
  double Pc[6];    /* collisional stress (1/(L^3 dt)) sum dp_1 r_12       */
  double P[6];     /* Pk + Pc                                             */
  double p;        /* pressure trace(P)/3                                 */
  double eta;      /* -P_xy / gammadot (NAN at gammadot = 0); with walls
                      from the momentum flux into the walls               */
  double dT;       /* temperature difference (P_xx - P_yy) / n            */
  double Pk_ratio; /* trace(Pk) / trace(P)                                */
  double Pxy_wall; /* walls: -(x-momentum given by the walls)/(area dt),
                      mean of both walls; NAN otherwise                   */
  double inside;   /* time-averaged number of pairs inside the well       */
  double core_rate;/* core hits per particle per unit time                */
  uint64_t events[SQW_MD_EV_MAX]; /* in the window                        */
  double reserved[SQW_RESERVED]; /* 0                                     */
} sqw_md_window;

/* SQW_EINVAL for NULL or an empty window (no time since the reset). */
SQW_API int sqw_md_window_get(const sqw_md *md, sqw_md_window *out,
                              sqw_error *err);
/* Starts a new averaging window at the clock. */
SQW_API void sqw_md_window_reset(sqw_md *md);

/* Instantaneous profiles in nslab equal slabs along y (slab 0 at
 * y = -L/2): number density (particles per unit volume) and mean lab v_x
 * (NAN in an empty slab); either output may be NULL. */
SQW_API int sqw_md_profile_get(const sqw_md *md, int nslab, double *density,
                           double *vx, sqw_error *err);

/* Mean of n correlated samples and its standard error by block averaging
 * (Flyvbjerg & Petersen 1989): neighbouring samples are averaged in pairs
 * repeatedly, and the error is the largest naive standard error over the
 * levels that keep at least 16 blocks (with n < 32 samples: the naive
 * error of the samples themselves, so give windows longer than the
 * correlation time).  The maximum over noisy levels errs on the large
 * side (by ~17 % for independent samples).  Needs n >= 2; SQW_EINVAL, SQW_ENOMEM. */
SQW_API int sqw_md_block_mean(const double *x, size_t n, double *mean,
                              double *err_out, sqw_error *err);

/* ------------------------------------------------------------------ */
/* Sampling: one measurement protocol (docs/md.md "Sampling API")      */
/* ------------------------------------------------------------------ */

/* One sample: the window from the previous sample (or the reset) to the
 * clock, normalised per particle where the theory is (docs/physics.md
 * starred units: m = d = eps = 1).  Tensor components are per particle:
 * X/n with n = N/L^3, as the theory's Pxy*, p*; the viscosities are
 * -P_xy/gammadot with P_xy in eps/d^3, the theory's eta*.  Quantities that
 * do not exist in a run are NAN: the viscosities at gammadot = 0, M2 and
 * n_clusters when clusters are not asked for.  Indexable by
 * sqw_md_field through sqw_md_sample_get. */
typedef struct sqw_md_sample {
  double t;          /* clock at the end of the window                    */
  double dt;         /* window length                                     */
  double gammadot;   /* the imposed shear rate (not a field)              */
  double T;          /* kinetic temperature sum m V^2 / (3N)              */
  double eta;        /* -P_xy / gammadot = eta_k + eta_c (to round-off);
                        with walls the x-momentum flux into the walls over
                        the imposed gammadot (sqw_md_summarize divides by
                        the bulk rate instead)                            */
  double eta_k;      /* -P^k_xy / gammadot (kinetic part)                 */
  double eta_c;      /* -P^c_xy / gammadot (collisional part)             */
  double dT;         /* (P_xx - P_yy) / n                                 */
  double dT_k;       /* (P^k_xx - P^k_yy) / n, its kinetic part           */
  double Pxy;        /* P_xy / n = Pk_xy + Pc_xy to round-off (walls too:
                        the virial, not the wall flux)                    */
  double Pk_xy;      /* P^k_xy / n                                        */
  double Pc_xy;      /* P^c_xy / n                                        */
  double p;          /* trace(P) / (3 n) = p_k + p_c to round-off         */
  double p_k;        /* trace(P^k) / (3 n), equal to T                    */
  double p_c;        /* trace(P^c) / (3 n)                                */
  double Pk_ratio;   /* trace(P^k) / trace(P)                             */
  double inside;     /* time-averaged number of pairs inside the well     */
  double core_rate;  /* core hits per particle per unit time              */
  double M2;         /* sum k^2 c_k of the clusters at the clock          */
  double n_clusters; /* number of clusters at the clock                   */
  double events;     /* events of the dynamics in the window (cell
                        crossings included, stale predictions not)        */
  double gammadot_bulk; /* walls: slope of the instantaneous mean v_x
                        profile over the central 8 of 12 slabs; otherwise
                        the imposed gammadot                              */
  double reserved[SQW_RESERVED]; /* 0                                      */
} sqw_md_sample;

/* The fields of sqw_md_sample in order, for loops over all of them. */
typedef enum sqw_md_field {
  SQW_MD_F_T = 0, SQW_MD_F_ETA, SQW_MD_F_ETA_K, SQW_MD_F_ETA_C, SQW_MD_F_DT,
  SQW_MD_F_DT_K, SQW_MD_F_PXY, SQW_MD_F_PK_XY, SQW_MD_F_PC_XY, SQW_MD_F_P, SQW_MD_F_P_K,
  SQW_MD_F_P_C, SQW_MD_F_PK_RATIO, SQW_MD_F_INSIDE, SQW_MD_F_CORE_RATE,
  SQW_MD_F_M2, SQW_MD_F_N_CLUSTERS, SQW_MD_F_EVENTS, SQW_MD_F_GAMMADOT_BULK,
  SQW_MD_NFIELDS /* 19; the arrays below hold 32 */
} sqw_md_field;

/* The field's value in s, NAN for a field outside 0..SQW_MD_NFIELDS-1. */
SQW_API double sqw_md_sample_get(const sqw_md_sample *s, int field);
/* Its name as in the sample record ("T", "eta_k", ...), NULL outside. */
SQW_API const char *sqw_md_field_name(int field);

/* Clusters of the simulation's state now (sqw_cluster_find): box, Lees-Edwards
 * shift and boundary from md, bonds shorter than cutoff (cutoff <= 0: p's
 * lambda, the paper's criterion; a NaN or infinite cutoff is SQW_EINVAL
 * naming cutoff).  p must be the parameters md was made from: it is
 * compared with sqw_md_params_get's, field by field (a NAN T0 matches the
 * resolved one), and a p that differs is SQW_EINVAL naming the first
 * field that does ("lambda = 1.2 contradicts the simulation's lambda =
 * 1.5"), so that a caller's mix-up is an error, not other clusters.
 * hist (n + 1 entries) may be NULL. */
struct sqw_cluster_stats; /* include/sqwell_cluster.h */
SQW_API int sqw_md_cluster_find(const sqw_md *md, const sqw_md_params *p, double cutoff,
                            size_t *hist, struct sqw_cluster_stats *cs, sqw_error *err);

/* The sampling step: advances md to t_end, reads the window since the
 * last reset, resets it, and (clusters != 0) takes the clusters of the
 * state at t_end (lambda criterion; their sizes into hist if not NULL).
 * p must be the parameters md was made from (checked as in
 * sqw_md_cluster_find, before the clock moves: SQW_EINVAL naming the first
 * field that differs).  Errors of sqw_md_advance pass through; SQW_EINVAL
 * for t_end not after the clock.  *out is written on success only. */
SQW_API int sqw_md_sample_next(sqw_md *md, const sqw_md_params *p, double t_end,
                               int clusters, size_t *hist, sqw_md_sample *out,
                               sqw_error *err);

/* Summary of a series of samples. */
typedef struct sqw_md_summary_opts {
  size_t discard;    /* samples to leave out, or SQW_SERIES_DETECT (default):
                        sqw_series_discard_find on the slowest field, T, and the
                        same discard for every field                      */
  double reserved[SQW_RESERVED]; /* must be 0                              */
} sqw_md_summary_opts;

SQW_API void sqw_md_summary_opts_default(sqw_md_summary_opts *o);

typedef struct sqw_md_summary {
  size_t n;          /* samples given (a last one whose window is shorter
                        than the one before it, time not a multiple of the
                        sample interval, is left out of every field: f[].n
                        says how many were used)                          */
  size_t discard;    /* samples left out (detected or as asked)           */
  double dt;         /* mean window length (the unit of tau, n_needed)    */
  int walls;         /* 1: eta, eta_k, eta_c are over the bulk rate       */
  sqw_series_stats f[32]; /* per field (sqw_md_field); mean err tau
                        converged n_needed.  No field is converged while
                        T is not (T is the slowest mode, 1/zeta, and the
                        other fields follow it; their n_needed is then at
                        least T's); a constant field stays converged.  A field that does not exist
                        (NAN in the samples) has mean = err = tau = NAN and
                        n = 0; a constant field has err = 0, converged 1.
                        With walls, eta's three fields are
                        mean(-P_xy)/mean(gammadot_bulk), their err from
                        the linearised ratio series (the rate's error and
                        its covariance included).  err_estimate of every
                        field but T adds T's slow mode: the field y split
                        as b T + (y - b T), b the slope of y's block means
                        on T's, the residual's estimate and b times T's
                        error (err, or err_estimate) in quadrature        */
  double reserved[SQW_RESERVED]; /* 0                                      */
} sqw_md_summary;

/* Applies sqw_series_stats_eval to every field of s[0..n-1] with one
 * discard (opts NULL: the defaults).  Needs n - discard >= 2 and, for the
 * detection, n >= 4: SQW_EINVAL otherwise (the message gives the numbers).
 * Every sample is checked before anything is computed: t finite and
 * increasing, dt finite and > 0, gammadot finite and >= 0, T finite, and
 * no field infinite or of size above SQW_SERIES_X_MAX (NAN is a field that
 * does not exist; T always exists); else SQW_EINVAL naming the value as
 * the caller indexes it, err->param "s" and err->index i ("s[3].T = inf
 * is not finite").  SQW_ENOMEM. */
SQW_API int sqw_md_summarize(const sqw_md_sample *s, size_t n, const sqw_md_summary_opts *opts,
                             sqw_md_summary *out, sqw_error *err);

/* A whole run: sqw_md_new, samples every `sample` up to `time`, the
 * summary.  The samples are kept (the estimator needs them) up to
 * SQW_MD_MAX_SAMPLES = 2^20 samples (216 bytes each with the summary's
 * column: 230 MB); more
 * is SQW_EINVAL before anything runs (stream longer runs with
 * sqw_md_sample_next and keep what is needed). */
#define SQW_MD_MAX_SAMPLES 1048576
typedef struct sqw_md_run_opts {
  double time;       /* run length, > 0 (default 5000)                    */
  double sample;     /* sample interval, 0 < sample <= time (default 1)   */
  double discard;    /* time left out of the summary; NAN (default):
                        detected from T (sqw_md_summary_opts)             */
  int clusters;      /* 1 (default): M2 and n_clusters at every sample    */
  double reserved[SQW_RESERVED]; /* must be 0                              */
} sqw_md_run_opts;

SQW_API void sqw_md_run_opts_default(sqw_md_run_opts *o);
/* Checks o against itself and the cap, and that the summary will have
 * at least 2 samples after the discard (with the detection: at least 4
 * samples): SQW_EINVAL naming the field and its value. */
SQW_API int sqw_md_run_opts_check(const sqw_md_run_opts *o, sqw_error *err);
/* The number of samples of o (ceil(time/sample)); 0 if o is invalid. */
SQW_API size_t sqw_md_run_samples(const sqw_md_run_opts *o);

/* Called after every sample with the simulation at the sample time (to
 * write frames or the clusters' sizes) and the sample; k counts from 0.
 * A nonzero return stops the run with that status (use an sqw_status). */
typedef int (*sqw_md_sample_fn)(void *ctx, const sqw_md *md, const sqw_md_sample *s,
                                size_t k);

typedef struct sqw_md_result {
  sqw_md_info info;       /* of the simulation at the end                */
  sqw_md_summary summary; /* of the samples                              */
  double reserved[SQW_RESERVED]; /* 0                                      */
} sqw_md_result;

/* One run (on_sample may be NULL).  Errors: those of sqw_md_params_check,
 * sqw_md_run_opts_check, sqw_md_advance, sqw_md_summarize, or the
 * callback's status.  *out is written on success only. */
SQW_API int sqw_md_run(const sqw_md_params *p, const sqw_md_run_opts *o, sqw_md_sample_fn on_sample,
                       void *ctx, sqw_md_result *out, sqw_error *err);

/* ------------------------------------------------------------------ */
/* Checkpoint and restart (docs/md.md "Checkpoint and restart")        */
/* ------------------------------------------------------------------ */

/* Writes the whole state of md (every particle, cell list, calendar,
 * captured set, counter and running sum; md is not changed) and, when o
 * is not NULL, the sampled run so far: o's time, sample, discard and
 * clusters and the ns samples s[0..ns-1] (ns <= SQW_MD_MAX_SAMPLES; s may
 * be NULL when ns = 0).  The file carries a magic, a format version, the
 * library version, a fingerprint of the engine's layout, the byte order,
 * the payload's length and a 64-bit checksum; it is written to
 * ".sqw-ck-H.tmp" in path's folder (H: 16 hex digits of the FNV-1a 64 of
 * path's last name, so any name the folder takes works), fsync'd and
 * renamed onto path, so a crash or a failed write leaves any old file at
 * path whole (a kill may leave the temporary, which the next write
 * replaces; one writer per path at a time).  A path that
 * exists and is not a regular file is refused.  A run (o not NULL) is
 * checked before anything is written, as sqw_md_run_from checks its
 * options and as sqw_md_checkpoint_read checks it again: o as
 * sqw_md_run_opts_check (SQW_EINVAL naming time, sample, discard or
 * clusters), ns at most the run's sqw_md_run_samples(o) (naming ns),
 * s[k].t exactly the run's k-th sample time (k + 1) sample (the run's
 * last at time) and every sample as sqw_md_summarize checks it (naming s,
 * index k), md's clock at s[ns-1].t (at 0 with ns = 0; naming md).  A checkpoint of N = 10^6 particles is
 * 164 MB, written in about 0.5 s with the fsync (docs/md.md, make
 * bench-ckpt).  SQW_EINVAL (a path that is not a regular file or whose
 * folder cannot take the temporary file), SQW_EIO (a write that failed
 * part-way: disk full, file size limit; the old file stays), each
 * message naming the file (a name of 72 bytes or more shortened to its
 * first 24 and last 44 around "...", so that the reason always fits) and
 * the system's reason; SQW_ENOMEM. */
SQW_API int sqw_md_checkpoint_write(const sqw_md *md, const sqw_md_run_opts *o,
                                    const sqw_md_sample *s, size_t ns, const char *path,
                                    sqw_error *err);

/* A simulation from a checkpoint: advancing it gives bitwise the events,
 * samples and sums the written one would have given.  It also holds the
 * checkpoint's run, if any (sqw_md_checkpoint_series_get), until it is freed
 * with sqw_md_free.  A file that is not a checkpoint (foreign), is
 * shorter or longer than its header says (truncated), fails its checksum
 * (corrupt), was written by another format version, another library
 * version or another build's layout, whose sizes contradict its own
 * parameters, or whose run contradicts itself (the checks of
 * sqw_md_checkpoint_write: its options, its series and the clock; "its
 * run contradicts itself (...)" with that check's message) is refused:
 * SQW_EINVAL with a message naming the file and the reason.  The checksum detects damage, not forgery: the arrays of a
 * file made to pass it and the size checks are trusted.  Memory stays
 * within a small multiple of the file's length.  *out is written on success only;
 * SQW_ENOMEM. */
SQW_API int sqw_md_checkpoint_read(const char *path, sqw_md **out, sqw_error *err);

/* The run a checkpoint carried: its options into *o (every field 0 and
 * discard NAN when it carried none, as for a simulation made by
 * sqw_md_new), its samples
 * (*s, owned by md, valid until sqw_md_free; s may be NULL) and their
 * number *ns (0 when none).  SQW_EINVAL for a NULL md or ns. */
SQW_API int sqw_md_checkpoint_series_get(const sqw_md *md, sqw_md_run_opts *o,
                                     const sqw_md_sample **s, size_t *ns, sqw_error *err);

/* The parameters md runs with (T0 resolved: the Bagnold one when the
 * default NAN was given).  SQW_EINVAL for NULL. */
SQW_API int sqw_md_params_get(const sqw_md *md, sqw_md_params *out, sqw_error *err);

/* sqw_md_run with checkpoints and restart.  from = NULL: a new run from
 * p, exactly sqw_md_run's.  from = a simulation at t = 0 that carries no
 * run (from sqw_md_new(p), its progress hook set, say): the same run, from
 * it, bitwise; a run stopped part-way (by its hook or callback) returns no
 * result and cannot be taken up again from that md unless it wrote a
 * checkpoint (then read the checkpoint and continue it).  from = a simulation from
 * sqw_md_checkpoint_read: the run it carried continues (from is used and
 * advanced, not freed): p must equal its parameters field by field (p's
 * T0 may be NAN: the checkpoint's rules) and o's sample, discard and
 * clusters its run's, else SQW_EINVAL naming the field; o->time may be
 * longer than the checkpointed run's (an extension) as long as the
 * checkpoint's clock is on o's sample grid (then the series, the summary
 * and every callback equal those of one run of o->time, bitwise);
 * on_sample is called for the new samples only (k counts from the
 * checkpoint's samples).  checkpoint != NULL: a checkpoint of the run is
 * written there at the first sample at or after every multiple of
 * `every` (every = 0 or INFINITY: none on the way) and at the end;
 * every < 0 or NAN is SQW_EINVAL, and so is an every that would write
 * more than SQW_MD_MAX_CHECKPOINTS in o->time (each holds the series so
 * far: the writing stays linear in the run).  The checkpoint's path is
 * checked before anything runs, with sqw_md_checkpoint_write's checks
 * (not empty, not an existing file that is not a regular one, its folder
 * taking the temporary file, which is created and removed again):
 * SQW_EINVAL naming the file, no sample taken.  Errors as sqw_md_run's
 * and sqw_md_checkpoint_write's. */
#define SQW_MD_MAX_CHECKPOINTS 10000
SQW_API int sqw_md_run_from(sqw_md *from, const sqw_md_params *p, const sqw_md_run_opts *o,
                            const char *checkpoint, double every, sqw_md_sample_fn on_sample,
                            void *ctx, sqw_md_result *out, sqw_error *err);

/* A seed ensemble: the ensemble mean and its error from the scatter of
 * the seeds' means, and the seeds' calibration. */
typedef struct sqw_md_ensemble_stat {
  double mean;       /* mean of the seeds' means                          */
  double sd;         /* their sample standard deviation                   */
  double err;        /* Student-t error: t_{m-1}(0.8413) sd / sqrt(m), the
                        half-width of the 68.27 % interval                */
  double chi2_dof;   /* sum (mean_i - mean)^2 / err_i^2 / (m - 1): near 1
                        when the seeds' own errors are honest; err_i the
                        seed's err where converged, else its err_estimate
                        (NAN when an err_i is 0 or NAN)                   */
  double chi2_dof_99;/* the 99 % point of chi2_dof for m - 1 dof          */
  int converged;     /* seeds whose own error was converged               */
  double reserved[SQW_RESERVED]; /* 0                                      */
} sqw_md_ensemble_stat;

typedef struct sqw_md_ensemble {
  size_t m;                    /* seeds                                  */
  sqw_md_ensemble_stat f[32];  /* per field (sqw_md_field)               */
  double reserved[SQW_RESERVED]; /* 0                                      */
} sqw_md_ensemble;

/* The ensemble statistics of m >= 2 results (each field over the seeds
 * where it exists, n > 0).  A field a seed has must have a finite mean,
 * |mean| <= SQW_SERIES_X_MAX: else SQW_EINVAL naming results[i]. */
SQW_API int sqw_md_ensemble_eval(const sqw_md_result *r, size_t m, sqw_md_ensemble *out,
                                 sqw_error *err);

/* Runs p with the m different seeds seeds[0..m-1] (p->seed ignored;
 * a seed given twice is SQW_EINVAL naming seeds[i]), m >= 2, on
 * `jobs` threads (1..256; pthreads), each seed's result into results[i]
 * (bitwise the same whatever jobs), then sqw_md_ensemble_eval.  The first
 * failing seed's status and message (by seed order) is returned. */
SQW_API int sqw_md_ensemble_run(const sqw_md_params *p, const sqw_md_run_opts *o,
                                const uint64_t *seeds, size_t m, int jobs,
                                sqw_md_result *results, sqw_md_ensemble *out,
                                sqw_error *err);

#ifdef __cplusplus
}
#endif
#endif
