/* SPDX-License-Identifier: GPL-3.0-or-later */
/* md_checkpoint.c - checkpoint and restart of a simulation (docs/md.md
 * "Checkpoint and restart"): the whole engine state (the struct and every
 * array it owns) and, optionally, the series of a sampled run, in one
 * file that a restart continues bitwise.
 *
 * File (native byte order; a file of the other order is refused):
 *   header, 64 bytes:
 *     magic "SQWMDCK\n" | u32 format version | u32 0x01020304 (order) |
 *     char[16] library version (NUL-terminated, the bytes after the NUL
 *     0: 22-31 for "0.5.0") | u64 layout fingerprint |
 *     u64 payload length | u64 checksum of the payload | u64 0 (56-63);
 *   the reserved bytes are written 0 and a file whose are not is refused
 *   (the checksum covers the payload only: they would pass unseen)
 *   payload:
 *     the struct sqw_md, its pointers zeroed;
 *     for each entry of md_arrays, in order: u64 count, count elements
 *     (a packed array row by row: row i's first ncap[i] slots);
 *     the run: 3 doubles (time, sample, discard), u64 clusters, u64 has_run,
 *     u64 ns, ns sqw_md_sample.
 * Checksum: FNV-1a 64 over the payload taken as 8-byte words (the tail
 * bytewise), so it runs at memory speed.  Written to DIR/.sqw-ck-H.tmp
 * (H: 16 hex digits of FNV-1a 64 of PATH's last name; short, so that any
 * name the folder takes works, and fixed, so that the next write replaces
 * what a killed one left) in the same folder, fsync'd, renamed over the
 * target, the folder fsync'd: a crash at any moment leaves the old file or
 * the new one. */
#include <errno.h>
#include <fcntl.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "md_internal.h"
#include "md_runs.h"

#define CK_MAGIC "SQWMDCK\n"
/* 2 (0.5.2): the particle record split into md_part (hot), md_event and md_guard */
#define CK_FORMAT 2u
#define CK_ORDER 0x01020304u
#define CK_HEADER 64

/* ---- the table of owned arrays ---------------------------------------- */

/* How many elements an array holds, from the struct's own sizes. */
enum { CK_N, CK_NBUCKET, CK_NC2, CK_CAP, CK_CAP_USED, CK_NHEAP, CK_HEAP_CAP, CK_NRING, CK_OCC };

static size_t ck_count(const sqw_md *md, int kind) {
  size_t n = md->n, nc = md->nc > 0 ? (size_t)md->nc : 0;
  switch (kind) {
    case CK_N: return n;
    case CK_NBUCKET: return md->nbucket > 0 ? (size_t)md->nbucket : 0;
    case CK_NC2: return nc * nc;
    case CK_CAP: return n * (md->maxcap > 0 ? (size_t)md->maxcap : 0);
    case CK_CAP_USED: { /* the rows' used slots (0 before ncap is known) */
      size_t u = 0;
      for (size_t i = 0; md->ncap && i < n; i++) u += md->ncap[i];
      return u;
    }
    case CK_NHEAP: return md->nheap > 0 ? (size_t)md->nheap : 0;
    case CK_HEAP_CAP: return md->heap_cap > 0 ? (size_t)md->heap_cap : 0;
    case CK_NRING: return md->nring > 0 ? (size_t)md->nring : 0;
    case CK_OCC: return (nc * nc * nc + 63) / 64;
    default: return 0;
  }
}

typedef struct md_array {
  const char *name;
  size_t off, size; /* offset of the pointer member, element size */
  int count, cap;   /* elements stored, elements allocated (ck_count) */
  int packed;       /* 1: rows of maxcap slots, row i's first ncap[i] stored */
} md_array;

