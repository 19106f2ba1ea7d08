/* SPDX-License-Identifier: GPL-3.0-or-later */
/* files.c - the identity of a file the tool writes, so that two outputs
 * that are one file under different names ("./x" and "x", a symbolic or a
 * hard link, "d/../x") are refused before anything is written. */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"

int cli_name_fits(const char *path, size_t extra, size_t *len, long *max) {
  const char *slash = strrchr(path, '/'), *base = slash ? slash + 1 : path;
  size_t dn = slash ? (size_t)(slash - path) + 1 : 0;
  char *dir = malloc(dn + 2);
  if (!dir) return 1; /* no memory: the write itself will say */
  memcpy(dir, path, dn);
  strcpy(dir + dn, dn ? "" : ".");
  long nmax = pathconf(dir, _PC_NAME_MAX);
  free(dir);
  *len = strlen(base) + extra;
  *max = nmax;
  return !(nmax > 0 && *len > (size_t)nmax);
}

char *cli_file_id(const char *path) {
  struct stat st;
  char *id;
  if (stat(path, &st) == 0) { /* it exists (through any links): its inode */
    if (!(id = malloc(64))) return NULL;
    snprintf(id, 64, "inode %llu:%llu", (unsigned long long)st.st_dev,
             (unsigned long long)st.st_ino);
    return id;
  }
  /* not there yet: the real path of its folder and its last name */
  const char *slash = strrchr(path, '/');
  const char *base = slash ? slash + 1 : path;
  size_t dn = slash ? (size_t)(slash - path) : 0;
  char *dir = malloc(dn + 2);
  if (!dir) return NULL;
  if (slash) memcpy(dir, path, dn), dir[dn] = 0;
  if (!slash) strcpy(dir, ".");
  else if (dn == 0) strcpy(dir, "/");
  char *real = realpath(dir, NULL);
  const char *d = real ? real : dir; /* no such folder: as written */
  size_t n = strlen(d) + strlen(base) + 8;
  if ((id = malloc(n))) snprintf(id, n, "path %s/%s", d, base);
  free(real);
  free(dir);
  return id;
}

int cli_same_file(const char *a, const char *b) {
  if (strcmp(a, b) == 0) return 1;
  char *x = cli_file_id(a), *y = cli_file_id(b);
  int same = !x || !y || strcmp(x, y) == 0; /* out of memory: refuse */
  free(x);
  free(y);
  return same;
}

char *cli_frame_head_id(const char *name, int *oom) {
  size_t n = strlen(name), d = 0;
  *oom = 0;
  while (d < n && name[n - 1 - d] >= '0' && name[n - 1 - d] <= '9') d++;
  if (d < 6 || d >= n || name[n - 1 - d] != '.') return NULL;
  char *head = malloc(n - d);
  if (!head) return *oom = 1, NULL;
  memcpy(head, name, n - d - 1);
  head[n - d - 1] = 0;
  char *id = cli_file_id(head);
  free(head);
  if (!id) *oom = 1;
  return id;
}

int cli_frame_is_document(const cli_ctx *cx, const char *snapshot) {
  const char *sl = strrchr(snapshot, '/'), *base = sl ? sl + 1 : snapshot;
  size_t dn = sl ? (size_t)(sl - snapshot) + 1 : 0, bn = strlen(base);
  char *dir = malloc(dn + 3); /* "DIR/" or "./" and its NUL */
  if (!dir) return 1;
  memcpy(dir, snapshot, dn);
  strcpy(dir + dn, dn ? "" : "./");
  DIR *dp = opendir(dir);
  int hit = 0;
  for (struct dirent *e; dp && !hit && (e = readdir(dp));) {
    size_t n = strlen(e->d_name), d = 0;
    if (n <= bn + 1 || strncmp(e->d_name, base, bn) != 0 || e->d_name[bn] != '.') continue;
    while (bn + 1 + d < n && e->d_name[bn + 1 + d] >= '0' && e->d_name[bn + 1 + d] <= '9') d++;
    if (d < 6 || bn + 1 + d != n) continue;
    char *path = malloc(strlen(dir) + n + 1);
    if (!path) { hit = 1; break; }
    sprintf(path, "%s%s", dir, e->d_name);
    hit = cli_is_document(cx, path);
    free(path);
  }
  if (dp) closedir(dp);
  free(dir);
  return hit;
}

int cli_is_document(const cli_ctx *cx, const char *path) {
  FILE *o = cx && cx->out ? cx->out : stdout;
  int fd = fileno(o);
  struct stat a, b;
  if (fd < 0 || fstat(fd, &a) != 0 || stat(path, &b) != 0) return 0;
  return a.st_dev == b.st_dev && a.st_ino == b.st_ino &&
         (S_ISREG(a.st_mode) || S_ISFIFO(a.st_mode) || S_ISSOCK(a.st_mode));
}

char *cli_tmp_name(const char *path, const char *tag) {
  const char *slash = strrchr(path, '/');
  size_t dn = slash ? (size_t)(slash - path) + 1 : 0, n = dn + strlen(tag) + 64;
  char *t = malloc(n);
  if (!t) return NULL;
  memcpy(t, path, dn);
  /* the target's own hash (FNV-1a 64) beside the pid: a sweep's tasks are
   * threads of one process writing into one folder (a snapshot's frames
   * side by side), and two targets must not share a temporary */
  unsigned long long h = 0xcbf29ce484222325ULL;
  for (const unsigned char *p = (const unsigned char *)path; *p; p++)
    h = (h ^ *p) * 0x100000001b3ULL;
  snprintf(t + dn, n - dn, ".sqw-%ld-%016llx-%s.tmp", (long)getpid(), h, tag);
  return t;
}

int cli_can_create(const char *path) {
  struct stat sb;
  if (stat(path, &sb) == 0 && !S_ISREG(sb.st_mode)) return 0; /* written in place */
  char *t = cli_tmp_name(path, "probe");
  if (!t) return 0; /* no memory: the write itself will say */
  int fd = open(t, O_WRONLY | O_CREAT | O_EXCL, 0600), e = errno;
  if (fd >= 0) close(fd), unlink(t);
  free(t);
  return fd >= 0 ? 0 : e;
}

int cli_is_tmp_name(const char *path) {
  const char *slash = strrchr(path, '/'), *b = slash ? slash + 1 : path;
  size_t n = strlen(b);
  return n >= 9 && strncmp(b, ".sqw-", 5) == 0 && strcmp(b + n - 4, ".tmp") == 0;
}

const char *cli_strerror(int errnum, char *buf, size_t n) {
  if (strerror_r(errnum, buf, n) != 0) snprintf(buf, n, "error %d", errnum);
  return buf;
}
