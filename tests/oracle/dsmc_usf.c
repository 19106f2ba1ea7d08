/* SPDX-License-Identifier: GPL-3.0-or-later */
/* dsmc_usf.c - the kinetic equation without a moment closure: direct
 * simulation Monte Carlo of uniform shear flow of smooth inelastic hard
 * spheres (diameter 1, mass 1, restitution e), Boltzmann or Enskog.
 *
 * An independent reference, sharing no code with lib/ (own random numbers,
 * own collision rule, plain C11 and libm).  The gas is homogeneous in the
 * Lagrangian frame of the flow u = a y x, so only the N peculiar velocities
 * V are kept:
 *   streaming   V_x -= a V_y dt            (exact for a free flight of dt;
 *                                           Strang split: dt/2, collide, dt/2)
 *   collisions  Bird's no-time-counter scheme: per step
 *               M = (1/2) N n chi 4 pi w_max dt candidate pairs (i, j) with a
 *               unit vector k uniform on the sphere; with
 *               g = V_i - V_j + a k_y x   (Enskog: the partner sits at
 *               r_i - k, where the flow is slower by a k_y; Montanero and
 *               Santos' form of the Enskog operator in USF; Boltzmann: no
 *               shift and chi = 1) and w = -k.g, the pair collides with
 *               probability w / w_max if w > 0:
 *               V_i += D, V_j -= D, D = (1 + e)/2 w k.
 * Measured (time averages over the steady state, independent replicas for
 * the errors): T = <V^2>/3, the kinetic pressure tensor n <V_i V_j>, the
 * collisional one from the collision virial (n/(N t)) sum D_i k_j, the
 * energy loss rate, the fourth cumulant a2 = (3/5) <V^4>/<V^2>^2 - 1.
 *
 *   dsmc_usf usf --e E --phi PHI --gammadot A [options]   one state, CSV
 *   dsmc_usf hcs --e E [--phi PHI] [options]              cooling state
 *   dsmc_usf check [--long]                               the self-tests
 *
 * docs/atlas.md, "The kinetic equation without closure". */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

/* ---- random numbers: xoshiro256** seeded by splitmix64 ---- */
typedef struct { uint64_t s[4]; } rng_t;

