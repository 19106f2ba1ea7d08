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
  double phi;         /* packing fraction N (pi/6) / L^3 (default 0.01)    */
  double e;           /* core restitution, 0 < e <= 1 (default 0.99)       */
  double lambda;      /* well range in d, 1 < lambda <= 2 (default 1.5)    */
  double eps;         /* well depth: 1 (the square well, default) or 0 (hard
                         spheres: no well, lambda ignored)                 */
  double gammadot;    /* shear rate, >= 0 (default 0.1)                    */
  double T0;          /* initial temperature; NAN (default): the Bagnold
                         temperature of gammadot (sqw_bagnold_eval, needs
                         e < 1 and gammadot > 0).  Must be normal (>=
                         DBL_MIN) with N (3 T0 + (gammadot L)^2) <= 1e-6
                         DBL_MAX, so velocities and energies stay finite:
                         SQW_EINVAL naming T0 (given) or SQW_ERANGE naming
                         gammadot (its Bagnold T0 under- or overflows)     */
  sqw_md_boundary boundary; /* default SQW_MD_LEES_EDWARDS                 */
  sqw_md_wall wall;   /* default SQW_MD_WALL_BOUNCE_BACK                   */
  uint64_t seed;      /* seed of xoshiro256** (via splitmix64), default 1  */
  double cell_width;  /* minimum cell width in units of the interaction
                         range (lambda, or 1 for hard spheres), >= 1;
                         default 1 (measured fastest, docs/md.md)          */
  double collapse_hits; /* inelastic-collapse guard (only at e < 1: an
                           elastic gas cannot collapse): more core hits
                           than this by one particle within collapse_time
                           stops the run with SQW_ENOCONV (default 1e4)    */
  double collapse_time; /* in mean core-hit times 1/omega_E at the
                           temperature of the moment (Enskog, omega_E =
                           4 sqrt(pi) n chi_CS sqrt(T)), so the guard
                           follows the gas's own collision rate at any
                           T and phi; default 1                           */
} sqw_md_params;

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
  SQW_MD_EV_KINDS = 7
} sqw_md_event_kind;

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
  uint64_t events[SQW_MD_EV_KINDS]; /* since creation, by kind            */
  size_t bytes;        /* heap memory held by the simulation             */
} sqw_md_info;

/* Fills out; SQW_EINVAL for a NULL argument. */
SQW_API int sqw_md_get_info(const sqw_md *md, sqw_md_info *out,
                            sqw_error *err);

/* Positions (x, z in [0, L), y in [-L/2, L/2)) and lab velocities at the
 * clock, 3n doubles each, x y z interleaved; either may be NULL. */
SQW_API int sqw_md_get_state(const sqw_md *md, double *pos, double *vel,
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
SQW_API int sqw_md_get_energy(const sqw_md *md, sqw_md_energy *out,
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
  uint64_t events[SQW_MD_EV_KINDS]; /* in the window                      */
} sqw_md_window;

/* SQW_EINVAL for NULL or an empty window (no time since the reset). */
SQW_API int sqw_md_get_window(const sqw_md *md, sqw_md_window *out,
                              sqw_error *err);
/* Starts a new averaging window at the clock. */
SQW_API void sqw_md_window_reset(sqw_md *md);

/* Instantaneous profiles in nslab equal slabs along y (slab 0 at
 * y = -L/2): number density (particles per unit volume) and mean lab v_x
 * (NAN in an empty slab); either output may be NULL. */
SQW_API int sqw_md_profile(const sqw_md *md, int nslab, double *density,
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

#ifdef __cplusplus
}
#endif
#endif
