/* SPDX-License-Identifier: GPL-3.0-or-later */
/* md_internal.h - the event-driven engine's private state (not installed). */
#ifndef SQW_MD_INTERNAL_H
#define SQW_MD_INTERNAL_H

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "sqwell_md.h"

/* md_rng.c: xoshiro256** seeded by splitmix64 (Blackman & Vigna). */
typedef struct md_rng { uint64_t s[4]; } md_rng;
void md_rng_seed(md_rng *r, uint64_t seed);
uint64_t md_rng_next(md_rng *r);
double md_rng_uniform(md_rng *r);  /* in (0, 1), 53 bits  */
double md_rng_normal(md_rng *r);   /* Box-Muller, N(0, 1) */

/* Kinds of scheduled events, as predicted: md_part.pkind (a pair event)
 * and xkind >> 3 (a crossing or wall hit).  They are stored in checkpoints,
 * so the values stay; they are not the public sqw_md_event_kind, which
 * counts what an event turned out to be (md_outcome). */
enum {
  MD_CORE = 0, MD_ENTRY = 1, MD_EXIT = 2, /* exit: escape or bounce, decided
                                             when it happens */
  MD_CELL = 4, MD_IMAGE = 5, MD_WALL = 6, MD_NONE = 7
};

/* What an executed event was.  The engine counts outcomes only through
 * md_count, which files each under exactly one public kind by the table
 * md_outcome_kind: the internal and public numbers never need to agree. */
typedef enum md_outcome {
  MD_OUT_CORE,     /* core hit (MD_CORE, approaching)                     */
  MD_OUT_ENTRY,    /* well entry (MD_ENTRY, approaching)                  */
  MD_OUT_ESCAPE,   /* well exit with escape (MD_EXIT, vn^2 > 4 eps)       */
  MD_OUT_BOUNCE,   /* well exit refused, bounce off the edge (MD_EXIT)    */
  MD_OUT_GRAZE,    /* a pair event whose sign test failed after round-off:
                      nothing changes, both are predicted again           */
  MD_OUT_OUTDATED, /* a pair event whose partner's velocity changed since
                      the prediction: predicted again                     */
  MD_OUT_CELL,     /* crossing of a cell's wall (periodic wraps and the
                      Lees-Edwards y-boundary included)                   */
  MD_OUT_IMAGE,    /* crossing of a top-row particle's image cell wall
                      (Lees-Edwards, md_cells.c)                          */
  MD_OUT_WALL,     /* hit of a moving wall                                */
  MD_OUTCOMES
} md_outcome;

/* The public kind of each outcome (tests/md/test_md.c checks that every
 * outcome has one and every public kind is fed by one). */
static const uint8_t md_outcome_kind[] = {
    [MD_OUT_CORE] = SQW_MD_EV_CORE,     [MD_OUT_ENTRY] = SQW_MD_EV_ENTRY,
    [MD_OUT_ESCAPE] = SQW_MD_EV_ESCAPE, [MD_OUT_BOUNCE] = SQW_MD_EV_BOUNCE,
    [MD_OUT_GRAZE] = SQW_MD_EV_STALE,   [MD_OUT_OUTDATED] = SQW_MD_EV_STALE,
    [MD_OUT_CELL] = SQW_MD_EV_CELL,     [MD_OUT_IMAGE] = SQW_MD_EV_CELL,
    [MD_OUT_WALL] = SQW_MD_EV_WALL,
};
_Static_assert(sizeof md_outcome_kind == MD_OUTCOMES,
               "md_outcome_kind has one entry per md_outcome");

/* One particle, in three records: md_part, the fields that a neighbour
 * search and a prediction read of every neighbour (one 64-byte cache line,
 * the array aligned to lines); md_event, its events and the rest, read for
 * the popped particle, its partner and a prediction's winner; md_guard.
 * Its position is stored at its own time t (lazy update:
 * r(now) = r + v (now - t)). */
typedef struct md_part {
  double r[3], v[3], t;
  int32_t next;       /* forward link of its cell bucket list (the back
                         link is md_event.prev: only a removal reads it) */
  int32_t cell;       /* the cell it is filed in, md_cell_index(ci):
                         what a bucket's visitors compare                */
} md_part;
_Static_assert(sizeof(md_part) == 64, "the hot record is one cache line");