static uint64_t splitmix64(uint64_t *x) {
  uint64_t z = (*x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
static void rng_seed(rng_t *r, uint64_t seed) {
  for (int i = 0; i < 4; i++) r->s[i] = splitmix64(&seed);
}
static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
static uint64_t rng_next(rng_t *r) {
  uint64_t *s = r->s, out = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;
  s[2] ^= s[0], s[3] ^= s[1], s[1] ^= s[2], s[0] ^= s[3], s[2] ^= t, s[3] = rotl(s[3], 45);
  return out;
}
/* uniform in (0, 1) */
static double rng_u01(rng_t *r) { return ((double)(rng_next(r) >> 11) + 0.5) * 0x1p-53; }
/* uniform integer in [0, n), n < 2^32 (Lemire's multiply, bias < n 2^-64) */
static uint32_t rng_below(rng_t *r, uint32_t n) {
  return (uint32_t)(((rng_next(r) >> 32) * (uint64_t)n) >> 32);
}
static double rng_gauss(rng_t *r) {
  return sqrt(-2 * log(rng_u01(r))) * cos(2 * PI * rng_u01(r));
}

/* ---- the model ---- */
typedef struct {
  double e, phi, a;  /* restitution, packing fraction, shear rate */
  int enskog;        /* 1: Enskog (chi, shifted partner); 0: Boltzmann */
  int N;             /* simulated particles */
  double dt_mft;     /* time step in mean free times 1/nu_c, nu_c = 4 n chi sqrt(pi T) */
  double T0;         /* initial temperature; with thermostat, the one rescaled to */
  double warm, run;  /* collisions per particle: discarded, then averaged */
  int thermostat;    /* 1: velocities rescaled to T0 at every pass (every 0.2 mean
                        free times), T measured just before: under shear the
                        mean T is above T0 by the heating of one pass */
  uint64_t seed;
} cfg_t;

typedef struct {
  double T, K[6];    /* <V^2>/3 and <V_i V_j> (xx yy zz xy xz yz) */
  double Pc[6];      /* collisional pressure tensor (per volume) */
  double a2;         /* (3/5) <V^4>/<V^2>^2 - 1, corrected for finite N */
  double loss;       /* energy loss rate per volume, sum (1-e^2)/4 w^2 */
  double zeta_nu0;   /* cooling rate / nu0(T), nu0 = (16/5) n chi sqrt(pi T) */
  double rate;       /* collisions per particle and time / nu_c(T) */
  double n, chi;     /* number density and contact value used */
  double steps, wmax_hits; /* steps taken, candidates above w_max */
  double Pmom;       /* max |sum V| / (N sqrt(T)) seen (momentum conservation) */
  double ncoll_warm, ncoll; /* collisions in the warm-up, in all */
} obs_t;

static double chi_cs(double phi) { return (1 - phi / 2) / ((1 - phi) * (1 - phi) * (1 - phi)); }

/* K[6] index of (i, j) */
static const int KI[6] = {0, 1, 2, 0, 0, 1}, KJ[6] = {0, 1, 2, 1, 2, 2};

static int simulate(const cfg_t *c, obs_t *o, char *msg, size_t msz) {
  memset(o, 0, sizeof *o);
  if (!(c->N >= 2 && c->N <= 10000000) || !(c->e > 0 && c->e <= 1) || !(c->phi > 0 && c->phi < 0.5) ||
      !(c->a >= 0 && isfinite(c->a)) || !(c->dt_mft > 0 && c->dt_mft <= 1) || !(c->T0 > 0 && isfinite(c->T0)) ||
      !(c->warm >= 0 && c->warm < 1e7) || !(c->run > 0 && c->run < 1e7)) {
    snprintf(msg, msz, "bad parameters (N %d e %g phi %g gammadot %g dt %g T0 %g warm %g run %g)",
             c->N, c->e, c->phi, c->a, c->dt_mft, c->T0, c->warm, c->run);
    return 1;
  }
  if ((double)c->N * (c->warm + c->run) > 2e11) { /* about a day of CPU */
    snprintf(msg, msz, "N (warm + run) = %g collisions x 2 is over the bound 2e11",
             (double)c->N * (c->warm + c->run));
    return 1;
  }
  const int N = c->N;
  const double n = 6 * c->phi / PI, chi = c->enskog ? chi_cs(c->phi) : 1.0;
  const double shift = c->enskog ? c->a : 0.0, h = (1 + c->e) / 2, lossf = (1 - c->e * c->e) / 4;
  double (*V)[3] = malloc(sizeof(double[3]) * (size_t)N);
  if (!V) {
    snprintf(msg, msz, "out of memory (N = %d)", N);
    return 1;
  }
  rng_t r;
  rng_seed(&r, c->seed);
  double mean[3] = {0, 0, 0};
  for (int i = 0; i < N; i++)
    for (int d = 0; d < 3; d++) V[i][d] = sqrt(c->T0) * rng_gauss(&r), mean[d] += V[i][d] / N;
  double S2 = 0;
  for (int i = 0; i < N; i++)
    for (int d = 0; d < 3; d++) V[i][d] -= mean[d], S2 += V[i][d] * V[i][d];
  double f0 = sqrt(3.0 * N * c->T0 / S2); /* start at T0 exactly */
  for (int i = 0; i < N; i++)
    for (int d = 0; d < 3; d++) V[i][d] *= f0;
  /* Streaming is applied lazily: particle i's V_x is known at time tl[i]
   * and brought to time t by V_x -= a V_y (t - tl[i]) when it collides or
   * at a sample (exact, V_y does not change in flight).  The collisions of
   * a step [t, t + dt] happen at t + dt/2 (Strang splitting). */
  double *tl = calloc((size_t)N, sizeof *tl);
  if (!tl) {
    free(V);
    snprintf(msg, msz, "out of memory (N = %d)", N);
    return 1;
  }
  double wmax = 5 * sqrt(c->T0) + shift, carry = 0, t = 0;
  double dt = c->dt_mft / (4 * n * chi * sqrt(PI * c->T0));
  double ncoll = 0, target = c->warm * N / 2;  /* collisions to the end of the phase */
  int phase = c->warm > 0 ? 0 : 1;              /* 0: warm-up, 1: averaging */
  if (phase == 1) target = c->run * N / 2;
  double t_avg = 0, nsamp = 0, sT = 0, sK[6] = {0}, sa2 = 0, sPc[6] = {0}, sloss = 0, scool = 0,
         srate = 0;
  /* a sample (a pass over all particles) every 0.2 mean free times */
  int every = c->dt_mft < 0.2 ? (int)(0.2 / c->dt_mft + 0.5) : 1, since = 0;
  double T_pass = c->T0, loss_since = 0; /* T at the last pass, energy lost since */
  for (long step = 0;; step++) {
    if (step > 2000000000L) {
      snprintf(msg, msz, "no end after 2e9 steps");
      free(V), free(tl);
      return 1;
    }
    double tc = t + dt / 2;
    double Mc = 0.5 * N * n * chi * 4 * PI * wmax * dt + carry;
    long M = (long)Mc;
    carry = Mc - M;
    double step_loss = 0, step_Pc[6] = {0};
    long step_coll = 0;
    for (long m = 0; m < M; m++) {
      uint32_t i = rng_below(&r, (uint32_t)N), j = rng_below(&r, (uint32_t)N - 1);
      if (j >= i) j++;
      double kz = 2 * rng_u01(&r) - 1, ph = 2 * PI * rng_u01(&r), s = sqrt(1 - kz * kz);
      double k[3] = {s * cos(ph), s * sin(ph), kz};
      double vix = V[i][0] - c->a * V[i][1] * (tc - tl[i]), vjx = V[j][0] - c->a * V[j][1] * (tc - tl[j]);
      double g[3] = {vix - vjx + shift * k[1], V[i][1] - V[j][1], V[i][2] - V[j][2]};
      double w = -(k[0] * g[0] + k[1] * g[1] + k[2] * g[2]);
      if (w <= 0) continue;
      if (w > wmax) wmax = w, o->wmax_hits++;
      else if (rng_u01(&r) * wmax > w) continue;
      V[i][0] = vix, tl[i] = tc, V[j][0] = vjx, tl[j] = tc;
      double D[3] = {h * w * k[0], h * w * k[1], h * w * k[2]};
      for (int d = 0; d < 3; d++) V[i][d] += D[d], V[j][d] -= D[d];
      if (c->enskog) /* collisional transfer across the diameter: Enskog only */
        for (int q = 0; q < 6; q++) step_Pc[q] += D[KI[q]] * k[KJ[q]];
      step_loss += lossf * w * w;
      step_coll++;
    }
    t += dt;
    ncoll += (double)step_coll;
    /* the collisions of this step happened at the temperature of the last
     * pass less the energy lost since (step_loss is of sum V^2/2; exact
     * without shear, where nothing else changes T) */
    double Tm = T_pass - (loss_since + step_loss / 2) / (1.5 * N);
    loss_since += step_loss;
    if (phase == 1) {
      t_avg += dt;
      for (int q = 0; q < 6; q++) sPc[q] += step_Pc[q];
      sloss += step_loss;
      /* zeta / nu0 and the rate / nu_c, both temperature-free ratios, times dt */
      scool += step_loss / (1.5 * N) / (Tm * (16.0 / 5) * n * chi * sqrt(PI * Tm));
      srate += 2.0 * (double)step_coll / N / (4 * n * chi * sqrt(PI * Tm));
    }
    int end_phase = ncoll >= target;
    if (++since >= every || end_phase) {
      since = 0;
      double S2 = 0, S4 = 0, Ks[6] = {0}, P[3] = {0, 0, 0};
      for (int i = 0; i < N; i++) {
        V[i][0] -= c->a * V[i][1] * (t - tl[i]), tl[i] = t;
        double v2 = V[i][0] * V[i][0] + V[i][1] * V[i][1] + V[i][2] * V[i][2];
        S2 += v2, S4 += v2 * v2;
        for (int q = 0; q < 6; q++) Ks[q] += V[i][KI[q]] * V[i][KJ[q]];
        for (int d = 0; d < 3; d++) P[d] += V[i][d];
      }
      double T_now = S2 / (3.0 * N);
      if (!(T_now > 0) || !isfinite(T_now)) {
        snprintf(msg, msz, "temperature %g at step %ld", T_now, step);
        free(V), free(tl);
        return 1;
      }
      if (phase == 1) {
        double pm = sqrt(P[0] * P[0] + P[1] * P[1] + P[2] * P[2]) / (N * sqrt(T_now));
        if (pm > o->Pmom) o->Pmom = pm;
        sT += T_now;
        for (int q = 0; q < 6; q++) sK[q] += Ks[q] / N;
        /* E[N S4 / S2^2] = (5/3) 3N/(3N+2) for N Maxwellian particles */
        sa2 += 0.6 * N * S4 / (S2 * S2) * (3.0 * N + 2) / (3.0 * N) - 1;
        nsamp++;
      }
      T_pass = T_now, loss_since = 0;
      if (c->thermostat) {
        /* rescale the peculiar velocities about their mean: a rescaling of
         * the mean (zero but for rounding) would grow it exponentially in a
         * cooling gas */
        double um[3] = {P[0] / N, P[1] / N, P[2] / N};
        double Tp = T_now - (um[0] * um[0] + um[1] * um[1] + um[2] * um[2]) / 3;
        double f = sqrt(c->T0 / Tp);
        for (int i = 0; i < N; i++)
          for (int d = 0; d < 3; d++) V[i][d] = (V[i][d] - um[d]) * f;
        T_pass = c->T0;
      }
      if (end_phase) {
        if (phase == 1) break;
        o->ncoll_warm = ncoll;
        phase = 1, target = ncoll + c->run * N / 2;
        /* the time step from the temperature reached */
        dt = c->dt_mft / (4 * n * chi * sqrt(PI * T_pass));
      }
    }
    o->steps++;
  }
  free(tl);
  free(V);
  if (nsamp < 1 || t_avg <= 0) {
    snprintf(msg, msz, "no samples (run %g collisions per particle too short)", c->run);
    return 1;
  }
  o->n = n, o->chi = chi, o->ncoll = ncoll;
  o->T = sT / nsamp;
  for (int q = 0; q < 6; q++) o->K[q] = sK[q] / nsamp, o->Pc[q] = n * sPc[q] / (N * t_avg);
  o->a2 = sa2 / nsamp;
  o->loss = n * sloss / (N * t_avg);
  o->zeta_nu0 = scool / t_avg;
  o->rate = srate / t_avg;
  return 0;
}

/* ---- derived quantities of one replica ---- */
enum { Q_T, Q_ETA, Q_ETAK, Q_PK, Q_PYY, Q_DT, Q_A2, Q_A2G, Q_PCXY, Q_BAL, Q_ZETA, Q_RATE, Q_MOM, Q_N };
static const char *QNAME[Q_N] = {"T", "eta", "eta_k", "Pk_ratio", "Pyy_p", "dT_T", "a2", "a2_gauss",
                                 "Pc_xy_ratio", "balance", "zeta_nu0", "rate_nuc", "momentum"};

static void derive(const cfg_t *c, const obs_t *o, double *q) {
  double n = o->n, Pkxy = n * o->K[3], Pxy = Pkxy + o->Pc[3];
  double pk = n * (o->K[0] + o->K[1] + o->K[2]) / 3, pc = (o->Pc[0] + o->Pc[1] + o->Pc[2]) / 3;
  q[Q_T] = o->T;
  q[Q_ETA] = c->a > 0 ? -Pxy / c->a : 0;
  q[Q_ETAK] = c->a > 0 ? -Pkxy / c->a : 0;
  q[Q_PK] = pk / (pk + pc);
  q[Q_PYY] = (n * o->K[1] + o->Pc[1]) / (pk + pc);
  q[Q_DT] = (o->K[0] - o->K[1]) / o->T;
  q[Q_A2] = o->a2;
  /* the a2 of a Gaussian with the measured <V_i V_j>: (2/15)(tr K^2 / T^2 - 3)
   * (Grad's distribution, linear in the anisotropy, has a2 = 0) */
  double trK2 = o->K[0] * o->K[0] + o->K[1] * o->K[1] + o->K[2] * o->K[2] +
                2 * (o->K[3] * o->K[3] + o->K[4] * o->K[4] + o->K[5] * o->K[5]);
  q[Q_A2G] = (2.0 / 15) * (trK2 / (o->T * o->T) - 3);
  q[Q_PCXY] = Pxy != 0 ? o->Pc[3] / Pxy : 0;
  /* steady energy balance: heating -a P_xy against the loss (1 if exact) */
  q[Q_BAL] = o->loss > 0 ? -c->a * Pxy / o->loss : 0;
  q[Q_ZETA] = o->zeta_nu0;
  q[Q_RATE] = o->rate;
  q[Q_MOM] = o->Pmom;
}

/* R replicas with seeds seed + 1 .. seed + R: mean and standard error */
static int replicas(const cfg_t *c0, int R, double *mean, double *err, char *msg, size_t msz) {
  double s[Q_N] = {0}, s2[Q_N] = {0};
  for (int k = 0; k < R; k++) {
    cfg_t c = *c0;
    c.seed = c0->seed * 1000003ULL + (uint64_t)k + 1;
    obs_t o;
    if (simulate(&c, &o, msg, msz)) return 1;
    double q[Q_N];
    derive(&c, &o, q);
    for (int i = 0; i < Q_N; i++) s[i] += q[i], s2[i] += q[i] * q[i];
  }
  for (int i = 0; i < Q_N; i++) {
    mean[i] = s[i] / R;
    double var = R > 1 ? (s2[i] - R * mean[i] * mean[i]) / (R - 1) : 0;
    err[i] = R > 1 ? sqrt(var > 0 ? var / R : 0) : NAN;
  }
  return 0;
}

/* ---- closed forms the oracle is tested against ---- */
/* van Noije and Ernst's first Sonine a2 of the cooling state, d = 3 */
static double a2_vne(double e) {
  return 16 * (1 - e) * (1 - 2 * e * e) / (9 + 24 * 3 + (8 * 3 - 41) * e + 30 * e * e * (1 - e));
}
/* dilute Grad (Bagnold) temperature at shear rate a (docs/physics.md s.8) */
static double T_bagnold(double e, double phi, double a) {
  return 5 * PI * (2 + e) / (432 * (1 - e) * (1 + e) * (1 + e) * (3 - e) * (3 - e)) * a * a / (phi * phi);
}

/* ---- command line ---- */
static int parse_double(const char *name, const char *s, double *v) {
  char *end;
  errno = 0;
  double x = strtod(s, &end);
  if (end == s || *end || (errno && errno != ERANGE) || !isfinite(x)) {
    fprintf(stderr, "dsmc_usf: %s: not a number: '%s'\n", name, s);
    return 1;
  }
  if (errno == ERANGE) { /* a subnormal (or one past a double): not "not a number" */
    fprintf(stderr, "dsmc_usf: %s: '%s' is below the smallest normal double\n", name, s);
    return 1;
  }
  *v = x;
  return 0;
}

static int checks_run(int lng);

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: dsmc_usf usf|hcs|check [--e E] [--phi PHI] [--gammadot A] [--N N] "
                    "[--dt DT] [--warm C] [--run C] [--replicas R] [--seed S] [--T0 T] "
                    "[--boltzmann] [--thermostat] [--header] | check [--long]\n");
    return 2;
  }
  const char *mode = argv[1];
  if (!strcmp(mode, "check")) return checks_run(argc > 2 && !strcmp(argv[2], "--long")) ? 1 : 0;
  int hcs = !strcmp(mode, "hcs");
  if (!hcs && strcmp(mode, "usf")) {
    fprintf(stderr, "dsmc_usf: unknown mode '%s' (usf, hcs, check)\n", mode);
    return 2;
  }
  cfg_t c = {0};
  c.e = 0.9, c.phi = 0.01, c.a = 0, c.enskog = 1, c.N = 4000, c.dt_mft = 0.05, c.T0 = 0;
  c.warm = NAN, c.run = NAN, c.seed = 1; /* defaults below: the atlas's protocol */
  double R = 10, N = c.N, seed = 1;
  int header = 0;
  for (int i = 2; i < argc; i++) {
    const char *o = argv[i];
    double *dst = NULL;
    if (!strcmp(o, "--boltzmann")) { c.enskog = 0; continue; }
    if (!strcmp(o, "--thermostat")) { c.thermostat = 1; continue; }
    if (!strcmp(o, "--header")) { header = 1; continue; }
    if (!strcmp(o, "--e")) dst = &c.e;
    else if (!strcmp(o, "--phi")) dst = &c.phi;
    else if (!strcmp(o, "--gammadot")) dst = &c.a;
    else if (!strcmp(o, "--N")) dst = &N;
    else if (!strcmp(o, "--dt")) dst = &c.dt_mft;
    else if (!strcmp(o, "--warm")) dst = &c.warm;
    else if (!strcmp(o, "--run")) dst = &c.run;
    else if (!strcmp(o, "--replicas")) dst = &R;
    else if (!strcmp(o, "--seed")) dst = &seed;
    else if (!strcmp(o, "--T0")) dst = &c.T0;
    else {
      fprintf(stderr, "dsmc_usf: unknown option '%s'\n", o);
      return 2;
    }
    if (i + 1 >= argc) {
      fprintf(stderr, "dsmc_usf: %s needs a value\n", o);
      return 2;
    }
    if (parse_double(o, argv[++i], dst)) return 2;
  }
  if (!(N >= 2 && N <= 1e7 && N == floor(N))) { fprintf(stderr, "dsmc_usf: --N: %g: give 2 .. 1e7\n", N); return 2; }
  /* the error is the replicas' scatter: one replica has none (it printed nan) */
  if (!(R >= 2 && R <= 1000 && R == floor(R))) { fprintf(stderr, "dsmc_usf: --replicas: %g: give 2 .. 1000 (the error is their scatter)\n", R); return 2; }
  if (!(seed >= 0 && seed < 1e15 && seed == floor(seed))) { fprintf(stderr, "dsmc_usf: --seed: %g: give an integer 0 .. 1e15\n", seed); return 2; }
  if (!(c.e > 0 && c.e <= 1)) { fprintf(stderr, "dsmc_usf: --e: %g: give 0 < e <= 1\n", c.e); return 2; }
  if (!(c.phi > 0 && c.phi < 0.5)) { fprintf(stderr, "dsmc_usf: --phi: %g: give 0 < phi < 0.5\n", c.phi); return 2; }
  if (!(c.a >= 0)) { fprintf(stderr, "dsmc_usf: --gammadot: %g: give gammadot >= 0\n", c.a); return 2; }
  if (hcs) {
    if (c.a != 0) { fprintf(stderr, "dsmc_usf: --gammadot: the cooling state has none\n"); return 2; }
    c.thermostat = 1;
    if (c.T0 == 0) c.T0 = 1;
  } else if (c.T0 == 0) {
    if (c.e < 1 && c.a > 0) {
      c.T0 = T_bagnold(c.e, c.phi, c.a);
      if (!(c.T0 > 0 && isfinite(c.T0))) { /* the default T0 from it: name what was typed */
        fprintf(stderr, "dsmc_usf: --gammadot: %g: its Bagnold temperature %g is out of a double's "
                        "reach\n", c.a, c.T0);
        return 2;
      }
    }
    else { fprintf(stderr, "dsmc_usf: --T0: give it (no steady state to start near at e = 1 or gammadot = 0)\n"); return 2; }
  }
  if (!(c.T0 > 0 && isfinite(c.T0))) { fprintf(stderr, "dsmc_usf: --T0: %g: give T0 > 0\n", c.T0); return 2; }
  /* a start far from the steady state took the warm-up with it (T0 1e10:
   * still cooling, eta < 0), and its steps shrank without end (1e-300):
   * within a factor 100 of Bagnold's T, whose state is within 30 % */
  if (!hcs && c.e < 1 && c.a > 0) {
    double TB = T_bagnold(c.e, c.phi, c.a);
    if (!(c.T0 >= 1e-2 * TB && c.T0 <= 1e2 * TB)) {
      fprintf(stderr, "dsmc_usf: --T0: %g: give 1e-2 T_B <= T0 <= 1e2 T_B (T_B = %.6g, Bagnold's "
                      "at this gammadot)\n", c.T0, TB);
      return 2;
    }
  }
  /* the atlas's protocol (docs/atlas.md): 8 and 40 cooling times, at least 60 and 600
   * collisions per particle */
  double ct = c.e < 1 ? 1 / (1 - c.e * c.e) : 0;
  if (isnan(c.warm)) c.warm = fmax(60, 8 * ct);
  if (isnan(c.run)) c.run = fmax(600, 40 * ct);
  if (!(c.run >= 10 && c.run <= 1e6)) { fprintf(stderr, "dsmc_usf: --run: %g: give 10 .. 1e6 collisions per particle\n", c.run); return 2; }
  if (!(c.warm >= 0 && c.warm <= 1e6)) { fprintf(stderr, "dsmc_usf: --warm: %g: give 0 .. 1e6 collisions per particle\n", c.warm); return 2; }
  /* usf without shear or thermostat cools without end (each step fewer
   * collisions: a hang, or a transient printed as a state): that is hcs */
  if (!hcs && !(c.a > 0) && !c.thermostat) { fprintf(stderr, "dsmc_usf: --gammadot: 0 without --thermostat cools without end: give gammadot > 0, or use hcs\n"); return 2; }
  /* the shift across a diameter against the thermal speed: a shear rate
   * far above the collision rate at T0 makes the majorant's candidates per
   * step past any bound (1e150 at e = 1, T0 = 1e-300) */
  {
    double nu0 = 16.0 / 5 * (6 * c.phi / PI) * chi_cs(c.enskog ? c.phi : 0) * sqrt(PI * c.T0);
    if (!(c.a <= 100 * nu0)) {
      fprintf(stderr, "dsmc_usf: --gammadot: %g is %g times the collision rate at T0 = %g: give "
                      "a T0 where it is at most 100 (e.g. Bagnold's)\n", c.a, c.a / nu0, c.T0);
      return 2;
    }
  }
  if (!(c.dt_mft >= 1e-3 && c.dt_mft <= 1)) { fprintf(stderr, "dsmc_usf: --dt: %g: give 1e-3 .. 1 (mean free times)\n", c.dt_mft); return 2; }
  /* the work in all: every replica's collisions, and steps (each one a pass
   * of candidate pairs) */
  if (R * N * (c.warm + c.run) > 2e11 || (c.warm + c.run) / c.dt_mft > 1e9) {
    fprintf(stderr, "dsmc_usf: --replicas %g x --N %g x (--warm + --run) %g = %g collisions, %g steps: "
                    "over the bounds 2e11 and 1e9 (about a day of CPU)\n", R, N, c.warm + c.run,
            R * N * (c.warm + c.run), (c.warm + c.run) / c.dt_mft);
    return 2;
  }
  if (c.e == 1 && c.a > 0 && !c.thermostat) { fprintf(stderr, "dsmc_usf: --e 1 with --gammadot > 0 heats without end: add --thermostat\n"); return 2; }
  c.N = (int)N, c.seed = (uint64_t)seed;
  double mean[Q_N], err[Q_N];
  char msg[256];
  if (replicas(&c, (int)R, mean, err, msg, sizeof msg)) {
    fprintf(stderr, "dsmc_usf: %s\n", msg);
    return 1;
  }
  /* success comes with finite numbers, and a steady state: heating equals
   * the loss (balance 1) within its error or 2 % */
  for (int i = 0; i < Q_N; i++)
    if (!isfinite(mean[i]) || !isfinite(err[i])) {
      fprintf(stderr, "dsmc_usf: %s = %g +- %g is not finite (a state out of a double's reach)\n",
              QNAME[i], mean[i], err[i]);
      return 3;
    }
  /* and the balance known well enough to say so (a run of one step passed
   * with 23.8 +- 24) */
  if (!hcs && c.a > 0 && !c.thermostat &&
      !(fabs(mean[Q_BAL] - 1) <= fmax(4 * err[Q_BAL], 0.02) && err[Q_BAL] <= 0.05)) {
    fprintf(stderr, "dsmc_usf: not steady, or too short to tell: heating / loss = %.4g +- %.2g "
                    "over the run (1 +- 0.05 when steady): give a longer --warm or --run, or a "
                    "T0 nearer the steady state\n", mean[Q_BAL], err[Q_BAL]);
    return 3;
  }
  if (header) {
    printf("e,phi,gammadot,model,N,dt,warm,run,replicas");
    for (int i = 0; i < Q_N; i++) printf(",%s,%s_err", QNAME[i], QNAME[i]);
    printf("\n");
  }
  printf("%.17g,%.17g,%.17g,%s,%d,%.17g,%.17g,%.17g,%d", c.e, c.phi, c.a, c.enskog ? "enskog" : "boltzmann",
         c.N, c.dt_mft, c.warm, c.run, (int)R);
  for (int i = 0; i < Q_N; i++) printf(",%.10g,%.4g", mean[i], err[i]);
  printf("\n");
  return 0;
}