#define MD_ARRAY(member, count, cap) \
  {#member, offsetof(sqw_md, member), sizeof *((sqw_md *)0)->member, count, cap, 0}
/* the captured partners: most rows are nearly empty (ncap precedes it) */
#define MD_PACKED(member, count, cap) \
  {#member, offsetof(sqw_md, member), sizeof *((sqw_md *)0)->member, count, cap, 1}

/* EVERY array that struct sqw_md owns, once (a new array is one line
 * here; its allocation stays in sqw_md_new).  The checkpoint stores each
 * one's first `count` elements and a restore allocates `cap`. */
static const md_array md_arrays[] = {
    MD_ARRAY(part, CK_N, CK_N),
    MD_ARRAY(ev, CK_N, CK_N),
    MD_ARRAY(guard, CK_N, CK_N),
    MD_ARRAY(head, CK_NBUCKET, CK_NBUCKET),
    MD_ARRAY(ihead, CK_NC2, CK_NC2),
    MD_ARRAY(ncap, CK_N, CK_N),
    MD_PACKED(cap, CK_CAP_USED, CK_CAP),
    MD_ARRAY(heap, CK_NHEAP, CK_HEAP_CAP),
    MD_ARRAY(ring, CK_NRING, CK_NRING),
    MD_ARRAY(id, CK_N, CK_N),
    MD_ARRAY(slot, CK_N, CK_N),
    MD_ARRAY(occ, CK_OCC, CK_OCC),
};
#define MD_NARRAYS (sizeof md_arrays / sizeof md_arrays[0])

/* A tripwire for whoever changes struct sqw_md: a pointer member missing
 * from md_arrays would be restored as the writer's address.  When this
 * fails, list any new owned array above (and any new field in
 * layout_fingerprint), then set the new size here. */
_Static_assert(sizeof(void *) != 8 || sizeof(sqw_md) == 1032,
               "struct sqw_md changed: update md_arrays, layout_fingerprint and this size");

static void *array_get(const sqw_md *md, const md_array *a) {
  void *p;
  memcpy(&p, (const char *)md + a->off, sizeof p);
  return p;
}
static void array_set(sqw_md *md, const md_array *a, void *p) {
  memcpy((char *)md + a->off, &p, sizeof p);
}

/* The struct as stored: every pointer it holds zeroed. */
static void struct_image(const sqw_md *md, sqw_md *img) {
  memcpy(img, md, sizeof *img);
  for (size_t k = 0; k < MD_NARRAYS; k++) array_set(img, &md_arrays[k], NULL);
  img->ck_s = NULL;
  img->ck_n = 0;
  img->progress = NULL;
  img->progress_ctx = NULL;
  img->ck_has_run = 0;
  memset(&img->ck_run, 0, sizeof img->ck_run);
}

/* ---- checksum and layout fingerprint ----------------------------------- */

#define FNV_OFFSET 14695981039346656037ULL
#define FNV_PRIME 1099511628211ULL

typedef struct ck_sum {
  uint64_t h;
  unsigned char tail[8];
  size_t ntail;
} ck_sum;

static void sum_word(ck_sum *c, uint64_t w) { c->h = (c->h ^ w) * FNV_PRIME; }

/* FNV-1a over 8-byte words of the byte stream (however it is cut into
 * calls); sum_end folds the last 0-7 bytes in bytewise. */
static void sum_add(ck_sum *c, const void *data, size_t n) {
  const unsigned char *b = data;
  while (n && c->ntail) {
    c->tail[c->ntail++] = *b++, n--;
    if (c->ntail == 8) {
      uint64_t w;
      memcpy(&w, c->tail, 8);
      sum_word(c, w);
      c->ntail = 0;
    }
  }
  for (; n >= 8; b += 8, n -= 8) {
    uint64_t w;
    memcpy(&w, b, 8);
    sum_word(c, w);
  }
  if (n) { /* n < 8 here, and the tail was emptied above */
    memcpy(c->tail, b, n & 7);
    c->ntail = n & 7;
  }
}

static uint64_t sum_end(const ck_sum *c) {
  uint64_t h = c->h;
  for (size_t i = 0; i < c->ntail; i++) h = (h ^ c->tail[i]) * FNV_PRIME;
  return h;
}

/* A hash of the sizes and field offsets of everything stored raw: any
 * change of the structs' layout makes old files foreign. */
static uint64_t layout_fingerprint(void) {
#define F(T, f) offsetof(T, f)
  const uint64_t v[] = {
      sizeof(sqw_md), sizeof(md_part), sizeof(md_event), sizeof(md_guard), sizeof(md_slot),
      sizeof(sqw_md_params), sizeof(sqw_md_sample), sizeof(void *), sizeof(size_t),
      MD_NARRAYS, SQW_MD_EV_KINDS,
      F(md_part, r), F(md_part, v), F(md_part, t), F(md_part, next), F(md_part, cell),
      F(md_event, coll), F(md_event, where), F(md_event, prev), F(md_event, icell),
      F(md_event, inext), F(md_event, iprev), F(md_event, ci), F(md_event, pkind),
      F(md_event, xkind), F(md_guard, hit_t0), F(md_guard, hits), F(md_guard, pad),
      F(md_event, tp), F(md_event, tx), F(md_event, partner), F(md_event, pcoll),
      F(md_event, cnext), F(md_event, cprev),
      F(md_slot, t), F(md_slot, i),
      F(sqw_md_params, cells), F(sqw_md_params, phi), F(sqw_md_params, e),
      F(sqw_md_params, lambda), F(sqw_md_params, eps), F(sqw_md_params, gammadot),
      F(sqw_md_params, T0), F(sqw_md_params, boundary), F(sqw_md_params, wall),
      F(sqw_md_params, seed), F(sqw_md_params, cell_width),
      F(sqw_md_params, collapse_hits), F(sqw_md_params, collapse_time),
      F(sqw_md_params, reserved),
      F(sqw_md, p), F(sqw_md, n), F(sqw_md, L), F(sqw_md, half_L), F(sqw_md, range),
      F(sqw_md, range2), F(sqw_md, lambda2), F(sqw_md, cell_side), F(sqw_md, inv_cell_side),
      F(sqw_md, le_speed), F(sqw_md, wall_speed), F(sqw_md, nc), F(sqw_md, ncells),
      F(sqw_md, nbucket), F(sqw_md, le), F(sqw_md, walls), F(sqw_md, now), F(sqw_md, le_offset),
      F(sqw_md, maxcap),
      F(sqw_md, nheap), F(sqw_md, heap_cap), F(sqw_md, nring), F(sqw_md, ring_count),
      F(sqw_md, cal_ovf), F(sqw_md, cal_w), F(sqw_md, cal_inv_w), F(sqw_md, cal_t0),
      F(sqw_md, cal_cur), F(sqw_md, cal_mark_t), F(sqw_md, cal_pops), F(sqw_md, inside),
      F(sqw_md, events), F(sqw_md, S), F(sqw_md, intS), F(sqw_md, W), F(sqw_md, dissipated),
      F(sqw_md, wall_dK), F(sqw_md, wall_px), F(sqw_md, t_obs), F(sqw_md, int_inside),
      F(sqw_md, w_t0), F(sqw_md, w_intS), F(sqw_md, w_W), F(sqw_md, w_wall_px),
      F(sqw_md, w_int_inside), F(sqw_md, w_events), F(sqw_md, K0U0), F(sqw_md, omega1),
      F(sqw_md, bytes), F(sqw_md, heap_ready), F(sqw_md, renumber_every),
      F(sqw_md, renumber_left), F(sqw_md, renumbers), F(sqw_md, bshift)};
#undef F
  ck_sum c = {FNV_OFFSET, {0}, 0};
  for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) sum_word(&c, v[i]);
  for (size_t k = 0; k < MD_NARRAYS; k++) {
    const md_array *a = &md_arrays[k];
    sum_word(&c, a->off), sum_word(&c, a->size), sum_word(&c, (uint64_t)a->count);
    sum_word(&c, (uint64_t)a->cap), sum_word(&c, (uint64_t)a->packed);
    sum_add(&c, a->name, strlen(a->name));
  }
  return sum_end(&c);
}

/* ---- the header -------------------------------------------------------- */

typedef struct ck_header {
  char magic[8];
  uint32_t format, order;
  char version[16];
  uint64_t layout, length, checksum;
  uint64_t zero; /* 0 (room for a later field) */
} ck_header;
_Static_assert(sizeof(ck_header) == CK_HEADER, "the header is 64 bytes");

/* The run section after the arrays. */
typedef struct ck_run {
  double time, sample, discard;
  uint64_t clusters, has_run, ns;
} ck_run;

static uint64_t payload_length(const sqw_md *md, size_t ns) {
  uint64_t len = sizeof(sqw_md);
  for (size_t k = 0; k < MD_NARRAYS; k++)
    len += 8 + (uint64_t)ck_count(md, md_arrays[k].count) * md_arrays[k].size;
  return len + sizeof(ck_run) + (uint64_t)ns * sizeof(sqw_md_sample);
}

/* ---- writing ------------------------------------------------------------ */

#define CK_BUF ((size_t)1 << 20)
typedef struct ck_out {
  int fd;
  ck_sum sum;
  int failed; /* errno of the first failed write, or 0 */
  char *buf;  /* CK_BUF bytes: small pieces are gathered here */
  size_t nbuf;
} ck_out;

static void out_raw(ck_out *o, const char *b, size_t n) {
  while (n && !o->failed) {
    ssize_t w = write(o->fd, b, n > ((size_t)1 << 30) ? (size_t)1 << 30 : n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      o->failed = w < 0 ? errno : EIO;
      break;
    }
    b += w, n -= (size_t)w;
  }
}

static void out_flush(ck_out *o) {
  out_raw(o, o->buf, o->nbuf);
  o->nbuf = 0;
}

static void out_put(ck_out *o, const void *data, size_t n) {
  sum_add(&o->sum, data, n);
  if (o->nbuf + n > CK_BUF) out_flush(o);
  if (n >= CK_BUF) out_raw(o, data, n);
  else memcpy(o->buf + o->nbuf, data, n), o->nbuf += n;
}

/* An array's stored elements (a packed one row by row). */
static void out_array(ck_out *o, const sqw_md *md, const md_array *a) {
  const char *p = array_get(md, a);
  if (!a->packed) {
    out_put(o, p, ck_count(md, a->count) * a->size);
    return;
  }
  size_t row = (size_t)md->maxcap * a->size;
  for (size_t i = 0; i < md->n; i++) out_put(o, p + i * row, md->ncap[i] * a->size);
}

/* The folder of path, for the temporary name and the fsync after the
 * rename ("." when path has no slash). */
/* A path as messages show it: whole up to CK_SHOWN - 1 bytes, else its
 * head and tail (the file's name) around "...", so that the reason after
 * it always fits in sqw_error.message. */
#define CK_SHOWN 72
static const char *ck_shown(const char *path, char buf[CK_SHOWN]) {
  size_t n = strlen(path);
  if (n < CK_SHOWN) return path;
  snprintf(buf, CK_SHOWN, "%.24s...%s", path, path + n - (CK_SHOWN - 1 - 27));
  return buf;
}

static char *dir_of(const char *path) {
  const char *s = strrchr(path, '/');
  size_t n = s ? (size_t)(s - path) : 1;
  if (s == path) n = 1; /* "/file" */
  char *d = malloc(n + 1);
  if (!d) return NULL;
  if (s) memcpy(d, path, n); else d[0] = '.';
  d[n] = 0;
  return d;
}

/* The checks of a target path and its temporary file opened (created or
 * truncated) for writing: the one place that says what a checkpoint path
 * may be, used by the writer and by sqwi_md_checkpoint_path_check before
 * a run.  On success *tmp and *dir are the caller's to free and *fd its
 * to close; on failure nothing is left behind. */
static int ck_open_tmp(const char *path, const char *shown, char **tmp_out, char **dir_out,
                       int *fd, sqw_error *err) {
  int st;
  if (!*path) return sqwi_fail_param(err, SQW_EINVAL, "path", -1, NAN, "path is empty");
  /* a device or a folder is never renamed over */
  struct stat sb;
  if (stat(path, &sb) == 0 && !S_ISREG(sb.st_mode))
    return sqwi_fail_param(err, SQW_EINVAL, "path", -1, NAN,
                          "checkpoint '%s' exists and is not a regular file", shown);
  size_t plen = strlen(path);
  char *tmp = malloc(plen + 32), *dir = dir_of(path);
  if (!tmp || !dir) {
    free(tmp), free(dir);
    return sqwi_fail(err, SQW_ENOMEM, "out of memory for the checkpoint's name");
  }
  /* one fixed name per target: a write killed part-way leaves it, the
   * next write replaces it (a run killed at every wall-time limit does not
   * pile them up); one writer per checkpoint at a time.  Short whatever
   * the target's name: PATH.tmp would not exist for a name near NAME_MAX */
  const char *slash = strrchr(path, '/'), *base = slash ? slash + 1 : path;
  /* a name its folder cannot take fails only at the rename, after the
   * whole write (reported as an I/O failure): refused here */
  long name_max = pathconf(dir, _PC_NAME_MAX);
  if (name_max > 0 && strlen(base) > (size_t)name_max) {
    free(tmp), free(dir);
    return sqwi_fail_param(err, SQW_EINVAL, "path", -1, NAN,
                           "checkpoint '%s': a name of %zu bytes, more than its folder takes "
                           "(%ld)", shown, strlen(base), name_max);
  }
  uint64_t hb = FNV_OFFSET;
  for (const unsigned char *c = (const unsigned char *)base; *c; c++) hb = (hb ^ *c) * FNV_PRIME;
  size_t dn = (size_t)(base - path);
  memcpy(tmp, path, dn);
  snprintf(tmp + dn, plen + 32 - dn, ".sqw-ck-%016llx.tmp", (unsigned long long)hb);
  if ((*fd = open(tmp, O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0644)) < 0) {
    st = sqwi_fail_param(err, SQW_EINVAL, "path", -1, NAN, "checkpoint '%s': cannot create its temporary file '%s' in "
                  "its folder (%s)", shown, tmp + dn, strerror(errno));
    free(tmp), free(dir);
    return st;
  }
  *tmp_out = tmp, *dir_out = dir;
  return SQW_OK;
}

int sqwi_md_checkpoint_path_check(const char *path, sqw_error *err) {
  int st, fd;
  if ((st = sqwi_check_ptr(err, "path", path))) return st;
  char sbuf[CK_SHOWN], *tmp, *dir;
  if ((st = ck_open_tmp(path, ck_shown(path, sbuf), &tmp, &dir, &fd, err))) return st;
  close(fd);
  unlink(tmp); /* the write creates it again */
  free(tmp), free(dir);
  return SQW_OK;
}

SQW_API int sqw_md_checkpoint_write(const sqw_md *md, const sqw_md_run_opts *o,
                                    const sqw_md_sample *s, size_t ns, const char *path,
                                    sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "md", md)) || (st = sqwi_check_ptr(err, "path", path))) return st;
  if (ns && !s) return sqwi_check_ptr(err, "s", s);
  if (ns && !o) return sqwi_check_ptr(err, "o", o);
  if (ns > SQW_MD_MAX_SAMPLES)
    return sqwi_fail_param(err, SQW_EINVAL, "ns", -1, (double)ns,
                          "ns = %zu samples is out of range: at most %d (SQW_MD_MAX_SAMPLES)",
                          ns, SQW_MD_MAX_SAMPLES);
  /* the run as sqw_md_run_from checks it, and its series against it and
   * against md's clock: what the file carries, a restart trusts */
  if (o && (st = sqwi_md_series_check(o, s, ns, md->now, err))) return st;
  char sbuf[CK_SHOWN], *tmp, *dir;
  const char *shown = ck_shown(path, sbuf);
  ck_out out = {-1, {FNV_OFFSET, {0}, 0}, 0, NULL, 0};
  if ((st = ck_open_tmp(path, shown, &tmp, &dir, &out.fd, err))) return st;
  if (!(out.buf = malloc(CK_BUF))) {
    close(out.fd), unlink(tmp);
    free(tmp), free(dir);
    return sqwi_fail(err, SQW_ENOMEM, "out of memory for the checkpoint's buffer");
  }
  ck_header h;
  memset(&h, 0, sizeof h);
  memcpy(h.magic, CK_MAGIC, 8);
  h.format = CK_FORMAT, h.order = CK_ORDER;
  snprintf(h.version, sizeof h.version, "%s", sqw_version());
  h.layout = layout_fingerprint();
  h.length = payload_length(md, ns);
  /* the header's place first; it is written again with the checksum */
  if (write(out.fd, &h, sizeof h) != (ssize_t)sizeof h) out.failed = errno ? errno : EIO;
  sqw_md img;
  struct_image(md, &img);
  out_put(&out, &img, sizeof img);
  for (size_t k = 0; k < MD_NARRAYS && !out.failed; k++) {
    const md_array *a = &md_arrays[k];
    uint64_t cnt = ck_count(md, a->count);
    out_put(&out, &cnt, sizeof cnt);
    out_array(&out, md, a);
  }
  ck_run run = {0};
  if (o) run.time = o->time, run.sample = o->sample, run.discard = o->discard;
  if (o) run.clusters = (uint64_t)o->clusters, run.has_run = 1;
  run.ns = ns;
  out_put(&out, &run, sizeof run);
  if (ns) out_put(&out, s, ns * sizeof *s);
  out_flush(&out);
  free(out.buf);
  h.checksum = sum_end(&out.sum);
  if (!out.failed && pwrite(out.fd, &h, sizeof h, 0) != (ssize_t)sizeof h)
    out.failed = errno ? errno : EIO;
  if (!out.failed && fsync(out.fd) != 0) out.failed = errno;
  if (close(out.fd) != 0 && !out.failed) out.failed = errno;
  if (!out.failed && rename(tmp, path) != 0) out.failed = errno;
  if (out.failed) {
    unlink(tmp);
    st = sqwi_fail(err, SQW_EIO, "checkpoint '%s': cannot write it (%s); the old file is "
                  "left as it was", shown, strerror(out.failed));
  } else {
    /* the rename itself survives a crash once the folder is synced */
    int dfd = open(dir, O_RDONLY);
    if (dfd >= 0) fsync(dfd), close(dfd);
    st = SQW_OK;
  }
  free(tmp), free(dir);
  return st;
}