/* n elements of size bytes, zeroed, aligned to 64-byte lines (so that an
 * md_part is one line); NULL when out of memory.  Freed by free. */
static inline void *md_calloc_lines(size_t n, size_t size) {
  size_t b = (n ? n : 1) * size;
  if (size && b / size != (n ? n : 1)) return NULL;
  b = (b + 63) & ~(size_t)63; /* aligned_alloc wants a multiple */
  void *p = b ? aligned_alloc(64, b) : NULL;
  if (p) memset(p, 0, b);
  return p;
}

/* A particle's next events and the rest of its state: its earliest
 * known pair event (tp, with partner and the partner's coll then;
 * tp = INFINITY and partner = -1: none) and its next crossing of a cell or
 * image wall, or wall hit (tx; kind and direction in xkind).  The calendar
 * holds min(tp, tx).  Keeping tp across crossings lets a crossing scan only
 * the layer of cells it enters (md_predict_layer).  One 64-byte line, read
 * for the popped particle, its partner and a prediction's winner, never
 * for the other neighbours (they read md_part only). */
typedef struct md_event {
  double tp, tx;
  int32_t partner;
  uint32_t pcoll;        /* partner's coll at prediction                 */
  int32_t cnext, cprev;  /* the calendar's bucket list (md_calendar.c):
                            next to the time it is filed by              */
  uint32_t coll;         /* velocity changes: a prediction made with an
                            older value is recognised as stale           */
  int32_t where;         /* its place in the calendar: heap slot,
                            MD_CAL_OVF, or -2 - ring slot                */
  int32_t prev;          /* back link of its cell bucket list (removal)  */
  int32_t icell;         /* top row under Lees-Edwards: x-index of the
                            image shifted by -D(t), filed in the image
                            list; -1                                     */
  int32_t inext, iprev;
  int16_t ci[3];         /* cell coordinates (nc <= MD_NC_MAX)           */
  uint8_t pkind;         /* kind of the pair event tp                    */
  uint8_t xkind;         /* kind of tx (MD_CELL, MD_IMAGE, MD_WALL,
                            MD_NONE) x 8 + its direction 2 dim + (dir > 0) */
} md_event;
_Static_assert(sizeof(md_event) == 64, "the event record is one cache line");

/* The inelastic-collapse guard's count (md_events.c), read at core hits
 * only. */
typedef struct md_guard {
  double hit_t0;         /* start of the counting interval               */
  uint32_t hits;         /* core hits since hit_t0                       */
  uint32_t pad;          /* 0: no uninitialised padding in a checkpoint  */
} md_guard;

static inline double md_ev_time(const md_event *e) { return e->tp <= e->tx ? e->tp : e->tx; }

/* A calendar entry: the key is kept next to the particle index. */
typedef struct md_slot {
  double t;
  int32_t i;
  int32_t pad;           /* 0: no uninitialised padding in a checkpoint  */
} md_slot;

/* Partners inside the well per particle: an FCC cluster puts 18 centres
 * within 1.5 d of one and 54 within 2 d, so 32 for lambda <= 1.5 and 64
 * above (more is reported as an error, never written). */
#define MD_MAXCAP_MAX 64
static inline int md_maxcap(double lambda) { return lambda <= 1.5 ? 32 : MD_MAXCAP_MAX; }

/* Units are those of docs/simulation.md: lengths in d, velocities in
 * d / t0, times in t0 = sqrt(m d^2 / eps), energies in eps (m = d = eps = 1). */