/* ---- self-tests: each against something independent of this file ---- */
typedef struct { int pass, fail; } tally_t;

static void verdict(tally_t *t, const char *name, double got, double err, double want, double tol) {
  int ok = fabs(got - want) <= tol && isfinite(got);
  printf("%s %s: %.6g +- %.2g, expected %.6g +- %.2g\n", ok ? "PASS" : "FAIL", name, got, err, want, tol);
  fflush(stdout);
  ok ? t->pass++ : t->fail++;
}

static int checks_run(int lng) {
  tally_t t = {0};
  char msg[256];
  double m[Q_N], s[Q_N];
  int L = lng ? 8 : 1; /* --long: 8 times the statistics, tolerances halved or better */
#define RUN(cfgp, R)                                                  \
  do {                                                                \
    if (replicas((cfgp), (R), m, s, msg, sizeof msg)) {               \
      printf("FAIL %s: %s\n", #cfgp, msg);                            \
      t.fail++;                                                       \
      return 1;                                                       \
    }                                                                 \
  } while (0)
  /* 1. elastic equilibrium: the collision rate 4 n chi sqrt(pi T) and,
   * Enskog, p = n T (1 + 4 phi chi) (the distribution is Maxwellian). */
  {
    cfg_t c = {0};
    c.e = 1, c.phi = 0.05, c.a = 0, c.enskog = 1, c.N = 2000, c.dt_mft = 0.05, c.T0 = 1;
    c.warm = 2, c.run = 40 * L, c.seed = 11;
    RUN(&c, 4);
    verdict(&t, "equilibrium Enskog collision rate / (4 n chi sqrt(pi T))", m[Q_RATE], s[Q_RATE], 1, 0.006 / sqrt(L));
    double chi = chi_cs(0.05);
    verdict(&t, "equilibrium Enskog P^k/P against 1/(1 + 4 phi chi)", m[Q_PK], s[Q_PK], 1 / (1 + 4 * 0.05 * chi), 0.0015 / sqrt(L));
    verdict(&t, "equilibrium temperature conserved (e = 1)", m[Q_T], s[Q_T], 1, 1e-9);
    c.enskog = 0;
    RUN(&c, 4);
    verdict(&t, "equilibrium Boltzmann collision rate / (4 n sqrt(pi T))", m[Q_RATE], s[Q_RATE], 1, 0.006 / sqrt(L));
    verdict(&t, "Boltzmann: no collisional pressure (P^k/P)", m[Q_PK], s[Q_PK], 1, 1e-12);
  }
  /* 2. the homogeneous cooling state (thermostatted by rescaling): a2 of
   * van Noije and Ernst, and zeta = (5/12)(1 - e^2) nu0 (1 + 3 a2/16). */
  {
    double es[2] = {0.9, 0.7};
    for (int k = 0; k < 2; k++) {
      cfg_t c = {0};
      c.e = es[k], c.phi = 0.01, c.enskog = 0, c.N = 4000, c.dt_mft = 0.02, c.T0 = 1;
      c.warm = 20, c.run = 150 * L, c.seed = 21 + (uint64_t)k, c.thermostat = 1;
      RUN(&c, 4);
      char name[128];
      double want = a2_vne(c.e);
      /* the first Sonine a2 is not exact: measured here (docs/atlas.md) it
       * is 8-10 % short of the DSMC's at e = 0.9 (-0.0146 against -0.0158)
       * and 0.0014 above it at e = 0.7, where a2 is near its zero; the bands
       * are that accuracy (12 % of a2, at least 0.002), so this tests the
       * oracle's distribution to that level only; the cooling rate below
       * is the sharp test */
      snprintf(name, sizeof name, "HCS e = %g: a2 against van Noije-Ernst", c.e);
      verdict(&t, name, m[Q_A2], s[Q_A2], want, lng ? fmax(0.12 * fabs(want), 0.002) : 0.004);
      snprintf(name, sizeof name, "HCS e = %g: zeta/nu0 against (5/12)(1-e^2)(1 + 3 a2/16)", c.e);
      double zw = (5.0 / 12) * (1 - c.e * c.e) * (1 + 3 * m[Q_A2] / 16);
      verdict(&t, name, m[Q_ZETA], s[Q_ZETA], zw, 0.004 * zw / sqrt(L));
    }
  }
  /* 3. elastic USF at small a* (thermostat): eta -> Chapman-Enskog's
   * (5/16) sqrt(T/pi) x 1.016 (Chapman and Cowling's converged factor).
   * Shear thinning is O(a*^2): at a = 0.05 nu_c (a/nu_eta = 0.06) about
   * -0.5 %; --long removes it by extrapolating from a and 2a in a^2. */
  {
    cfg_t c = {0};
    c.e = 1, c.phi = 0.01, c.enskog = 0, c.N = 4000, c.dt_mft = 0.05, c.T0 = 1, c.thermostat = 1;
    double nuc = 4 * (6 * c.phi / PI) * sqrt(PI), eta0 = (5.0 / 16) * sqrt(1 / PI);
    c.warm = 20, c.seed = 31;
    if (!lng) {
      c.a = 0.05 * nuc, c.run = 400;
      RUN(&c, 4);
      verdict(&t, "elastic USF (a = 0.05 nu_c): eta / (5/16 sqrt(T/pi)) against 1.016 (a* -> 0)",
              m[Q_ETA] / eta0, s[Q_ETA] / eta0, 1.016, 0.05);
    } else {
      c.a = 0.04 * nuc, c.run = 4000;
      RUN(&c, 8);
      double e1 = m[Q_ETA] / eta0, s1 = s[Q_ETA] / eta0;
      c.a = 0.08 * nuc, c.run = 2000;
      RUN(&c, 8);
      double e2 = m[Q_ETA] / eta0, s2 = s[Q_ETA] / eta0;
      printf("     eta/eta0 = %.5f +- %.5f (a = 0.04 nu_c), %.5f +- %.5f (0.08 nu_c)\n", e1, s1, e2, s2);
      verdict(&t, "elastic USF, eta / (5/16 sqrt(T/pi)) extrapolated to a* = 0, against 1.016",
              (4 * e1 - e2) / 3, sqrt(16 * s1 * s1 + s2 * s2) / 3, 1.016, 0.008);
    }
  }
  /* 4. steady inelastic USF, Enskog, phi = 0.05: the heating -a P_xy (with
   * the collisional P_xy from the virial) balances the collisional loss;
   * and at e = 0.99, where the distribution is nearly Maxwellian, P^k/P
   * is Enskog's 1/(1 + 2 (1 + e) phi chi). */
  {
    cfg_t c = {0};
    c.e = 0.7, c.phi = 0.05, c.a = 8.371110352988802, c.enskog = 1, c.N = 2000, c.dt_mft = 0.02;
    c.T0 = 500, c.warm = 20, c.run = 100 * L, c.seed = 41;
    RUN(&c, 4);
    verdict(&t, "USF e = 0.7 phi = 0.05: -a P_xy / loss rate (steady energy balance)", m[Q_BAL], s[Q_BAL], 1, 0.01 / sqrt(L));
    /* collisions conserve momentum, streaming keeps sum V_y = 0: |sum V| stays at rounding */
    verdict(&t, "USF e = 0.7 phi = 0.05: |sum V| / (N sqrt(T)) (momentum, largest over the run)", m[Q_MOM], s[Q_MOM], 0, 1e-10);
    if (!(m[Q_PCXY] > 0.05)) printf("FAIL collisional share of P_xy %g: not positive\n", m[Q_PCXY]), t.fail++;
    else t.pass++;
    c.e = 0.99, c.a = 0.6065484243656624, c.T0 = 96, c.warm = 100, c.run = 100 * L;
    RUN(&c, 4);
    double chi = chi_cs(0.05);
    verdict(&t, "USF e = 0.99 phi = 0.05: P^k/P against 1/(1 + 2 (1+e) phi chi)", m[Q_PK], s[Q_PK],
            1 / (1 + 2 * 1.99 * 0.05 * chi), 0.0012 / sqrt(L));
  }
#undef RUN
  printf("%d passed, %d failed\n", t.pass, t.fail);
  return t.fail != 0;
}