/* ---- reading ------------------------------------------------------------ */

typedef struct ck_in {
  FILE *fp;
  ck_sum sum;
  uint64_t left; /* payload bytes not yet read */
  int short_read;
} ck_in;

static int in_get(ck_in *in, void *data, size_t n) {
  if (in->short_read || n > in->left) return in->short_read = 1, -1;
  if (n && fread(data, 1, n, in->fp) != n) return in->short_read = 1, -1;
  in->left -= n;
  sum_add(&in->sum, data, n);
  return 0;
}

/* The struct's sizes against its own parameters: a file that passed the
 * checksum but was written by something else must not size the
 * allocations (memory stays bounded by the file's length). */
static const char *struct_inconsistent(const sqw_md *m) {
  const sqw_md_params *p = &m->p;
  if (sqw_md_params_check(p, NULL)) return "its parameters are invalid";
  if (m->n != (size_t)4 * p->cells * p->cells * p->cells) return "n is not 4 cells^3";
  if (m->nc < 4 || m->nc > MD_NC_MAX || m->ncells != m->nc * m->nc * m->nc)
    return "the cell grid is inconsistent";
  /* the list heads cover runs of 2^bshift cells (md_init.c) */
  if (m->bshift < 0 || m->bshift > 30 || m->nbucket != ((m->ncells - 1) >> m->bshift) + 1 ||
      (double)m->nbucket > 4.0 * MD_BUCKETS_PER_PARTICLE * (double)m->n + 1)
    return "the bucket count is inconsistent";
  if (m->nring < 1 || (m->nring & (m->nring - 1)) || (size_t)m->nring < m->n ||
      (size_t)m->nring >= 2 * m->n + 1)
    return "the calendar ring is inconsistent";
  if (m->maxcap != (p->eps > 0 ? md_maxcap(p->lambda) : 0)) return "maxcap is inconsistent";
  if (m->heap_cap < 64 || m->nheap < 0 || m->nheap > m->heap_cap || (size_t)m->nheap > m->n ||
      (size_t)m->heap_cap > 2 * m->n + 64)
    return "the calendar heap is inconsistent";
  if (m->ring_count < 0 || (size_t)m->ring_count > m->n || m->cal_ovf < -1 ||
      (size_t)(m->cal_ovf + 1) > m->n)
    return "the calendar lists are inconsistent";
  if (m->le != (p->boundary == SQW_MD_LEES_EDWARDS) || m->walls != (p->boundary == SQW_MD_WALLS))
    return "the boundary is inconsistent";
  if (m->progress_left < 1 || m->progress_left > SQW_MD_PROGRESS_EVENTS)
    return "the progress count is inconsistent";
  return NULL;
}