struct sqw_md {
  sqw_md_params p;
  size_t n;                /* particles, N = 4 cells^3                    */
  double L;                /* box side (d)                                */
  double half_L;           /* L / 2 (d): the box is y in [-L/2, L/2)      */
  double range;            /* interaction range: lambda with a well, else
                              1 (d)                                       */
  double range2;           /* range^2 (d^2)                               */
  double lambda2;          /* lambda^2, the well's edge squared (d^2)     */
  double cell_side;        /* side of a cell, L / nc >= range x
                              p.cell_width (d)                            */
  double inv_cell_side;    /* 1 / cell_side (1/d)                         */
  double le_speed;         /* x-velocity of the image box above, gammadot
                              L, under Lees-Edwards; else 0 (d/t0)        */
  double wall_speed;       /* speed U = gammadot L/2 of the walls at
                              y = +-L/2 (the top moves at +U); 0 without
                              walls (d/t0)                                */
  int nc;                  /* cells per side                              */
  int32_t ncells;          /* nc^3                                        */
  int32_t nbucket;         /* list heads: ncells >> bshift (rounded up)   */
  int bshift;              /* cells per head 2^bshift, the least with at
                              most MD_BUCKETS_PER_PARTICLE N heads        */
  int le, walls;           /* p.boundary is Lees-Edwards, walls (0 or 1):
                              set by md_bc_init, which the checkpoint's
                              check compares; the engine asks md_bc.h     */
  double now;              /* the clock (t0)                              */
  double le_offset;        /* Lees-Edwards offset D(now) = gammadot L now
                              mod L, in [0, L); else 0 (d)                */
  md_part *part;           /* hot records, 64-byte aligned               */
  md_event *ev;            /* events and the rest, 64-byte aligned       */
  md_guard *guard;         /* collapse guard                             */
  int32_t *head;           /* nbucket list heads (md_bucket)              */
  int32_t *ihead;          /* nc^2 image heads (x, z) of the top row      */
  uint8_t *ncap;           /* captured partners per particle              */
  int32_t *cap;            /* n x maxcap                                  */
  int maxcap;
  /* the calendar (md_calendar.c) */
  md_slot *heap;           /* 4-ary min-heap of the current bucket(s)     */
  int32_t nheap, heap_cap;
  int32_t *ring;           /* nring list heads (a power of two >= N)      */
  int32_t nring, ring_count, cal_ovf;
  double cal_w, cal_inv_w, cal_t0, cal_cur; /* width, origin, bucket now  */
  double cal_mark_t;       /* time of the last wrap or rebuild            */
  uint64_t cal_pops;       /* events since then                           */
  uint64_t *occ;           /* occupancy bitmap of the cells: most are
                              empty at low density, and one bit per cell
                              stays in cache where the heads do not       */
  size_t inside;           /* captured pairs now                          */
  uint64_t events[SQW_MD_EV_KINDS]; /* events since creation, by public kind */
  /* running sums: S_ab = sum m V_a V_b now; integrals since creation */
  double S[6];
  double intS[6], W[6];    /* Int S_ab dt; the collisional virial, the
                              sum of dp_1 r_12 over events (both eps t0)  */
  double dissipated;       /* energy lost in core hits (eps)              */
  double wall_dK, wall_px[2]; /* walls: peculiar kinetic energy they gave
                              (eps); x-momentum given by the bottom [0]
                              and top [1] wall (m d/t0)                   */
  double t_obs;            /* time up to which intS is integrated         */
  double int_inside;       /* Int inside dt (t0)                          */
  /* the window: copies of the totals at its start */
  double w_t0, w_intS[6], w_W[6], w_wall_px[2], w_int_inside;
  uint64_t w_events[SQW_MD_EV_KINDS];
  double K0U0;             /* K + U at creation                           */
  double omega1;           /* Enskog core-hit rate per particle over
                              sqrt(T): 4 sqrt(pi) n chi_CS(phi)          */
  size_t bytes;
  int heap_ready;          /* md_predict also reschedules              */
  /* a restored run's series (sqw_md_checkpoint_read; not engine state,
   * not in the table of owned arrays, never written back as a pointer) */
  sqw_md_sample *ck_s;
  size_t ck_n;
  sqw_md_run_opts ck_run;  /* time, sample, discard, clusters of its run */
  int ck_has_run;
  /* renumbering (md_renumber.c): particle i of the arrays is particle
   * id[i] of the public API, and particle k of the API is slot[k] */
  int32_t *id, *slot;      /* n each                                      */
  uint64_t renumber_every; /* events between renumberings; 0: never       */
  uint64_t renumber_left;  /* events until the next one                   */
  uint64_t renumbers;      /* renumberings done                           */
  /* the caller's progress hook (sqw_md_progress_set; not engine state,
   * never written to a checkpoint) */
  sqw_md_progress_fn progress;
  void *progress_ctx;
  uint64_t progress_left;  /* events until the hook's next call, counted
                              across calls (1 .. SQW_MD_PROGRESS_EVENTS) */
};

