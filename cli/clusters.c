/* SPDX-License-Identifier: GPL-3.0-or-later */
/* clusters.c - `sqwell clusters`: cluster statistics of a snapshot in the
 * extended XYZ layout of docs/clusters.md. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "sqwell_cluster.h"
#include "sqwell_md.h"

/* What the snapshot holds. */
typedef struct snapshot {
  size_t n;
  double *pos;            /* 3n */
  double L[3];
  double shift, time, gammadot;
  int has_shift, has_time, has_gammadot;
  const char *boundary;   /* from the file, or NULL (points into text) */
  sqw_md_boundary bkind;  /* its kind, when boundary is set */
} snapshot;

/* The file as lines: the text is cut in place at each '\n'. */
typedef struct reader {
  const cli_ctx *cx; /* messages go to its sink */
  const char *file;
  char *text, *next;
  long line;
} reader;

/* "sqwell: FILE:LINE: message" to the command's message sink; returns EXIT_USAGE.  Words of
 * the file go into the message through quote(). */
static int bad(const reader *r, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int bad(const reader *r, const char *fmt, ...) {
  va_list ap;
  quoted q;
  FILE *ef = r->cx && r->cx->errf ? r->cx->errf : stderr;
  fprintf(ef, "sqwell: %s:%ld: ", quote(&q, r->file), r->line);
  va_start(ap, fmt);
  vfprintf(ef, fmt, ap);
  va_end(ap);
  fputc('\n', ef);
  return EXIT_USAGE;
}

static char *next_line(reader *r) {
  char *s = r->next;
  if (!s) return NULL;
  char *nl = strchr(s, '\n');
  if (nl) {
    *nl = '\0';
    r->next = nl + 1;
  } else {
    r->next = NULL;
    if (!*s) return NULL; /* the empty remainder after the last '\n' */
  }
  r->line++;
  return s;
}

static int blank(int c) { return c == ' ' || c == '\t' || c == '\r'; }

/* Cuts the next blank-separated word out of *s (NULL when none). */
static char *word(char **s) {
  char *p = *s;
  while (blank((unsigned char)*p)) p++;
  if (!*p) return *s = p, NULL;
  char *w = p;
  while (*p && !blank((unsigned char)*p)) p++;
  if (*p) *p++ = '\0';
  *s = p;
  return w;
}

static int number(const reader *r, const char *w, const char *what, double *out) {
  quoted q;
  int why = parse_double(w, out);
  if (why == PARSE_NOT_DOUBLE)
    return bad(r, "%s: %s is not a double (need 0 or a magnitude from 2.2250738585072014e-308 "
                  "to 1.7976931348623157e+308)", what, quote(&q, w));
  if (why || !isfinite(*out))
    return bad(r, "%s: '%s' is not a finite decimal number", what, quote(&q, w));
  return EXIT_OK;
}

static int parse_lattice(const reader *r, char *v, snapshot *s) {
  double m[9];
  char *w;
  for (int i = 0; i < 9; i++) {
    if (!(w = word(&v))) return bad(r, "Lattice needs 9 numbers");
    int rc = number(r, w, "Lattice", &m[i]);
    if (rc) return rc;
  }
  if (word(&v)) return bad(r, "Lattice needs 9 numbers");
  for (int i = 0; i < 9; i++)
    if (i % 4 != 0 && m[i] != 0)
      return bad(r, "Lattice: the box must be orthorhombic (off-diagonal entries 0; "
                    "the Lees-Edwards offset goes in shift=)");
  for (int d = 0; d < 3; d++) {
    if (!(m[4 * d] > 0 && m[4 * d] <= SQW_CLUSTER_L_MAX))
      return bad(r, "Lattice: the diagonal entries must be > 0 and <= %g", SQW_CLUSTER_L_MAX);
    s->L[d] = m[4 * d];
  }
  return EXIT_OK;
}

/* Line 2: key=value pairs; *ncol gets 4 or 7 from Properties, else 0. */
static int parse_comment(reader *r, char *p, snapshot *s, int *ncol) {
  int have_lattice = 0, seen_props = 0;
  *ncol = 0;
  for (;;) {
    while (blank((unsigned char)*p)) p++;
    if (!*p) break;
    char *key = p;
    while (*p && *p != '=' && !blank((unsigned char)*p)) p++;
    if (*p != '=') {
      if (*p) *p = '\0';
      quoted q;
      return bad(r, "'%s' is not key=value", quote(&q, key));
    }
    *p++ = '\0';
    char *val = p;
    if (*p == '"') {
      val = ++p;
      while (*p && *p != '"') p++;
      quoted q;
      if (*p != '"') return bad(r, "%s: unterminated quoted value", quote(&q, key));
    } else {
      while (*p && !blank((unsigned char)*p)) p++;
    }
    if (*p) *p++ = '\0';
    int rc = EXIT_OK;
    if (strcmp(key, "Lattice") == 0) {
      if (have_lattice++) return bad(r, "Lattice given twice");
      rc = parse_lattice(r, val, s);
    } else if (strcmp(key, "Properties") == 0) {
      if (seen_props++) return bad(r, "Properties given twice");
      if (strcmp(val, "species:S:1:pos:R:3") == 0) *ncol = 4;
      else if (strcmp(val, "species:S:1:pos:R:3:vel:R:3") == 0) *ncol = 7;
      else {
        quoted q;
        return bad(r, "Properties=%s: need species:S:1:pos:R:3[:vel:R:3]", quote(&q, val));
      }
    } else if (strcmp(key, "shift") == 0) {
      if (s->has_shift++) return bad(r, "shift given twice");
      rc = number(r, val, "shift", &s->shift);
    } else if (strcmp(key, "time") == 0) {
      if (s->has_time++) return bad(r, "time given twice");
      rc = number(r, val, "time", &s->time);
    } else if (strcmp(key, "gammadot") == 0) {
      if (s->has_gammadot++) return bad(r, "gammadot given twice");
      rc = number(r, val, "gammadot", &s->gammadot);
    } else if (strcmp(key, "boundary") == 0) {
      if (s->boundary) return bad(r, "boundary given twice");
      if (sqw_md_boundary_parse(val, &s->bkind, NULL)) {
        quoted q;
        /* the words of the one name table, in its order */
        static const char *const words[] = {SQW_MD_BOUNDARY_NAMES};
        _Static_assert(sizeof words / sizeof words[0] == 3, "the message lists three kinds");
        return bad(r, "boundary=%s: need %s, %s or %s", quote(&q, val), words[0], words[1],
                   words[2]);
      }
      s->boundary = val;
    } /* other keys: ignored */
    if (rc) return rc;
  }
  if (!have_lattice) return bad(r, "no Lattice=\"Lx 0 0 0 Ly 0 0 0 Lz\"");
  return EXIT_OK;
}

/* Line 1: N, digits only; bounded by the file size (8 bytes a particle). */
static int parse_count(reader *r, char *p, size_t bytes, size_t *n) {
  char *w = word(&p), *end;
  if (!w || word(&p)) return bad(r, "line 1 must hold N alone");
  quoted q;
  for (char *c = w; *c; c++)
    if (!isdigit((unsigned char)*c))
      return bad(r, "N = '%s' is not a non-negative integer", quote(&q, w));
  errno = 0;
  unsigned long long v = strtoull(w, &end, 10);
  if (errno == ERANGE || v > bytes / 8)
    return bad(r, "N = %s: more particles than the file can hold", quote(&q, w));
  *n = (size_t)v;
  return EXIT_OK;
}

static int parse_particles(reader *r, snapshot *s, int ncol) {
  for (size_t i = 0; i < s->n; i++) {
    char *p = next_line(r);
    if (!p) {
      r->line++;
      return bad(r, "end of file: fewer particle lines than N");
    }
    char *w[8];
    int k = 0;
    while (k < 8 && (w[k] = word(&p))) k++;
    if (k != 4 && k != 7) return bad(r, "need 4 columns (species x y z) or 7 (with vx vy vz)");
    if (ncol && k != ncol)
      return bad(r, "%d columns, but %d from Properties or the first particle line", k, ncol);
    ncol = k;
    static const char *const name[3] = {"x", "y", "z"};
    for (size_t d = 0; d < 3; d++) {
      int rc = number(r, w[1 + d], name[d], &s->pos[3 * i + d]);
      if (rc) return rc;
    }
    for (int d = 4; d < k; d++) {
      double v;
      int rc = number(r, w[d], "velocity", &v);
      if (rc) return rc;
    }
  }
  for (char *p; (p = next_line(r));) {
    char *w = word(&p);
    quoted q;
    if (w) return bad(r, "text after the last particle ('%s'): one frame per file", quote(&q, w));
  }
  return EXIT_OK;
}

/* The whole of a regular file (not a device or pipe, which might never
 * end), NUL-terminated; NULL if it cannot be read. */
static char *slurp(const char *file, size_t *bytes) {
  struct stat pre; /* before the open, which would wait on a FIFO */
  if (stat(file, &pre) == 0 && !S_ISREG(pre.st_mode)) return NULL;
  FILE *fp = fopen(file, "rb");
  if (!fp) return NULL;
  struct stat sb;
  if (fstat(fileno(fp), &sb) != 0 || !S_ISREG(sb.st_mode)) {
    fclose(fp);
    return NULL;
  }
  size_t cap = 1 << 16, n = 0;
  char *buf = malloc(cap + 1);
  while (buf) {
    n += fread(buf + n, 1, cap - n, fp);
    if (n < cap) break;
    char *b = cap < ((size_t)-1) / 4 ? realloc(buf, 2 * cap + 1) : NULL;
    if (!b) free(buf);
    buf = b, cap *= 2;
  }
  int failed = ferror(fp);
  fclose(fp);
  if (!buf || failed) {
    free(buf);
    return NULL;
  }
  buf[n] = '\0';
  *bytes = n;
  return buf;
}

static int read_snapshot(const cli_ctx *cx, const char *file, snapshot *s, char **text) {
  size_t bytes = 0;
  reader r = {cx, file, NULL, NULL, 0};
  r.text = r.next = *text = slurp(file, &bytes);
  if (!r.text) {
    quoted q;
    cli_err(cx, "sqwell: %s: cannot read it as a regular file (--snapshot)\n", quote(&q, file));
    return EXIT_USAGE;
  }
  if (strlen(r.text) != bytes) {
    r.line = 1;
    return bad(&r, "the file holds a NUL byte: not a text file");
  }
  char *p = next_line(&r);
  int ncol = 0, rc;
  if (!p) return r.line = 1, bad(&r, "empty file");
  if ((rc = parse_count(&r, p, bytes, &s->n))) return rc;
  if (!(p = next_line(&r))) return r.line = 2, bad(&r, "no comment line with Lattice=");
  if ((rc = parse_comment(&r, p, s, &ncol))) return rc;
  s->pos = malloc((3 * s->n + 1) * sizeof *s->pos);
  if (!s->pos) {
    cli_err(cx, "sqwell: out of memory for %zu particles\n", s->n);
    return EXIT_NUM;
  }
  return parse_particles(&r, s, ncol);
}

static const char *const bc_words[] = {SQW_MD_BOUNDARY_NAMES, NULL}; /* index = value */

typedef struct clusters_args {
  const char *snapshot;
  double cutoff, shift;
  int boundary;
  long long kmin, kmax;
} clusters_args;
enum { CL_SNAPSHOT, CL_CUTOFF, CL_SHIFT, CL_BOUNDARY, CL_KMIN, CL_KMAX };
/* NAN / -1 / 0 without a default: the cutoff is lambda, the shift and the
 * boundary the file's, no fit */
static const opt_spec clusters_opts[] = {
    [CL_SNAPSHOT] = {.name = "snapshot", OPT_STR(clusters_args, snapshot), .required = 1, .meta = "FILE",
     .help = "extended XYZ snapshot (docs/clusters.md)"},
    [CL_CUTOFF] = {.name = "cutoff", OPT_NUM(clusters_args, cutoff), .lo = 0, .lo_open = 1, .hi = HUGE_VAL,
     .meta = "X", .help = "bond length, < half the box (default lambda)"},
    [CL_SHIFT] = {.name = "shift", OPT_NUM(clusters_args, shift), OPT_ANY, .meta = "D",
     .help = "Lees-Edwards offset (default the file's shift=, else 0)"},
    [CL_BOUNDARY] = {.name = "boundary", OPT_ENUM(clusters_args, boundary, bc_words),
     .help = "default the file's boundary=, else lees-edwards"},
    [CL_KMIN] = {.name = "kmin", OPT_INT(clusters_args, kmin), .lo = 1, .hi = 1e15, .meta = "A",
     .help = "fit c_k ~ k^-beta over kmin <= k <= kmax (with --kmax)"},
    [CL_KMAX] = {.name = "kmax", OPT_INT(clusters_args, kmax), .lo = 1, .hi = 1e15, .meta = "B",
     .help = "the fit's largest size, > kmin (with --kmin)"},
};

/* lambda is the default --cutoff, and no more */
static const char *clusters_unused(const cli_ctx *cx, int g, char *buf, size_t n) {
  if (g != G_LAMBDA || !cx->given[CL_CUTOFF].name) return NULL;
  snprintf(buf, n, "lambda is the default of --cutoff, and --cutoff = %s is given",
           OPT_QUOTED(cx, CL_CUTOFF));
  return buf;
}

/* --kmin/--kmax: both or neither, kmin < kmax. */
static int check_clusters(cli_ctx *cx) {
  const clusters_args *a = cx->args;
  if (!a->kmin && !a->kmax) return EXIT_OK;
  if (a->kmin && a->kmax && a->kmin < a->kmax) return EXIT_OK;
  cli_err(cx, "sqwell: --kmin = %s, --kmax = %s: need both, integers with 1 <= kmin < kmax\n",
          a->kmin ? OPT_QUOTED(cx, CL_KMIN) : "(none)", a->kmax ? OPT_QUOTED(cx, CL_KMAX) : "(none)");
  return EXIT_USAGE;
}

/* beta of c_k ~ k^(-beta) over [kmin, kmax] (sqw_fit_powerlaw). */
static int fit_beta(const cli_ctx *cx, doc *d, const size_t *hist, size_t n, size_t kmin,
                    size_t kmax) {
  if (kmax > n) {
    cli_err(cx, "sqwell: --kmax = %zu: the snapshot has only N = %zu particles\n", kmax, n);
    return EXIT_USAGE;
  }
  double *counts = malloc((kmax + 1) * sizeof *counts);
  if (!counts) {
    cli_err(cx, "sqwell: out of memory\n");
    return EXIT_NUM;
  }
  if (kmin + 2 > kmax) { /* the ML fit's least range, said in the options' words */
    free(counts);
    cli_err(cx, "sqwell: --kmin = %s, --kmax = %s: need kmax >= kmin + 2 (three sizes at least)\n",
            OPT_QUOTED(cx, CL_KMIN), OPT_QUOTED(cx, CL_KMAX));
    return EXIT_USAGE;
  }
  for (size_t k = 0; k <= kmax; k++) counts[k] = (double)hist[k];
  sqw_fit_powerlaw_result ml, ll;
  sqw_error err = {0}, lerr = {0};
  int st = sqw_fit_powerlaw_ml(counts, kmax + 1, kmin, kmax, &ml, &err);
  int lst = st ? st : sqw_fit_powerlaw(counts, kmax + 1, kmin, kmax, &ll, &lerr);
  free(counts);
  if (st) return report(cx, st, &err);
  doc_num(d, "beta", ml.beta);
  doc_num(d, "beta_err", ml.beta_err);
  doc_num(d, "beta_chi2_dof", ml.chi2_dof); /* the Poisson deviance per dof */
  doc_num(d, "beta_bins", (double)ml.n_used);
  /* the log-log fit needs non-empty bins the ML fit does not: absent is
   * null with its reason on stderr, not a failure of the command */
  if (lst) {
    cli_err(cx, "sqwell: warning: beta_loglog: %s\n", lerr.message);
    doc_null(d, "beta_loglog");
    doc_null(d, "beta_loglog_err");
    doc_null(d, "beta_loglog_bins");
  } else {
    doc_num(d, "beta_loglog", ll.beta);
    doc_num(d, "beta_loglog_err", ll.beta_err);
    doc_num(d, "beta_loglog_bins", (double)ll.n_used);
  }
  return EXIT_OK;
}

/* What sqw_cluster_find would refuse in its own words (cutoff, pos[i]), said
 * in the user's: the option as typed, or FILE:LINE of the particle. */
static int check_fit(const cli_ctx *cx, const char *file, const snapshot *s, double cutoff,
                     int periodic_y) {
  double Lmin = fmin(s->L[0], fmin(s->L[1], s->L[2]));
  const clusters_args *a = cx->args;
  quoted q;
  if (!(cutoff < Lmin / 2)) {
    char range[160];
    opt_range_text(range, sizeof range, "cutoff", 0, 1, Lmin / 2, 1, 0, 1);
    if (!isnan(a->cutoff))
      cli_err(cx, "sqwell: --cutoff = %s is out of range: need %s, half the smallest side of "
              "%s's box\n", OPT_QUOTED(cx, CL_CUTOFF), range, quote(&q, file));
    else
      cli_err(cx, "sqwell: the cutoff (lambda = %.17g, no --cutoff given) must be below "
              "%.17g, half the smallest side of %s's box\n", cutoff, Lmin / 2, quote(&q, file));
    return EXIT_USAGE;
  }
  for (size_t i = 0; periodic_y && i < s->n; i++)
    if (fabs(s->pos[3 * i + 1]) > 0x1p50 * s->L[1]) {
      cli_err(cx, "sqwell: %s:%zu: y = %g: need |y| <= 2^50 Ly with periodic or "
              "Lees-Edwards images (or --boundary walls)\n", quote(&q, file), i + 3, s->pos[3 * i + 1]);
      return EXIT_USAGE;
    }
  return EXIT_OK;
}

static int cmd_clusters(cli_ctx *cx, doc *d) {
  const clusters_args *a = cx->args;
  const char *file = a->snapshot;
  double cutoff = isnan(a->cutoff) ? cx->params.lambda : a->cutoff;
  size_t kmin = (size_t)a->kmin, kmax = (size_t)a->kmax;
  int rc;
  snapshot s = {0};
  char *text = NULL;
  rc = read_snapshot(cx, file, &s, &text);
  size_t *hist = NULL;
  if (rc) goto done;
  /* the option, else the file's boundary=, else md's default */
  sqw_md_params dp;
  sqw_md_params_default(&dp);
  sqw_md_boundary b = a->boundary >= 0 ? (sqw_md_boundary)a->boundary
                      : s.boundary        ? s.bkind
                                          : dp.boundary;
  double shift = !isnan(a->shift) ? a->shift : s.has_shift ? s.shift : 0;
  /* the offset as the images see it, in [0, Lx) (fmod is exact): what the
   * output says is the shift used, whatever multiple of Lx was added */
  shift = fmod(shift, s.L[0]);
  if (shift < 0) shift += s.L[0];
  if (!(shift < s.L[0])) shift = 0; /* -tiny + Lx rounded to Lx */
  shift += 0.0;                     /* -0 (fmod keeps the sign) is 0 */
  sqw_cluster_box box;
  sqw_error berr = {0};
  if (sqw_md_boundary_box(b, s.L, shift, &box, &berr)) {
    rc = report(cx, SQW_EINVAL, &berr);
    goto done;
  }
  if ((rc = check_fit(cx, file, &s, cutoff, box.periodic_y))) goto done;
  hist = malloc((s.n + 1) * sizeof *hist);
  if (!hist) {
    cli_err(cx, "sqwell: out of memory\n");
    rc = EXIT_NUM;
    goto done;
  }
  sqw_cluster_stats st;
  sqw_error err = {0};
  int status = sqw_cluster_find(s.pos, s.n, &box, cutoff, NULL, hist, &st, &err);
  if (status) {
    rc = report(cx, status, &err);
    goto done;
  }
  doc_num(d, "n", (double)st.n);
  doc_num(d, "Lx", s.L[0]);
  doc_num(d, "Ly", s.L[1]);
  doc_num(d, "Lz", s.L[2]);
  doc_str(d, "boundary", sqw_md_boundary_name(b));
  doc_num(d, "shift", box.shift);
  doc_num(d, "cutoff", cutoff);
  if (s.has_time) doc_num(d, "time", s.time); else doc_null(d, "time");
  if (s.has_gammadot) doc_num(d, "gammadot", s.gammadot); else doc_null(d, "gammadot");
  doc_num(d, "n_clusters", (double)st.n_clusters);
  doc_num(d, "largest", (double)st.largest);
  doc_num(d, "M2", st.M2);
  if (kmax && (rc = fit_beta(cx, d, hist, s.n, kmin, kmax))) goto done;
  doc_str(d, "snapshot", file); /* last: 0.2.0's columns keep their places */
  /* c_k = n_k / N for the sizes that occur */
  doc_list(d, "sizes");
  for (size_t k = 1, rows = 0; k <= s.n && rc == EXIT_OK; k++) {
    if (!hist[k]) continue;
    row *r = doc_row(d);
    if (!r) break;
    row_num(r, "k", (double)k);
    row_num(r, "n_k", (double)hist[k]);
    row_num(r, "c_k", (double)hist[k] / (double)s.n);
    if (++rows % 256 == 0) rc = emit_rows(cx, d); /* the rows stream */
  }
done:
  free(hist);
  free(s.pos);
  free(text);
  return rc;
}

const command cmd_clusters_def = {
    "clusters", "cluster statistics (n_clusters, M2, largest, c_k) of an extended XYZ snapshot",
    CMD_OPTS(clusters_opts, clusters_args), FMT_TEXT, MODEL_NONE, check_clusters, cmd_clusters,
    .globals = GU(G_LAMBDA) | GU(G_FORMAT), .indifferent = GU_MODEL & ~GU(G_LAMBDA),
    .unused = clusters_unused};