static int refuse(sqw_error *err, const char *path, const char *why) {
  return sqwi_fail_param(err, SQW_EINVAL, "path", -1, NAN, "checkpoint '%s' is refused: %s", path, why);
}

SQW_API int sqw_md_checkpoint_read(const char *path, sqw_md **out, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "path", path)) || (st = sqwi_check_ptr(err, "out", out))) return st;
  char sbuf[CK_SHOWN];
  const char *shown = ck_shown(path, sbuf);
  struct stat pre; /* before the open, which would wait on a FIFO */
  if (stat(path, &pre) == 0 && !S_ISREG(pre.st_mode))
    return sqwi_fail_param(err, SQW_EINVAL, "path", -1, NAN, "checkpoint '%s': not a regular file", shown);
  FILE *fp = fopen(path, "rb");
  if (!fp) return sqwi_fail_param(err, SQW_EINVAL, "path", -1, NAN, "checkpoint '%s': cannot open it (%s)", shown,
                           strerror(errno));
  sqw_md *md = NULL;
  ck_header h;
  struct stat sb;
  char why[160];
  memset(&h, 0, sizeof h);
  if (fread(&h, 1, sizeof h, fp) != sizeof h || memcmp(h.magic, CK_MAGIC, 8) != 0) {
    /* shorter than a header with the right magic is truncated, else foreign */
    int trunc = !ferror(fp) && memcmp(h.magic, CK_MAGIC, 8) == 0;
    fclose(fp);
    return refuse(err, shown, trunc ? "truncated (shorter than its header)"
                                   : "not a checkpoint of sqwell md (no SQWMDCK magic)");
  }
  if (h.order != CK_ORDER) {
    fclose(fp);
    return refuse(err, shown, "written on a machine of the other byte order");
  }
  if (h.format != CK_FORMAT) {
    snprintf(why, sizeof why, "format version %u, this library reads version %u",
             (unsigned)h.format, CK_FORMAT);
    fclose(fp);
    return refuse(err, shown, why);
  }
  /* the reserved bytes: the version's after its NUL, and the last word */
  size_t vlen = strnlen(h.version, sizeof h.version), zpos = 0;
  for (size_t i = vlen + 1; !zpos && i < sizeof h.version; i++)
    if (h.version[i]) zpos = offsetof(ck_header, version) + i;
  if (!zpos && h.zero) {
    const unsigned char *z = (const unsigned char *)&h.zero;
    for (size_t i = 0; !zpos && i < sizeof h.zero; i++)
      if (z[i]) zpos = offsetof(ck_header, zero) + i;
  }
  if (zpos || vlen == sizeof h.version) {
    if (vlen == sizeof h.version) zpos = offsetof(ck_header, version) + sizeof h.version - 1;
    snprintf(why, sizeof why, "its reserved header byte %zu is not 0 (bytes after the "
             "version's NUL and 56-63 are written 0): damaged or not written by libsqwell", zpos);
    fclose(fp);
    return refuse(err, shown, why);
  }
  if (strcmp(h.version, sqw_version()) != 0) {
    snprintf(why, sizeof why, "written by libsqwell %.15s, this is %s (a restart continues "
             "bitwise only under the same version)", h.version, sqw_version());
    fclose(fp);
    return refuse(err, shown, why);
  }
  if (h.layout != layout_fingerprint()) {
    fclose(fp);
    return refuse(err, shown, "its layout fingerprint differs from this build's "
                  "(another build of the engine)");
  }
  if (fstat(fileno(fp), &sb) != 0 || (uint64_t)sb.st_size != CK_HEADER + h.length) {
    snprintf(why, sizeof why, "%s: %lld bytes, its header says %llu",
             (uint64_t)sb.st_size < CK_HEADER + h.length ? "truncated" : "longer than written",
             (long long)sb.st_size, (unsigned long long)(CK_HEADER + h.length));
    fclose(fp);
    return refuse(err, shown, why);
  }
  ck_in in = {fp, {FNV_OFFSET, {0}, 0}, h.length, 0};
  const char *bad = NULL;
  if (!(md = calloc(1, sizeof *md))) {
    fclose(fp);
    return sqwi_fail(err, SQW_ENOMEM, "out of memory for the checkpoint '%s'", shown);
  }
  in_get(&in, md, sizeof *md);
  /* nothing in the struct is a pointer any more */
  for (size_t k = 0; k < MD_NARRAYS; k++) array_set(md, &md_arrays[k], NULL);
  md->ck_s = NULL;
  md->progress = NULL;
  md->progress_ctx = NULL;
  if (in.short_read) bad = "truncated";
  if (!bad && (bad = struct_inconsistent(md)) == NULL &&
      payload_length(md, 0) > h.length)
    bad = "its sizes exceed its length";
  for (size_t k = 0; k < MD_NARRAYS && !bad; k++) {
    const md_array *a = &md_arrays[k];
    uint64_t cnt = 0, want = ck_count(md, a->count);
    size_t cap = ck_count(md, a->cap);
    if (in_get(&in, &cnt, sizeof cnt) || cnt != want) {
      bad = in.short_read ? "truncated" : "an array's count is inconsistent";
      break;
    }
    /* records of one cache line each (md_part, md_event) start on a line */
    void *p = a->size % 64 ? calloc(cap ? cap : 1, a->size) : md_calloc_lines(cap, a->size);
    if (!p) {
      fclose(fp);
      sqw_md_free(md);
      return sqwi_fail(err, SQW_ENOMEM, "out of memory for the checkpoint '%s' (%s)", shown,
                      a->name);
    }
    array_set(md, a, p);
    if (!a->packed) {
      if (in_get(&in, p, (size_t)cnt * a->size)) bad = "truncated";
      continue;
    }
    size_t row = (size_t)md->maxcap * a->size;
    for (size_t i = 0; i < md->n && !bad; i++)
      if (md->ncap[i] > md->maxcap) bad = "a row count exceeds its capacity";
      else if (in_get(&in, (char *)p + i * row, md->ncap[i] * a->size)) bad = "truncated";
  }
  ck_run run = {0};
  if (!bad && in_get(&in, &run, sizeof run)) bad = "truncated";
  if (!bad && (run.ns > SQW_MD_MAX_SAMPLES || run.ns * sizeof(sqw_md_sample) != in.left))
    bad = "its series length is inconsistent";
  if (!bad && run.ns) {
    if (!(md->ck_s = malloc(run.ns * sizeof *md->ck_s))) {
      fclose(fp);
      sqw_md_free(md);
      return sqwi_fail(err, SQW_ENOMEM, "out of memory for the checkpoint '%s' (series)", shown);
    }
    if (in_get(&in, md->ck_s, run.ns * sizeof *md->ck_s)) bad = "truncated";
  }
  /* a structure check that failed first on a damaged file: the rest is
   * hashed too (in a small buffer), and a checksum that fails says what
   * happened better than the field it happened to hit */
  if (bad && !in.short_read) {
    char buf[1 << 16];
    while (in.left && !in.short_read) in_get(&in, buf, in.left < sizeof buf ? in.left : sizeof buf);
  }
  if (!in.short_read && in.left == 0 && sum_end(&in.sum) != h.checksum)
    bad = "corrupt (its checksum does not match)";
  /* the renumbering's maps index every array: inverse permutations */
  for (size_t i = 0; !bad && i < md->n; i++)
    if (md->id[i] < 0 || (size_t)md->id[i] >= md->n || md->slot[md->id[i]] != (int32_t)i)
      bad = "its particle numbering is inconsistent";
  /* the run it carries, checked as at its write: its options as a run
   * checks them, its series against them and against the clock */
  char rwhy[sizeof err->message + 64];
  if (!bad && (run.has_run > 1 || run.clusters > 1 || (!run.has_run && run.ns)))
    bad = "its run section is inconsistent";
  if (!bad && run.has_run) {
    sqw_md_run_opts ro = {0};
    ro.time = run.time, ro.sample = run.sample, ro.discard = run.discard;
    ro.clusters = (int)run.clusters;
    sqw_error re = {0};
    if (sqwi_md_series_check(&ro, md->ck_s, run.ns, md->now, &re)) {
      snprintf(rwhy, sizeof rwhy, "its run contradicts itself (%s)", re.message);
      bad = rwhy;
    }
  }
  fclose(fp);
  if (bad) {
    sqw_md_free(md);
    return refuse(err, shown, bad);
  }
  md->ck_n = run.ns;
  md->ck_has_run = run.has_run != 0;
  memset(&md->ck_run, 0, sizeof md->ck_run);
  if (md->ck_has_run) {
    md->ck_run.time = run.time, md->ck_run.sample = run.sample;
    md->ck_run.discard = run.discard, md->ck_run.clusters = (int)run.clusters;
  }
  *out = md;
  return SQW_OK;
}

SQW_API int sqw_md_checkpoint_series_get(const sqw_md *md, sqw_md_run_opts *o,
                                     const sqw_md_sample **s, size_t *ns, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "md", md)) || (st = sqwi_check_ptr(err, "ns", ns))) return st;
  if (o && md->ck_has_run) *o = md->ck_run;
  if (o && !md->ck_has_run) { /* all 0, discard NAN: no run */
    memset(o, 0, sizeof *o);
    o->discard = NAN;
  }
  if (s) *s = md->ck_s;
  *ns = md->ck_n;
  return SQW_OK;
}