/* Counts one executed event under its public kind. */
static inline void md_count(sqw_md *md, md_outcome o) { md->events[md_outcome_kind[o]]++; }

/* Brings particle i's stored position to the clock (inline: every event
 * does it). */
static inline void md_to_now(sqw_md *md, int32_t i) {
  md_part *p = &md->part[i];
  double dt = md->now - p->t;
  for (int d = 0; d < 3; d++) p->r[d] += p->v[d] * dt;
  p->t = md->now;
}

/* Cell geometry (md_cells.c, md_bc.h). */
static inline int md_wrap(int c, int nc) { return c < 0 ? c + nc : c >= nc ? c - nc : c; }
/* The cell coordinate of x, clamped to 0 .. nc-1. */
static inline int md_cell_coord(const sqw_md *md, double x) {
  double f = floor(x * md->inv_cell_side); /* compared as a double: no int overflow */
  return f < 0 ? 0 : f >= md->nc ? md->nc - 1 : (int)f;
}
/* x reduced into [0, L). */
static inline double md_wrap_x(const sqw_md *md, double x) {
  x = fmod(x, md->L);
  return x < 0 ? x + md->L : x;
}
/* x moved by whole periods to within L/2 of the centre of x-cell c, so
 * that a position and the cell it is filed in never disagree by a period
 * after round-off. */
static inline double md_near_cell(const sqw_md *md, double x, int c) {
  return x - md->L * rint((x - (c + 0.5) * md->cell_side) / md->L);
}

/* Memory O(N) at any phi: at most MD_CELLS_PER_PARTICLE cells per
 * particle (a bit each in the occupancy map; wider cells below phi ~ 0.005
 * at lambda = 1.5, where nothing collides anyway) and at most
 * MD_BUCKETS_PER_PARTICLE list heads per particle (4x that for hard
 * spheres, which have no captured lists); nc <= MD_NC_MAX keeps
 * nc^3 in int32 and the coordinates in int16. */
#define MD_CELLS_PER_PARTICLE 32
/* Within those bounds the cell width is chosen from a cost model
 * (md_init.c, cell_count) in which a crossing event (calendar, cell lists,
 * the next crossing, the layer's occupancy) costs MD_CROSSING_COST times
 * one neighbour visited by a search (its record read, its pair predicted):
 * fitted to the fastest widths measured, hard spheres at phi = 0.01 ...
 * 0.1 and the square well at phi = 0.005 and 0.01 (docs/performance.md,
 * fifth pass).  At low density the crossings dominate and the width tends
 * to (MD_CROSSING_COST / (18 n))^(1/3), n the number density. */
#define MD_CROSSING_COST 3.5
#define MD_BUCKETS_PER_PARTICLE 2
#define MD_NC_MAX 1290

/* The list head of cell c: the cell itself when there are few enough
 * cells, else the head of its run of 2^bshift consecutive cell numbers
 * (along x; a run may end one row and start the next), whose list then
 * holds the particles of the whole run: visitors compare md_cell_of.
 * Neighbouring cells keep neighbouring heads, as in the occupancy map, so
 * a neighbour search reads a few cache lines of heads, not one per cell
 * (a hash did). */
static inline int32_t md_bucket(const sqw_md *md, int32_t c) { return c >> md->bshift; }

/* md_cells.c */
/* The index of the cell particle p is filed in. */
static inline int32_t md_cell_of(const sqw_md *md, const md_part *p) {
  (void)md;
  return p->cell;
}
/* The index of the cell of coordinates ci (md_cell_insert stores it). */
static inline int32_t md_cell_index(const sqw_md *md, const int16_t ci[3]) {
  return (ci[1] * md->nc + ci[2]) * md->nc + ci[0];
}
void md_cell_insert(sqw_md *md, int32_t i);
void md_cell_remove(sqw_md *md, int32_t i);
void md_image_insert(sqw_md *md, int32_t i);
void md_image_remove(sqw_md *md, int32_t i);
/* Files particle i (position at md->now) in its cell and image list. */
void md_cell_file(sqw_md *md, int32_t i);
/* Earliest crossing of i's cell (or image cell) walls after now, or wall
 * hit: sets ev[i].tx and part[i].xkind. */
void md_next_crossing(sqw_md *md, int32_t i);
/* Executes the crossing event of i (already moved to now).  Returns 1
 * when i's new neighbourhood is its old one plus the layer of cells
 * entered (md_for_layer may then replace the full search), else 0. */
int md_do_crossing(sqw_md *md, int32_t i, int32_t what, int image);
/* Calls f for every particle filed in the 3 x 3 layer of cells that a
 * crossing in dimension d, direction step, brought next to i. */
/* Calls f(md, i, k, ctx) for every particle k filed in a cell next to i's
 * (Lees-Edwards images included); stops when f returns non-zero. */
typedef int (*md_visit)(sqw_md *md, int32_t i, int32_t k, void *ctx);
int md_for_neighbours(sqw_md *md, int32_t i, md_visit f, void *ctx);
int md_for_layer(sqw_md *md, int32_t i, int d, int step, md_visit f, void *ctx);

/* md_calendar.c: bucketed calendar of the particles keyed by md_ev_time. */
#define MD_CAL_OVF (-1)
int md_heap_build(sqw_md *md, sqw_error *err);
int md_heap_update(sqw_md *md, int32_t i, sqw_error *err); /* after ev[i] changed */
/* The earliest event (t, i); t = INFINITY, i = -1 when there is none. */
int md_cal_top(sqw_md *md, md_slot *top, sqw_error *err);

/* md_events.c */
/* Separation r = r_i - r_k (minimum image) and relative velocity at now. */
void md_pair_sep(const sqw_md *md, int32_t i, int32_t k, double r[3],
                 double v[3]);
int md_is_captured(const sqw_md *md, int32_t i, int32_t k);
/* Predicts i's next events at now (every neighbour) and reschedules it. */
int md_predict(sqw_md *md, int32_t i, sqw_error *err);
/* The same after a crossing that md_do_crossing found layer-only: the
 * pair event kept from before (if its partner has not changed since)
 * against the particles of the layer entered; else md_predict. */
int md_predict_layer(sqw_md *md, int32_t i, int d, int step, sqw_error *err);
/* Adds the pair (i, k) to the captured set. */
int md_capture(sqw_md *md, int32_t i, int32_t k, sqw_error *err);
/* Executes the pair event of (i, k) of the given kind at the clock, and
 * predicts both again. */
int md_pair_event(sqw_md *md, int32_t i, int32_t k, int kind, sqw_error *err);

/* md_renumber.c: renumbers the particles in the Morton order of their
 * cells (a relabelling: the trajectory is bitwise the same).  Returns 1
 * when the numbers changed, 0 when they were in that order already or
 * the scratch memory (16 bytes per particle) could not be had. */
int md_renumber(sqw_md *md);
/* Events per particle between renumberings (the default of
 * md->renumber_every / n), and the least N renumbered by default.  A
 * renumbering costs 130 (N = 1372 ... 87808) to 400 ns (702464) per
 * particle, 1 to 3 events' time; below ~10^5 particles the working set
 * (300 B each) is in the last-level cache anyway and it buys nothing. */
#define MD_RENUMBER_EVENTS 16
#define MD_RENUMBER_MIN_N 65536

/* md_run.c: the main loop of sqw_md_advance (arguments checked). */
int md_advance(sqw_md *md, double t_end, uint64_t max_events, int *hooked, sqw_error *err);

/* md_observables.c */
/* Adds the integral of S over [t_obs, t] (free flight). */
void md_obs_flight(sqw_md *md, double t);
/* Peculiar velocity of i (its v and its stored y). */
void md_peculiar(const sqw_md *md, int32_t i, double V[3]);
/* S update for a velocity change of i: call with sign -1 before and +1
 * after the change. */
void md_obs_S(sqw_md *md, int32_t i, double sign);
void md_obs_recompute_S(sqw_md *md);

#endif
